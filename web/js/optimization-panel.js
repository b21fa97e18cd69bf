// Geometry optimization: a search job from the editor's geometry, before/after drawings,
// convergence, the Monte Carlo comparison and the constraints.
import { button, el, progress, table } from './dom.js';
import { apiDelete, apiPost } from './api.js';
import { clearFieldErrors } from './field-errors.js';
import { fixed } from './format.js';
import { describeEnd, runJob } from './job.js';
import { drawLegs } from './leg-drawing.js';
import { numberField, readNumber } from './number-field.js';
import { drawPlot } from './plots.js';

/** @typedef {import('./api-types.js').components['schemas']} Schemas */
/** @typedef {Schemas['OptimizationResult']} Result */

/** @type {Record<Result['comparison']['table'][number]['component'], string>} */
const COMPONENTS = { dx_mm: 'Δx (mm)', dy_mm: 'Δy (mm)', dz_mm: 'Δz (mm)', rx_deg: 'Δθx (°)', ry_deg: 'Δθy (°)', rz_deg: 'Δθz (°)' };

export class OptimizationPanel {
  /** @param {{editor: import('./geometry-editor.js').GeometryEditor}} options */
  constructor({ editor }) {
    this.editor = editor;
    /** @type {`/api/v1/optimizations/${string}` | undefined} the running job's status path */
    this.location = undefined;
    /** @type {Result | undefined} the shown result */
    this.result = undefined;
    const f = el('optimization-fields');
    this.starts = numberField(f, { label: 'starts', pointer: '/search/starts', value: 4, step: 1, id: 'opt-starts' });
    this.budget = numberField(f, { label: 'max evaluations', pointer: '/search/max_evaluations', value: 3000, step: 1, id: 'opt-budget' });
    this.seed = numberField(f, { label: 'seed', pointer: '/search/seed', value: 1, step: 1, id: 'opt-seed' });
    this.samples = numberField(f, { label: 'Monte Carlo samples per pose', pointer: '/study/samples_per_pose', value: 50, step: 1, id: 'opt-samples' });
    el('optimization-form').addEventListener('submit', (e) => { e.preventDefault(); this.run(); });
    button('optimization-cancel').addEventListener('click', () => this.location && apiDelete(this.location));
    button('optimization-load').addEventListener('click', () => this.result?.optimum &&
      this.editor.setGeometry(this.result.optimum.geometry));
  }

  async run() {
    const form = el('optimization-form');
    const error = el('optimization-error');
    clearFieldErrors(form);
    error.textContent = '';
    const request = {
      geometry: this.editor.geometry(),
      search: { starts: readNumber(this.starts), max_evaluations: readNumber(this.budget), seed: readNumber(this.seed) },
      study: { samples_per_pose: readNumber(this.samples) },
      pareto: { footprint_radii_mm: [] },
    };
    const status = await runJob('/api/v1/optimizations', request, {
      editorSection: this.editor.section, form, error,
      runButton: button('optimization-run'),
      cancelButton: button('optimization-cancel'),
      progress: progress('optimization-progress'),
      stage: el('optimization-stage'),
      describe: (st) => {
        const best = st.progress?.best_so_far;
        return best ? `, best ${fixed(best.best_objective_mm)} mm${best.feasible ? '' : ' (infeasible)'}` : '';
      },
      onLocation: (location) => { this.location = location; },
    });
    if (!status) return;
    if (status.state === 'succeeded' && status.result) await this.show(status.result);
    else error.textContent = `Optimization ${describeEnd(status)}.`;
  }

  // What changed in the design: per leg, the fields that differ between start and optimum.
  /** @param {Result} result */
  showChanges(result) {
    let changes = /** @type {HTMLTableElement | null} */ (document.getElementById('optimization-changes'));  // made here, may not exist yet
    if (!changes) {
      const wrap = document.createElement('div');
      wrap.className = 'table-wrap';
      changes = document.createElement('table');
      changes.id = 'optimization-changes';
      wrap.append(changes);
      table('optimization-table').parentElement?.before(wrap);
    }
    const start = result.start.geometry, best = result.optimum?.geometry;
    if (!best) { changes.innerHTML = ''; return; }
    /** @type {string[]} */
    const rows = [];
    /** @param {string} what @param {number} a @param {number} b @param {string} unit */
    const add = (what, a, b, unit) => {
      if (Math.abs(a - b) > 1e-9) rows.push(`<tr><th scope="row">${what}</th><td>${fixed(a)}</td><td>${fixed(b)}</td><td>${fixed(b - a)} ${unit}</td></tr>`);
    };
    add('home elevation z', start.home.position_mm[2], best.home.position_mm[2], 'mm');
    /** @type {[('base_anchor_mm' | 'axis' | 'platform_joint_mm'), string][]} */
    const names = [['base_anchor_mm', 'base anchor S'], ['axis', 'axis s'], ['platform_joint_mm', 'platform joint P']];
    start.legs.forEach((leg, i) => {
      const bestLeg = best.legs[i];
      for (const [key, label] of names) {
        leg[key].forEach((v, k) => add(`leg ${i + 1} ${label} ${'xyz'[k]}`, v, bestLeg[key][k], key === 'axis' ? '' : 'mm'));
      }
      add(`leg ${i + 1} bar length L`, leg.bar_length_mm, bestLeg.bar_length_mm, 'mm');
    });
    changes.innerHTML = '<caption>What changed in the design (start → optimum)</caption><thead><tr><th scope="col">field</th>' +
      '<th scope="col">start</th><th scope="col">optimum</th><th scope="col">change</th></tr></thead><tbody>' +
      (rows.length ? rows.join('') : '<tr><td colspan="4">nothing changed</td></tr>') + '</tbody>';
  }

