// Labelled number inputs whose data-pointer names the request field they fill.

export function numberField(container, { label, pointer, value, step = 'any', id }) {
  const wrap = document.createElement('label');
  wrap.className = 'field';
  wrap.textContent = label;
  const input = document.createElement('input');
  input.type = 'number';
  input.step = step;
  input.dataset.pointer = pointer;
  if (id) input.id = id;
  if (value !== undefined) input.value = value;
  wrap.append(input);
  container.append(wrap);
  return input;
}

// A number, or null for an empty or non-numeric entry (the server then names the field).
export function readNumber(input) {
  const v = input.value.trim();
  if (v === '') return null;
  const n = Number(v);
  return Number.isFinite(n) ? n : null;
}
