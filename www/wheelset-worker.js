// The wheelset worker: builds the wheelset model once per edit (one parse and
// assembly in the module) and computes its drawing, modes, every mode's shape
// and the Campbell diagram off the page's main thread. Charts are drawn here too:
// the module measures text from bundled font metrics and needs no DOM.
import init, * as wp from './pkg/wheel_polygon.js';

const ready = init();

onmessage = async (ev) => {
  const { id, table, view } = ev.data;
  let model = null;
  try {
    await ready;
    const t0 = performance.now();
    model = new wp.Wheelset(table);
    const axleSvg = model.axleSvg(view.axle_width_px, 260);
    const modes = model.modes(view.speed_kmh, view.diameter_mm, 12, true);
    const shapeSvgs = modes.modes.map((m) => model.modeShapeSvg(m, view.shape_width_px, Math.round(view.shape_width_px * 0.55)));
    const campbell = model.campbell(view.diameter_mm, view.speed_min_kmh, view.speed_max_kmh, 37, 10, view.order_min, view.order_max);
    const campbellSvg = wp.campbellSvg(campbell, view.campbell_width_px, Math.round(view.campbell_width_px * 0.6));
    postMessage({ id, kind: 'done', result: { axleSvg, modes, shapeSvgs, campbell, campbellSvg, ms: performance.now() - t0 } });
  } catch (err) {
    postMessage({ id, kind: 'error', message: String(err?.message ?? err), errors: Array.isArray(err?.errors) ? err.errors : null });
  } finally {
    model?.free();
  }
};
