// The track worker: the Track section's coupled modes of the wheelsets on the flexible
// track, off the page's main thread (lib/worker.js posts progress and the result).
import * as wp from './pkg/full/wheel_polygon.js';
import { serveJobs } from './lib/worker.js';

serveJobs({
  // The coupled modes of the form's case, every mode's shape drawn for the page's box,
  // then (when the model or the track changed) the paper's four cases of Table 3, which
  // take about three times as long.
  coupled({ table, track, form, speed_kmh, diameter_mm, shape_width_px, table3 }, progress) {
    progress(0, 'coupled modes');
    const t0 = performance.now();
    const panel = wp.coupledPanel(table, track, form, speed_kmh, diameter_mm, shape_width_px);
    const ms = performance.now() - t0;
    let t3 = null;
    if (table3) {
      progress(0.25, "the paper's four cases (Table 3)");
      t3 = wp.table3(table, track);
    }
    return { coupled: { ...panel, ms }, table3: t3 };
  },
  // The track's vertical point receptance for the receptance form, drawn for the page's box.
  receptance({ track, form, width_px }, progress) {
    progress(0, 'track receptance');
    const t0 = performance.now();
    const out = wp.trackReceptance(track, form, width_px);
    return { ...out, ms: performance.now() - t0 };
  },
});
