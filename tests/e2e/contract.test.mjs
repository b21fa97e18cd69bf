// The contract's own examples conform to it, and the server's answers to the repository's
// examples, to the contract's request examples, to errors and to a missing token conform to it,
// each for both validators of openapi-validator.mjs (ajv, and Redocly's as the lint uses it).
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { after, before, test } from 'node:test';
import { OpenApiValidator } from './openapi-validator.mjs';
import { repo, startServer } from './server.mjs';

let server;
const validator = new OpenApiValidator();

before(async () => { server = await startServer(); });
after(async () => { await server?.stop(); });

async function call(method, path, body) {
  const r = await fetch(server.url + path, {
    method, headers: body === undefined ? {} : { 'Content-Type': 'application/json' },
    body: body === undefined ? undefined : JSON.stringify(body),
  });
  const contentType = r.headers.get('content-type') || '';
  const text = await r.text();
  const parsed = contentType.includes('json') && text ? JSON.parse(text) : null;
  return { method, path, status: r.status, contentType, body: parsed, location: r.headers.get('location') };
}

async function finished(location) {
  for (let i = 0; i < 600; ++i) {
    const r = await call('GET', location);
    if (!['queued', 'running'].includes(r.body.state)) return r;
    await new Promise((ok) => setTimeout(ok, 100));
  }
  throw new Error(`${location} did not finish`);
}

function expectConforms(response) {
  assert.deepEqual(validator.check(response), [], `${response.method} ${response.path} ${response.status}`);
}

test('the validator rejects a response that breaks the spec (it can fail)', () => {
  const problems = validator.check({ method: 'GET', path: '/api/v1/health', status: 200,
    contentType: 'application/json', body: { status: 42 } });
  assert.ok(problems.length > 0);
  // A field the contract does not declare: refused by the Redocly-mode validator.
  const extra = validator.check({ method: 'GET', path: '/api/v1/health', status: 200, contentType: 'application/json',
    body: { status: 'ok', queued_jobs: 0, max_queued_jobs: 16, uptime_s: 3 } });
  assert.ok(extra.some((p) => p.includes('(redocly)') && p.includes('uptime_s')), extra.join('\n'));
});

// Every example the contract holds (request and response media examples), each by both validators.
function contractExamples() {
  const out = [];
  for (const [path, item] of Object.entries(validator.spec.paths)) {
    for (const [method, operation] of Object.entries(item)) {
      if (method === 'parameters') continue;
      const media = operation.requestBody?.content?.['application/json'];
      if (media) {
        if (media.example !== undefined) out.push({ key: `${method} ${path} request`, schema: media.schema, value: media.example });
        for (const [name, e] of Object.entries(media.examples || {})) {
          out.push({ key: `${method} ${path} request`, name, schema: media.schema, value: e.value });
        }
      }
      for (const [status, r] of Object.entries(operation.responses || {})) {
        for (const [type, m] of Object.entries(validator.resolve(r).content || {})) {
          if (type.includes('json') && m.example !== undefined) {
            out.push({ key: `${method} ${path} ${status} ${type}`, schema: m.schema, value: m.example });
          }
        }
      }
    }
  }
  return out;
}

test('every example in the contract conforms for both validators (ajv and Redocly\'s)', () => {
  const examples = contractExamples();
  assert.ok(examples.length >= 40, `examples found: ${examples.length}`);
  const problems = examples.flatMap(({ key, name, schema, value }) =>
    validator.validate(key, schema, value).map((p) => `${name ?? ''} ${p}`));
  assert.deepEqual(problems, []);
});

test('both validators refuse an example with a field the contract does not declare', () => {
  const example = contractExamples().find((e) => e.key === 'post /api/v1/motions request' && e.name === 'task-line');
  assert.ok(example, 'the task-line motion example');
  for (const [name, ajv] of validator.validators) {
    const validate = ajv.getSchema('openapi.json#/components/schemas/MotionRequest');
    assert.equal(validate(example.value), true, `${name}: the example as written`);
    assert.equal(validate({ ...example.value, stepz: 10 }), false, `${name}: with an undeclared field`);
  }
});

