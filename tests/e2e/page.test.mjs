// The page in real Chromium against a real server: study, heatmaps, field errors, export and
// import, shared URL; every API response the page receives is checked against the OpenAPI spec.
import assert from 'node:assert/strict';
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { after, before, test } from 'node:test';
import { launchChromium, recordApiResponses } from './browser.mjs';
import { OpenApiValidator } from './openapi-validator.mjs';
import { repo, startServer } from './server.mjs';

const output = join(repo, 'tests', 'e2e', 'output');
mkdirSync(output, { recursive: true });
let server, browser, page;
const responses = [];

before(async () => {
  server = await startServer();
  browser = await launchChromium();
  page = await browser.newPage({ viewport: { width: 1280, height: 800 }, acceptDownloads: true });
  page.on('pageerror', (e) => { throw e; });
  recordApiResponses(page, responses);
  await page.goto(`${server.url}/`);
  await page.waitForSelector('body[data-ready=true]', { timeout: 20000 });
});

after(async () => {
  await browser?.close();
  await server?.stop();
});

test('the page loads the prototype into the editable table and draws the legs', async () => {
  assert.equal(await page.inputValue('[data-pointer="/geometry/legs/0/bar_length_mm"]'), '236.5');
  assert.equal(await page.inputValue('#home-z'), '278.256');
  await page.waitForFunction(() => document.querySelectorAll('#top-view .bar').length === 6);
  assert.equal(await page.locator('#side-view .bar').count(), 6);
  assert.match(await page.textContent('#geometry-status'), /Valid/);
  await page.screenshot({ path: join(output, 'page-loaded.png'), fullPage: true });
});

