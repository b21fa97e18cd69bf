// Typed look-ups of the page's elements (web/index.html): a missing id is a programming error.

/** @param {string} id @returns {HTMLElement} */
export function el(id) {
  const found = document.getElementById(id);
  if (!found) throw new Error(`index.html has no #${id}`);
  return found;
}
/** @param {string} id @returns {HTMLInputElement} */
export const input = (id) => /** @type {HTMLInputElement} */ (el(id));
/** @param {string} id @returns {HTMLSelectElement} */
export const select = (id) => /** @type {HTMLSelectElement} */ (el(id));
/** @param {string} id @returns {HTMLButtonElement} */
export const button = (id) => /** @type {HTMLButtonElement} */ (el(id));
/** @param {string} id @returns {HTMLTableElement} */
export const table = (id) => /** @type {HTMLTableElement} */ (el(id));
/** @param {string} id @returns {HTMLProgressElement} */
export const progress = (id) => /** @type {HTMLProgressElement} */ (el(id));
/** @param {string} id @returns {HTMLFormElement} */
export const form = (id) => /** @type {HTMLFormElement} */ (el(id));
