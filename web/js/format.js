// Number formatting for the page: mm and degrees to 3 decimals.

/** @param {number | null | undefined} value @param {number} [decimals] @returns {string} */
export function fixed(value, decimals = 3) {
  if (value === null || value === undefined) return '∞';
  if (!Number.isFinite(value)) return String(value);
  return value.toFixed(decimals);
}

/** @param {number} ratio @returns {string} */
export function percent(ratio) {
  if (!Number.isFinite(ratio)) return '–';
  const sign = ratio > 0 ? '+' : '';
  return `${sign}${(100 * ratio).toFixed(1)} %`;
}

/** @param {string} filename @param {string} text @param {string} type the MIME type */
export function download(filename, text, type) {
  const url = URL.createObjectURL(new Blob([text], { type }));
  const a = document.createElement('a');
  a.href = url;
  a.download = filename;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
}
