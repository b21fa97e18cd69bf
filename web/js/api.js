// Calls to the service's REST API; problem+json answers become ProblemError.

export class ProblemError extends Error {
  constructor(problem, status) {
    super(problem.detail || problem.title || `HTTP ${status}`);
    this.problem = problem;
    this.status = status;
  }
}

// The API token (docs/security.md): required when the server is reached off loopback; kept in
// this tab's sessionStorage and sent as `Authorization: Bearer`.
const TOKEN_KEY = 'hexaglide-api-token';
export function apiToken() { return sessionStorage.getItem(TOKEN_KEY) || ''; }
export function setApiToken(token) {
  if (token) sessionStorage.setItem(TOKEN_KEY, token); else sessionStorage.removeItem(TOKEN_KEY);
}
function withToken(headers) {
  const token = apiToken();
  return token ? { ...headers, Authorization: `Bearer ${token}` } : headers;
}

async function parse(response) {
  const type = response.headers.get('Content-Type') || '';
  const text = await response.text();
  let body = null;
  try { body = text ? JSON.parse(text) : null; } catch { body = null; }
  if (response.status === 401) {
    document.dispatchEvent(new CustomEvent('hexaglide:unauthorized'));
    throw new ProblemError({ title: 'API token needed', status: 401, detail: apiToken()
      ? 'the server refused this API token; enter the right one in the API token field at the top of the page'
      : 'this server requires an API token; enter it in the API token field at the top of the page' }, 401);
  }
  if (!response.ok) {
    const problem = body && type.includes('problem+json') ? body : { title: `HTTP ${response.status}`, detail: text.slice(0, 200) };
    throw new ProblemError(problem, response.status);
  }
  return { status: response.status, body, location: response.headers.get('Location') };
}

export async function apiGet(path) {
  return parse(await fetch(path, { headers: withToken({ Accept: 'application/json' }) }));
}

export async function apiPost(path, body) {
  return parse(await fetch(path, {
    method: 'POST',
    headers: withToken({ 'Content-Type': 'application/json', Accept: 'application/json' }),
    body: JSON.stringify(body),
  }));
}

export async function apiDelete(path) {
  return parse(await fetch(path, { method: 'DELETE', headers: withToken({}) }));
}
