// Shows a problem's field errors beside the inputs their JSON pointers name.

export function clearFieldErrors(root) {
  root.querySelectorAll('[aria-invalid=true]').forEach((el) => {
    el.removeAttribute('aria-invalid');
    el.removeAttribute('aria-describedby');
  });
  root.querySelectorAll('.field-error').forEach((el) => el.remove());
}

// The input for a pointer: exact match, else the first input below it, else its nearest parent.
function inputsFor(root, pointer) {
  let p = pointer;
  while (p) {
    const exact = root.querySelectorAll(`[data-pointer="${CSS.escape(p)}"]`);
    if (exact.length) return [...exact];
    const below = root.querySelectorAll(`[data-pointer^="${CSS.escape(p + '/')}"]`);
    if (below.length) return [...below];
    p = p.slice(0, p.lastIndexOf('/'));
  }
  return [];
}

let counter = 0;

// Marks every field named by problem.errors (pointers prefixed with `prefix`). Returns the
// messages that found no field, for a general error line.
export function showFieldErrors(root, problem, prefix = '') {
  const unplaced = [];
  for (const error of problem.errors || []) {
    const inputs = inputsFor(root, prefix + error.pointer);
    const message = `${error.reason} (got ${error.value})`;
    if (!inputs.length) {
      unplaced.push(`${error.pointer || 'request'}: ${message}`);
      continue;
    }
    const id = `field-error-${++counter}`;
    inputs.forEach((input) => {
      input.setAttribute('aria-invalid', 'true');
      input.setAttribute('aria-describedby', id);
    });
    const note = document.createElement('span');
    note.className = 'field-error';
    note.id = id;
    note.dataset.pointer = prefix + error.pointer;
    note.textContent = message;
    inputs[0].insertAdjacentElement('afterend', note);
  }
  if (!problem.errors) unplaced.push(problem.detail || problem.title);
  return unplaced;
}