test('examples/: geometries validate, study requests run, every answer conforms', async () => {
  for (const name of ['paper-prototype.geometry.json', 'tilted-axes.geometry.json']) {
    const geometry = JSON.parse(readFileSync(join(repo, 'examples', name), 'utf8'));
    const r = await call('POST', '/api/v1/geometries/validate', geometry);
    assert.equal(r.status, 200, name);
    expectConforms(r);
  }
  for (const name of ['study-request.json', 'pose-list-study.json']) {
    const request = JSON.parse(readFileSync(join(repo, 'examples', name), 'utf8'));
    const accepted = await call('POST', '/api/v1/studies', request);
    assert.equal(accepted.status, 202, name);
    expectConforms(accepted);
    const done = await finished(accepted.location);
    assert.equal(done.body.state, 'succeeded', name);
    expectConforms(done);
  }
  expectConforms(await call('GET', '/api/v1/studies'));
});

test('the spec\'s request examples give conforming answers', async () => {
  let exercised = 0;
  for (const [path, item] of Object.entries(validator.spec.paths)) {
    for (const [method, operation] of Object.entries(item)) {
      const media = operation.requestBody?.content?.['application/json'];
      const examples = media ? [media.example, ...Object.values(media.examples || {}).map((e) => e.value)].filter(Boolean) : [];
      for (const example of examples) {
        const r = await call(method.toUpperCase(), path, example);
        assert.ok(r.status < 500, `${method} ${path}: ${r.status}`);
        expectConforms(r);
        if (r.status === 202) expectConforms(await finished(r.location));
        ++exercised;
      }
    }
  }
  assert.ok(exercised >= 4, `request examples exercised: ${exercised}`);
});

test('the GET routes and the error answers conform', async () => {
  for (const path of ['/api/v1/health', '/api/v1/version', '/api/v1/presets', '/api/v1/presets/paper-prototype',
    '/api/v1/presets/nope', '/api/v1/reference/paper-tables', '/api/v1/evaluations',
    '/api/v1/studies/0123456789abcdef0123456789abcdef']) {
    expectConforms(await call('GET', path));
  }
  expectConforms(await call('POST', '/api/v1/ik', { preset: 'paper-prototype', poses: [] }));
  expectConforms(await call('DELETE', '/api/v1/evaluations/0123456789abcdef0123456789abcdef'));
  const raw = await fetch(`${server.url}/api/v1/ik`, { method: 'POST', headers: { 'Content-Type': 'text/plain' }, body: '{}' });
  expectConforms({ method: 'POST', path: '/api/v1/ik', status: raw.status, contentType: raw.headers.get('content-type'),
    body: await raw.json() });
});

test('a server with an API token: its 401 answers conform, say Bearer, and health needs no token', async () => {
  const token = 'contract-test-token-0123456789';
  const saved = process.env.HEXAGLIDE_API_TOKEN;
  process.env.HEXAGLIDE_API_TOKEN = token;  // inherited by the server process
  let guarded;
  try {
    guarded = await startServer();
  } finally {
    if (saved === undefined) delete process.env.HEXAGLIDE_API_TOKEN; else process.env.HEXAGLIDE_API_TOKEN = saved;
  }
  try {
    for (const [method, path] of [['GET', '/api/v1/version'], ['GET', '/api/v1/studies'], ['DELETE', '/api/v1/maps/0123456789abcdef0123456789abcdef']]) {
      const r = await fetch(guarded.url + path, { method });
      assert.equal(r.status, 401, `${method} ${path}`);
      assert.equal(r.headers.get('www-authenticate'), 'Bearer');
      const response = { method, path, status: r.status, contentType: r.headers.get('content-type'), body: await r.json() };
      assert.deepEqual(validator.check(response), [], `${method} ${path} 401`);
    }
    const health = await fetch(`${guarded.url}/api/v1/health`);
    assert.equal(health.status, 200);
    const version = await fetch(`${guarded.url}/api/v1/version`, { headers: { Authorization: `Bearer ${token}` } });
    assert.equal(version.status, 200);
  } finally {
    await guarded.stop();
  }
});
