// Motion quality: one move and its deviation from the straight line; deviation and conditioning maps.
import { button, el, progress } from './dom.js';
import { apiDelete, apiPostForm } from './api.js';
import { clearFieldErrors, tidyNumbers } from './field-errors.js';
import { fixed } from './format.js';
import { describeEnd, runJob, showProblem } from './job.js';
import { numberField, readNumber, readTriple } from './number-field.js';
import { drawPlot, figurePlot } from './plots.js';

/** @typedef {import('./api-types.js').components['schemas']} Schemas */
/** @typedef {import('./api.js').Draft<Schemas['MapRequest']>} MapRequestDraft */
/** @typedef {'deviation' | keyof Schemas['ConditioningMapResult']['fields']} MapField */
/** @typedef {{min: HTMLInputElement, max: HTMLInputElement, step: HTMLInputElement}} GridInputs */

/**
 * @param {HTMLElement} container
 * @param {{label: string, pointer: string, options: [string, string][], id: string}} spec
 * @returns {HTMLSelectElement}
 */
function select(container, { label, pointer, options, id }) {
  const wrap = document.createElement('label');
  wrap.className = 'field';
  wrap.textContent = label;
  const el = document.createElement('select');
  el.dataset.pointer = pointer;
  el.id = id;
  el.innerHTML = options.map(([v, text]) => `<option value="${v}">${text}</option>`).join('');
  wrap.append(el);
  container.append(wrap);
  return el;
}

/** @type {[Schemas['JointBlend'], string][]} */
const BLENDS = [['linear', 'linear'], ['smoothstep', 'smoothstep'], ['equal_velocity', 'equal velocity']];
/** @type {[MapField, string][]} */
const FIELDS = [['deviation', 'deviation from the straight line (mm)'], ['condition_number', 'condition number'],
  ['horizontal_amplification', 'horizontal amplification (mm/mm)'], ['manipulability', 'manipulability'],
  ['nonlinearity_index', 'nonlinearity index']];

export class MotionPanel {
  /** @param {{editor: import('./geometry-editor.js').GeometryEditor}} options */
  constructor({ editor }) {
    this.editor = editor;
    /** @type {`/api/v1/maps/${string}` | undefined} the running map job's status path */
    this.location = undefined;
    this.section = el('motion-section');
    const m = el('move-fields');
    this.goal = ['x', 'y', 'z'].map((a, k) => numberField(m, { label: `goal ${a} (mm)`, pointer: `/goal/position_mm/${k}`,
      value: [20, 10, 278.256][k], id: `move-goal-${a}` }));
    this.space = select(m, { label: 'interpolate in', pointer: '/space', id: 'move-space',
      options: [['joint', 'joint space (point to point)'], ['task', 'task space (straight line)']] });
    this.blend = select(m, { label: 'joint blend', pointer: '/blend', id: 'move-blend', options: BLENDS });
    this.steps = numberField(m, { label: 'steps', pointer: '/steps', value: 50, step: 1, id: 'move-steps' });
    const f = el('map-fields');
    this.mapField = select(f, { label: 'map', pointer: '/kind', id: 'map-field', options: FIELDS });
    this.mapBlend = select(f, { label: 'joint blend', pointer: '/blends/0', id: 'map-blend', options: BLENDS });
    /** @param {'x' | 'y'} a @returns {GridInputs} */
    const axisInputs = (a) => {
      /** @param {'min' | 'max' | 'step'} k @param {number} v */
      const field = (k, v) => numberField(f, { label: `${a} ${k} (mm)`, pointer: `/workspace/grid/${a}_mm/${k}`, value: v, id: `map-${a}-${k}` });
      return { min: field('min', -30), max: field('max', 30), step: field('step', 2) };
    };
    this.grid = { x: axisInputs('x'), y: axisInputs('y') };
    this.mapSteps = numberField(f, { label: 'steps per move', pointer: '/steps', value: 50, step: 1, id: 'map-steps' });
    // The joint blend only applies to joint-space moves.
    const syncBlend = () => { this.blend.disabled = this.space.value !== 'joint'; };
    this.space.addEventListener('change', syncBlend);
    syncBlend();
    // The goal follows the editor's home when it was at the old home's z.
    document.addEventListener('hexaglide:home', (e) => {
      const { oldHome, newHome } = /** @type {import('./geometry-editor.js').HomeEvent} */ (e).detail;
      const goalZ = this.goal[2];
      if (goalZ.value === '' || readNumber(goalZ) === oldHome[2]) goalZ.value = String(newHome[2]);
    });
    const sf = el('spiral-fields');
    this.spiralStep = numberField(sf, { label: 'ring spacing (mm)', pointer: '/step_mm', value: 2, id: 'spiral-step' });
    this.spiralRadius = numberField(sf, { label: 'half-width (mm)', pointer: '/max_radius_mm', value: 10, id: 'spiral-radius' });
    this.spiralDirection = select(sf, { label: 'turn', pointer: '/direction', id: 'spiral-direction',
      options: [['ccw', 'counter-clockwise'], ['cw', 'clockwise']] });
    el('spiral-form').addEventListener('submit', (e) => { e.preventDefault(); this.runSpiral(); });
    el('move-form').addEventListener('submit', (e) => { e.preventDefault(); this.runMove(); });
    el('map-form').addEventListener('submit', (e) => { e.preventDefault(); this.runMap(); });
    button('map-cancel').addEventListener('click', () => this.location && apiDelete(this.location));
  }

