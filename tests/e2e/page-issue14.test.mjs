// Issue 14 in real Chromium against a real server: one test per defect the issue lists, the
// budget (interactive within 1.5 s, under 1.5 MB), axe-core on every section, a 390 px phone.
import assert from 'node:assert/strict';
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { after, before, test } from 'node:test';
import { launchChromium } from './browser.mjs';
import { repo, startServer } from './server.mjs';

const require = createRequire(import.meta.url);
const axeSource = readFileSync(require.resolve('axe-core/axe.min.js'), 'utf8');
const output = join(repo, 'tests', 'e2e', 'output');
mkdirSync(output, { recursive: true });
let server, browser, page;
const pageErrors = [];

async function openPage(viewport = { width: 1440, height: 900 }) {
  const p = await browser.newPage({ viewport, acceptDownloads: true });
  p.on('pageerror', (e) => pageErrors.push(e.message));
  await p.goto(`${server.url}/`);
  await p.waitForSelector('body[data-ready=true]', { timeout: 20000 });
  return p;
}

async function validGeometry(p) {
  await p.waitForFunction(() => document.getElementById('geometry-status').textContent.startsWith('Valid'), null, { timeout: 10000 });
}

before(async () => {
  server = await startServer();
  browser = await launchChromium();
  page = await openPage();
});

after(async () => {
  await browser?.close();
  await server?.stop();
});

// One navigation in a fresh context (cache off): the interactive mark and the bytes transferred.
async function navigate() {
  const context = await browser.newContext({ viewport: { width: 1440, height: 900 } });
  const p = await context.newPage();
  const cdp = await context.newCDPSession(p);
  await cdp.send('Network.enable');
  await cdp.send('Network.setCacheDisabled', { cacheDisabled: true });
  const state = { bytes: 0, urls: /** @type {string[]} */ ([]) };
  cdp.on('Network.loadingFinished', (e) => { state.bytes += e.encodedDataLength; });
  cdp.on('Network.responseReceived', (e) => state.urls.push(e.response.url));
  await p.goto(`${server.url}/`);
  await p.waitForSelector('body[data-ready=true]', { timeout: 20000 });
  await p.waitForFunction(() => performance.getEntriesByName('hexaglide:interactive').length > 0, null, { timeout: 20000 });
  // Interactive: the legs drawn from the server's validation (the page's mark), from the navigation's start.
  const interactive_ms = await p.evaluate(() => performance.getEntriesByName('hexaglide:interactive')[0].startTime);
  await p.waitForTimeout(300);
  return { context, p, state, interactive_ms };
}

test('budget: interactive within 1.5 s of navigation, under 1.5 MB, plots loaded only when needed', async () => {
  // The median of three navigations (this machine is shared: one sample can land in a load spike).
  const runs = [];
  for (let k = 0; k < 3; ++k) {
    const run = await navigate();
    runs.push(run);
    if (k < 2) await run.context.close();
  }
  const times = runs.map((r) => Math.round(r.interactive_ms)).sort((a, b) => a - b);
  const { context, p, state } = runs[2];
  const navigationBytes = state.bytes;
  assert.ok(!state.urls.some((u) => u.includes('plotly')), 'the plotting library is not fetched before a plot is needed');
  // The first plot brings the (gzip-compressed) cartesian bundle.
  await p.fill('#samples', '5');
  await p.click('#study-run');
  await p.waitForFunction(() => document.querySelectorAll('#heatmaps .heatmap .main-svg').length >= 4, null, { timeout: 60000 });
  const withPlotsBytes = state.bytes;
  const report = { interactive_ms: times, navigation_bytes: navigationBytes, after_first_study_bytes: withPlotsBytes };
  writeFileSync(join(output, 'budget.json'), JSON.stringify(report, null, 2));
  console.log('budget', JSON.stringify(report));
  assert.ok(times[1] < 1500, `interactive after ${times.join(', ')} ms (median ${times[1]})`);
  assert.ok(navigationBytes < 1.5e6, `navigation transferred ${navigationBytes} bytes`);
  assert.ok(withPlotsBytes < 1.5e6, `navigation + first study with plots transferred ${withPlotsBytes} bytes`);
  await context.close();
});

