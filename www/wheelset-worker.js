// The wheelset worker: builds the wheelset model once per edit (one parse and
// assembly in the module) and asks it for the panel (drawing, modes, every mode's
// shape, Campbell diagram; counts and chart heights are the module's) off the
// page's main thread. The module measures text from bundled font metrics and
// needs no DOM to draw the charts.
import init, * as wp from './pkg/full/wheel_polygon.js';

const ready = init();

onmessage = async (ev) => {
  const { id, table, view } = ev.data;
  let model = null;
  try {
    await ready;
    const t0 = performance.now();
    model = new wp.Wheelset(table);
    const result = model.panel(view);
    postMessage({ id, kind: 'done', result: { ...result, ms: performance.now() - t0 } });
  } catch (err) {
    postMessage({ id, kind: 'error', message: String(err?.message ?? err), errors: Array.isArray(err?.errors) ? err.errors : null });
  } finally {
    model?.free();
  }
};
