// The predicted-polygons panel: wires the wear inputs to the wear worker and
// its results to the charts (drawn here, on the main thread). No physics here.

const $ = (id) => document.getElementById(id);
const fmt = (x, d = 1) => Number(x).toFixed(d);
const sci = (x) => (Math.abs(x) >= 0.01 && Math.abs(x) < 1e4 ? Number(x).toPrecision(3) : Number(x).toExponential(2));

// The core's field names -> the input that shows their errors.
const FIELD_INPUT = {
  speed_kmh: 'wear_speeds_kmh', speeds_kmh: 'wear_speeds_kmh', eccentricity_m: 'wear_eccentricity_mm',
  revolutions: 'wear_revolutions', settle_revolutions: 'wear_revolutions', distance_km: 'wear_distance_km',
  step_km: 'wear_step_km', initial_roughness_db: 'wear_initial_roughness_db', rail_roughness_db: 'wear_rail_roughness_db',
  wear_coefficient: 'wear_coefficient', band_width_mm: 'wear_band_mm', traction_creepage: 'wear_traction',
  sweep_from_kmh: 'wear_sweep_from_kmh', sweep_to_kmh: 'wear_sweep_from_kmh', sweep_step_kmh: 'wear_sweep_from_kmh',
};
const INPUTS = ['wear_speeds_kmh', 'wear_eccentricity_mm', 'wear_revolutions', 'wear_distance_km', 'wear_step_km',
  'wear_initial_roughness_db', 'wear_rail_roughness_db', 'wear_coefficient', 'wear_band_mm', 'wear_traction',
  'wear_sweep_from_kmh'];
const MAX_POLYGONS = 8;

class InputProblem extends Error {
  constructor(field, message) { super(message); this.errors = [{ field, message }]; }
}

function svgInto(el, svgText) {
  // The SVG is the module's own output (numbers and fixed labels), never file text.
  const svg = document.createRange().createContextualFragment(svgText).firstElementChild;
  svg.removeAttribute('height');
  svg.setAttribute('width', '100%');
  el.replaceChildren(svg);
}

function widthOf(el, min = 320, max = 1200) {
  return Math.round(Math.min(max, Math.max(min, el.clientWidth || 800)));
}

