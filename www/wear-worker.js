// The wear worker: the long wheel–track simulations of the predicted-polygons panel,
// off the page's main thread, with progress (lib/worker.js posts it). The page cancels
// a run by terminating this worker and starting a fresh one.
import * as wp from './pkg/full/wheel_polygon.js';
import { serveJobs } from './lib/worker.js';

serveJobs({
  // Polygons at the form's speeds: the module's job runs a wear prediction and a
  // wheel–track run per speed, one speed per step.
  polygons({ table, form, diameter_mm }, progress) {
    const job = new wp.PolygonsJob(table, form, diameter_mm);
    try {
      for (;;) {
        const v = job.nextSpeedKmh();
        if (v === undefined) break;
        job.step((f) => progress(f, `${v} km/h`));
      }
      return { polygons: job.report() };
    } finally {
      job.free();
    }
  },

  sweep({ table, form, diameter_mm }, progress) {
    const s = wp.WearSweep.fromForm(table, form, diameter_mm);
    try {
      const n = s.len();
      while (s.step()) progress(s.done() / n, `${s.done()} of ${n} speeds`);
      // v_N on the heat map at the model's own constant frequency (standstill).
      const model = new wp.Wheelset(table);
      let f1_hz;
      try { f1_hz = model.constantFrequencyHz(); } finally { model.free(); }
      return { sweep: s.report(), f1_hz };
    } finally {
      s.free();
    }
  },
});
