// Calls to the service's REST API, typed against the contract: api-types.d.ts is generated from
// api/openapi.yaml by openapi-typescript (npm run types:api); problem+json answers become ProblemError.

/** @typedef {import('./api-types.js').paths} Paths */
/** @typedef {import('./api-types.js').components['schemas']} Schemas */
/** @typedef {'get' | 'post' | 'delete'} Method */

/**
 * The contract's paths that have method M ('/api/v1/studies/{id}', ...).
 * @template {Method} M
 * @typedef {{ [P in keyof Paths]: Paths[P] extends { [K in M]: object } ? P : never }[keyof Paths]} PathOf
 */

/**
 * A contract path with each `{parameter}` replaced by any text: '/api/v1/studies/{id}' becomes
 * `/api/v1/studies/${string}`, the type of the concrete paths a client sends.
 * @template {string} T
 * @typedef {T extends `${infer Head}{${string}}${infer Tail}` ? `${Head}${string}${Concrete<Tail>}` : T} Concrete
 */

/**
 * Any concrete path of the contract that has method M, e.g. a job's Location for 'get'.
 * @template {Method} M
 * @typedef {Concrete<PathOf<M>>} ApiPath
 */

/**
 * The contract path (template) that the concrete path S matches for method M.
 * @template {string} S
 * @template {Method} M
 * @typedef {{ [P in PathOf<M>]: S extends Concrete<P> ? P : never }[PathOf<M>]} RouteOf
 */

/**
 * The operation object of method M on the route that S matches.
 * @template {string} S
 * @template {Method} M
 * @typedef {Paths[RouteOf<S, M>][M]} OperationOf
 */

/**
 * The JSON body of an operation's success answers (2XX; null for one without a body).
 * @template O
 * @typedef {O extends { responses: infer R }
 *   ? { [C in keyof R]: C extends 200 | 201 | 202 | 204
 *       ? (R[C] extends { content: { 'application/json': infer B } } ? B : null) : never }[keyof R]
 *   : never} SuccessBody
 */

/**
 * The JSON request body an operation takes.
 * @template O
 * @typedef {O extends { requestBody?: { content: { 'application/json': infer B } } } ? B : never} RequestBody
 */

/**
 * A request as the page's forms hold it: every number may be null (an empty or non-numeric entry,
 * see number-field.js readNumber), which the server refuses naming the field; names and shape are
 * the contract's.
 * @template T
 * @typedef {T extends number ? T | null
 *   : T extends readonly unknown[] ? { [K in keyof T]: Draft<T[K]> }
 *   : T extends object ? { [K in keyof T]: Draft<T[K]> } : T} Draft
 */

/**
 * The `Location` of the job a POST to path S creates, when the contract has `S/{id}`.
 * @template {string} S
 * @typedef {`${S}/{id}` extends PathOf<'get'> ? Concrete<`${S}/{id}`> : string} LocationOf
 */

/**
 * A successful answer: status, parsed JSON body (typed from the contract) and Location header.
 * @template B
 * @template [L=string]
 * @typedef {{ status: number, body: B, location: L | null }} Answer
 */

/**
 * An RFC 9457 problem as the service sends it (Problem, InvalidInputProblem's `errors`), or as this
 * client makes it from a status (then without `instance`).
 * @typedef {Omit<Schemas['Problem'], 'instance'> & { instance?: string, errors?: Schemas['FieldError'][] }} Problem
 */

export class ProblemError extends Error {
  /**
   * @param {Problem} problem the RFC 9457 problem the service answered (or one made from the status)
   * @param {number} status the HTTP status
   */
  constructor(problem, status) {
    super(problem.detail || problem.title || `HTTP ${status}`);
    /** @type {Problem} */
    this.problem = problem;
    this.status = status;
  }
}

/** Where the service is: '' on the page (same origin), the server's URL in the tests. */
let base = '';

/** @param {string} url the origin the API paths are appended to ('' for the page's own) */
export function setApiBase(url) {
  base = url;
}

// The API token (docs/security.md): needed when the server is reached off loopback; kept in this
// tab's sessionStorage (the page's token field) and sent as `Authorization: Bearer`.
const TOKEN_KEY = 'hexaglide-api-token';
/** @returns {string} the token of this tab, '' when none */
export function apiToken() {
  return (typeof sessionStorage === 'undefined' ? null : sessionStorage.getItem(TOKEN_KEY)) || '';
}
/** @param {string} token '' forgets it */
export function setApiToken(token) {
  if (token) sessionStorage.setItem(TOKEN_KEY, token); else sessionStorage.removeItem(TOKEN_KEY);
}

