// Commissioning: the last diagnosis' calibration (parameters ± 1σ, identifiability), its
// controller exports as downloads, the calibrated geometry into the editor, and a measurement plan.
import { button, el, input, table } from './dom.js';
import { apiPost } from './api.js';
import { clearFieldErrors, tidyNumbers } from './field-errors.js';
import { download, fixed } from './format.js';
import { showProblem } from './job.js';
import { numberField, readNumber } from './number-field.js';

/** @type {import('./api-types.js').components['schemas']['ExportFormat'][]} */
const ALL_FORMATS = ['linuxcnc_type0', 'linuxcnc_type1', 'sinumerik', 'twincat', 'csv', 'plc_thermal', 'geometry_json',
  'kinematics_parameters'];

/** @param {unknown} text @returns {string} */
function escape(text) {
  /** @type {Record<string, string>} */
  const entities = { '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;' };
  return String(text).replace(/[&<>"]/g, (c) => entities[c]);
}

// A geometric parameter in the reader's units: lengths in µm, angles in arcseconds.
/** @param {string} name @param {number | null | undefined} value @returns {string} */
function inUnits(name, value) {
  if (value === null || value === undefined) return '–';
  if (/_mm$/.test(name)) return `${fixed(value * 1000, 1)} µm`;
  return `${fixed(value * 206264.806, 1)}″`;  // radians to arcseconds
}

/** @typedef {import('./api-types.js').components['schemas']['DiagnosisResult']} Diagnosis */

export class CommissioningPanel {
  /** @param {{editor: import('./geometry-editor.js').GeometryEditor}} options */
  constructor({ editor }) {
    this.editor = editor;
    /** @type {Diagnosis | null} */
    this.diagnosis = null;
    /** @type {any} */
    this.plan = null;
    button('calibration-load').addEventListener('click', () => {
      if (this.diagnosis) this.editor.setGeometry(this.diagnosis.calibrated_model.geometry);
    });
    button('calibration-download-model').addEventListener('click', () => {
      if (this.diagnosis) download('calibrated-model.json', JSON.stringify(this.diagnosis.calibrated_model, null, 2), 'application/json');
    });
    button('export-run').addEventListener('click', () => this.runExports());
    const f = el('plan-fields');
    this.stops = numberField(f, { label: 'measured stops', pointer: '/stops', value: 40, step: 1, id: 'plan-stops' });
    this.noise = numberField(f, { label: 'instrument noise (µm)', pointer: '/instrument/position_noise_mm', value: 5, id: 'plan-noise' });
    this.range = numberField(f, { label: 'workspace half-range x, y (mm)', pointer: '/workspace/half_range_xy_mm', value: 30, id: 'plan-range' });
    el('plan-form').addEventListener('submit', (e) => { e.preventDefault(); this.runPlan(); });
    button('plan-download').addEventListener('click', () => {
      if (this.plan) download('calibration-plan.csv', this.plan.program_csv, 'text/csv');
    });
  }

  // The diagnosis result (null while a new one runs: nothing stale stays).
  /** @param {Diagnosis | null} d */
  setDiagnosis(d) {
    this.diagnosis = d;
    el('calibration-results').hidden = !d;
    el('calibration-empty').hidden = !!d;
    el('export-files').replaceChildren();
    if (!d) return;
    const c = d.calibration;
    const shown = c.parameters.filter((p) => p.value !== null && p.value !== 0);
    el('calibration-summary').textContent =
      `${shown.length} of ${c.parameters.length} geometric parameters fitted; residual σ ` +
      `${c.residual_sigma_mm === null ? '–' : fixed(c.residual_sigma_mm * 1000, 1)} µm. ${c.note}`;
    table('calibration-table').innerHTML =
      '<caption>Calibrated deviations from the nominal geometry, ± 1σ (lengths in µm, angles in arcseconds)</caption>' +
      '<thead><tr><th scope="col">leg</th><th scope="col">parameter</th><th scope="col">value</th><th scope="col">± 1σ</th></tr></thead><tbody>' +
      shown.map((p) => `<tr><th scope="row">${p.leg}</th><td>${escape(p.parameter.replace(/_/g, ' '))}</td>` +
        `<td>${inUnits(p.parameter, p.value)}</td><td>${inUnits(p.parameter, p.uncertainty)}</td></tr>`).join('') + '</tbody>';
    const i = d.identifiability;
    el('identifiability-summary').textContent =
      `${i.identifiable_count} of ${i.parameter_count} parameters identifiable; condition number ` +
      `${i.condition_number === null ? '∞' : fixed(i.condition_number, 1)}, observability index O1 ` +
      `${i.observability_index === null ? '–' : Number(i.observability_index.toPrecision(3))}. ${i.note}`;
    el('identifiability-list').innerHTML = i.unidentifiable.length
      ? i.unidentifiable.map((u) => `<li>not identifiable: ${escape(u.combination.replace(/_/g, ' '))}</li>`).join('')
      : '<li>every parameter is identifiable from these stops</li>';
  }

  async runExports() {
    if (!this.diagnosis) return;
    const error = el('export-error');
    const list = el('export-files');
    error.textContent = '';
    list.replaceChildren();
    let r;
    try {
      ({ body: r } = await apiPost('/api/v1/compensations', {
        geometry: this.editor.geometry(), // The diagnosis's model is what the compensation takes; the contract types the two apart.
        calibrated_model: /** @type {any} */ (this.diagnosis.calibrated_model),
        rows: readNumber(input('export-rows')) ?? undefined, formats: ALL_FORMATS,
      }));
    } catch (e) {
      showProblem(e, { editorSection: this.editor.section, form: el('calibration-results'), error });
      return;
    }
    const files = r.export?.files || [];
    this.files = files;
    files.forEach((f, k) => {
      const li = document.createElement('li');
      const button = document.createElement('button');
      button.type = 'button';
      button.className = 'export-download';
      button.textContent = `Download ${f.file_name}`;
      button.addEventListener('click', () => download(f.file_name, f.text, 'text/plain'));
      li.append(button, ` ${f.format.replace(/_/g, ' ')} (${f.manual_section})`);
      list.append(li);
      if (k === 0) button.focus();
    });
    for (const term of r.export?.pose_dependent || []) {
      const li = document.createElement('li');
      li.textContent = `not in a per-joint table (left to the corrected commands): ${tidyNumbers(term)}`;
      list.append(li);
    }
  }

  async runPlan() {
    const form = el('plan-form');
    const error = el('plan-error');
    clearFieldErrors(form);
    error.textContent = '';
    el('plan-results').hidden = true;
    const noise = readNumber(this.noise);
    const request = {
      geometry: this.editor.geometry(), stops: readNumber(this.stops) ?? undefined,
      instrument: { kind: /** @type {const} */ ('position'), position_noise_mm: noise === null ? undefined : noise / 1000 },
      workspace: { half_range_xy_mm: readNumber(this.range) ?? undefined },
    };
    let p;
    try {
      ({ body: p } = await apiPost('/api/v1/plans', request));
    } catch (e) {
      showProblem(e, { editorSection: this.editor.section, form, error });
      return;
    }
    this.plan = p;
    el('plan-summary').textContent = `${p.measured_stops} measured + ${p.reference_stops} reference stops; ` +
      `predicted accuracy after calibration ${p.predicted_accuracy_mm === null ? '–' : fixed(p.predicted_accuracy_mm * 1000, 2)} µm RMS per coordinate; ` +
      `condition number ${p.indices.condition_number === null ? '∞' : fixed(p.indices.condition_number, 1)}.`;
    table('plan-table').innerHTML =
      '<caption>Predicted 1σ of each parameter after calibration (lengths in µm, angles in arcseconds)</caption>' +
      '<thead><tr><th scope="col">leg</th><th scope="col">parameter</th><th scope="col">1σ</th></tr></thead><tbody>' +
      p.parameters.map((x) => `<tr><th scope="row">${x.leg}</th><td>${escape(String(x.parameter).replace(/_/g, ' '))}</td>` +
        `<td>${inUnits(String(x.parameter), x.sigma)}</td></tr>`).join('') + '</tbody>';
    el('plan-results').hidden = false;
  }
}
