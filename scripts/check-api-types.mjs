// Fails when web/js/api-types.d.ts is not what openapi-typescript generates from api/openapi.yaml
// now (a contract edited without regenerating the types): `npm run types:api` rewrites it.
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';

const repo = resolve(new URL('..', import.meta.url).pathname);
const committed = join(repo, 'web', 'js', 'api-types.d.ts');
const dir = mkdtempSync(join(tmpdir(), 'hexaglide-types-'));
try {
  const fresh = join(dir, 'api-types.d.ts');
  execFileSync(process.execPath, [join(repo, 'node_modules', 'openapi-typescript', 'bin', 'cli.js'),
    join(repo, 'api', 'openapi.yaml'), '--default-non-nullable', 'false', '--output', fresh], { stdio: ['ignore', 'ignore', 'inherit'] });
  const want = readFileSync(fresh, 'utf8');
  const have = readFileSync(committed, 'utf8');
  if (want !== have) {
    const a = have.split('\n'); const b = want.split('\n');
    let line = 0;
    while (line < a.length && a[line] === b[line]) ++line;
    console.error(`web/js/api-types.d.ts differs from a fresh generation from api/openapi.yaml at line ${line + 1}:`);
    console.error(`  committed: ${a[line] ?? '(end of file)'}\n  fresh:     ${b[line] ?? '(end of file)'}`);
    console.error('Run `npm run types:api` and commit the result.');
    process.exit(1);
  }
  console.log('web/js/api-types.d.ts is up to date with api/openapi.yaml');
} finally {
  rmSync(dir, { recursive: true, force: true });
}
