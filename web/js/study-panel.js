// The tolerance study: inputs, the job (progress, cancel), statistics, heatmaps, downloads.
import { button, el, progress, select, table } from './dom.js';
import { apiDelete, apiGet } from './api.js';
import { clearFieldErrors } from './field-errors.js';
import { download, fixed, percent } from './format.js';
import { describeEnd, followBusy, submitJob } from './job.js';
import { numberField, readNumber, readTriple } from './number-field.js';
import { drawPlot, figurePlot, sharedRange } from './plots.js';

/** @typedef {import('./api-types.js').components['schemas']} Schemas */
/** @typedef {`/api/v1/studies/${string}`} StudyLocation */
/** @typedef {import('./job.js').StatusAt<StudyLocation>} StudyStatus */
/** @typedef {keyof Schemas['Components6']} ComponentKey */
/** @typedef {keyof Schemas['Tolerances']} ToleranceKey */
/** @typedef {keyof Schemas['PaperTables']['tables']} PaperSource */
/** @typedef {'x_mm' | 'y_mm' | 'z_mm'} GridAxisName */
/** @typedef {{min: HTMLInputElement, max: HTMLInputElement, step: HTMLInputElement}} GridInputs */

/** @type {{key: ComponentKey, title: string, unit: string}[]} */
const COMPONENTS = [
  { key: 'dx_mm', title: 'Δx', unit: 'mm' }, { key: 'dy_mm', title: 'Δy', unit: 'mm' },
  { key: 'dz_mm', title: 'Δz', unit: 'mm' }, { key: 'rx_deg', title: 'Δθx', unit: '°' },
  { key: 'ry_deg', title: 'Δθy', unit: '°' }, { key: 'rz_deg', title: 'Δθz', unit: '°' },
];
/** @type {[ToleranceKey, string][]} */
const TOLERANCES = [
  ['bar_length_mm', 'bar length ± (mm)'], ['axis_position_mm', 'axis position ± (mm)'],
  ['axis_orientation_arcmin', 'axis cone (arcmin)'], ['platform_joint_mm', 'platform joint ± (mm)'],
  ['joint_zero_offset_mm', 'joint zero offset ± (mm)'],
];

export class StudyPanel {
  /**
   * @param {{editor: import('./geometry-editor.js').GeometryEditor, paperTables: Schemas['PaperTables'],
   *   prototype: Schemas['Geometry']}} options
   */
  constructor({ editor, paperTables, prototype }) {
    this.editor = editor;
    this.paper = paperTables;
    this.prototype = prototype;
    this.form = el('study-form');
    this.section = el('study-section');
    this.progress = progress('study-progress');
    this.stage = el('study-stage');
    this.error = el('study-error');
    this.runButton = button('study-run');
    this.cancelButton = button('study-cancel');
    /** @type {StudyLocation | null | undefined} the running or shown study's status path */
    this.location = undefined;
    /** @type {StudyStatus | undefined} the shown study */
    this.status = undefined;
    const paperGrid = paperTables.workspace.grid;
    if (!paperGrid) throw new Error('the paper tables have no workspace grid');
    this.paperGrid = paperGrid;
    const fields = this.buildFields();
    this.tolerance = fields.tolerance;
    this.grid = fields.grid;
    this.rotation = fields.rotation;
    this.samples = fields.samples;
    this.seed = fields.seed;
    this.zReference = fields.zReference;
    this.form.addEventListener('submit', (e) => { e.preventDefault(); this.run(); });
    this.cancelButton.addEventListener('click', () => this.cancel());
    const paperSource = select('paper-source');
    paperSource.addEventListener('change', () => this.applyPaperSource(/** @type {PaperSource | ''} */ (paperSource.value)));
    button('download-json').addEventListener('click', () => this.downloadJson());
    button('download-csv').addEventListener('click', () => this.downloadCsv());
    select('z-layer').addEventListener('change', () => this.drawMaps());
    const mapComponent = select('map-component');
    mapComponent.innerHTML = COMPONENTS.map((c) => `<option value="${c.key}">${c.title} (${c.unit})</option>`).join('');
    mapComponent.addEventListener('change', () => this.drawMaps());
    // An edited tolerance is no longer the paper's table.
    for (const [key] of TOLERANCES) {
      this.tolerance[key].addEventListener('input', () => { select('paper-source').value = ''; });
    }
    // The grid's z follows the editor's home when it was at the old home (e.g. an optimum loaded).
    document.addEventListener('hexaglide:home', (e) => {
      const { oldHome, newHome } = /** @type {import('./geometry-editor.js').HomeEvent} */ (e).detail;
      for (const k of /** @type {const} */ (['min', 'max'])) {
        const input = this.grid.z_mm[k];
        if (input.value === '' || readNumber(input) === oldHome[2]) input.value = String(newHome[2]);
      }
    });
    this.applyPaperSource('combined');
  }

