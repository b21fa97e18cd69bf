// Jobs of the service: submit (field errors beside their inputs), follow while the buttons say
// busy, end. Every section that runs a job uses these.
import { apiGet, apiPostForm, ProblemError } from './api.js';
import { markEmptyInputs, showFieldErrors, tidyNumbers } from './field-errors.js';

/** @typedef {'/api/v1/studies' | '/api/v1/optimizations' | '/api/v1/maps' | '/api/v1/diagnoses'} JobPath */
/** @typedef {`${JobPath}/${string}`} JobLocation */
/**
 * The status of the job at location L, as the contract's GET of that route answers it
 * (StudyJobStatus for `/api/v1/studies/${id}`, ...).
 * @template {JobLocation} L
 * @typedef {import('./api.js').SuccessBody<import('./api.js').OperationOf<L, 'get'>>} StatusAt
 */
/**
 * What the page reads of every job's status (JobStatus of the contract, with the part of the
 * progress that every kind has).
 * @typedef {import('./api-types.js').components['schemas']['JobStatus'] &
 *   {progress?: Pick<import('./api-types.js').components['schemas']['JobProgress'], 'fraction' | 'stage'>}} AnyJobStatus
 */
/**
 * The request a POST to path P takes, as the page's forms hold it (numbers may be null).
 * @template {JobPath} P
 * @typedef {import('./api.js').Draft<import('./api.js').RequestBody<import('./api.js').OperationOf<P, 'post'>>>} JobRequest
 */
/**
 * @typedef {{editorSection: HTMLElement, form: HTMLElement, error: HTMLElement}} ProblemUi
 */
/**
 * @template {JobLocation} L
 * @typedef {{runButton: HTMLButtonElement, cancelButton?: HTMLButtonElement, progress: HTMLProgressElement,
 *   stage: HTMLElement, describe?: (status: StatusAt<L>) => string}} BusyUi
 */

// onProgress(status) after every poll; resolves with the final status.
/**
 * @template {JobLocation} L
 * @param {L} location @param {(status: StatusAt<L> & AnyJobStatus) => void} [onProgress] @param {number} [interval_ms]
 * @returns {Promise<StatusAt<L>>}
 */
export async function followJob(location, onProgress, interval_ms = 200) {
  for (;;) {
    const status = /** @type {StatusAt<L> & AnyJobStatus} */ ((await apiGet(location)).body);
    onProgress?.(status);
    if (!['queued', 'running'].includes(status.state)) return status;
    await new Promise((r) => setTimeout(r, interval_ms));
  }
}

/** @param {AnyJobStatus} status @returns {string} */
export function describeEnd(status) {
  if (status.state === 'failed') return `failed: ${tidyNumbers(status.error?.detail ?? '')}`;
  if (status.state === 'interrupted') return 'the server stopped while this job ran; run it again';
  return status.state;
}

// A refused request: the errors under /geometry beside the geometry editor's inputs, the others
// beside the form's, and the problem's title and detail in `error`.
/** @param {unknown} e @param {ProblemUi} ui */
export function showProblem(e, { editorSection, form, error }) {
  if (!(e instanceof ProblemError)) throw e;
  const errors = e.problem.errors || [];
  showFieldErrors(editorSection, { ...e.problem, errors: errors.filter((x) => x.pointer.startsWith('/geometry')) });
  const unplaced = showFieldErrors(form, { ...e.problem, errors: errors.filter((x) => !x.pointer.startsWith('/geometry')) });
  const empty = markEmptyInputs(form) + markEmptyInputs(editorSection);
  const marked = errors.length - unplaced.length + empty;
  error.textContent = e.status === 401 ? `${e.problem.title}: ${e.problem.detail}` : marked > 0
    ? `Not run: correct the ${marked === 1 ? 'marked field' : `${marked} marked fields`}${unplaced.length ? ` (${unplaced.join('; ')})` : ''}.`
    : `Not run: ${tidyNumbers(e.problem.detail || e.problem.title)}`;
}

// POSTs a job request; resolves with its Location, or null when it was refused (shown by showProblem).
/**
 * @template {JobPath} P
 * @param {P} path @param {JobRequest<P>} request @param {ProblemUi} ui @returns {Promise<`${P}/${string}` | null>}
 */
export async function submitJob(path, request, ui) {
  try {
    const accepted = await apiPostForm(path, request);
    // The contract's 202 body names the job's status path (JobAccepted.location).
    return /** @type {`${P}/${string}`} */ (accepted.location || /** @type {{location: string}} */ (accepted.body).location);
  } catch (e) {
    showProblem(e, ui);
    return null;
  }
}

// Follows a job with the run button disabled and the cancel button (if any) enabled, the
// progress bar and stage line updated (describe(status) adds to the stage); resolves with the
// final status.
/**
 * @template {JobLocation} L
 * @param {L} location @param {BusyUi<L>} ui @returns {Promise<StatusAt<L>>}
 */
export async function followBusy(location, { runButton, cancelButton, progress, stage, describe }) {
  runButton.disabled = true;
  if (cancelButton) cancelButton.disabled = false;
  try {
    return await followJob(location, (st) => {
      progress.value = st.progress?.fraction ?? 0;
      stage.textContent = `${st.state}: ${st.progress?.stage ?? st.state}` + (describe ? describe(st) : '');
    });
  } finally {
    runButton.disabled = false;
    if (cancelButton) cancelButton.disabled = true;
  }
}

// submitJob then followBusy; onLocation(location) is called once the job is accepted. Resolves
// with the final status, or null if the request was refused.
/**
 * @template {JobPath} P
 * @param {P} path @param {JobRequest<P>} request
 * @param {ProblemUi & BusyUi<`${P}/${string}`> & {onLocation?: (location: `${P}/${string}`) => void}} ui
 * @returns {Promise<StatusAt<`${P}/${string}`> | null>}
 */
export async function runJob(path, request, ui) {
  // Nothing of the previous run's end ("succeeded: done") stays while this one starts.
  ui.stage.textContent = 'submitting…';
  ui.progress.value = 0;
  const location = await submitJob(path, request, ui);
  if (!location) return null;
  ui.onLocation?.(location);
  return followBusy(location, ui);
}
