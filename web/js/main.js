// The page: loads the prototype and the paper's tables, then wires the geometry and the study.
import { button, el, input } from './dom.js';
import { apiGet, apiToken, setApiToken } from './api.js';
import { CommissioningPanel } from './commissioning-panel.js';
import { download } from './format.js';
import { AssemblyPanel } from './assembly-panel.js';
import { DiagnosisPanel } from './diagnosis-panel.js';
import { GeometryEditor } from './geometry-editor.js';
import { MotionPanel } from './motion-panel.js';
import { OptimizationPanel } from './optimization-panel.js';
import { StudyPanel } from './study-panel.js';

async function start() {
  performance.mark('hexaglide:modules');  // marks for the budget test (tests/e2e/page-issue14.test.mjs)
  const boot = /** @type {Window & {hexaglideBoot?: import('./boot.js').Boot}} */ (window).hexaglideBoot;
  const [{ body: prototype }, { body: paperTables }] = await (boot || Promise.all([
    apiGet('/api/v1/presets/paper-prototype'), apiGet('/api/v1/reference/paper-tables')]));
  performance.mark('hexaglide:api');
  const editor = new GeometryEditor({});
  const study = new StudyPanel({ editor, paperTables, prototype });
  new MotionPanel({ editor });
  new OptimizationPanel({ editor });
  const commissioning = new CommissioningPanel({ editor });
  const diagnosis = new DiagnosisPanel({ editor, onResult: (d) => commissioning.setDiagnosis(d) });
  // An assembled recording (from the raw traces) becomes the diagnosis' recording.
  new AssemblyPanel();
  document.addEventListener('hexaglide:recording', (event) => {
    const { csv, name } = /** @type {CustomEvent<{csv: string, name: string}>} */ (event).detail;
    diagnosis.csv = csv;
    el('diagnosis-file-name').textContent = `${name} (${csv.split('\n').length} lines)`;
    button('diagnosis-run').disabled = false;
  });
  performance.mark('hexaglide:sections');
  editor.setGeometry(prototype);

  button('geometry-reset').addEventListener('click', () => editor.setGeometry(prototype));
  button('geometry-export').addEventListener('click', () => {
    const g = editor.geometry();
    download(`${g.name || 'geometry'}.geometry.json`, JSON.stringify(g, null, 2), 'application/json');
  });
  const importInput = input('geometry-import');
  importInput.addEventListener('change', async () => {
    const file = importInput.files?.[0];
    if (!file) return;
    const status = el('geometry-status');
    try {
      editor.setGeometry(JSON.parse(await file.text()));
    } catch (error) {
      status.textContent = `Could not import ${file.name}: ${/** @type {Error} */ (error).message}`;
      status.className = 'form-error';
    }
    importInput.value = '';
  });

  const shared = new URLSearchParams(location.hash.slice(1)).get('study');
  if (shared) {
    try {
      await study.load(shared);
    } catch (error) {
      el('study-error').textContent = `Could not load the shared study ${shared}: ${/** @type {Error} */ (error).message}`;
    }
  }
  document.body.dataset.ready = 'true';
}

// The API token field: kept in sessionStorage (this tab only), sent by api.js; a 401 says so here.
function wireToken() {
  const tokenInput = input('api-token');
  const status = el('api-token-status');
  tokenInput.value = apiToken();
  status.textContent = apiToken() ? 'token set for this tab' : '';
  el('token-form').addEventListener('submit', (e) => {
    e.preventDefault();
    setApiToken(tokenInput.value.trim());
    if (document.body.dataset.ready !== 'true') location.reload();
    status.textContent = apiToken() ? 'token set for this tab' : 'no token';
  });
  const refused = () => {
    status.textContent = apiToken() ? 'the server refused this token: enter the right one' : 'this server needs an API token: enter it here';
    status.className = 'form-error';
    tokenInput.focus();
  };
  document.addEventListener('hexaglide:unauthorized', refused);
  // A 401 to boot.js's first calls can arrive before this module runs.
  if (document.documentElement.dataset.unauthorized === 'true') refused();
}

wireToken();
start().catch((error) => {
  const p = document.createElement('p');
  p.className = 'form-error';
  p.setAttribute('role', 'alert');
  p.id = 'start-error';
  p.textContent = `The page could not start: ${error.message}`;
  document.querySelector('main')?.prepend(p);
});
