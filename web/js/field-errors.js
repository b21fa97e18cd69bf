// Shows a problem's field errors beside the inputs their JSON pointers name.

/** @typedef {{pointer: string, value?: string | null, reason?: string}} FieldError */
/** @typedef {{title?: string, detail?: string, errors?: FieldError[]}} ProblemLike */

/** @param {ParentNode} root */
export function clearFieldErrors(root) {
  root.querySelectorAll('[aria-invalid=true]').forEach((el) => {
    el.removeAttribute('aria-invalid');
    el.removeAttribute('aria-describedby');
  });
  root.querySelectorAll('.field-error').forEach((el) => el.remove());
}

// The input for a pointer: exact match, else the first input below it, else its nearest parent.
/** @param {ParentNode} root @param {string} pointer @returns {Element[]} */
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

// Long binary fractions in a server sentence (278.25599999999997) shortened to what a reader needs.
/** @param {unknown} text @returns {string} */
export function tidyNumbers(text) {
  return String(text).replace(/-?\d+\.\d{7,}(e-?\d+)?/g, (m) => String(Number(Number(m).toPrecision(8))));
}

// A reason as a person reads it: no parser wording, no "(got null)".
/** @param {FieldError} error @returns {string} */
export function humanReason(error) {
  const reason = tidyNumbers(error.reason || '');
  if (/not null|must be a number/.test(reason) && (error.value === 'null' || error.value === null)) return 'enter a number';
  if (error.value === undefined || error.value === null || error.value === 'null' || error.value === '') return reason;
  return `${reason} (entered: ${tidyNumbers(error.value)})`;
}

// Every empty or non-numeric number input under root, marked as needing a number (the server
// names only its first error); returns how many.
/** @param {ParentNode} root @returns {number} */
export function markEmptyInputs(root) {
  let n = 0;
  root.querySelectorAll('input[type=number]').forEach((element) => {
    const input = /** @type {HTMLInputElement} */ (element);
    if (input.value.trim() !== '' || input.getAttribute('aria-invalid') === 'true' || input.closest('[hidden]')) return;
    const id = `field-error-${++counter}`;
    input.setAttribute('aria-invalid', 'true');
    input.setAttribute('aria-describedby', id);
    const note = document.createElement('span');
    note.className = 'field-error';
    note.id = id;
    note.dataset.pointer = input.dataset.pointer || '';
    note.textContent = 'enter a number';
    input.insertAdjacentElement('afterend', note);
    ++n;
  });
  return n;
}

// Marks every field named by problem.errors (pointers prefixed with `prefix`). Returns the
// messages that found no field, for a general error line.
/** @param {ParentNode} root @param {ProblemLike} problem @param {string} [prefix] @returns {string[]} */
export function showFieldErrors(root, problem, prefix = '') {
  const unplaced = [];
  for (const error of problem.errors || []) {
    const inputs = inputsFor(root, prefix + error.pointer);
    const message = humanReason(error);
    if (!inputs.length) {
      unplaced.push(message);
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
  if (!problem.errors) unplaced.push(problem.detail || problem.title || 'the request was refused');
  return unplaced;
}
