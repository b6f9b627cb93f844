// The wear worker: runs the long wheel–track simulations off the page's main
// thread and reports progress. The page cancels a run by terminating this worker
// and starting a fresh one.
import init, * as wp from './pkg/wheel_polygon.js';

const ready = init();

function fail(id, err) {
  postMessage({ id, kind: 'error', message: String(err?.message ?? err), errors: Array.isArray(err?.errors) ? err.errors : null });
}

// Polygons at the form's speeds: the module's job runs a wear prediction and a
// wheel–track run per speed, one speed per step.
function polygons(id, { table, form, diameter_mm }) {
  const job = new wp.PolygonsJob(table, form, diameter_mm);
  try {
    for (;;) {
      const v = job.nextSpeedKmh();
      if (v === undefined) break;
      job.step((f) => postMessage({ id, kind: 'progress', fraction: f, what: `${v} km/h` }));
    }
    postMessage({ id, kind: 'done', result: { polygons: job.report() } });
  } finally {
    job.free();
  }
}

function sweep(id, { table, form, diameter_mm }) {
  const s = wp.WearSweep.fromForm(table, form, diameter_mm);
  try {
    const n = s.len();
    while (s.step()) {
      postMessage({ id, kind: 'progress', fraction: s.done() / n, what: `${s.done()} of ${n} speeds` });
    }
    postMessage({ id, kind: 'done', result: { sweep: s.report() } });
  } finally {
    s.free();
  }
}

onmessage = async (ev) => {
  const { id, job, payload } = ev.data;
  try {
    await ready;
    if (job === 'polygons') await polygons(id, payload);
    else if (job === 'sweep') await sweep(id, payload);
    else throw new Error(`unknown job '${job}'`);
  } catch (err) {
    fail(id, err);
  }
};
