// The geometry as an editable table of six legs plus the home pose; validated by the server.
import { el, input, select, table } from './dom.js';
import { apiPost, ProblemError } from './api.js';
import { clearFieldErrors, humanReason, markEmptyInputs, showFieldErrors, tidyNumbers } from './field-errors.js';
import { readNumber } from './number-field.js';
import { drawLegs } from './leg-drawing.js';

/** @typedef {import('./api-types.js').components['schemas']['Geometry']} Geometry */
/** @typedef {import('./api-types.js').components['schemas']['GeometryValidation']} Validation */
/**
 * The document event 'hexaglide:home': the home position before (as its inputs held it) and after setGeometry.
 * @typedef {CustomEvent<{oldHome: (number | null)[], newHome: number[]}>} HomeEvent
 */
/** @typedef {'base_anchor_mm' | 'axis' | 'platform_joint_mm' | 'bar_length_mm' | 'stroke_mm'} LegKey */

/** @type {{key: LegKey, labels: string[], unit: string}[]} */
const LEG_COLUMNS = [
  { key: 'base_anchor_mm', labels: ['S x', 'S y', 'S z'], unit: 'mm' },
  { key: 'axis', labels: ['s x', 's y', 's z'], unit: '' },
  { key: 'platform_joint_mm', labels: ['P x', 'P y', 'P z'], unit: 'mm' },
  { key: 'bar_length_mm', labels: ['L'], unit: 'mm' },
  { key: 'stroke_mm', labels: ['stroke min', 'stroke max'], unit: 'mm' },
];

export class GeometryEditor {
  /** @param {{onChange?: (geometry: Geometry, valid: boolean) => void}} options */
  constructor({ onChange }) {
    this.table = table('legs-table');
    this.section = el('geometry-section');
    this.status = el('geometry-status');
    this.onChange = onChange;
    /** @type {Validation | null} the last successful validation answer */
    this.validation = null;
    /** @type {ReturnType<typeof setTimeout> | undefined} */
    this.timer = undefined;
    /** @type {Record<LegKey, HTMLInputElement[]>[]} */
    this.legInputs = [];
    /** @type {HTMLInputElement[]} */
    this.homePosition = [];
    /** @type {HTMLInputElement[]} */
    this.homeRotation = [];
    this.buildTable();
    this.buildHome();
    this.section.addEventListener('input', () => this.scheduleValidation());
    this.section.addEventListener('change', () => this.scheduleValidation());
  }

  buildTable() {
    const head = /** @type {HTMLTableSectionElement} */ (this.table.tHead);
    const row = head.insertRow();
    row.insertCell().outerHTML = '<th scope="col">leg</th>';
    for (const c of LEG_COLUMNS) {
      for (const l of c.labels) row.insertCell().outerHTML = `<th scope="col">${l}${c.unit ? ` (${c.unit})` : ''}</th>`;
    }
    const body = this.table.tBodies[0];
    for (let i = 0; i < 6; ++i) {
      const tr = body.insertRow();
      tr.insertCell().outerHTML = `<th scope="row">${i + 1}</th>`;
      const inputs = /** @type {Record<LegKey, HTMLInputElement[]>} */ ({});
      for (const c of LEG_COLUMNS) {
        inputs[c.key] = c.labels.map((l, k) => {
          const td = tr.insertCell();
          const input = document.createElement('input');
          input.type = 'number';
          input.step = 'any';
          const pointer = `/geometry/legs/${i}/${c.key}`;
          input.dataset.pointer = c.labels.length > 1 ? `${pointer}/${k}` : pointer;
          input.setAttribute('aria-label', `Leg ${i + 1} ${l}${c.unit ? ` (${c.unit})` : ''}`);
          td.append(input);
          return input;
        });
      }
      this.legInputs.push(inputs);
    }
  }

  buildHome() {
    const box = el('home-fields');
    box.className = 'field-grid';
    const make = (/** @type {string} */ key, /** @type {string[]} */ labels) => labels.map((l, k) => {
      const wrap = document.createElement('label');
      wrap.className = 'field';
      wrap.textContent = l;
      const input = document.createElement('input');
      input.type = 'number';
      input.step = 'any';
      input.dataset.pointer = `/geometry/home/${key}/${k}`;
      if (key === 'position_mm' && k === 2) input.id = 'home-z';
      wrap.append(input);
      box.append(wrap);
      return input;
    });
    this.homePosition = make('position_mm', ['x (mm)', 'y (mm)', 'elevation z (mm)']);
    this.homeRotation = make('rotation_deg', ['rx (deg)', 'ry (deg)', 'rz (deg)']);
  }

