// Plots for every section: Plotly is fetched on the first plot (the page works before it
// arrives), each chart sits in a figure with an HTML caption and a text alternative.

// The vendored bundles (scripts/vendor-web.sh; versioned names are cached as immutable).
const CARTESIAN = 'vendor/plotly-cartesian-3.1.0.min.js';
const FULL = 'vendor/plotly-3.1.0.min.js';  // with scatter3d, only for the 3-D path

// Plotly's own types are not installed: the page's traces, layouts and config are plain data
// (Plotly checks them), and of the library the page calls newPlot only.
/** @typedef {Record<string, unknown>} PlotSpec a trace, layout or config as Plotly's docs describe it */
/**
 * @typedef {{newPlot: (div: HTMLElement, traces: PlotSpec[], layout: PlotSpec, config: PlotSpec) => Promise<unknown>}} Plotly
 */

/** @type {Map<string, Promise<Plotly>>} */
const loading = new Map();

/** @param {string} src @returns {Promise<Plotly>} the Plotly global once the script has run */
function loadScript(src) {
  if (!loading.has(src)) {
    loading.set(src, new Promise((resolve, reject) => {
      const script = document.createElement('script');
      script.src = src;
      script.onload = () => {
        const P = /** @type {Window & {Plotly?: Plotly}} */ (window).Plotly;
        if (P) resolve(P); else reject(new Error(`the plotting library (${src}) did not define Plotly`));
      };
      script.onerror = () => reject(new Error(`the plotting library (${src}) could not be loaded`));
      document.head.append(script);
    }));
  }
  return /** @type {Promise<Plotly>} */ (loading.get(src));
}

/** @param {boolean} [needs3d] @returns {Promise<Plotly>} */
export function plotly(needs3d = false) {
  return loadScript(needs3d ? FULL : CARTESIAN);
}

const CONFIG = { displaylogo: false, responsive: true };

/**
 * A figure with caption `title` (plus `summary`, visually hidden) appended to `box`; the plot
 * inside is drawn when the library is there. Resolves with the plot's div.
 * @param {HTMLElement} box
 * @param {{title: string, summary: string, traces: PlotSpec[], layout?: PlotSpec, className?: string, id?: string,
 *   needs3d?: boolean, dataset?: Record<string, string>}} spec
 * @returns {Promise<HTMLDivElement>}
 */
export async function figurePlot(box, { title, summary, traces, layout = {}, className = 'heatmap', id, needs3d, dataset }) {
  const figure = document.createElement('figure');
  figure.className = 'plot-figure';
  // The caption is the chart's text alternative: its title, and (for screen readers) what it shows.
  const caption = document.createElement('figcaption');
  caption.textContent = title;
  const text = document.createElement('span');
  text.className = 'visually-hidden plot-summary';
  text.textContent = ` ${summary}`;
  caption.append(text);
  const div = document.createElement('div');
  div.className = className;
  if (id) div.id = id;
  Object.assign(div.dataset, dataset || {});
  div.textContent = 'Loading the plot…';
  figure.append(caption, div);
  box.append(figure);
  await drawPlot(div, traces, layout, needs3d);
  return div;
}

/**
 * Draws into an existing div (its caption is the page's), with the shared margins.
 * @param {HTMLElement} div @param {PlotSpec[]} traces @param {PlotSpec} layout @param {boolean} [needs3d]
 */
export async function drawPlot(div, traces, layout, needs3d = false) {
  let P;
  try {
    P = await plotly(needs3d);
  } catch (error) {
    div.textContent = /** @type {Error} */ (error).message;
    return;
  }
  div.textContent = '';
  await P.newPlot(div, traces, { height: 320, margin: { l: 60, r: 10, t: 24, b: 45 }, ...layout }, CONFIG);
}

/**
 * The range of finite numbers over several arrays (a shared colour scale); null when none.
 * @param {Array<Array<number|null|undefined>>} arrays @returns {[number, number] | null}
 */
export function sharedRange(arrays) {
  let lo = Infinity, hi = -Infinity;
  for (const a of arrays) {
    for (const v of a) {
      if (typeof v === 'number' && Number.isFinite(v)) { lo = Math.min(lo, v); hi = Math.max(hi, v); }
    }
  }
  return lo <= hi ? [lo, hi] : null;
}
