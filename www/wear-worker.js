// The wear worker: runs the long wheel–track simulations off the page's main
// thread and reports progress. Charts are drawn by the page (plotters measures
// text through the DOM, which a worker does not have). The page cancels a run by
// terminating this worker and starting a fresh one.
import init, * as wp from './pkg/wheel_polygon.js';

const ready = init();

function fail(id, err) {
  postMessage({ id, kind: 'error', message: String(err?.message ?? err), errors: Array.isArray(err?.errors) ? err.errors : null });
}

// Polygons at a list of speeds: a wear prediction and a wheel–track run (for the
// displacement spectrum and the time histories) per speed.
async function polygons(id, { table, wear, simulation, speeds }) {
  const reports = [];
  const runs = [];
  const n = speeds.length;
  for (let i = 0; i < n; i++) {
    const w = structuredClone(wear);
    w.simulation.speed_kmh = speeds[i];
    const r = wp.wearPredict(table, w, (f) => postMessage({ id, kind: 'progress', fraction: (i + 0.8 * f) / n, what: `${speeds[i]} km/h: wear` }));
    reports.push(r);
    const s = structuredClone(simulation);
    s.speed_kmh = speeds[i];
    const t = wp.transientRun(table, s);
    // Histories only for the first speed: they are large (one row per time step).
    if (i > 0) t.csv = '';
    runs.push(t);
    postMessage({ id, kind: 'progress', fraction: (i + 1) / n, what: `${speeds[i]} km/h done` });
  }
  postMessage({ id, kind: 'done', result: { reports, runs } });
}

async function sweep(id, { table, wear, speeds }) {
  const s = new wp.WearSweep(table, wear, speeds);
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