test('static files: the plotting bundle is gzip, immutable, and revalidates with 304 elsewhere', async () => {
  const r = await page.request.get(`${server.url}/vendor/plotly-cartesian-3.1.0.min.js`, { headers: { 'Accept-Encoding': 'gzip, br' } });
  assert.equal(r.status(), 200);
  assert.equal(r.headers()['content-encoding'], 'gzip');
  assert.match(r.headers()['cache-control'], /immutable/);
  const index = await page.request.get(`${server.url}/`);
  const etag = index.headers().etag;
  assert.ok(etag);
  assert.equal(index.headers()['cache-control'], 'no-cache');
  const again = await page.request.get(`${server.url}/`, { headers: { 'If-None-Match': etag } });
  assert.equal(again.status(), 304);
});

test('legs are numbered from 1 in messages, the note sits at the bar length, numbers are short', async () => {
  await page.click('#geometry-reset');
  await validGeometry(page);
  await page.fill('[data-pointer="/geometry/legs/1/bar_length_mm"]', '10');
  await page.waitForFunction(() => document.getElementById('geometry-status').textContent.startsWith('Invalid'), null, { timeout: 10000 });
  const status = await page.textContent('#geometry-status');
  assert.match(status, /leg 2 has discriminant/, status);  // the table's leg 2
  assert.doesNotMatch(status, /278\.25599999/);
  assert.equal(await page.getAttribute('[data-pointer="/geometry/legs/1/bar_length_mm"]', 'aria-invalid'), 'true');
  assert.equal(await page.locator('.field-error[data-pointer="/geometry/legs/1/bar_length_mm"]').count(), 1);
  // An invalid geometry does not leave the last drawing as if it were current.
  assert.equal(await page.locator('#geometry-stale').count(), 1);
  assert.equal(await page.evaluate(() => document.getElementById('geometry-drawings').classList.contains('stale')), true);
  await page.fill('[data-pointer="/geometry/legs/1/bar_length_mm"]', '236.5');
  await validGeometry(page);
  assert.equal(await page.locator('#geometry-stale').count(), 0);
});

test('a geometry loaded into the editor moves the study grid z and the move goal to its home', async () => {
  await page.click('#geometry-reset');
  await validGeometry(page);
  const preset = await (await fetch(`${server.url}/api/v1/presets/paper-prototype`)).json();
  preset.home.position_mm[2] = 270;
  const file = join(tmpdir(), `hexaglide-home-${process.pid}.json`);
  writeFileSync(file, JSON.stringify(preset));
  await page.setInputFiles('#geometry-import', file);
  await validGeometry(page);
  assert.equal(await page.inputValue('#grid-z-min'), '270');
  assert.equal(await page.inputValue('#grid-z-max'), '270');
  assert.equal(await page.inputValue('#move-goal-z'), '270');
  await page.click('#geometry-reset');
  await validGeometry(page);
  assert.equal(await page.inputValue('#grid-z-min'), '278.256');
});

test('a failed move clears the previous move\'s plots', async () => {
  await page.click('#geometry-reset');
  await validGeometry(page);
  await page.fill('#move-goal-x', '20');
  await page.click('#move-run');
  await page.waitForFunction(() => document.querySelectorAll('#move-plots .main-svg').length >= 3, null, { timeout: 30000 });
  await page.fill('#move-goal-x', '400');
  await page.click('#move-run');
  await page.waitForFunction(() => /failed|Not run/.test(document.getElementById('move-summary').textContent +
    document.getElementById('move-error').textContent), null, { timeout: 20000 });
  assert.equal(await page.locator('#move-plots .main-svg').count(), 0);
  await page.fill('#move-goal-x', '20');
});