  /** @param {Result} result */
  async show(result) {
    this.result = result;
    const c = result.comparison;
    const mc = c.monte_carlo_max_horizontal_mm;
    // No value on either side (no feasible optimum): no ratio.
    const ratio = mc.start === null || mc.optimum === null ? NaN : mc.start / mc.optimum;
    const headline = document.getElementById('optimization-headline') || document.createElement('p');
    headline.id = 'optimization-headline';
    headline.className = 'headline';
    headline.textContent = Number.isFinite(ratio) && ratio > 0
      ? `The optimum's Monte Carlo max horizontal error is ${ratio >= 1 ? `${fixed(ratio, 1)}× smaller` : `${fixed(1 / ratio, 1)}× larger`} ` +
        `than the start's (${fixed(c.monte_carlo_max_horizontal_mm.start)} → ${fixed(c.monte_carlo_max_horizontal_mm.optimum)} mm).`
      : 'No feasible optimum to compare.';
    el('optimization-summary').before(headline);
    el('optimization-summary').textContent = `${result.status} (${result.stop_reason}) after ` +
      `${result.evaluations} evaluations in ${fixed(result.wall_s, 1)} s. ${result.message} ` +
      `First-order worst-case horizontal: ${fixed(c.objective_mm.start)} → ${fixed(c.objective_mm.optimum)} mm; ` +
      `Monte Carlo max horizontal: ${fixed(c.monte_carlo_max_horizontal_mm.start)} → ` +
      `${fixed(c.monte_carlo_max_horizontal_mm.optimum)} mm.`;
    // Both designs at one scale, so that a smaller platform looks smaller.
    /** @type {[Schemas['Geometry'], Schemas['GeometryValidation'], string][]} */
    const drawn = [];
    /** @type {[Schemas['OptimizationDesign'] | null, string][]} */
    const designs = [[result.start, 'opt-start'], [result.optimum, 'opt-best']];
    for (const [design, prefix] of designs) {
      if (!design) continue;
      const { body } = await apiPost('/api/v1/geometries/validate', design.geometry);
      drawn.push([design.geometry, body, prefix]);
    }
    for (const [g, v, prefix] of drawn) {
      drawLegs(g, v, { top: `${prefix}-top`, side: `${prefix}-side` }, drawn.filter((d) => d[0] !== g).map((d) => [d[0], d[1]]));
    }
    this.showChanges(result);
    el('optimization-results').hidden = false;  // drawings done; plots need a visible box
    const h = result.history;
    const conv = el('optimization-convergence');
    conv.setAttribute('aria-label', `Convergence over ${h.length} evaluations: best feasible objective ` +
      `${fixed(h[h.length - 1]?.best_feasible_objective_mm)} mm at the end.`);
    await drawPlot(conv, [
      { x: h.map((p) => p.evaluations), y: h.map((p) => p.objective_mm), mode: 'markers', name: 'evaluated', marker: { size: 3 } },
      { x: h.map((p) => p.evaluations), y: h.map((p) => p.best_feasible_objective_mm), mode: 'lines', name: 'best feasible' }],
    { xaxis: { title: { text: 'evaluations' } },
      // Logarithmic: one evaluation near 3000 mm no longer flattens the descent.
      yaxis: { title: { text: 'worst-case horizontal (mm, log)' }, type: 'log' } });
    /** @param {Schemas['OptimizationStatistics']} s */
    const stat = (s) => (s ? `<td>${fixed(s.max)}</td><td>${fixed(s.mean)}</td><td>${fixed(s.s)}</td>` : '<td>–</td><td>–</td><td>–</td>');
    // Better / worse on the maximum: smaller is better.
    /** @param {Result['comparison']['table'][number]} row */
    const mark = (row) => {
      if (!row.start || !row.optimum) return '<td>–</td>';
      const better = row.optimum.max < row.start.max;
      const same = row.optimum.max === row.start.max;
      return same ? '<td>same</td>' : `<td class="${better ? 'better' : 'worse'}">${better ? '▼ better' : '▲ worse'}</td>`;
    };
    table('optimization-table').innerHTML =
      '<thead><tr><th rowspan="2" scope="col">component</th><th colspan="3" scope="colgroup">start</th>' +
      '<th colspan="3" scope="colgroup">optimum</th><th rowspan="2" scope="col">max</th></tr><tr><th scope="col">max</th><th scope="col">mean</th><th scope="col">s</th><th scope="col">max</th><th scope="col">mean</th><th scope="col">s</th></tr></thead>' +
      `<tbody>${c.table.map((row) => `<tr><th scope="row">${COMPONENTS[row.component]}</th>${stat(row.start)}${stat(row.optimum)}${mark(row)}</tr>`).join('')}</tbody>`;
    const optimum = new Map((result.optimum?.constraints || []).map((k) => [k.name, k]));
    table('optimization-constraints').innerHTML =
      '<thead><tr><th scope="col">constraint</th><th scope="col">limit</th><th scope="col">start</th>' +
      '<th scope="col">optimum</th><th scope="col">active</th></tr></thead><tbody>' +
      result.start.constraints.map((k) => {
        const o = optimum.get(k.name);
        return `<tr><th scope="row">${k.name}</th><td>${k.limit_name} ${fixed(k.limit)}</td><td>${fixed(k.value)}</td>` +
          `<td>${o ? fixed(o.value) : '–'}</td><td>${o?.active ? 'active' : ''}${o && !o.satisfied ? ' violated' : ''}</td></tr>`;
      }).join('') + '</tbody>';
  }
}
