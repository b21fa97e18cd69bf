// Test support: validates a response (method, path, status, body) against api/openapi.yaml, with
// two validators that must both accept it:
// - ajv's JSON Schema 2020-12 (what generic OpenAPI 3.1 clients read), and
// - Redocly's ajv with the options `redocly lint` checks the contract's examples with, where an
//   object schema with `properties` admits no property it does not declare (and a oneOf branch
//   is judged on its own): so the contract declares every field the service answers.
import Ajv2020 from 'ajv/dist/2020.js';
import addFormats from 'ajv-formats';
import { createRequire } from 'node:module';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import YAML from 'yaml';
import { repo } from './server.mjs';

const RedoclyAjv2020 = createRequire(import.meta.url)('@redocly/ajv/dist/2020').default;
const SPEC_ID = 'openapi.json';

function rewriteRefs(node) {
  if (Array.isArray(node)) return node.map(rewriteRefs);
  if (node && typeof node === 'object') {
    const out = {};
    for (const [k, v] of Object.entries(node)) {
      out[k] = k === '$ref' && typeof v === 'string' && v.startsWith('#/') ? SPEC_ID + v
        : k === 'mapping' && v && typeof v === 'object' ? Object.fromEntries(Object.entries(v).map(([tag, ref]) => [tag, SPEC_ID + ref]))
          : rewriteRefs(v);
    }
    return out;
  }
  return node;
}

export class OpenApiValidator {
  constructor() {
    this.spec = YAML.parse(readFileSync(join(repo, 'api', 'openapi.yaml'), 'utf8'));
    const document = { ...rewriteRefs(this.spec), $id: SPEC_ID };
    const plain = new Ajv2020({ strict: false, allErrors: true });
    addFormats(plain);
    plain.addSchema(document);
    // As @redocly/openapi-core's rules/ajv.js sets it up (formats are not checked there; ajv above does).
    const redocly = new RedoclyAjv2020({
      schemaId: '$id', meta: true, allErrors: true, strictSchema: false, inlineRefs: false, validateSchema: false,
      discriminator: true, allowUnionTypes: true, validateFormats: false, defaultUnevaluatedProperties: false, logger: false,
    });
    redocly.addSchema(document);
    this.validators = [['ajv', plain], ['redocly', redocly]];
    this.compiled = new Map();
  }

  // The spec's path template matching a concrete path ("/api/v1/studies/{id}").
  template(path) {
    for (const t of Object.keys(this.spec.paths)) {
      const pattern = new RegExp(`^${t.replace(/[.]/g, '\\.').replace(/\{[^}]+\}/g, '[^/]+')}$`);
      if (pattern.test(path)) return t;
    }
    return null;
  }

  resolve(node) {
    while (node && node.$ref && node.$ref.startsWith('#/')) {
      node = node.$ref.slice(2).split('/').reduce((o, k) => o[k.replace(/~1/g, '/').replace(/~0/g, '~')], this.spec);
    }
    return node;
  }

  // Problems of `value` against `schema` (a node of the spec), for both validators; `key` names
  // the compiled schema in the cache and the messages.
  validate(key, schema, value) {
    if (!this.compiled.has(key)) {
      const rewritten = rewriteRefs(schema);
      this.compiled.set(key, this.validators.map(([name, ajv]) => [name, ajv.compile(rewritten)]));
    }
    const problems = [];
    for (const [name, validate] of this.compiled.get(key)) {
      if (!validate(value)) {
        problems.push(...validate.errors.slice(0, 8).map((e) =>
          `${key} (${name}): ${e.instancePath} ${e.message} ${JSON.stringify(e.params)}`));
      }
    }
    return problems;
  }

  // Returns a list of problems (empty when a JSON request body conforms for both validators).
  checkRequest({ method, path, body }) {
    const t = this.template(path);
    if (!t) return [`${method} ${path}: no such path in the spec`];
    const operation = this.spec.paths[t][method.toLowerCase()];
    if (!operation) return [`${method} ${t}: no such operation in the spec`];
    const media = operation.requestBody?.content?.['application/json'];
    if (!media) return body === undefined ? [] : [`${method} ${t}: the spec takes no JSON body`];
    return this.validate(`${method} ${t} request`, media.schema, body);
  }

  // Returns a list of problems (empty when the response conforms for both validators).
  check({ method, path, status, contentType, body }) {
    const t = this.template(path);
    if (!t) return [`${method} ${path}: no such path in the spec`];
    const operation = this.spec.paths[t][method.toLowerCase()];
    if (!operation) return [`${method} ${t}: no such operation in the spec`];
    const response = this.resolve(operation.responses[String(status)] || operation.responses.default);
    if (!response) return [`${method} ${t}: status ${status} is not in the spec`];
    if (!response.content) return body ? [`${method} ${t} ${status}: the spec has no body, got one`] : [];
    const type = (contentType || '').split(';')[0].trim();
    const media = response.content[type];
    if (!media) return [`${method} ${t} ${status}: content type ${type} not in the spec (${Object.keys(response.content)})`];
    if (!type.includes('json')) return [];
    return this.validate(`${method} ${t} ${status} ${type}`, media.schema, body);
  }
}
