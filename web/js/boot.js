// Starts the page's first API calls (the prototype and the paper's tables) as soon as api.js is
// loaded, while the other modules are still arriving; main.js awaits them.
import { apiGet } from './api.js';

const boot = Promise.all([
  apiGet('/api/v1/presets/paper-prototype'), apiGet('/api/v1/reference/paper-tables')]);
/** @typedef {typeof boot} Boot the two answers main.js starts from */
/** @type {Window & {hexaglideBoot?: Boot}} */ (window).hexaglideBoot = boot;
// A refusal (e.g. 401) is reported by main.js when it awaits this; not an unhandled rejection here.
boot.catch(() => {});
