// Jobs of the service: submit (field errors beside their inputs), follow while the buttons say
// busy, end. Every section that runs a job uses these.
import { apiGet, apiPost, ProblemError } from './api.js';
import { markEmptyInputs, showFieldErrors, tidyNumbers } from './field-errors.js';

// onProgress(status) after every poll; resolves with the final status.
export async function followJob(location, onProgress, interval_ms = 200) {
  for (;;) {
    const { body: status } = await apiGet(location);
    onProgress?.(status);
    if (!['queued', 'running'].includes(status.state)) return status;
    await new Promise((r) => setTimeout(r, interval_ms));
  }
}

export function describeEnd(status) {
  if (status.state === 'failed') return `failed: ${tidyNumbers(status.error?.detail ?? '')}`;
  if (status.state === 'interrupted') return 'the server stopped while this job ran; run it again';
  return status.state;
}

// A refused request: the errors under /geometry beside the geometry editor's inputs, the others
// beside the form's, and the problem's title and detail in `error`.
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
export async function submitJob(path, request, ui) {
  try {
    const accepted = await apiPost(path, request);
    return accepted.location || accepted.body.location;
  } catch (e) {
    showProblem(e, ui);
    return null;
  }
}

// Follows a job with the run button disabled and the cancel button (if any) enabled, the
// progress bar and stage line updated (describe(status) adds to the stage); resolves with the
// final status.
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
export async function runJob(path, request, ui) {
  const location = await submitJob(path, request, ui);
  if (!location) return null;
  ui.onLocation?.(location);
  return followBusy(location, ui);
}
