// Test support: starts the built `hexaglide serve` on a free port with a fresh data dir.
import { spawn } from 'node:child_process';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { createInterface } from 'node:readline';

export const repo = resolve(new URL('../..', import.meta.url).pathname);

// args: more `hexaglide serve` arguments (e.g. --token-file FILE).
export async function startServer({ args = [] } = {}) {
  const dataDir = mkdtempSync(join(tmpdir(), 'hexaglide-e2e-'));
  const binary = process.env.HEXAGLIDE_CLI || join(repo, 'build', 'hexaglide');
  const child = spawn(binary, ['serve', '--port', '0', '--data-dir', dataDir, '--web-dir', join(repo, 'web'), ...args], {
    stdio: ['ignore', 'pipe', 'inherit'],
  });
  const lines = createInterface({ input: child.stdout });
  const url = await new Promise((ok, fail) => {
    const timer = setTimeout(() => fail(new Error('server did not start within 10 s')), 10000);
    lines.on('line', (line) => {
      const m = line.match(/listening on (http:\/\/[\d.]+:\d+)\//);
      if (m) { clearTimeout(timer); ok(m[1]); }
    });
    child.on('exit', (code) => fail(new Error(`server exited with ${code}`)));
  });
  return {
    url,
    async stop() {
      child.kill('SIGTERM');
      await new Promise((ok) => child.once('exit', ok));
      rmSync(dataDir, { recursive: true, force: true });
    },
  };
}
