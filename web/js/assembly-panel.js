// Recording assembly: upload a joint trace and an instrument trace, show the report, and hand the
// assembled recording to the diagnosis section below.
import { button, el, input, table } from './dom.js';
import { apiPost, ProblemError } from './api.js';
import { fixed } from './format.js';

function escape(text) {
  return String(text).replace(/[&<>"]/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;' }[c]));
}

export class AssemblyPanel {
  constructor() {
    this.form = el('assembly-form');
    this.error = el('assembly-error');
    this.files = {};
    for (const key of ['joints', 'measurements', 'covariates']) {
      document.getElementById(`assembly-${key}`).addEventListener('change', async (e) => {
        const file = e.target.files[0];
        this.files[key] = file ? { name: file.name, text: await file.text() } : undefined;
        button('assembly-run').disabled = !(this.files.joints && this.files.measurements);
      });
    }
    this.form.addEventListener('submit', (e) => { e.preventDefault(); this.run(); });
  }

  async run() {
    this.error.textContent = '';
    const columns = input('assembly-columns').value.trim();
    const period = Number(input('assembly-period').value);
    const body = {
      joints: { text: this.files.joints.text, name: this.files.joints.name, period_s: period },
      measurements: { text: this.files.measurements.text, name: this.files.measurements.name },
    };
    if (columns) body.joints.columns = columns.split(',').map((c) => c.trim());
    if (this.files.covariates) body.covariates = { text: this.files.covariates.text, name: this.files.covariates.name };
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
    window.hexaglideAssembledRecording = csv;
    document.dispatchEvent(new CustomEvent('hexaglide:recording', { detail: { csv, name: 'assembled recording' } }));
  }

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