  buildFields() {
    const t = el('tolerance-fields');
    const tolerance = /** @type {Record<ToleranceKey, HTMLInputElement>} */ (Object.fromEntries(TOLERANCES.map(([key, label]) =>
      [key, numberField(t, { label, pointer: `/tolerances/${key}`, value: 0, id: `tol-${key}` })])));
    const g = el('grid-fields');
    const paperGrid = this.paperGrid;
    /** @param {GridAxisName} axis @returns {GridInputs} */
    const axisInputs = (axis) => {
      const name = axis[0];
      /** @param {'min' | 'max' | 'step'} k */
      const field = (k) => numberField(g, { label: `${name} ${k} (mm)`, pointer: `/workspace/grid/${axis}/${k}`,
        value: paperGrid[axis][k], id: `grid-${name}-${k}` });
      return { min: field('min'), max: field('max'), step: field('step') };
    };
    /** @type {Record<GridAxisName, GridInputs>} */
    const grid = { x_mm: axisInputs('x_mm'), y_mm: axisInputs('y_mm'), z_mm: axisInputs('z_mm') };
    const rotation = ['rx', 'ry', 'rz'].map((r, k) =>
      numberField(g, { label: `${r} (deg)`, pointer: `/workspace/grid/rotation_deg/${k}`, value: 0 }));
    const s = el('sampling-fields');
    const samples = numberField(s, { label: 'samples per pose', pointer: '/samples_per_pose', value: 100, step: 1, id: 'samples' });
    const seed = numberField(s, { label: 'seed', pointer: '/seed', value: 1, step: 1, id: 'seed' });
    const label = document.createElement('label');
    label.className = 'field';
    label.textContent = 'z reference';
    const zReference = document.createElement('select');
    zReference.dataset.pointer = '/z_reference';
    zReference.id = 'z-reference';
    zReference.innerHTML = '<option value="nominal">nominal (correct)</option>' +
      '<option value="first_sample">first sample (as the authors\' notebook)</option>';
    label.append(zReference);
    s.append(label);
    return { tolerance, grid, rotation, samples, seed, zReference };
  }

  /** @param {PaperSource | ''} source '' for custom tolerances */
  applyPaperSource(source) {
    if (!source) return;
    const t = this.paper.tables[source].tolerances;
    for (const [key] of TOLERANCES) this.tolerance[key].value = t[key] === undefined ? '' : String(t[key]);
    this.zReference.value = this.paper.z_reference;  // compare like with like: the authors' z reference
  }

  /** @returns {import('./job.js').JobRequest<'/api/v1/studies'>} */
  request() {
    /** @param {GridAxisName} a */
    const axis = (a) => {
      const g = this.grid[a];
      return { min: readNumber(g.min), max: readNumber(g.max), step: readNumber(g.step) };
    };
    return {
      geometry: this.editor.geometry(),
      tolerances: Object.fromEntries(TOLERANCES.map(([key]) => [key, readNumber(this.tolerance[key])])),
      workspace: { grid: { x_mm: axis('x_mm'), y_mm: axis('y_mm'), z_mm: axis('z_mm'), rotation_deg: readTriple(this.rotation) } },
      samples_per_pose: readNumber(this.samples),
      seed: readNumber(this.seed),
      z_reference: /** @type {Schemas['ZReference']} */ (this.zReference.value),
    };
  }

