// Recording assembly: upload a joint trace and an instrument trace, show the report, and hand the
// assembled recording to the diagnosis section below.
import { button, el, input, table } from './dom.js';
import { apiPost, ProblemError } from './api.js';
import { fixed } from './format.js';

/** @type {Record<string, string>} */
const ENTITIES = { '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;' };
/** @param {unknown} text @returns {string} */
function escape(text) {
  return String(text).replace(/[&<>"]/g, (c) => ENTITIES[c]);
}

/** @typedef {{name: string, text: string}} LoadedFile */
/** @typedef {import('./api-types.js').components['schemas']['AssemblyReport']} Report */

export class AssemblyPanel {
  constructor() {
    this.form = el('assembly-form');
    this.error = el('assembly-error');
    /** @type {{joints?: LoadedFile, measurements?: LoadedFile, covariates?: LoadedFile}} */
    this.files = {};
    for (const key of /** @type {const} */ (['joints', 'measurements', 'covariates'])) {
      const picker = input(`assembly-${key}`);
      picker.addEventListener('change', async () => {
        const file = picker.files?.[0];
        this.files[key] = file ? { name: file.name, text: await file.text() } : undefined;
        button('assembly-run').disabled = !(this.files.joints && this.files.measurements);
      });
    }
    this.form.addEventListener('submit', (e) => { e.preventDefault(); this.run(); });
  }

  async run() {
    this.error.textContent = '';
    const { joints, measurements, covariates } = this.files;
    if (!joints || !measurements) return;
    const columns = input('assembly-columns').value.trim();
    const period = Number(input('assembly-period').value);
    const body = {
      joints: { text: joints.text, name: joints.name, period_s: period,
        ...(columns ? { columns: columns.split(',').map((c) => c.trim()) } : {}) },
      measurements: { text: measurements.text, name: measurements.name },
      ...(covariates ? { covariates: { text: covariates.text, name: covariates.name } } : {}),
    };
    let answer;
    try {
      answer = await apiPost('/api/v1/recordings/assemble', body);
    } catch (e) {
      if (!(e instanceof ProblemError)) throw e;
      const first = (e.problem.errors || [])[0];
      this.error.textContent = `${e.problem.title}: ${first ? `${first.pointer}: ${first.reason}` : e.problem.detail}`;
      return;
    }
    this.show(answer.body.report);
    // Hand the recording to the diagnosis form below.
    const csv = answer.body.recording_csv;
    /** @type {any} */ (window).hexaglideAssembledRecording = csv;
    document.dispatchEvent(new CustomEvent('hexaglide:recording', { detail: { csv, name: 'assembled recording' } }));
  }

  /** @param {Report} r */
  show(r) {
    el('assembly-results').hidden = false;
    const c = r.clock;
    const rows = [
      ['stops', `${r.stops_found} found, ${r.stops_accepted} accepted, ${r.stops_rejected} rejected`],
      ['clock', `controller = ${fixed(c.offset_s, 6)} s (± ${fixed(c.offset_sigma_s * 1e3, 3)} ms) + (1 + ${fixed(c.drift_ppm, 3)} ppm (± ${fixed(c.drift_sigma_ppm, 3)})) × instrument; ${c.onsets_used} onsets${c.ambiguous ? ' — ambiguous alignment' : ''}`],
      ['settling', `median ${fixed(r.settle_median_s, 3)} s, max ${fixed(r.settle_max_s, 3)} s`],
      ['per-stop spread', `${fixed(r.instrument_noise_mm * 1e3, 2)} µm per coordinate`],
    ];
    table('assembly-report').innerHTML =
      '<caption>What the assembly did</caption><tbody>' +
      rows.map(([k, v]) => `<tr><th scope="row">${escape(k)}</th><td>${escape(v)}</td></tr>`).join('') + '</tbody>';
    const rejected = (r.stops || []).filter((s) => !s.accepted);
    el('assembly-rejected').innerHTML = rejected.length
      ? rejected.map((s) => `<li>stop ${s.stop} (${fixed(s.start_s, 3)}–${fixed(s.end_s, 3)} s): ${escape(s.reason)}</li>`).join('')
      : '<li>none</li>';
  }
}