/**
 * The headers every request carries.
 * @param {Record<string, string>} extra
 * @returns {Record<string, string>}
 */
function requestHeaders(extra) {
  const token = apiToken();
  return { Accept: 'application/json', ...(token ? { Authorization: `Bearer ${token}` } : {}), ...extra };
}

/**
 * @param {Response} response
 * @returns {Promise<Answer<unknown>>} the body as parsed; the callers type it from the contract
 */
async function parse(response) {
  const type = response.headers.get('Content-Type') || '';
  const text = await response.text();
  /** @type {unknown} */
  let body = null;
  try { body = text ? JSON.parse(text) : null; } catch { body = null; }
  if (response.status === 401 && typeof document !== 'undefined') {
    // Said where the token is entered (the page's header), whatever the server's wording. The
    // mark stays for a listener that is attached later (boot.js calls before main.js has loaded).
    document.documentElement.dataset.unauthorized = 'true';
    document.dispatchEvent(new CustomEvent('hexaglide:unauthorized'));
    throw new ProblemError(/** @type {Problem} */ ({ type: 'about:blank', title: 'API token needed', status: 401, detail: apiToken()
      ? 'the server refused this API token; enter the right one in the API token field at the top of the page'
      : 'this server requires an API token; enter it in the API token field at the top of the page' }), 401);
  }
  if (!response.ok) {
    /** @type {Problem} */
    const problem = body && type.includes('problem+json') ? /** @type {Problem} */ (body)
      : { type: 'about:blank', title: `HTTP ${response.status}`, status: response.status, detail: text.slice(0, 200) };
    throw new ProblemError(problem, response.status);
  }
  return { status: response.status, body, location: response.headers.get('Location') };
}

/**
 * GET a path of the contract, e.g. `/api/v1/studies/${id}`; resolves with the typed success
 * answer, rejects with ProblemError.
 * @template {string} S
 * @param {S & Concrete<PathOf<'get'>>} path
 * @returns {Promise<Answer<SuccessBody<OperationOf<S, 'get'>>>>}
 */
export async function apiGet(path) {
  return /** @type {Answer<SuccessBody<OperationOf<S, 'get'>>>} */ (await parse(await fetch(base + path, { headers: requestHeaders({}) })));
}

/**
 * POST a JSON body (typed from the contract) to a path of the contract; resolves with the typed
 * success answer (a job's Location typed as its status path), rejects with ProblemError.
 * @template {string} S
 * @param {S & Concrete<PathOf<'post'>>} path
 * @param {RequestBody<OperationOf<S, 'post'>>} body
 * @returns {Promise<Answer<SuccessBody<OperationOf<S, 'post'>>, LocationOf<S>>>}
 */
export async function apiPost(path, body) {
  return /** @type {Answer<SuccessBody<OperationOf<S, 'post'>>, LocationOf<S>>} */ (await parse(await fetch(base + path, {
    method: 'POST',
    headers: requestHeaders({ 'Content-Type': 'application/json' }),
    body: JSON.stringify(body),
  })));
}

/**
 * POST a request from the page's forms (numbers may be null: the server's 400 then names the
 * field); otherwise apiPost.
 * @template {string} S
 * @param {S & Concrete<PathOf<'post'>>} path
 * @param {Draft<RequestBody<OperationOf<S, 'post'>>>} body
 * @returns {Promise<Answer<SuccessBody<OperationOf<S, 'post'>>, LocationOf<S>>>}
 */
export async function apiPostForm(path, body) {
  return apiPost(path, /** @type {RequestBody<OperationOf<S, 'post'>>} */ (/** @type {unknown} */ (body)));
}

/**
 * DELETE a path of the contract (cancel a job); resolves with the typed success answer.
 * @template {string} S
 * @param {S & Concrete<PathOf<'delete'>>} path
 * @returns {Promise<Answer<SuccessBody<OperationOf<S, 'delete'>>>>}
 */
export async function apiDelete(path) {
  return /** @type {Answer<SuccessBody<OperationOf<S, 'delete'>>>} */ (await parse(await fetch(base + path, { method: 'DELETE', headers: requestHeaders({}) })));
}
