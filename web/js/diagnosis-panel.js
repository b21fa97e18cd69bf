// Recording diagnosis: upload a CSV, run the diagnosis job, show residuals, findings and maps.
import { button, el, input, progress, table } from './dom.js';
import { clearFieldErrors } from './field-errors.js';
import { fixed } from './format.js';
import { describeEnd, runJob } from './job.js';
import { figurePlot, sharedRange } from './plots.js';

/** @typedef {import('./api-types.js').components['schemas']} Schemas */
/** @typedef {Schemas['DiagnosisResult']} Diagnosis */

/** @type {Record<string, string>} */
const ENTITIES = { '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;' };
/** @param {unknown} text @returns {string} */
function escape(text) {
  return String(text).replace(/[&<>"]/g, (c) => ENTITIES[c] ?? c);
}

/** @type {Record<string, string>} */
const UNITS = { mm: 'µm', um: 'µm', deg: '°', rad: 'rad', s: 's', K: 'K', N: 'N', ppm: 'ppm' };

/** @param {number | null} v @param {number} scale @returns {number | null} null stays null (no value) */
const scaled = (v, scale) => (v === null ? null : v * scale);

// A parameter name as a reader says it: "dead_band_mm" → "dead band (µm)" when the card is in µm.
/** @param {string} name @returns {{text: string, unit: string, scale: number}} */
export function parameterLabel(name) {
  const m = /^(.*?)_(mm|deg|rad|s|K|N|ppm|um)$/.exec(name);
  const base = (m ? m[1] : name).replace(/_/g, ' ').replace(/\bq mod\b/, 'lead error').replace(/\bq\b/, 'joint');
  const unit = m ? UNITS[m[2] ?? ''] ?? '' : '';
  return { text: base, unit, scale: m && m[2] === 'mm' ? 1000 : 1 };
}

// A length in mm as µm to one decimal; '–' when there is none (no stops to measure it on).
/** @param {number | null} v_mm @returns {string} */
const um = (v_mm) => (v_mm === null ? '–' : fixed(v_mm * 1000, 1));

// Four significant digits, whatever the magnitude (a phase is not given to six decimals).
/** @param {number | null | undefined} v @returns {string} */
function sig(v) {
  if (v === null || v === undefined || !Number.isFinite(v)) return '–';
  if (v === 0) return '0';
  return Number(v.toPrecision(4)).toString();
}

export class DiagnosisPanel {
  /**
   * @param {{editor: import('./geometry-editor.js').GeometryEditor, onResult?: (d: Diagnosis | null) => void}} options
   */
  constructor({ editor, onResult }) {
    this.editor = editor;
    this.onResult = onResult;
    /** @type {string | undefined} the chosen or assembled recording */
    this.csv = undefined;
    this.form = el('diagnosis-form');
    this.error = el('diagnosis-error');
    const fileInput = input('diagnosis-file');
    fileInput.addEventListener('change', async () => {
      const file = fileInput.files?.[0];
      if (!file) return;
      this.csv = await file.text();
      el('diagnosis-file-name').textContent = `${file.name} (${this.csv.split('\n').length} lines)`;
      button('diagnosis-run').disabled = false;
    });
    this.form.addEventListener('submit', (e) => { e.preventDefault(); this.run(); });
  }

  async run() {
    clearFieldErrors(this.form);
    this.error.textContent = '';
    // The previous file's results go at once: never shown beside a new run's stage.
    el('diagnosis-results').hidden = true;
    el('diagnosis-findings').replaceChildren();
    el('diagnosis-plots').replaceChildren();
    this.onResult?.(null);
    // No recording yet: the run button is disabled until one is chosen; the server would name /recording_csv.
    const status = await runJob('/api/v1/diagnoses', { geometry: this.editor.geometry(), recording_csv: /** @type {string} */ (this.csv) }, {
      editorSection: this.editor.section, form: this.form, error: this.error,
      runButton: button('diagnosis-run'),
      progress: progress('diagnosis-progress'),
      stage: el('diagnosis-stage'),
    });
    if (!status) return;
    if (status.state === 'succeeded' && status.result) { this.show(status.result); this.onResult?.(status.result); }
    else this.error.textContent = `Diagnosis ${describeEnd(status)}.`;
  }

  /** @param {Diagnosis} d */
  show(d) {
    el('diagnosis-results').hidden = false;
    const v = d.verdict;
    const verdict = el('diagnosis-verdict');
    verdict.className = v.state === 'explained' ? 'verdict-explained' : 'verdict-unexplained';
    verdict.innerHTML = `<strong>${v.state === 'explained' ? 'Explained' : 'Unexplained residual'}:</strong> ${escape(v.text)}`;
    const nf = d.noise_floor;
    el('diagnosis-noise-floor').textContent =
      `Noise floor ${nf.position_mm === null ? '–' : fixed(nf.position_mm * 1000, 2)} µm per coordinate (${nf.method}): ${nf.text}`;
    const h = d.heldout_rms_mm;
    table('diagnosis-rms').innerHTML =
      '<caption>Position residual (µm): all stops, and on the held-out stops no fit has seen</caption>' +
      '<thead><tr><th scope="col">model</th><th scope="col">RMS, all stops</th><th scope="col">held-out RMS</th></tr></thead><tbody>' +
      /** @type {[string, Schemas['DiagnosisAnalysis'], number | null][]} */ ([['nominal geometry', d.baseline, h.nominal],
        ['calibrated geometry', d.geometry, h.geometry], ['geometry + effects', d.final, h.final]])
        .map(([name, a, held]) => `<tr><th scope="row">${name}</th><td>${um(a.rms_mm)}</td><td>${um(held)}</td></tr>`).join('') +
      '</tbody>';
    const findings = el('diagnosis-findings');
    findings.innerHTML = d.findings.length ? d.findings.map((f) => {
      const params = Object.entries(f.parameters).map(([name, values]) => {
        const l = parameterLabel(name);
        return `${escape(l.text)} = ${values.map((v, i) => `${sig(scaled(v, l.scale))} ± ${sig(scaled(f.uncertainty[name]?.[i] ?? null, l.scale))}`).join(', ')}${l.unit ? ` ${l.unit}` : ''}`;
      }).join('; ');
      const where = f.legs.length ? ` on leg${f.legs.length > 1 ? 's' : ''} ${f.legs.join(', ')}` : '';
      const constants = Object.entries(f.constants || {}).map(([name, c]) => {
        const l = parameterLabel(name);
        return `${escape(l.text)} = ${sig(scaled(c.value, l.scale))} ± ${sig(scaled(c.uncertainty, l.scale))}${l.unit ? ` ${l.unit}` : ''}`;
      }).join('; ');
      return `<article class="finding"><h4>${escape(f.effect)}${where} (${escape(f.kind)}, site ${escape(f.site)})</h4>` +
        `<p><strong>Formula:</strong> <code>${escape(f.formula)}</code>${constants ? `; ${constants}` : ''}</p>` +
        `<p>${escape(params)}</p><p><strong>Evidence:</strong> ${escape(f.evidence)}</p>` +
        `<p><strong>Physics:</strong> ${escape(f.physics)}</p>` +
        (f.runner_up ? `<p><strong>Runner-up:</strong> ${escape(f.runner_up.explanation)} (${escape(f.runner_up.evidence)})</p>` : '') +
        (f.site_distinguishable === false
          ? `<p><strong>Site:</strong> not distinguishable in this recording (${escape(f.site)} or ${escape(f.tied_site)})</p>`
          : '') +
        (f.plausible ? '' : `<p><strong>Implausible:</strong> ${escape(f.implausibility)}</p>`) +
        `<p>Held-out RMS ${um(f.heldout_rms_mm.without)} → ${um(f.heldout_rms_mm.with)} µm.</p></article>`;
    }).join('') : '<p>No effect kept; see the verdict above for what remains.</p>';
    const box = el('diagnosis-plots');
    box.replaceChildren();
    /** @type {Promise<HTMLDivElement>[]} */
    const plots = [];
    for (const f of d.findings) {
      for (const series of f.series || []) {
        const what = series.leg ? `Leg ${series.leg}: joint residual` : `${series.component} residual`;
        plots.push(figurePlot(box, { title: `${what} against ${f.signal} (µm)`, className: 'heatmap diagnosis-plot',
          summary: `${series.signal.length} stops, without and with ${f.effect}.`,
          traces: [
            { x: series.signal, y: series.residual_before_mm.map((v) => scaled(v, 1000)), mode: 'markers', name: `without ${f.effect}`, marker: { size: 4 } },
            { x: series.signal, y: series.residual_after_mm.map((v) => scaled(v, 1000)), mode: 'markers', name: 'with it', marker: { size: 4 } }],
          layout: { xaxis: { title: { text: f.signal } }, yaxis: { title: { text: series.leg ? 'joint residual (µm)' : 'position residual (µm)' } } } }));
      }
    }
    // Before and after on one colour scale: a 30× improvement must look like one.
    /** @type {[string, Schemas['DiagnosisAnalysis']][]} */
    const analyses = [['nominal geometry', d.baseline], ['geometry + effects', d.final]];
    const range = sharedRange(analyses.map(([, a]) => a.map.cells.map((c) => scaled(c.rms_mm, 1000))));
    for (const [name, analysis] of analyses) {
      const cells = analysis.map.cells;
      const r = sharedRange([cells.map((c) => scaled(c.rms_mm, 1000))]);
      plots.push(figurePlot(box, { title: `Residual RMS over the workspace, ${name} (µm)`, className: 'heatmap diagnosis-plot',
        summary: r ? `${fixed(r[0], 1)} to ${fixed(r[1], 1)} µm; both maps share one colour scale.` : 'No cells.',
        dataset: { map: name },
        traces: [{ type: 'heatmap', x: cells.map((c) => c.x_mm), y: cells.map((c) => c.y_mm),
          z: cells.map((c) => scaled(c.rms_mm, 1000)), colorscale: 'Viridis', colorbar: { title: { text: 'µm' } },
          ...(range ? { zmin: range[0], zmax: range[1] } : {}) }],
        layout: { xaxis: { title: { text: 'x (mm)' } }, yaxis: { title: { text: 'y (mm)' }, scaleanchor: 'x' } } }));
    }
    return Promise.all(plots);
  }
}
