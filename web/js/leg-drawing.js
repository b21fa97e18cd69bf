// Top (x–y) and side (x–z) views of the legs at the home pose, as SVG.
const NS = 'http://www.w3.org/2000/svg';

/** @typedef {import('./api-types.js').components['schemas']['Geometry']} Geometry */
/** @typedef {import('./api-types.js').components['schemas']['GeometryValidation']} Validation */
/** @typedef {[number, number, number]} Point */

/** @param {string} name @param {Record<string, string | number>} attributes @returns {SVGElement} */
function element(name, attributes) {
  const el = document.createElementNS(NS, name);
  for (const [k, v] of Object.entries(attributes)) el.setAttribute(k, String(v));
  return el;
}

// validation: the server's answer to /geometries/validate (joints and platform joints in B).
/** @param {Geometry} geometry @param {Validation} validation @returns {Point[]} */
function viewPoints(geometry, validation) {
  return [...geometry.legs.map((l) => l.base_anchor_mm), ...validation.home_joints_B_mm, ...validation.home_platform_joints_B_mm];
}

// others: more [geometry, validation] pairs drawn elsewhere at the same scale (before/after).
/**
 * @param {SVGSVGElement} svg @param {Geometry} geometry @param {Validation} validation
 * @param {[number, number]} axes @param {[string, string]} labels @param {Array<[Geometry, Validation]>} [others]
 */
function drawView(svg, geometry, validation, [a, b], labels, others = []) {
  svg.replaceChildren();
  const anchors = geometry.legs.map((l) => l.base_anchor_mm);
  const joints = validation.home_joints_B_mm;
  const platform = validation.home_platform_joints_B_mm;
  const points = [viewPoints(geometry, validation), ...others.map(([g, v]) => viewPoints(g, v))].flat();
  const us = points.map((p) => p[a]);
  const vs = points.map((p) => p[b]);
  const pad = 20;
  const minU = Math.min(...us) - pad, maxU = Math.max(...us) + pad;
  const minV = Math.min(...vs) - pad, maxV = Math.max(...vs) + pad;
  const width = 420, height = 320;
  const scale = Math.min(width / (maxU - minU), height / (maxV - minV));
  const x = (/** @type {number[]} */ p) => (width - scale * (maxU - minU)) / 2 + scale * (p[a] - minU);
  const y = (/** @type {number[]} */ p) => height - ((height - scale * (maxV - minV)) / 2 + scale * (p[b] - minV));
  svg.setAttribute('viewBox', `0 0 ${width} ${height}`);
  svg.dataset.pxPerMm = String(scale);  // drawings compared side by side share it (tests read it)
  svg.append(element('polygon', {
    points: platform.map((p) => `${x(p)},${y(p)}`).join(' '), fill: '#dbe9f7', stroke: '#0b5cad', 'stroke-width': 1,
  }));
  geometry.legs.forEach((leg, i) => {
    const S = anchors[i], J = joints[i], P = platform[i];
    const s = leg.axis;
    const [lo, hi] = leg.stroke_mm;
    const end = (/** @type {number} */ t) => S.map((v, k) => v + t * s[k]);
    svg.append(element('line', { x1: x(end(lo)), y1: y(end(lo)), x2: x(end(hi)), y2: y(end(hi)), stroke: '#aaa', 'stroke-width': 2 }));
    svg.append(element('rect', { x: x(S) - 4, y: y(S) - 4, width: 8, height: 8, fill: '#57606a' }));
    svg.append(element('line', { x1: x(J), y1: y(J), x2: x(P), y2: y(P), stroke: '#0b5cad', 'stroke-width': 2.5, class: 'bar' }));
    svg.append(element('circle', { cx: x(J), cy: y(J), r: 3.5, fill: '#b3261e' }));
    svg.append(element('circle', { cx: x(P), cy: y(P), r: 3.5, fill: '#0b5cad' }));
    const label = element('text', { x: x(S) + 6, y: y(S) - 6, 'font-size': 11, fill: '#1b1f24' });
    label.textContent = String(i + 1);
    svg.append(label);
  });
  const axes = element('text', { x: 6, y: height - 6, 'font-size': 11, fill: '#57606a' });
  axes.textContent = `${labels[0]} →, ${labels[1]} ↑ (mm); ■ base anchor, ● joint, ● platform joint`;
  svg.append(axes);
}

// ids: the two SVG elements (top view x–y, side view x–z).
// others: [geometry, validation] pairs whose drawings must share this one's scale.
/**
 * @param {Geometry} geometry @param {Validation} validation @param {{top: string, side: string}} [ids]
 * @param {Array<[Geometry, Validation]>} [others]
 */
export function drawLegs(geometry, validation, ids = { top: 'top-view', side: 'side-view' }, others = []) {
  drawView(/** @type {SVGSVGElement} */ (/** @type {unknown} */ (document.getElementById(ids.top))), geometry, validation, [0, 1], ['x', 'y'], others);
  drawView(/** @type {SVGSVGElement} */ (/** @type {unknown} */ (document.getElementById(ids.side))), geometry, validation, [0, 2], ['x', 'z'], others);
}