  home() {
    const g = this.editor.geometry();
    return { geometry: g, start: g.home };
  }

  async runMove() {
    const form = el('move-form');
    const error = el('move-error');
    clearFieldErrors(form);
    error.textContent = '';
    const { geometry, start } = this.home();
    /** @type {import('./api.js').Draft<Schemas['MotionRequest']>} */
    const request = { geometry, start, goal: { position_mm: readTriple(this.goal), rotation_deg: start.rotation_deg },
      space: /** @type {Schemas['MoveSpace']} */ (this.space.value), steps: readNumber(this.steps) };
    if (request.space === 'joint') request.blend = /** @type {Schemas['JointBlend']} */ (this.blend.value);
    let answer;
    try {
      answer = await apiPostForm('/api/v1/motions', request);
    } catch (e) {
      showProblem(e, { editorSection: this.editor.section, form, error });
      return;
    }
    const r = answer.body;
    const summary = el('move-summary');
    const box = el('move-plots');
    if (r.status !== 'ok') {
      box.replaceChildren();  // never the previous move's plots under a failure
      summary.textContent = `Move failed: ${tidyNumbers(r.reason)}`;
      return;
    }
    const d = r.deviation;
    summary.textContent = `Largest deviation from the straight line ${fixed(d.max_mm)} mm ` +
      `(horizontal ${fixed(d.max_horizontal_mm)} mm, vertical ${fixed(d.max_vertical_mm)} mm) at ` +
      `${fixed(100 * d.time_fraction, 1)} % of the move.`;
    box.replaceChildren();
    const s = r.samples;
    /** @param {0 | 1 | 2} k */
    const line = (k) => [s[0].position_mm[k], s[s.length - 1].position_mm[k]];
    /** @param {0 | 1 | 2} k */
    const span = (k) => Math.max(...s.map((p) => p.position_mm[k])) - Math.min(...s.map((p) => p.position_mm[k]));
    /** @param {string} xTitle @param {string} yTitle @param {boolean} square */
    const lines = (xTitle, yTitle, square) => ({ xaxis: { title: { text: xTitle } },
      yaxis: { title: { text: yTitle }, ...(square ? { scaleanchor: 'x' } : {}) } });
    const plots = [
      figurePlot(box, { title: 'Platform path, top view (mm)', className: 'heatmap motion-plot',
        summary: `From (${fixed(s[0].position_mm[0])}, ${fixed(s[0].position_mm[1])}) to (${fixed(s[s.length - 1].position_mm[0])}, ${fixed(s[s.length - 1].position_mm[1])}) mm; largest deviation ${fixed(d.max_mm)} mm.`,
        traces: [{ x: s.map((p) => p.position_mm[0]), y: s.map((p) => p.position_mm[1]), mode: 'lines+markers', name: 'path', marker: { size: 3 } },
          { x: line(0), y: line(1), mode: 'lines', name: 'straight line', line: { dash: 'dash' } }], layout: lines('x (mm)', 'y (mm)', true) }),
      figurePlot(box, { title: 'Platform height along the move (mm)', className: 'heatmap motion-plot',
        summary: `z spans ${fixed(span(2))} mm over the move.`,
        traces: [{ x: s.map((p) => p.time_fraction), y: s.map((p) => p.position_mm[2]), mode: 'lines+markers', name: 'z', marker: { size: 3 } }],
        layout: lines('fraction of the move', 'z (mm)', false) }),
      figurePlot(box, { title: 'Deviation from the straight line per axis (mm)', className: 'heatmap motion-plot',
        summary: `Largest ${fixed(d.max_mm)} mm (horizontal ${fixed(d.max_horizontal_mm)}, vertical ${fixed(d.max_vertical_mm)}).`,
        traces: ['x', 'y', 'z'].map((a, k) => ({ x: s.map((p) => p.time_fraction), y: s.map((p) => p.deviation_mm[k]), mode: 'lines', name: `d${a}` })),
        layout: lines('fraction of the move', 'deviation (mm)', false) }),
      // Joint positions and their rate of change per unit of move fraction, from the samples.
      figurePlot(box, { title: 'Joint positions q against the move fraction (mm)', className: 'heatmap motion-plot',
        summary: `Six joints from ${s[0].q_mm.map((q) => fixed(q, 1)).join(', ')} to ${s[s.length - 1].q_mm.map((q) => fixed(q, 1)).join(', ')} mm.`,
        traces: [0, 1, 2, 3, 4, 5].map((i) => ({ x: s.map((p) => p.time_fraction), y: s.map((p) => p.q_mm[i]), mode: 'lines', name: `q${i + 1}` })),
        layout: lines('fraction of the move', 'q (mm)', false) }),
    ];
    plots.push(figurePlot(box, { title: 'Platform path in 3-D (axes scaled to fill the box, not to one scale)', id: 'move-path-3d', className: 'heatmap motion-plot',
      needs3d: true, summary: `x spans ${fixed(span(0))} mm, y ${fixed(span(1))} mm, z ${fixed(span(2))} mm.`,
      traces: [
        { type: 'scatter3d', mode: 'lines', name: 'path', x: s.map((p) => p.position_mm[0]), y: s.map((p) => p.position_mm[1]),
          z: s.map((p) => p.position_mm[2]), line: { width: 5 } },
        { type: 'scatter3d', mode: 'lines', name: 'straight line', x: line(0), y: line(1), z: line(2), line: { dash: 'dash', width: 3 } }],
      // aspectmode cube: a 0.25 mm z span is drawn as tall as a 20 mm x span instead of a flat line.
      layout: { margin: { l: 0, r: 0, t: 10, b: 0 }, scene: { aspectmode: 'cube', xaxis: { title: { text: 'x (mm)' } },
        yaxis: { title: { text: 'y (mm)' } }, zaxis: { title: { text: 'z (mm)' } } } } }));
    await Promise.all(plots);
  }