test('motion: blend disabled in task space, a 3-D path not squashed, joint positions against time', async () => {
  await page.selectOption('#move-space', 'task');
  assert.equal(await page.isDisabled('#move-blend'), true);
  await page.selectOption('#move-space', 'joint');
  assert.equal(await page.isDisabled('#move-blend'), false);
  await page.fill('#move-goal-x', '20');
  await page.click('#move-run');
  await page.waitForSelector('#move-path-3d canvas', { timeout: 30000 });
  assert.equal(await page.evaluate(() => document.getElementById('move-path-3d').layout.scene.aspectmode), 'cube');
  const captions = await page.$$eval('#move-plots figcaption', (f) => f.map((x) => x.textContent));
  assert.ok(captions.some((c) => c.startsWith('Joint positions q')), captions.join(' | '));
  // Tick labels are plain numbers: Plotly's SI prefixes turned rounding noise into labels like
  // "-1.5f" (femto) on a straight move's deviation plot.
  const ticks = await page.$$eval('#move-plots .xtick text, #move-plots .ytick text', (t) => t.map((x) => x.textContent));
  assert.ok(ticks.length > 0, 'the move plots have tick labels');
  const notNumbers = ticks.filter((t) => !/^[−-]?\d+(\.\d+)?(e[+−-]?\d+)?$/.test(t.replace(/,/g, '')));
  assert.deepEqual(notNumbers, [], `tick labels that are not plain numbers: ${notNumbers.join(' | ')}`);
});

test('spiral search paths have a control and a plot', async () => {
  await page.fill('#spiral-step', '5');
  await page.fill('#spiral-radius', '10');
  await page.click('#spiral-run');
  await page.waitForSelector('#spiral-plot .main-svg', { timeout: 30000 });
  assert.match(await page.textContent('#spiral-summary'), /corners/);
});

test('study maps: mean, quantile, max and first-order bound on one colour scale, and the samples the max needs', async () => {
  await page.click('#geometry-reset');
  await validGeometry(page);
  await page.selectOption('#paper-source', 'bar_length');
  // The paper's z reference with the paper's table.
  assert.equal(await page.inputValue('#z-reference'), 'first_sample');
  await page.fill('#samples', '20');
  await page.click('#study-run');
  await page.waitForFunction(() => document.querySelectorAll('#heatmaps .heatmap .main-svg').length >= 4, null, { timeout: 60000 });
  const maps = await page.$$eval('#heatmaps .heatmap', (ds) => ds.map((d) => ({
    statistic: d.dataset.statistic, zmin: d.data[0].zmin, zmax: d.data[0].zmax,
    label: d.closest('figure').querySelector('figcaption').textContent })));
  assert.deepEqual(maps.map((m) => m.statistic), ['mean', 'quantile', 'max', 'first_order']);
  for (const m of maps) {
    assert.equal(m.zmin, maps[0].zmin);
    assert.equal(m.zmax, maps[0].zmax);
    assert.ok(m.label.length > 20);
  }
  assert.match(await page.textContent('#maps-note'), /n = 59 samples/);
  // The paper's table: Δz comparable, and editing a tolerance leaves "Table 3".
  const dz = await page.$$eval('#stats-table tbody tr', (t) => t[2].cells[7].textContent);
  assert.match(dz, /%/);
  await page.fill('#tol-bar_length_mm', '0.3');
  assert.equal(await page.inputValue('#paper-source'), '');
  await page.screenshot({ path: join(output, 'issue14-study.png'), fullPage: true });
});

test('errors read like sentences, and every empty field is marked', async () => {
  await page.click('#geometry-reset');
  await validGeometry(page);
  await page.fill('#grid-x-step', '');
  await page.fill('#samples', '');
  await page.click('#study-run');
  await page.waitForFunction(() => document.getElementById('study-error').textContent.startsWith('Not run'), null, { timeout: 10000 });
  const notes = await page.$$eval('#study-section .field-error', (n) => n.map((x) => x.textContent));
  assert.ok(notes.length >= 2, notes.join(' | '));
  for (const n of notes) {
    assert.doesNotMatch(n, /got null|not null|\/workspace|\/samples/);
  }
  assert.equal(await page.getAttribute('#grid-x-step', 'aria-invalid'), 'true');
  assert.equal(await page.getAttribute('#samples', 'aria-invalid'), 'true');
  await page.fill('#grid-x-step', '5');
  await page.fill('#samples', '20');
});

