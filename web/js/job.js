// Following a job of the service until it leaves queued/running.
import { apiGet } from './api.js';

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
  if (status.state === 'failed') return `failed: ${status.error?.detail}`;
  if (status.state === 'interrupted') return 'the server stopped while this job ran; run it again';
  return status.state;
}
