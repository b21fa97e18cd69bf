// Every operation of api/openapi.yaml called once through the typed client (contract-client.mjs,
// web/js/api.js) against a real server; every request and answer validated against the contract
// by both validators (openapi-validator.mjs), and the operations called compared with the contract's.
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { after, before, test } from 'node:test';
import { setApiBase } from '../../web/js/api.js';
import { callEveryRoute } from './contract-client.mjs';
import { OpenApiValidator } from './openapi-validator.mjs';
import { repo, startServer } from './server.mjs';

let server, dir;
const validator = new OpenApiValidator();
const answers = [];
const realFetch = globalThis.fetch;

before(async () => {
  server = await startServer();
  setApiBase(server.url);
  // Every answer the client receives is recorded (a clone) for validation.
  globalThis.fetch = async (input, init) => {
    const response = await realFetch(input, init);
    answers.push({ method: init?.method || 'GET', url: String(input), request: init?.body, response: response.clone() });
    return response;
  };
  dir = mkdtempSync(join(tmpdir(), 'hexaglide-contract-'));
});

after(async () => {
  globalThis.fetch = realFetch;
  await server?.stop();
  if (dir) rmSync(dir, { recursive: true, force: true });
});

// A tracker recording in the base frame (docs/commissioning.md) made from a recording's stops:
// one reflector at the platform origin, so its position is the recording's x_mm, y_mm, z_mm.
function trackerFromRecording(csv, stops) {
  const lines = csv.split('\n').filter((l) => l && !l.startsWith('#'));
  const header = lines[0].split(',');
  const columns = ['t_s', 'q1_mm', 'q2_mm', 'q3_mm', 'q4_mm', 'q5_mm', 'q6_mm', 'x_mm', 'y_mm', 'z_mm'].map((c) => header.indexOf(c));
  assert.ok(columns.every((c) => c >= 0), 'the recording has t_s, q and position columns');
  const rows = lines.slice(1, stops + 1).map((l) => { const cells = l.split(','); return columns.map((c) => cells[c]).join(','); });
  return ['# frame: base', 't_s,q1_mm,q2_mm,q3_mm,q4_mm,q5_mm,q6_mm,reflector1_x_mm,reflector1_y_mm,reflector1_z_mm', ...rows, ''].join('\n');
}

test('the typed client calls every operation of the contract; every answer conforms', async () => {
  const binary = process.env.HEXAGLIDE_CLI || join(repo, 'build', 'hexaglide');
  // 12 stops of raw traces at 100 Hz / 20 Hz for the assembly (written by `hexaglide synth --traces`).
  const synth = spawnSync(binary, ['synth', '--stops', '12', '--seed', '5', '--out', join(dir, 'direct.csv'),
    '--traces', join(dir, 't'), '--joint-rate-hz', '100', '--instrument-rate-hz', '20']);
  assert.equal(synth.status, 0, String(synth.stderr));
  const recordingCsv = readFileSync(join(repo, 'examples', 'recordings', 'recording-a.csv'), 'utf8');
  await callEveryRoute({
    recordingCsv,
    trackerCsv: trackerFromRecording(recordingCsv, 120),
    jointsHal: readFileSync(join(dir, 't.joints.hal'), 'utf8'),
    measurementsCsv: readFileSync(join(dir, 't.measurements.csv'), 'utf8'),
    jointPeriodS: 0.01,
  });

  const problems = new Set();
  const called = new Set();
  const recorded = [];
  for (const { method, url, request, response } of answers) {
    const path = new URL(url).pathname;
    const sent = typeof request === 'string' ? JSON.parse(request) : undefined;
    for (const p of validator.checkRequest({ method, path, body: sent })) problems.add(p);
    const contentType = response.headers.get('content-type') || '';
    const text = await response.text();
    const body = contentType.includes('json') && text ? JSON.parse(text) : null;
    for (const p of validator.check({ method, path, status: response.status, contentType, body })) problems.add(p);
    called.add(`${method} ${validator.template(path)}`);
    recorded.push({ method, path, status: response.status, contentType, body });
  }
  if (process.env.HEXAGLIDE_CONTRACT_ANSWERS) writeFileSync(process.env.HEXAGLIDE_CONTRACT_ANSWERS, JSON.stringify(recorded));
  assert.equal(problems.size, 0, `requests or answers that break the contract:\n${[...problems].join('\n')}`);
  const operations = Object.entries(validator.spec.paths).flatMap(([path, item]) =>
    Object.keys(item).filter((m) => ['get', 'post', 'put', 'patch', 'delete'].includes(m)).map((m) => `${m.toUpperCase()} ${path}`));
  assert.deepEqual([...called].sort(), operations.sort(), 'the operations the client called are the contract\'s');
});