test('optimization: headline, what changed, better/worse marks, a log convergence axis', async () => {
  await page.click('#geometry-reset');
  await validGeometry(page);
  await page.fill('#opt-starts', '1');
  await page.fill('#opt-budget', '300');
  await page.fill('#opt-samples', '5');
  await page.click('#optimization-run');
  await page.waitForFunction(() => !document.getElementById('optimization-results').hidden, null, { timeout: 120000 });
  assert.match(await page.textContent('#optimization-headline'), /× (smaller|larger)/);
  assert.ok(await page.locator('#optimization-changes tbody tr').count() >= 1);
  const marks = await page.$$eval('#optimization-table tbody tr', (t) => t.map((r) => r.cells[7].textContent));
  assert.ok(marks.every((m) => /better|worse|same|–/.test(m)), marks.join(' | '));
  await page.waitForSelector('#optimization-convergence .main-svg', { timeout: 30000 });
  assert.equal(await page.evaluate(() => document.getElementById('optimization-convergence').layout.yaxis.type), 'log');
  // The start and the optimum are drawn at one scale (px per mm), in both views.
  for (const view of ['top', 'side']) {
    const [start, best] = await page.evaluate((v) => [`opt-start-${v}`, `opt-best-${v}`]
      .map((id) => Number(document.getElementById(id).dataset.pxPerMm)), view);
    assert.ok(start > 0 && Math.abs(start - best) < 1e-12 * start, `${view} view: ${start} vs ${best} px/mm`);
  }
  // Loading the optimum moves the study grid and the move goal with it.
  await page.click('#optimization-load');
  await validGeometry(page);
  const home = await page.inputValue('#home-z');
  assert.equal(await page.inputValue('#grid-z-min'), home);
  assert.equal(await page.inputValue('#move-goal-z'), home);
  await page.click('#geometry-reset');
  await validGeometry(page);
});

test('diagnosis: no stale result while a new one runs; calibration ± 1σ, exports, calibrated geometry into the editor', async () => {
  await page.click('#geometry-reset');
  await validGeometry(page);
  await page.setInputFiles('#diagnosis-file', join(repo, 'examples', 'recordings', 'recording-a.csv'));
  await page.click('#diagnosis-run');
  await page.waitForFunction(() => !document.getElementById('diagnosis-results').hidden, null, { timeout: 90000 });
  // Before/after residual maps on one colour scale.
  await page.waitForFunction(() => [...document.querySelectorAll('#diagnosis-plots [data-map]')].filter((d) => d.data).length === 2,
    null, { timeout: 30000 });
  const ranges = await page.$$eval('#diagnosis-plots [data-map]', (ds) => ds.map((d) => [d.data[0].zmin, d.data[0].zmax]));
  assert.deepEqual(ranges[0], ranges[1]);
  // Units: µm in the card, no raw keys such as dead_band_mm.
  const findings = await page.textContent('#diagnosis-findings');
  assert.doesNotMatch(findings, /\b\w+_mm\b/);
  // Commissioning: the calibration, identifiability, downloads, load into the editor.
  assert.equal(await page.isHidden('#calibration-results'), false);
  assert.ok(await page.locator('#calibration-table tbody tr').count() > 0);
  assert.match(await page.textContent('#calibration-table tbody'), /µm|″/);
  assert.match(await page.textContent('#identifiability-summary'), /identifiable/);
  await page.click('#export-run');
  await page.waitForSelector('#export-files .export-download', { timeout: 30000 });
  const [download] = await Promise.all([page.waitForEvent('download'), page.click('#export-files .export-download >> nth=0')]);
  assert.ok(download.suggestedFilename().length > 0);
  await page.click('#calibration-load');
  await validGeometry(page);
  assert.match(await page.inputValue('#geometry-name'), /calibrated/);
  // A new diagnosis: the previous results disappear at once.
  await page.click('#diagnosis-run');
  assert.equal(await page.isHidden('#diagnosis-results'), true);
  assert.doesNotMatch(await page.textContent('#diagnosis-stage'), /succeeded/);
  assert.equal(await page.isHidden('#calibration-results'), true);
  await page.waitForFunction(() => !document.getElementById('diagnosis-results').hidden, null, { timeout: 90000 });
  await page.click('#geometry-reset');
});