  /** @param {Schemas['StudyRequest']} r a study's request as the service stored it */
  setRequest(r) {
    const grid = r.workspace.grid;
    // The page's form holds a geometry and a grid; a study by preset name or pose list is not shown.
    if (!r.geometry) throw new Error('the study names a preset, not a geometry; the page shows only studies of a geometry');
    if (!grid) throw new Error('the study lists poses, not a grid; the page shows only studies of a grid');
    this.editor.setGeometry(r.geometry);
    for (const [key] of TOLERANCES) this.tolerance[key].value = String(r.tolerances?.[key] ?? 0);
    for (const a of /** @type {const} */ (['x_mm', 'y_mm', 'z_mm'])) {
      for (const k of /** @type {const} */ (['min', 'max', 'step'])) this.grid[a][k].value = String(grid[a][k] ?? '');
    }
    (grid.rotation_deg || [0, 0, 0]).forEach((v, k) => { this.rotation[k].value = String(v); });
    this.samples.value = String(r.samples_per_pose ?? 100);
    this.seed.value = String(r.seed ?? 1);
    this.zReference.value = r.z_reference || 'nominal';
    select('paper-source').value = '';
  }

  async run() {
    clearFieldErrors(this.section);
    clearFieldErrors(this.editor.section);
    this.error.textContent = '';
    this.stage.textContent = 'submitting…';
    this.progress.value = 0;
    const request = this.request();
    this.location = await submitJob('/api/v1/studies', request,
      { editorSection: this.editor.section, form: this.section, error: this.error });
    if (this.location) await this.follow(this.location);
  }

  /** @param {StudyLocation} location */
  async follow(location) {
    try {
      const status = await followBusy(location,
        { runButton: this.runButton, cancelButton: this.cancelButton, progress: this.progress, stage: this.stage });
      if (status.state === 'succeeded') {
        this.show(status);
        history.replaceState(null, '', `#study=${status.id}`);
      } else {
        this.error.textContent = `Study ${describeEnd(status)}.`;
      }
    } catch (e) {
      this.error.textContent = /** @type {Error} */ (e).message;
    }
  }

  async cancel() {
    if (!this.location) return;
    try { await apiDelete(this.location); } catch (e) { this.error.textContent = /** @type {Error} */ (e).message; }
  }

  /** @param {string} id a study's id (from a shared #study= link) */
  async load(id) {
    /** @type {StudyLocation} */
    const path = `/api/v1/studies/${id}`;
    const { body } = await apiGet(path);
    // The contract's `location` of a study is its status path.
    const location = /** @type {StudyLocation} */ (body.location);
    this.location = location;
    this.setRequest(body.request);
    if (body.state === 'succeeded') this.show(body);
    else if (['queued', 'running'].includes(body.state)) await this.follow(location);
  }

  // The paper's table when the study is the paper's set-up for one of its sources.
  /** @param {StudyStatus} status @returns {{source: string, table: Schemas['PaperTable']} | null} */
  paperTable(status) {
    const r = status.request;
    if (!r.geometry || JSON.stringify(r.geometry.legs) !== JSON.stringify(this.prototype.legs)) return null;
    const g = r.workspace.grid, p = this.paperGrid;
    if (!g || /** @type {const} */ (['x_mm', 'y_mm']).some((a) =>
      /** @type {const} */ (['min', 'max', 'step']).some((k) => g[a][k] !== p[a][k]))) return null;
    for (const [source, table] of Object.entries(this.paper.tables)) {
      if (TOLERANCES.every(([key]) => (r.tolerances[key] ?? 0) === table.tolerances[key])) return { source, table };
    }
    return null;
  }