  async runSpiral() {
    const form = el('spiral-form');
    const error = el('spiral-error');
    const box = el('spiral-plots');
    clearFieldErrors(form);
    error.textContent = '';
    box.replaceChildren();
    const { geometry, start } = this.home();
    /** @type {import('./api.js').Draft<Schemas['SpiralRequest']>} */
    const request = { geometry, center: start, step_mm: readNumber(this.spiralStep), max_radius_mm: readNumber(this.spiralRadius),
      direction: /** @type {'ccw' | 'cw'} */ (this.spiralDirection.value) };
    let answer;
    try {
      answer = await apiPostForm('/api/v1/motions/spirals', request);
    } catch (e) {
      showProblem(e, { editorSection: this.editor.section, form, error });
      return;
    }
    const r = answer.body;
    const corners = r.corners_mm || [];
    const xy = (r.legs || []).flatMap((l) => l.samples.map((p) => p.position_mm));
    const worst = r.max_deviation;
    el('spiral-summary').textContent = r.status !== 'ok' ? `Spiral failed: ${tidyNumbers(r.reason)}`
      : `${corners.length} corners, ${(r.legs || []).length} straight legs` +
        (worst ? `; largest deviation from the straight legs ${fixed(worst.max_mm)} mm on leg ${worst.leg + 1}` : '') + '.';
    if (r.status !== 'ok') return;
    await figurePlot(box, { title: 'Spiral search path, top view (mm)', id: 'spiral-plot',
      summary: `${corners.length} corners around home, ${xy.length} samples.`,
      traces: [{ x: xy.map((p) => p[0]), y: xy.map((p) => p[1]), mode: 'lines+markers', marker: { size: 3 }, name: 'path' }],
      layout: { xaxis: { title: { text: 'x (mm)' } }, yaxis: { title: { text: 'y (mm)' }, scaleanchor: 'x' } } });
  }

