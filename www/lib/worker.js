// The Workers' side of lib/job.js: loads the full module (pkg/full: the solving jobs) once, runs each posted job by its
// name and posts its progress, result or error with the job's id.
import init from '../pkg/full/wheel_polygon.js';

const ready = init();

/// Serves `jobs` (name → `(payload, progress) => result`, `progress(fraction, what)`).
export function serveJobs(jobs) {
  onmessage = async (ev) => {
    const { id, job, payload } = ev.data;
    try {
      await ready;
      const run = jobs[job];
      if (!run) throw new Error(`unknown job '${job}'`);
      const result = await run(payload, (fraction, what) => postMessage({ id, kind: 'progress', fraction, what }));
      postMessage({ id, kind: 'done', result });
    } catch (err) {
      postMessage({ id, kind: 'error', message: String(err?.message ?? err), errors: Array.isArray(err?.errors) ? err.errors : null });
    }
  };
}