  /** @param {StudyStatus} status a succeeded study */
  show(status) {
    const result = status.result;
    if (!result) throw new Error(`study ${status.id} succeeded without a result`);
    this.status = status;
    el('study-results').hidden = false;
    const paper = this.paperTable(status);
    el('study-summary').textContent =
      `${result.poses.length} poses × ${result.samples_per_pose} samples, seed ${result.seed}, z reference ` +
      `${result.z_reference}, ${result.failed_samples} samples not converged. Library ${result.library_version}, input ` +
      `${(result.input_hash ?? '').slice(0, 12)}…` + (paper ? ` Compared with the paper's ${paper.table.title} (the authors used ${this.paper.samples_per_pose} samples ` +
        `per pose and z reference ${this.paper.z_reference}).` : '') +
      (paper && result.z_reference !== this.paper.z_reference ? ` Δz is not comparable: this study measured z against ` +
        `${result.z_reference}, the paper against ${this.paper.z_reference}.` : '');
    const head = '<tr><th scope="col">component</th><th scope="col">max</th><th scope="col">mean</th><th scope="col">s</th>' +
      (paper ? '<th scope="col">paper max</th><th scope="col">paper mean</th><th scope="col">paper s</th><th scope="col">mean diff</th>' : '') +
      '<th scope="col">first-order bound (max)</th></tr>';
    const rows = COMPONENTS.map((c) => {
      const s = result.statistics[c.key];
      const fo = result.first_order?.worst_case_statistics[c.key];
      let cells = `<th scope="row">${c.title} (${c.unit})</th><td>${fixed(s.max)}</td><td>${fixed(s.mean)}</td><td>${fixed(s.s)}</td>`;
      if (paper) {
        const t = paper.table[c.key];
        const comparable = c.key !== 'dz_mm' || result.z_reference === this.paper.z_reference;
        cells += `<td>${fixed(t.max)}</td><td>${fixed(t.mean)}</td><td>${fixed(t.s)}</td>` +
          `<td>${comparable ? percent(s.mean / t.mean - 1) : 'other z reference'}</td>`;
      }
      return `<tr>${cells}<td>${fo ? fixed(fo.max) : '–'}</td></tr>`;
    });
    table('stats-table').innerHTML = `<thead>${head}</thead><tbody>${rows.join('')}</tbody>`;
    const [nx, ny, nz] = result.grid_shape;
    const layer = select('z-layer');
    layer.innerHTML = Array.from({ length: nz }, (_, k) =>
      `<option value="${k}">z = ${fixed(result.poses[k * nx * ny].position_mm[2])} mm</option>`).join('');
    this.drawMaps();
  }