  async runMap() {
    const form = el('map-form');
    const error = el('map-error');
    clearFieldErrors(form);
    error.textContent = '';
    const { geometry, start } = this.home();
    const z = start.position_mm[2];
    /** @param {'x' | 'y'} a */
    const axis = (a) => {
      const g = this.grid[a];
      return { min: readNumber(g.min), max: readNumber(g.max), step: readNumber(g.step) };
    };
    const field = /** @type {MapField} */ (this.mapField.value);
    // The blend of this run: the selector may change while the job runs.
    const blend = /** @type {Schemas['JointBlend']} */ (this.mapBlend.value);
    /** @type {MapRequestDraft} */
    const request = { geometry, kind: field === 'deviation' ? 'deviation' : 'conditioning',
      workspace: { grid: { x_mm: axis('x'), y_mm: axis('y'), z_mm: { min: z, max: z }, rotation_deg: start.rotation_deg } } };
    if (request.kind === 'deviation') Object.assign(request, { start, blends: [blend], steps: readNumber(this.mapSteps) });
    const status = await runJob('/api/v1/maps', request, {
      editorSection: this.editor.section, form, error,
      runButton: button('map-run'),
      cancelButton: button('map-cancel'),
      progress: progress('map-progress'),
      stage: el('map-stage'),
      onLocation: (location) => { this.location = location; },
    });
    if (!status) return;
    if (status.state === 'succeeded' && status.result) this.drawMap(status.result, field, blend);
    else error.textContent = `Map ${describeEnd(status)}.`;
  }

  /**
   * @param {Schemas['DeviationMapResult'] | Schemas['ConditioningMapResult']} result
   * @param {MapField} field the map asked for @param {Schemas['JointBlend']} blend the joint blend asked for
   */
  drawMap(result, field, blend) {
    const [nx, ny] = result.grid_shape;
    /** @type {(number | null)[]} */
    const values = result.kind === 'deviation' ? result.by_blend[blend]?.max_mm ?? []
      : field === 'deviation' ? [] : result.fields[field];
    const xs = Array.from({ length: nx }, (_, i) => result.positions_mm[i][0]);
    const ys = Array.from({ length: ny }, (_, j) => result.positions_mm[j * nx][1]);
    const z = ys.map((_, j) => xs.map((_, i) => values[j * nx + i]));
    const label = FIELDS.find(([k]) => k === field)?.[1] ?? field;
    const title = field === 'deviation' ? `max deviation of ${blend} moves from home (mm)` :
      `${label}${result.kind === 'conditioning' && result.global_conditioning_index !== undefined ? `, GCI ${fixed(result.global_conditioning_index, 4)}` : ''}`;
    const div = el('map-plot');
    div.setAttribute('aria-label', title);
    let caption = document.getElementById('map-caption');  // made here, may not exist yet
    if (!caption) {
      caption = document.createElement('p');
      caption.id = 'map-caption';
      caption.className = 'plot-caption';
      div.before(caption);
    }
    caption.textContent = title;
    drawPlot(div, [{ type: 'heatmap', x: xs, y: ys, z, colorscale: 'Viridis',
      colorbar: { title: { text: field === 'deviation' ? 'mm' : '' } } }],
    { height: 380, xaxis: { title: { text: 'goal x (mm)' } }, yaxis: { title: { text: 'goal y (mm)' }, scaleanchor: 'x' } });
  }
}