test('commissioning: a calibration plan with its stop list', async () => {
  await page.click('#geometry-reset');
  await validGeometry(page);
  await page.click('#plan-run');
  await page.waitForFunction(() => !document.getElementById('plan-results').hidden || document.getElementById('plan-error').textContent,
    null, { timeout: 60000 });
  assert.equal(await page.textContent('#plan-error'), '');
  assert.match(await page.textContent('#plan-summary'), /predicted accuracy/);
  const [download] = await Promise.all([page.waitForEvent('download'), page.click('#plan-download')]);
  assert.equal(download.suggestedFilename(), 'calibration-plan.csv');
});

test('keyboard: a visible focus ring, skip links to "Run study", charts with text alternatives', async () => {
  const p = await openPage();
  await p.keyboard.press('Tab');
  assert.equal(await p.evaluate(() => document.activeElement.textContent), 'Geometry');
  let presses = 1;
  while (presses < 10 && (await p.evaluate(() => document.activeElement.getAttribute('href'))) !== '#study-run') {
    await p.keyboard.press('Tab');
    ++presses;
  }
  assert.ok(presses <= 3, `${presses} Tab presses to the Run study link`);
  await p.keyboard.press('Enter');
  assert.equal(await p.evaluate(() => document.activeElement.id), 'study-run');
  const outline = await p.evaluate(() => getComputedStyle(document.activeElement).outlineColor);
  assert.equal(outline, 'rgb(11, 92, 173)');  // 6.6:1 against white
  await p.close();
  // Every chart's figure has a caption that says what it shows (title and a summary in words).
  const figures = await page.$$eval('.plot-figure', (fs) => fs.map((f) => f.querySelector('figcaption .plot-summary')?.textContent.trim() ?? ''));
  assert.ok(figures.length > 5);
  assert.equal(figures.filter((t) => t.length < 10).length, 0);
});

test('accessibility: axe-core finds no serious or critical violation in any section', async () => {
  await page.addScriptTag({ content: axeSource });
  const sections = ['header', '#geometry-section', '#study-section', '#optimization-section', '#diagnosis-section',
    '#commissioning-section', '#motion-section'];
  const found = [];
  for (const selector of sections) {
    const result = await page.evaluate(async (s) => {
      // eslint-disable-next-line no-undef
      const r = await axe.run(s, { resultTypes: ['violations'] });
      return r.violations.filter((v) => ['serious', 'critical'].includes(v.impact))
        .map((v) => `${v.id} (${v.impact}): ${v.nodes.slice(0, 3).map((n) => n.target.join(' ')).join(', ')}`);
    }, selector);
    found.push(...result.map((x) => `${selector}: ${x}`));
  }
  assert.deepEqual(found, []);
});

test('phone: at 390 px nothing scrolls sideways and the drawings fit', async () => {
  const p = await openPage({ width: 390, height: 844 });
  await p.waitForFunction(() => document.querySelectorAll('#top-view .bar').length === 6);
  const width = await p.evaluate(() => document.documentElement.scrollWidth);
  assert.ok(width <= 390, `page is ${width} px wide`);
  const svg = await p.evaluate(() => document.getElementById('top-view').getBoundingClientRect().right);
  assert.ok(svg <= 390, `top view ends at ${svg} px`);
  await p.screenshot({ path: join(output, 'issue14-phone.png'), fullPage: true });
  await p.close();
});

test('API token: a 401 asks for the token, which is then sent as a bearer token', async () => {
  const file = join(tmpdir(), `hexaglide-token-${process.pid}`);
  writeFileSync(file, 'issue14-page-token-0123456789\n');
  const guarded = await startServer({ args: ['--token-file', file] });
  try {
    const p = await browser.newPage();
    await p.goto(`${guarded.url}/`);
    await p.waitForSelector('#start-error', { timeout: 20000 });
    assert.match(await p.textContent('#start-error'), /API token/);
    assert.match(await p.textContent('#api-token-status'), /needs an API token/);
    await p.fill('#api-token', 'issue14-page-token-0123456789');
    await Promise.all([p.waitForNavigation(), p.click('#api-token-save')]);
    await p.waitForSelector('body[data-ready=true]', { timeout: 20000 });
    assert.equal(await p.evaluate(() => sessionStorage.getItem('hexaglide-api-token')), 'issue14-page-token-0123456789');
    await p.close();
  } finally {
    await guarded.stop();
  }
});

test('no page errors were thrown', () => {
  assert.deepEqual(pageErrors, []);
});