  /** @param {Geometry} g a geometry of the contract (a preset, an optimum, a calibrated model's) */
  setGeometry(g) {
    const oldHome = this.homePosition.map(readNumber);
    input('geometry-name').value = g.name || '';
    select('geometry-branch').value = g.ik_branch || 'platform_above_joints';
    g.home.position_mm.forEach((v, k) => { this.homePosition[k].value = String(v); });
    (g.home.rotation_deg || [0, 0, 0]).forEach((v, k) => { this.homeRotation[k].value = String(v); });
    g.legs.forEach((leg, i) => {
      for (const c of LEG_COLUMNS) {
        const value = /** @type {number | number[]} */ (leg[c.key]);
        const values = Array.isArray(value) ? value : [value];
        values.forEach((v, k) => { this.legInputs[i][c.key][k].value = String(v); });
      }
    });
    // Sections whose inputs follow the home pose (the study's z layer, the move goal) update.
    document.dispatchEvent(new CustomEvent('hexaglide:home', { detail: { oldHome, newHome: [...g.home.position_mm] } }));
    this.scheduleValidation(0);
  }

  // The table as a geometry; an empty or non-numeric field is sent as null for the server to name,
  // so the value is a Geometry of the contract only when every field holds a number.
  /** @returns {Geometry} */
  geometry() {
    const legs = this.legInputs.map((inputs) => {
      /** @type {Record<string, unknown>} */
      const leg = {};
      for (const c of LEG_COLUMNS) {
        const values = inputs[c.key].map(readNumber);
        leg[c.key] = c.labels.length > 1 ? values : values[0];
      }
      return leg;
    });
    return /** @type {Geometry} */ (/** @type {unknown} */ ({
      name: input('geometry-name').value,
      ik_branch: select('geometry-branch').value,
      home: { position_mm: this.homePosition.map(readNumber), rotation_deg: this.homeRotation.map(readNumber) },
      legs,
    }));
  }

  // "home pose is not reachable: leg 2 has discriminant …" is about leg 2's bar (or stroke):
  // the note goes beside that field as well as the home fields.
  /** @param {import('./field-errors.js').ProblemLike} problem @returns {import('./field-errors.js').ProblemLike} */
  routeLegFailure(problem) {
    const errors = [];
    for (const error of problem.errors || []) {
      errors.push(error);
      const m = error.pointer === '/home/position_mm' && /leg (\d) (has discriminant|needs q)/.exec(error.reason || '');
      if (m) {
        const leg = Number(m[1]) - 1;
        errors.push({ ...error, pointer: `/legs/${leg}/${m[2] === 'needs q' ? 'stroke_mm' : 'bar_length_mm'}` });
      }
    }
    return { ...problem, errors };
  }

  // The drawings show the last valid geometry: say so when the table no longer is one.
  /** @param {boolean} stale */
  setStale(stale) {
    const box = el('geometry-drawings');
    box.classList.toggle('stale', stale);
    let note = document.getElementById('geometry-stale');  // made here, may not exist yet
    if (stale && !note) {
      note = document.createElement('p');
      note.id = 'geometry-stale';
      note.className = 'stale-note';
      note.textContent = 'The drawings show the last valid geometry, not the table: correct the marked fields.';
      box.before(note);
    }
    if (!stale && note) note.remove();
  }

  scheduleValidation(delay_ms = 300) {
    clearTimeout(this.timer);
    this.timer = setTimeout(() => this.validate(), delay_ms);
  }

  async validate() {
    const geometry = this.geometry();
    clearFieldErrors(this.section);
    try {
      const { body } = await apiPost('/api/v1/geometries/validate', geometry);
      this.validation = body;
      const c = body.home_conditioning;
      this.status.textContent = `Valid. At home: condition number ${c.condition_number?.toFixed(2) ?? '∞'}, ` +
        `horizontal amplification ${c.horizontal_amplification?.toFixed(2) ?? '∞'} mm/mm per joint.`;
      this.status.className = '';
      drawLegs(geometry, body);
      this.setStale(false);
      // The page is usable from here (the budget test reads this mark).
      if (!performance.getEntriesByName('hexaglide:interactive').length) performance.mark('hexaglide:interactive');
      this.onChange?.(geometry, true);
      return true;
    } catch (e) {
      if (!(e instanceof ProblemError)) throw e;
      const problem = this.routeLegFailure(e.problem);
      showFieldErrors(this.section, problem, '/geometry');
      markEmptyInputs(this.section);
      const first = (problem.errors || [])[0];
      this.status.textContent = e.status === 401 ? `${e.problem.title}: ${e.problem.detail}`
        : `Invalid geometry: ${first ? humanReason(first) : tidyNumbers(e.problem.detail)}`;
      this.setStale(true);
      this.status.className = 'form-error';
      this.onChange?.(geometry, false);
      return false;
    }
  }
}