test('a small study runs as a job: progress, six heatmaps, statistics beside the paper, shareable URL', async () => {
  await page.selectOption('#paper-source', 'bar_length');
  await page.fill('#samples', '20');
  await page.click('#study-run');
  // Per component (chosen above the maps): mean, quantile, max and first-order bound (issue 14).
  for (const component of ['dx_mm', 'dy_mm', 'dz_mm', 'rx_deg', 'ry_deg', 'rz_deg']) {
    await page.selectOption('#map-component', component);
    await page.waitForFunction((c) => [...document.querySelectorAll('#heatmaps .heatmap')]
      .filter((d) => d.dataset.component === c && d.querySelector('.main-svg')).length === 4, component, { timeout: 60000 });
    const cells = await page.locator(`#heatmaps .heatmap[data-component="${component}"] .hm, ` +
      `#heatmaps .heatmap[data-component="${component}"] image`).count();
    assert.ok(cells > 0, `heatmap ${component} has drawn cells`);
  }
  // Statistics: six rows of numbers, with the paper's Table 3 beside them (the paper's grid and tolerances).
  const rows = await page.$$eval('#stats-table tbody tr', (trs) => trs.map((tr) => [...tr.cells].map((c) => c.textContent)));
  assert.equal(rows.length, 6);
  for (const row of rows) {
    for (const cell of row.slice(1, 4)) assert.match(cell, /^\d+\.\d{3}$/, `a number with 3 decimals: ${cell}`);
  }
  assert.equal(rows[0][4], '2.202');  // Table 3 max dx
  const meanDx = Number(rows[0][2]);
  assert.ok(meanDx > 1.3 && meanDx < 1.9, `mean dx ${meanDx} near the paper's 1.635 mm`);
  assert.equal(await page.locator('#amplification-map .main-svg').count() > 0, true);
  assert.equal(await page.evaluate(() => document.getElementById('study-progress').value), 1);
  const hash = new URL(page.url()).hash;
  assert.match(hash, /^#study=[0-9a-f]{32}$/);
  await page.screenshot({ path: join(output, 'study-result.png'), fullPage: true });

  // The shared URL shows the same result in a new tab.
  const shared = await browser.newPage({ viewport: { width: 1280, height: 800 } });
  await shared.goto(`${server.url}/${hash}`);
  await shared.waitForFunction(() => document.querySelectorAll('#heatmaps .heatmap .main-svg').length >= 4, null,
    { timeout: 20000 });
  assert.equal(await shared.inputValue('#samples'), '20');
  assert.equal((await shared.$$eval('#stats-table tbody tr', (t) => t[0].cells[2].textContent)), rows[0][2]);
  await shared.close();
});

test('a negative bar length gets the server\'s message beside the field, and nothing is lost', async () => {
  const field = '[data-pointer="/geometry/legs/0/bar_length_mm"]';
  await page.fill('#samples', '7');
  await page.fill(field, '-5');
  const note = page.locator('.field-error[data-pointer="/geometry/legs/0/bar_length_mm"]');
  await note.waitFor({ timeout: 10000 });
  assert.match(await note.textContent(), /positive/);
  assert.equal(await page.getAttribute(field, 'aria-invalid'), 'true');
  // Running the study anyway: the study's 422 lands beside the same field.
  await page.click('#study-run');
  await page.waitForFunction(() => document.getElementById('study-error').textContent.startsWith('Not run'));
  assert.equal(await page.locator('.field-error[data-pointer="/geometry/legs/0/bar_length_mm"]').count(), 1);
  assert.equal(await page.inputValue(field), '-5');
  assert.equal(await page.inputValue('#samples'), '7');
  assert.equal(await page.inputValue('[data-pointer="/geometry/legs/1/bar_length_mm"]'), '236.5');
  await page.screenshot({ path: join(output, 'field-error.png'), fullPage: true });
  await page.fill(field, '236.5');
  await page.waitForFunction(() => !document.querySelector('.field-error'));
});

test('a study form error names its field too', async () => {
  await page.fill('#grid-x-step', '0');
  await page.click('#study-run');
  const note = page.locator('.field-error[data-pointer="/workspace/grid/x_mm/step"]');
  await note.waitFor({ timeout: 10000 });
  assert.match(await note.textContent(), /step/);
  await page.fill('#grid-x-step', '5');
});

test('geometry export and re-import round-trip', async () => {
  await page.fill('[data-pointer="/geometry/legs/2/bar_length_mm"]', '240.25');
  const [download] = await Promise.all([page.waitForEvent('download'), page.click('#geometry-export')]);
  const file = join(output, 'exported.geometry.json');
  await download.saveAs(file);
  const exported = JSON.parse(readFileSync(file, 'utf8'));
  assert.equal(exported.legs[2].bar_length_mm, 240.25);
  assert.equal(exported.legs.length, 6);
  await page.click('#geometry-reset');
  await page.waitForFunction(() =>
    document.querySelector('[data-pointer="/geometry/legs/2/bar_length_mm"]').value === '236.5');
  await page.setInputFiles('#geometry-import', file);
  await page.waitForFunction(() =>
    document.querySelector('[data-pointer="/geometry/legs/2/bar_length_mm"]').value === '240.25');
  await page.waitForFunction(() => document.getElementById('geometry-status').textContent.startsWith('Valid'));
  // A broken file is refused with a message, and the table keeps its values.
  const broken = join(output, 'broken.json');
  writeFileSync(broken, '{"legs": [');
  await page.setInputFiles('#geometry-import', broken);
  await page.waitForFunction(() => document.getElementById('geometry-status').textContent.includes('Could not import'));
  assert.equal(await page.inputValue('[data-pointer="/geometry/legs/2/bar_length_mm"]'), '240.25');
});

test('keyboard: the form is reachable and Enter in a field runs the study', async () => {
  await page.click('#geometry-reset');
  await page.focus('#seed');
  await page.keyboard.press('Tab');
  const focused = await page.evaluate(() => document.activeElement.id);
  assert.equal(focused, 'z-reference');
  await page.focus('#samples');
  await page.fill('#samples', '5');
  await page.keyboard.press('Enter');
  await page.waitForFunction(() => document.getElementById('study-stage').textContent.startsWith('succeeded'), null,
    { timeout: 60000 });
});

test('a long study shows its progress and can be cancelled', async () => {
  await page.fill('#samples', '200000');
  await page.click('#study-run');
  await page.waitForFunction(() => document.getElementById('study-stage').textContent.includes('Monte Carlo study: pose'),
    null, { timeout: 20000 });
  assert.equal(await page.isDisabled('#study-cancel'), false);
  await page.click('#study-cancel');
  await page.waitForFunction(() => document.getElementById('study-error').textContent.includes('cancelled'), null,
    { timeout: 20000 });
  assert.equal(await page.isDisabled('#study-run'), false);
  assert.equal(await page.inputValue('#samples'), '200000');
});

test('motion: a joint-space move is plotted against the straight line; a deviation map is drawn', async () => {
  await page.click('#geometry-reset');
  await page.fill('#move-goal-x', '20');
  await page.fill('#move-goal-y', '10');
  await page.selectOption('#move-blend', 'equal_velocity');
  await page.click('#move-run');
  await page.waitForFunction(() => document.getElementById('move-summary').textContent.startsWith('Largest deviation'),
    null, { timeout: 20000 });
  const deviation = Number((await page.textContent('#move-summary')).match(/line ([\d.]+) mm/)[1]);
  assert.ok(deviation > 0.1, `an equal-velocity move bends away from the line (${deviation} mm)`);
  assert.equal(await page.locator('#move-plots .motion-plot .main-svg').count() >= 3, true);
  await page.waitForSelector('#move-path-3d canvas', { timeout: 30000 });  // the 3-D path (WebGL, its bundle on demand)
  await page.fill('#map-x-step', '15');
  await page.fill('#map-y-step', '15');
  await page.click('#map-run');
  await page.waitForFunction(() => document.querySelector('#map-plot .main-svg'), null, { timeout: 30000 });
  assert.match(await page.textContent('#map-stage'), /succeeded/);
  // A bad step is named beside its field.
  await page.fill('#map-x-step', '0');
  await page.click('#map-run');
  await page.locator('.field-error[data-pointer="/workspace/grid/x_mm/step"]').waitFor({ timeout: 10000 });
  await page.fill('#map-x-step', '15');
  await page.screenshot({ path: join(output, 'motion.png'), fullPage: true });
});

test('optimization: a short search shows before/after drawings, convergence and the tables', async () => {
  await page.click('#geometry-reset');
  await page.fill('#opt-starts', '1');
  await page.fill('#opt-budget', '600');
  await page.fill('#opt-samples', '10');
  await page.click('#optimization-run');
  await page.waitForFunction(() => !document.getElementById('optimization-results').hidden, null, { timeout: 120000 });
  const summary = await page.textContent('#optimization-summary');
  const [, before, after] = summary.match(/horizontal: ([\d.]+) → ([\d.]+) mm;/);
  assert.ok(Number(after) < Number(before), summary);
  assert.equal(await page.locator('#opt-best-top .bar').count(), 6);
  assert.equal(await page.locator('#opt-start-side .bar').count(), 6);
  assert.equal(await page.locator('#optimization-convergence .main-svg').count() > 0, true);
  assert.equal(await page.locator('#optimization-table tbody tr').count(), 6);
  assert.equal(await page.locator('#optimization-constraints tbody tr').count(), 10);
  await page.screenshot({ path: join(output, 'optimization.png'), fullPage: true });
  await page.click('#optimization-load');
  await page.waitForFunction(() =>
    document.querySelector('[data-pointer="/geometry/legs/0/bar_length_mm"]').value !== '236.5');
  await page.click('#geometry-reset');
});

test('diagnosis: a recording is diagnosed, the finding and its plots are shown', async () => {
  await page.click('#geometry-reset');
  await page.setInputFiles('#diagnosis-file', join(repo, 'examples', 'recordings', 'recording-a.csv'));
  await page.click('#diagnosis-run');
  await page.waitForFunction(() => !document.getElementById('diagnosis-results').hidden, null, { timeout: 60000 });
  const truth = JSON.parse(readFileSync(join(repo, 'examples', 'recordings', 'truth', 'recording-a.truth.json'), 'utf8'));
  const heading = await page.textContent('#diagnosis-findings h4');
  assert.ok(heading.includes(JSON.stringify(truth).match(/"effect":\s*"(\w+)"/)[1]), `${heading} names the hidden effect`);
  assert.ok(await page.locator('#diagnosis-plots .diagnosis-plot .main-svg').count() >= 3);
  const rows = await page.$$eval('#diagnosis-rms tbody tr', (trs) => trs.map((tr) => Number(tr.cells[2].textContent)));
  assert.ok(rows[2] < rows[0] / 5, `held-out RMS falls from ${rows[0]} to ${rows[2]} mm`);
  await page.screenshot({ path: join(output, 'diagnosis.png'), fullPage: true });
});

test('every API response the page received conforms to api/openapi.yaml', () => {
  const validator = new OpenApiValidator();
  assert.ok(responses.length > 10, `responses recorded: ${responses.length}`);
  const problems = responses.flatMap((r) => validator.check(r));
  assert.deepEqual(problems, []);
  const seen = new Set(responses.map((r) => `${r.method} ${validator.template(r.path)} ${r.status}`));
  for (const expected of ['GET /api/v1/presets/{name} 200', 'POST /api/v1/geometries/validate 200',
    'POST /api/v1/geometries/validate 422', 'POST /api/v1/studies 202', 'POST /api/v1/studies 422',
    'GET /api/v1/studies/{id} 200', 'GET /api/v1/reference/paper-tables 200', 'DELETE /api/v1/studies/{id} 202', 'POST /api/v1/motions 200', 'POST /api/v1/maps 202',
    'GET /api/v1/maps/{id} 200', 'POST /api/v1/optimizations 202', 'GET /api/v1/optimizations/{id} 200',
    'POST /api/v1/diagnoses 202', 'GET /api/v1/diagnoses/{id} 200']) {
    assert.ok(seen.has(expected), `the page exercised ${expected}`);
  }
});
