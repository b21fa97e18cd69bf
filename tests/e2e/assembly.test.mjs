// The page's recording-assembly step in real Chromium against a real server: upload a joint trace
// and a tracker trace (written by `hexaglide synth --traces`), see the report, and find the
// assembled recording handed to the diagnosis form. Every API response is checked against the spec.
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { after, before, test } from 'node:test';
import { launchChromium, recordApiResponses } from './browser.mjs';
import { OpenApiValidator } from './openapi-validator.mjs';
import { repo, startServer } from './server.mjs';

let server, browser, page, dir;
const responses = [];

before(async () => {
  dir = mkdtempSync(join(tmpdir(), 'hexaglide-assembly-'));
  const binary = process.env.HEXAGLIDE_CLI || join(repo, 'build', 'hexaglide');
  // 60 stops at 100 Hz / 20 Hz: about 3 MB of text, under the service's payload limit.
  const synth = spawnSync(binary, ['synth', '--stops', '60', '--seed', '9', '--out', join(dir, 'direct.csv'),
    '--traces', join(dir, 't'), '--joint-rate-hz', '100', '--instrument-rate-hz', '20']);
  assert.equal(synth.status, 0, String(synth.stderr));
  server = await startServer();
  browser = await launchChromium();
  page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
  page.on('pageerror', (e) => { throw e; });
  recordApiResponses(page, responses);
  await page.goto(`${server.url}/`);
  await page.waitForSelector('body[data-ready=true]', { timeout: 20000 });
});

after(async () => {
  await browser?.close();
  await server?.stop();
  if (dir) rmSync(dir, { recursive: true, force: true });
});

test('assembly: two traces become a recording handed to the diagnosis', async () => {
  await page.setInputFiles('#assembly-joints', join(dir, 't.joints.hal'));
  await page.setInputFiles('#assembly-measurements', join(dir, 't.measurements.csv'));
  await page.setInputFiles('#assembly-covariates', join(dir, 't.temperature.csv'));
  await page.fill('#assembly-period', '0.01');
  await page.click('#assembly-run');
  await page.waitForFunction(() => !document.getElementById('assembly-results').hidden, null, { timeout: 60000 });
  const report = await page.textContent('#assembly-report');
  assert.ok(report.includes('60 found'), report);
  const truth = JSON.parse(readFileSync(join(dir, 't.traces.truth.json'), 'utf8'));
  const rejected = await page.locator('#assembly-rejected li').count();
  assert.equal(rejected, Math.max(1, truth.unusable_stops.length));
  assert.ok((await page.textContent('#diagnosis-file-name')).includes('assembled recording'));
  assert.equal(await page.isDisabled('#diagnosis-run'), false);
});

test('assembly: a bad trace shows the file, line and reason', async () => {
  await page.setInputFiles('#assembly-measurements', {
    name: 'backwards.csv', mimeType: 'text/csv', buffer: Buffer.from('t_s,x_mm,y_mm,z_mm\n1,0,0,278\n0.5,0,0,278\n'),
  });
  await page.click('#assembly-run');
  await page.waitForFunction(() => document.getElementById('assembly-error').textContent.includes('backwards.csv'));
  assert.ok((await page.textContent('#assembly-error')).includes('line 3'));
});

test('every API response the assembly step received conforms to api/openapi.yaml', () => {
  const validator = new OpenApiValidator();
  assert.deepEqual(responses.flatMap((r) => validator.check(r)), []);
  const seen = new Set(responses.map((r) => `${r.method} ${validator.template(r.path)} ${r.status}`));
  for (const expected of ['POST /api/v1/recordings/assemble 200', 'POST /api/v1/recordings/assemble 422']) {
    assert.ok(seen.has(expected), `the page exercised ${expected}`);
  }
});