export function initWear(wp, calc) {
  const defaults = { paper: wp.wearDefaults('paper'), feedback: wp.wearDefaults('feedback') };
  const st = { worker: null, job: 0, running: null, reports: null, runs: null, sweep: null, sweepF1: null, selected: 0, lastError: null, started: 0 };
  window.wheelPolygon.wear = st;

  function fill(mode) {
    const d = defaults[mode];
    $('wear_eccentricity_mm').value = String(d.simulation.eccentricity_m * 1e3);
    $('wear_revolutions').value = String(d.revolutions);
    $('wear_distance_km').value = d.distance_km == null ? '' : String(d.distance_km);
    $('wear_step_km').value = String(d.step_km);
    $('wear_initial_roughness_db').value = d.initial_roughness_db == null ? '' : String(d.initial_roughness_db);
    $('wear_rail_roughness_db').value = d.simulation.rail_roughness_db == null ? '' : String(d.simulation.rail_roughness_db);
    $('wear_form').value = d.law.form;
    $('wear_coefficient').value = String(d.law.coefficient_kg_per_n_m);
    $('wear_band_mm').value = String(d.law.band_width_m * 1e3);
    $('wear_traction').value = String(d.simulation.traction_creepage);
    $('wear_engine').disabled = mode !== 'feedback';
    $('wear_step_km').disabled = mode !== 'feedback';
  }

  const num = (id) => { const t = $(id).value.trim(); return t === '' ? null : Number(t); };
  function whole(id, field, what) {
    const t = $(id).value.trim();
    if (!/^\d+$/.test(t)) throw new InputProblem(field, `${what} must be a whole number, got '${t.slice(0, 40)}'`);
    return Number(t);
  }

  // The wear input: the mode's defaults with the form's values on top.
  function readWear() {
    const mode = $('wear_mode').value;
    const w = structuredClone(defaults[mode]);
    const { report } = calc();
    if (!report) throw new InputProblem(null, 'Correct the calculator inputs above first: the runs use its wheel diameter.');
    w.simulation.diameter_mm = report.input.diameter_mm;
    w.engine = mode === 'feedback' ? $('wear_engine').value : 'time_domain';
    w.simulation.eccentricity_m = (num('wear_eccentricity_mm') ?? NaN) * 1e-3;
    w.revolutions = whole('wear_revolutions', 'revolutions', 'revolutions simulated');
    w.distance_km = num('wear_distance_km');
    w.step_km = num('wear_step_km') ?? NaN;
    w.initial_roughness_db = num('wear_initial_roughness_db');
    w.simulation.rail_roughness_db = num('wear_rail_roughness_db');
    w.law.form = $('wear_form').value;
    w.law.coefficient_kg_per_n_m = num('wear_coefficient') ?? NaN;
    w.law.band_width_m = (num('wear_band_mm') ?? NaN) * 1e-3;
    w.simulation.traction_creepage = num('wear_traction') ?? NaN;
    if ($('wear_contact').value === 'hertz') w.simulation.creep = wp.hertzCreep(w.simulation.diameter_mm, w.simulation.wheel_load_n);
    return w;
  }

  function readSpeeds() {
    const parts = $('wear_speeds_kmh').value.split(',').map((x) => x.trim()).filter((x) => x !== '');
    if (parts.length === 0 || parts.length > MAX_POLYGONS) {
      throw new InputProblem('speed_kmh', `give 1 to ${MAX_POLYGONS} speeds separated by commas, got ${parts.length}`);
    }
    return parts.map(Number);
  }

  function clearErrors() {
    $('wear-err').textContent = '';
    for (const id of INPUTS) {
      $(`${id}-err`).textContent = '';
      $(id).removeAttribute('aria-invalid');
    }
  }

  function showError(err) {
    const list = Array.isArray(err?.errors) ? err.errors : [{ field: null, message: String(err?.message ?? err) }];
    for (const { field, message } of list) {
      const id = FIELD_INPUT[field];
      if (id) {
        const box = $(`${id}-err`);
        box.textContent = box.textContent ? `${box.textContent} ${message}` : message;
        $(id).setAttribute('aria-invalid', 'true');
      } else {
        $('wear-err').textContent = `${$('wear-err').textContent} ${message}`.trim();
      }
    }
    st.lastError = list.map((e) => e.message).join(' ');
    $('wear-status').textContent = (st.reports || st.sweep) ? 'Not run: the last results are still shown.' : 'Not run.';
  }

  function busy(on, label) {
    $('wear-run').disabled = on;
    $('wear-sweep-run').disabled = on;
    $('wear-cancel').disabled = !on;
    $('wear-progress').hidden = !on;
    $('wear-progress').value = 0;
    if (on) $('wear-status').textContent = label;
  }

  function worker() {
    if (!st.worker) {
      st.worker = new Worker(new URL('./wear-worker.js', import.meta.url), { type: 'module' });
      st.worker.onerror = (ev) => finish({ kind: 'error', message: `the wear worker failed: ${ev.message ?? 'unknown error'}` });
    }
    return st.worker;
  }

  function finish(msg) {
    const job = st.running;
    st.running = null;
    busy(false);
    if (msg.kind === 'error') {
      showError(msg);
      return;
    }
    const secs = (performance.now() - st.started) / 1000;
    if (job === 'polygons') {
      st.reports = msg.result.reports;
      st.runs = msg.result.runs;
      st.selected = 0;
      renderPolygons();
    } else {
      st.sweep = msg.result.sweep;
      renderSweep();
    }
    $('wear-status').textContent = `Done in ${fmt(secs, 1)} s.`;
    st.lastSeconds = secs;
  }

  function start(job, payload) {
    const id = ++st.job;
    st.running = job;
    st.started = performance.now();
    busy(true, 'Starting…');
    const w = worker();
    w.onmessage = (ev) => {
      const m = ev.data;
      if (m.id !== id) return;
      if (m.kind === 'progress') {
        $('wear-progress').value = m.fraction;
        const elapsed = (performance.now() - st.started) / 1000;
        const left = m.fraction > 0.02 ? elapsed * (1 - m.fraction) / m.fraction : NaN;
        $('wear-status').textContent = `${m.what} · ${fmt(100 * m.fraction, 0)} % · `
          + (Number.isFinite(left) ? `about ${fmt(left, 0)} s left` : 'estimating the time left…');
      } else {
        finish(m);
      }
    };
    w.postMessage({ id, job, payload });
  }

  function table() {
    const t = window.wheelPolygon.wheelset?.table;
    if (!t) throw new InputProblem(null, 'The wheelset model is not ready.');
    return t;
  }

  function runPolygons() {
    clearErrors();
    try {
      const wear = readWear();
      const speeds = readSpeeds();
      const simulation = structuredClone(wear.simulation);
      simulation.start = 'steady_unbalance';
      simulation.duration_s = 0.5;
      simulation.rail_roughness_db = simulation.rail_roughness_db ?? 0;
      // Check every speed here, so a bad one is reported before any long run.
      for (const v of speeds) {
        if (!Number.isFinite(v) || v < 1 || v > 500) throw new InputProblem('speed_kmh', `each speed must be between 1 and 500 km/h, got ${v}`);
      }
      start('polygons', { table: table(), wear, simulation, speeds });
    } catch (err) {
      showError(err);
    }
  }

  function runSweep() {
    clearErrors();
    try {
      const wear = readWear();
      const speeds = wp.sweepSpeeds(num('wear_sweep_from_kmh') ?? NaN, num('wear_sweep_to_kmh') ?? NaN, num('wear_sweep_step_kmh') ?? NaN);
      // v_N on the heat map at the model's own constant frequency (standstill).
      const model = new wp.Wheelset(table());
      try { st.sweepF1 = model.constantFrequencyHz(); } finally { model.free(); }
      start('sweep', { table: table(), wear, speeds });
    } catch (err) {
      showError(err);
    }
  }

  function cancel() {
    if (!st.running) return;
    st.worker?.terminate();
    st.worker = null;
    st.running = null;
    busy(false);
    $('wear-status').textContent = (st.reports || st.sweep) ? 'Cancelled: the last results are still shown.' : 'Cancelled.';
  }

  function constantPeak(run) {
    return run.peaks.find((p) => p.kind === 'constant_frequency') ?? null;
  }

  function renderPolygons() {
    const reports = st.reports;
    const first = reports[0];
    $('wear-law').textContent = `${first.mode === 'paper' ? 'Paper mode' : `Feedback mode (${first.engine === 'frequency' ? 'frequency domain' : 'time domain'})`}: ${first.law}. `
      + `Distance ${sci(first.distance_km)} km, ${first.revolutions_simulated} revolutions simulated per speed, time step ${first.time_step_s} s, `
      + `${first.coordinates} modal coordinates. Dominant order among orders ${defaults.paper.dominant_min_order}–${first.orders.length}.`;
    // One exaggeration for all wheels, so their shapes compare.
    const peak = Math.max(...reports.map((r) => Math.max(...r.profile_um.map(Math.abs))));
    const k = peak > 0 ? 0.15 * first.diameter_mm * 500 / peak : 1;
    const box = $('wear-polars');
    box.replaceChildren();
    reports.forEach((r, i) => {
      const fig = document.createElement('figure');
      const chart = document.createElement('div');
      chart.className = 'chart';
      chart.setAttribute('role', 'img');
      const run = st.runs[i];
      const p = constantPeak(run);
      const ratio = p ? p.frequency_hz / run.rotation_frequency_hz : NaN;
      chart.setAttribute('aria-label', `Predicted wheel at ${r.speed_kmh} km/h`);
      const out = wp.wearPolarSvg(Float64Array.from(r.profile_um), r.diameter_mm, k, `${r.speed_kmh} km/h`, 360);
      svgInto(chart, out.svg);
      const cap = document.createElement('figcaption');
      cap.textContent = `v = ${r.speed_kmh} km/h · f1/f2 = ${Number.isFinite(ratio) ? fmt(ratio, 2) : '—'} · `
        + `N = ${r.dominant_order} · ${sci(r.dominant_amplitude_um)} µm · wear × ${out.exaggeration_text}`;
      fig.append(chart, cap);
      fig.tabIndex = 0;
      fig.addEventListener('click', () => { st.selected = i; renderOrders(); });
      box.append(fig);
    });
    renderOrders();
    const spectra = $('wear-spectra');
    svgInto(spectra, wp.displacementSpectraSvg(st.runs.map((r) => r.spectrum), 1000, widthOf(spectra, 330, 900), 420));
    const body = $('wear-table').tBodies[0];
    body.replaceChildren();
    reports.forEach((r, i) => {
      const run = st.runs[i];
      const p = constantPeak(run);
      const dom = r.orders.find((o) => o.order === r.dominant_order);
      const tr = body.insertRow();
      const cells = [fmt(r.speed_kmh, 1), fmt(r.rotation_frequency_hz, 2), p ? fmt(p.frequency_hz / run.rotation_frequency_hz, 2) : '—',
        String(r.dominant_order), sci(r.dominant_amplitude_um), dom ? fmt(dom.level_db, 1) : '—', sci(r.wheels[0].mean_wear_um),
        p ? fmt(p.frequency_hz, 1) : '—'];
      for (const c of cells) { const td = tr.insertCell(); td.textContent = c; td.className = 'num'; }
      const notes = tr.insertCell();
      notes.className = 'notes';
      const growth = r.growth.length > 2
        ? `Dominant order per ${sci(r.growth[1].distance_km)} km step: ${r.growth.map((g) => `${g.dominant_order}: ${sci(g.dominant_amplitude_um)}`).join(' → ')} µm.` : '';
      notes.textContent = [growth, ...r.notes.slice(1), run.contact_losses ? `${run.contact_losses} steps without contact` : ''].filter(Boolean).join(' ');
    });
    $('wear-export-profiles').disabled = false;
    $('wear-export-history').disabled = !st.runs[0].csv;
    window.wheelPolygon.wearReady = true;
  }

  function renderOrders() {
    const r = st.reports?.[st.selected];
    if (!r) return;
    const el = $('wear-orders');
    svgInto(el, wp.wearOrdersSvg(r.orders, r.dominant_order, `Order spectrum at ${r.speed_kmh} km/h (left wheel)`, widthOf(el, 330, 900), 420));
  }

  function renderSweep() {
    const el = $('wear-map');
    const w = widthOf(el);
    svgInto(el, wp.wearSweepSvg(st.sweep, st.sweepF1, defaults.paper.dominant_min_order, w, Math.round(w * 0.55)));
    const s = st.sweep;
    let best = 0;
    s.dominant_amplitude_um.forEach((a, i) => { if (a > s.dominant_amplitude_um[best]) best = i; });
    $('wear-map-note').textContent = `${s.mode === 'paper' ? 'Paper mode' : 'Feedback mode'}, ${s.speeds_kmh.length} speeds, `
      + `distance ${sci(s.distance_km)} km. White circles: v_N = π D f1 / N at the model's f1 = ${fmt(st.sweepF1, 1)} Hz; the white line is f1/f2. `
      + `Strongest: order ${s.dominant_order[best]} at ${fmt(s.speeds_kmh[best], 1)} km/h (${sci(s.dominant_amplitude_um[best])} µm). `
      + s.notes.slice(0, 3).join(' ');
    $('wear-export-sweep').disabled = false;
    $('wear-export-svg').disabled = false;
    window.wheelPolygon.wearSweepReady = true;
  }

  function exporting(fn) {
    return () => {
      try { fn(); } catch (err) { showError(err); }
    };
  }

  $('wear_mode').addEventListener('change', () => fill($('wear_mode').value));
  $('wear-run').addEventListener('click', runPolygons);
  $('wear-sweep-run').addEventListener('click', runSweep);
  $('wear-cancel').addEventListener('click', cancel);
  $('wear-export-profiles').addEventListener('click', exporting(() => calc.download('predicted-profiles.csv', wp.wearProfilesCsv(st.reports), 'text/csv')));
  $('wear-export-sweep').addEventListener('click', exporting(() => calc.download('wear-sweep.csv', wp.wearSweepCsv(st.sweep), 'text/csv')));
  $('wear-export-history').addEventListener('click', exporting(() => calc.download(`time-histories-${st.reports[0].speed_kmh}kmh.csv`, st.runs[0].csv, 'text/csv')));
  $('wear-export-svg').addEventListener('click', exporting(() => calc.download('wear-heat-map.svg', wp.wearSweepSvg(st.sweep, st.sweepF1, defaults.paper.dominant_min_order, 1200, 660), 'image/svg+xml')));
  fill('paper');
  return { runPolygons, runSweep, cancel };
}
