// Labelled number inputs whose data-pointer names the request field they fill.

/**
 * @param {HTMLElement} container
 * @param {{label: string, pointer: string, value?: number | string, step?: number | string, id?: string}} spec
 * @returns {HTMLInputElement}
 */
export function numberField(container, { label, pointer, value, step = 'any', id }) {
  const wrap = document.createElement('label');
  wrap.className = 'field';
  wrap.textContent = label;
  const input = document.createElement('input');
  input.type = 'number';
  input.step = String(step);
  input.dataset.pointer = pointer;
  if (id) input.id = id;
  if (value !== undefined) input.value = String(value);
  wrap.append(input);
  container.append(wrap);
  return input;
}

// A number, or null for an empty or non-numeric entry (the server then names the field).
/** @param {HTMLInputElement} input @returns {number | null} */
export function readNumber(input) {
  const v = input.value.trim();
  if (v === '') return null;
  const n = Number(v);
  return Number.isFinite(n) ? n : null;
}

/** @param {HTMLInputElement[]} inputs three inputs (x, y, z) @returns {[number | null, number | null, number | null]} */
export function readTriple(inputs) {
  return [readNumber(inputs[0]), readNumber(inputs[1]), readNumber(inputs[2])];
}
