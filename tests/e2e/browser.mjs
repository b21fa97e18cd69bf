// Test support: Debian's Chromium, headless, driven by playwright-core (never a downloaded browser).
import { chromium } from 'playwright-core';

export function launchChromium() {
  return chromium.launch({
    executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
    headless: true,
    args: ['--no-sandbox', '--disable-gpu', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--disable-quic', '--no-first-run', '--disable-background-networking',
      '--disable-component-update', '--disable-sync'],
  });
}

/**
 * Records every API response the page receives (method, path, status, content type, parsed JSON
 * body) into `responses`, for the tests that check them against api/openapi.yaml.
 * @param {import('playwright-core').Page} page
 * @param {Array<object>} responses
 */
export function recordApiResponses(page, responses) {
  page.on('response', async (r) => {
    const url = new URL(r.url());
    if (!url.pathname.startsWith('/api/v1/')) return;
    const contentType = r.headers()['content-type'] || '';
    let body = null;
    try { body = contentType.includes('json') ? await r.json() : null; } catch { body = null; }
    responses.push({ method: r.request().method(), path: url.pathname, status: r.status(), contentType, body });
  });
}