  // Per component: the mean, the quantile (hover: its confidence interval), the maximum and the
  // first-order worst-case bound of |deviation| per pose, all four on one colour scale.
  async drawMaps() {
    const result = this.status?.result;
    if (!result) return;
    const [nx, ny] = result.grid_shape;
    const layer = Number(select('z-layer').value || 0);
    const base = layer * nx * ny;
    const xs = Array.from({ length: nx }, (_, i) => result.poses[base + i].position_mm[0]);
    const ys = Array.from({ length: ny }, (_, j) => result.poses[base + j * nx].position_mm[1]);
    /** @param {(pose: Schemas['PoseStudy']) => number | null} value @returns {(number | null)[][]} */
    const field = (value) => ys.map((_, j) => xs.map((_, i) => value(result.poses[base + j * nx + i])));
    const key = /** @type {ComponentKey} */ (select('map-component').value || 'dx_mm');
    const c = COMPONENTS.find((x) => x.key === key) || COMPONENTS[0];
    const sampling = result.sampling;
    const q = sampling ? `${Math.round(sampling.quantile * 100)} %` : 'quantile';
    const maps = [
      { name: 'mean', title: `mean |${c.title}| (${c.unit})`, z: field((p) => p.mean_abs_deviation?.[key] ?? null) },
      { name: 'quantile', title: `${q} quantile of |${c.title}| (${c.unit})`, z: field((p) => p.quantile_abs_deviation?.estimate[key] ?? null),
        low: field((p) => p.quantile_abs_deviation?.low[key] ?? null), high: field((p) => p.quantile_abs_deviation?.high[key] ?? null) },
      { name: 'max', title: `max |${c.title}| over ${result.samples_per_pose} samples (${c.unit})`, z: field((p) => p.max_abs_deviation[key]) },
      { name: 'first_order', title: `first-order worst-case bound of |${c.title}| (${c.unit})`, z: field((p) => p.first_order?.worst_case[key] ?? null) },
    ];
    const range = sharedRange(maps.flatMap((m) => m.z));
    const need = sampling?.samples_for_max_to_bound_quantile ?? 0;
    el('maps-note').textContent = sampling
      ? `The four maps share one colour scale. The maximum of n samples is at least the pose's ${q} quantile with ` +
        `${Math.round(sampling.confidence * 100)} % confidence only from n = ${need} samples; this study took ` +
        `${result.samples_per_pose}${result.samples_per_pose < need ? ', so its maximum map is speckle: read the mean and quantile maps for the trend' : ''}.`
      : '';
    const box = el('heatmaps');
    box.replaceChildren();
    const layout = { xaxis: { title: { text: 'x (mm)' } }, yaxis: { title: { text: 'y (mm)' }, scaleanchor: 'x' } };
    await Promise.all(maps.map((m) => {
      const trace = {
        type: 'heatmap', x: xs, y: ys, z: m.z, colorscale: 'Viridis', colorbar: { title: { text: c.unit } },
        ...(range ? { zmin: range[0], zmax: range[1] } : {}),
        hovertemplate: `x %{x} mm, y %{y} mm: %{z:.4f} ${c.unit}` + (m.low ? ' (interval %{customdata})' : '') + '<extra></extra>',
        ...(m.low ? { customdata: m.z.map((row, j) => row.map((_, i) =>
          `${m.low[j][i] === null ? '–' : fixed(m.low[j][i], 4)} to ${m.high[j][i] === null ? 'more than the samples show' : fixed(m.high[j][i], 4)}`)) } : {}),
      };
      const r = sharedRange([m.z.flat()]);
      return figurePlot(box, { title: m.title, traces: [trace], layout, dataset: { component: key, statistic: m.name },
        summary: r ? `Values from ${fixed(r[0], 4)} to ${fixed(r[1], 4)} ${c.unit} over ${nx} × ${ny} poses at this z.` : 'No values.' });
    }));
    const amp = el('amplification-map');
    if (result.poses[0].first_order) {
      const z = field((p) => p.first_order.horizontal_amplification);
      const r = sharedRange([z.flat()]);
      amp.setAttribute('aria-label', `First-order horizontal amplification: ${r ? `${fixed(r[0], 2)} to ${fixed(r[1], 2)} mm/mm` : 'no values'}.`);
      await drawPlot(amp, [{
        type: 'heatmap', x: xs, y: ys, z, colorscale: 'Magma',
        colorbar: { title: { text: 'mm/mm' } }, hovertemplate: 'x %{x} mm, y %{y} mm: %{z:.2f}<extra></extra>',
      }], layout);
    }
  }

  downloadJson() {
    if (!this.status) return;  // the buttons are shown with a study's results
    download(`hexaglide-study-${this.status.id}.json`, JSON.stringify(this.status.result, null, 2), 'application/json');
  }

  downloadCsv() {
    const header = ['x_mm', 'y_mm', 'z_mm', ...COMPONENTS.map((c) => `max_abs_${c.key}`), 'worst_sample',
      ...COMPONENTS.map((c) => `first_order_worst_${c.key}`), 'first_order_horizontal_amplification'];
    if (!this.status?.result) return;
    const lines = this.status.result.poses.map((p) => [
      ...p.position_mm, ...COMPONENTS.map((c) => p.max_abs_deviation[c.key]), p.worst_sample,
      ...COMPONENTS.map((c) => p.first_order?.worst_case[c.key] ?? ''), p.first_order?.horizontal_amplification ?? '',
    ].join(','));
    download(`hexaglide-study-${this.status.id}.csv`, [header.join(','), ...lines].join('\n') + '\n', 'text/csv');
  }
}
