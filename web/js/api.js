// Calls to the service's REST API; problem+json answers become ProblemError.

export class ProblemError extends Error {
  constructor(problem, status) {
    super(problem.detail || problem.title || `HTTP ${status}`);
    this.problem = problem;
    this.status = status;
  }
}

async function parse(response) {
  const type = response.headers.get('Content-Type') || '';
  const text = await response.text();
  let body = null;
  try { body = text ? JSON.parse(text) : null; } catch { body = null; }
  if (!response.ok) {
    const problem = body && type.includes('problem+json') ? body : { title: `HTTP ${response.status}`, detail: text.slice(0, 200) };
    throw new ProblemError(problem, response.status);
  }
  return { status: response.status, body, location: response.headers.get('Location') };
}

export async function apiGet(path) {
  return parse(await fetch(path, { headers: { Accept: 'application/json' } }));
}

export async function apiPost(path, body) {
  return parse(await fetch(path, {
    method: 'POST',
    headers: { 'Content-Type': 'application/json', Accept: 'application/json' },
    body: JSON.stringify(body),
  }));
}

export async function apiDelete(path) {
  return parse(await fetch(path, { method: 'DELETE' }));
}
