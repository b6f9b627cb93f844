// The predicted-polygons panel: wires the wear form to the wear worker and its
// results to the charts. The fields' labels, units, defaults and ranges come from
// the module (wearFields), which also reads and checks the form; no physics,
// units or limits here.
import { renderFields, readFields, clearFieldErrors, showFieldErrors, errorList } from './fields.js';
import { inputsOf, tableCopy, chartCopy } from './report.js';
import { $, fmt, svgInto, widthOf } from './lib/dom.js';
import { WorkerJobs } from './lib/job.js';

const sci = (x) => (Math.abs(x) >= 0.01 && Math.abs(x) < 1e4 ? Number(x).toPrecision(3) : Number(x).toExponential(2));

class InputProblem extends Error {
  constructor(field, message) { super(message); this.errors = [{ field, message }]; }
}

export function initWear(wp, calc) {
  const fields = { paper: wp.wearFields('paper'), feedback: wp.wearFields('feedback') };
  const keys = fields.paper.map((f) => f.key);
  const st = { polygons: null, sweep: null, sweepF1: null, selected: 0, lastError: null };
  const jobs = new WorkerJobs(new URL('./wear-worker.js', import.meta.url), 'wear',
    { run: ['wear-run', 'wear-sweep-run'], cancel: 'wear-cancel', progress: 'wear-progress', progressText: 'wear-progress-text', status: 'wear-status' },
    { timeLeft: true });
  window.wheelPolygon.wear = st;

  renderFields(fields.paper);

  // Every field on the first load; on a mode change, the fields whose default differs.
  function fill(mode, all = false) {
    fields[mode].forEach((f, i) => {
      if (all || f.default !== fields[mode === 'paper' ? 'feedback' : 'paper'][i].default) $(f.key).value = f.default;
    });
    $('wear_engine').disabled = mode !== 'feedback';
    $('wear_step_km').disabled = mode !== 'feedback';
    $('wear_speed_spread_kmh').disabled = mode !== 'feedback';
  }

  const readForm = () => readFields(keys);

  function diameter() {
    const { report } = calc();
    if (!report) throw new InputProblem(null, 'Correct the calculator inputs above first: the runs use its wheel diameter.');
    return report.input.diameter_mm;
  }

  function clearErrors() {
    $('wear-err').textContent = '';
    clearFieldErrors(keys);
  }

  function showError(err) {
    const rest = showFieldErrors(err, keys);
    if (rest.length) $('wear-err').textContent = `${$('wear-err').textContent} ${rest.join(' ')}`.trim();
    st.lastError = errorList(err).map((e) => e.message).join(' ');
    $('wear-status').textContent = (st.polygons || st.sweep) ? 'Not run: the last results are still shown.' : 'Not run.';
  }

  async function start(job, payload) {
    try {
      const { result, seconds } = await jobs.start(job, payload);
      if (job === 'polygons') {
        st.polygons = result.polygons;
        st.selected = 0;
        renderPolygons();
      } else {
        st.sweep = result.sweep;
        st.sweepF1 = result.f1_hz;
        renderSweep();
      }
      $('wear-status').textContent = `Done in ${fmt(seconds, 1)} s.`;
      st.lastSeconds = seconds;
    } catch (err) {
      if (err?.kind === 'cancelled') {
        $('wear-status').textContent = (st.polygons || st.sweep) ? 'Cancelled: the last results are still shown.' : 'Cancelled.';
      } else {
        showError(err);
      }
    }
  }

  function table() {
    const t = window.wheelPolygon.wheelset?.table;
    if (!t) throw new InputProblem(null, 'The wheelset model is not ready.');
    return t;
  }

  // The form is checked here first, so a bad field is marked before any long run.
  function runPolygons() {
    clearErrors();
    try {
      const form = readForm();
      const diameter_mm = diameter();
      wp.checkWearForm(form, diameter_mm, false);
      start('polygons', { table: table(), form, diameter_mm });
    } catch (err) {
      showError(err);
    }
  }

  function runSweep() {
    clearErrors();
    try {
      const form = readForm();
      const diameter_mm = diameter();
      wp.checkWearForm(form, diameter_mm, true);
      start('sweep', { table: table(), form, diameter_mm });
    } catch (err) {
      showError(err);
    }
  }

  function cancel() {
    jobs.cancel();
  }

  function renderPolygons() {
    const { reports, runs, rows, exaggeration, summary } = st.polygons;
    $('wear-law').textContent = summary;
    const box = $('wear-polars');
    box.replaceChildren();
    reports.forEach((r, i) => {
      const fig = document.createElement('figure');
      const chart = document.createElement('div');
      chart.className = 'chart';
      chart.setAttribute('role', 'img');
      chart.setAttribute('aria-label', `Predicted wheel at ${r.speed_kmh} km/h`);
      const out = wp.wearPolarSvg(Float64Array.from(r.profile_um), r.diameter_mm, exaggeration, `${r.speed_kmh} km/h`, 360);
      svgInto(chart, out.svg);
      const cap = document.createElement('figcaption');
      cap.textContent = rows[i].caption;
      fig.append(chart, cap);
      fig.tabIndex = 0;
      fig.setAttribute('role', 'button');
      fig.setAttribute('aria-label', `Show the order spectrum at ${r.speed_kmh} km/h`);
      fig.addEventListener('click', () => { st.selected = i; renderOrders(); });
      fig.addEventListener('keydown', (ev) => {
        if (ev.key === 'Enter' || ev.key === ' ') { ev.preventDefault(); st.selected = i; renderOrders(); }
      });
      box.append(fig);
    });
    renderOrders();
    const spectra = $('wear-spectra');
    svgInto(spectra, wp.displacementSpectraSvg(runs.map((r) => r.spectrum), 1000, widthOf(spectra, 330, 900), 420));
    const body = $('wear-table').tBodies[0];
    body.replaceChildren();
    for (const row of rows) {
      const tr = body.insertRow();
      const cells = [fmt(row.speed_kmh, 1), fmt(row.rotation_frequency_hz, 2), row.frequency_ratio == null ? '—' : fmt(row.frequency_ratio, 2),
        String(row.dominant_order), sci(row.dominant_amplitude_um), row.dominant_level_db == null ? '—' : fmt(row.dominant_level_db, 1),
        sci(row.mean_wear_um), row.constant_frequency_hz == null ? '—' : fmt(row.constant_frequency_hz, 1)];
      for (const c of cells) { const td = tr.insertCell(); td.textContent = c; td.className = 'num'; }
      const notes = tr.insertCell();
      notes.className = 'notes';
      notes.textContent = row.notes;
    }
    $('wear-export-profiles').disabled = false;
    $('wear-print').disabled = false;
    $('wear-export-history').disabled = !runs[0].csv;
    window.wheelPolygon.wearReady = true;
  }

  function renderOrders() {
    const r = st.polygons?.reports[st.selected];
    if (!r) return;
    const el = $('wear-orders');
    svgInto(el, wp.wearOrdersSvg(r.orders, r.dominant_order, `Order spectrum at ${r.speed_kmh} km/h (left wheel)`, widthOf(el, 330, 900), 420));
  }

  function renderSweep() {
    const el = $('wear-map');
    const w = widthOf(el);
    svgInto(el, wp.wearSweepSvg(st.sweep, st.sweepF1, st.sweep.dominant_min_order, w, Math.round(w * 0.55)));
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
  $('wear-export-profiles').addEventListener('click', exporting(() => calc.download('predicted-profiles.csv', wp.wearProfilesCsv(st.polygons.reports), 'text/csv')));
  $('wear-export-sweep').addEventListener('click', exporting(() => calc.download('wear-sweep.csv', wp.wearSweepCsv(st.sweep), 'text/csv')));
  $('wear-export-history').addEventListener('click', exporting(() => calc.download(`time-histories-${st.polygons.reports[0].speed_kmh}kmh.csv`, st.polygons.runs[0].csv, 'text/csv')));
  $('wear-export-svg').addEventListener('click', exporting(() => calc.download('wear-heat-map.svg', wp.wearSweepSvg(st.sweep, st.sweepF1, st.sweep.dominant_min_order, 1200, 660), 'image/svg+xml')));
  fill('paper', true);
  // Drawn again at the panel's width (after it was opened).
  function redraw() {
    if (st.polygons) renderPolygons();
    if (st.sweep) renderSweep();
  }

  // The print report's parts: the summary, the predicted wheels, the table, the inputs.
  function report() {
    const mode = $('wear_mode').value;
    return {
      title: 'predicted polygons',
      verdicts: [st.polygons ? $('wear-law').textContent : 'Not run yet: press "Predict polygons".'],
      charts: [...$('wear-polars').querySelectorAll('.chart')].slice(0, 4).map(chartCopy).concat([chartCopy($('wear-orders'))]),
      tables: [{ title: 'Predicted polygons per speed', table: tableCopy($('wear-table'), 10) }],
      inputs: [['Wheel diameter (the calculator\'s)', calc().report ? `${calc().report.input.diameter_mm} mm` : '—'], ...inputsOf(fields[mode])],
    };
  }

  return { runPolygons, runSweep, cancel, redraw, report };
}
