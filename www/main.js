// Wires the page to the wasm module: inputs -> calls -> DOM. No physics here.
import init, * as wp from './pkg/wheel_polygon.js';
import { initWheelset } from './wheelset.js';
import { initTrack } from './track.js';
import { initMeasured, initFleet } from './measured.js';
import { initWear } from './wear.js';
import { initTurning } from './turning.js';
import { renderFields, readFields, clearFieldErrors, showFieldErrors } from './fields.js';
import { initPanels } from './panels.js';
import { initReports, inputsOf, tableCopy, chartCopy } from './report.js';
import { initOffline } from './offline.js';
import { watchScrollers } from './scrollers.js';
import { $, fmt, cell } from './lib/dom.js';

// The calculator's fields (key, label, unit, default, range) come from the module.
let FIELDS = [];
let CATALOGUE = [];
const SAMPLE_RECORDS = 'diameter_mm,speed_kmh,order\n915,300,20\n875,300,19\n830,300,18\n';

const params = new URLSearchParams(location.search);
const embed = params.get('embed') === '1';

// Exposed for the page test and the benchmark script.
const state = { ready: false, lastUpdateMs: NaN, lastChartMs: NaN, updates: 0, chartDrawn: -1, report: null, estimate: null, wasm: wp };
window.wheelPolygon = state;

const readForm = () => readFields(FIELDS);

const clearErrors = clearFieldErrors;

// Each error under its field; one that names no field goes under `fallbackId`.
function showErrors(err, fallbackId) {
  const rest = showFieldErrors(err, [...FIELDS, 'records']);
  if (rest.length) showFieldErrors({ errors: rest.map((message) => ({ field: fallbackId, message })) }, [fallbackId]);
}

// A band of speeds as the verdict lists it: whole km/h rounded outward, as the module says them.
const bandText = (b) => `${Math.floor(b.from_kmh)}–${Math.ceil(b.to_kmh)} km/h (${b.order} lobes, ${b.side === 'contains' ? 'holds the cruise speed' : `${fmt(b.margin_kmh, 1)} km/h ${b.side}`})`;

function renderVerdicts(report) {
  const box = $('verdicts');
  box.replaceChildren();
  for (const v of report.verdicts) {
    const a = v.action;
    const card = document.createElement('article');
    card.className = `verdict ${v.status}`;
    // The lead: what to do, in one sentence from the module; the numbers under it, smaller.
    const lead = document.createElement('p');
    lead.className = 'verdict-lead';
    lead.textContent = report.verdicts.length > 1 ? `f1 = ${v.frequency_hz} Hz: ${a.sentence}` : a.sentence;
    const head = document.createElement('p');
    head.className = 'verdict-text';
    head.textContent = v.text;
    const dl = document.createElement('dl');
    const next = a.next_band;
    const items = [
      ['Speeds to avoid', a.avoid_speeds_kmh.map(bandText).join('; ')],
      ['Next band', next == null
        ? 'none before the limit diameter'
        : `${next.order} lobes from ${fmt(next.enters_at_diameter_mm, 1)} mm: ${fmt(next.diameter_wear_mm, 1)} mm of wear`
          + (a.distance_to_next_band_km == null ? '' : `, about ${(Math.round(a.distance_to_next_band_km / 1000) * 1000).toLocaleString('en')} km`)],
      ['Life in bands', `${fmt(100 * a.life.in_band_fraction, 0)}% of ${fmt(a.life.new_mm, 0)} → ${fmt(a.life.limit_mm, 0)} mm at ${fmt(a.life.speed_kmh, 0)} km/h`],
      ['f1', `${v.frequency_hz} Hz ± ${a.tolerance_hz} Hz`],
      ['Rotation f2', `${fmt(v.rotation_frequency_hz, 2)} Hz (ω ${fmt(v.angular_velocity_rad_s, 1)} rad/s)`],
      ['Order m = f1/f2', `${fmt(v.order, 2)} (N = ${v.nearest_order}, detuning ${fmt(v.detuning_orders, 2)})`],
      [`${v.nearest_order} × f2`, `${fmt(v.passing_frequency_hz, 1)} Hz`],
      [`Critical speed for N = ${v.nearest_order}`, `${fmt(v.nearest_critical_speed_kmh, 1)} km/h`],
      ['Next critical diameter (band centre)', v.next_critical_diameter_mm == null
        ? 'none before the limit diameter'
        : `${fmt(v.next_critical_diameter_mm, 1)} mm (order ${v.next_critical_order})`],
    ];
    if (a.in_band) {
      items.splice(1, 0, ['In band', `${a.in_band.order} lobes until ${fmt(a.in_band.leaves_at_diameter_mm, 1)} mm: ${fmt(a.in_band.diameter_wear_mm, 1)} mm of wear`]);
    }
    for (const [k, val] of items) {
      const pair = document.createElement('div');
      const dt = document.createElement('dt'); dt.textContent = k;
      const dd = document.createElement('dd'); dd.textContent = val;
      pair.append(dt, dd);
      dl.append(pair);
    }
    card.append(lead, head, dl);
    box.append(card);
  }
  // Only the lead is announced, and only when it changes.
  const said = [...box.querySelectorAll('.verdict-lead')].map((p) => p.textContent).join(' ');
  if ($('verdict-live').textContent !== said) $('verdict-live').textContent = said;
}

function renderTables(report) {
  const { diameter_mm, speed_kmh } = report.input;
  $('cs-diameter').textContent = fmt(diameter_mm, 1);
  $('cd-speed').textContent = fmt(speed_kmh, 1);
  const sb = $('speeds-table').tBodies[0];
  sb.replaceChildren();
  // The nearest bands each f1's action names (app::decisions): held, or just above or below.
  const nearest = new Set(report.verdicts.flatMap((v) => v.action.avoid_speeds_kmh.map((b) => `${v.frequency_hz}/${b.order}`)));
  const nextBands = new Set(report.verdicts.filter((v) => v.action.next_band).map((v) => `${v.frequency_hz}/${v.action.next_band.order}`));
  for (const r of report.critical_speeds) {
    const row = sb.insertRow();
    if (speed_kmh >= r.band_kmh[0] && speed_kmh <= r.band_kmh[1]) row.className = 'hit';
    else if (nearest.has(`${r.frequency_hz}/${r.order}`)) row.className = 'near-band';
    cell(row, r.frequency_hz); cell(row, r.order, 'num'); cell(row, fmt(r.speed_kmh, 1), 'num');
    cell(row, `${fmt(r.band_kmh[0], 1)} – ${fmt(r.band_kmh[1], 1)}`, 'num');
  }
  const db = $('diameters-table').tBodies[0];
  db.replaceChildren();
  for (const r of report.critical_diameters) {
    const row = db.insertRow();
    if (diameter_mm >= r.band_mm[0] && diameter_mm <= r.band_mm[1]) row.className = 'hit';
    else if (nextBands.has(`${r.frequency_hz}/${r.order}`)) row.className = 'near-band';
    cell(row, r.frequency_hz); cell(row, r.order, 'num'); cell(row, fmt(r.diameter_mm, 1), 'num');
    cell(row, `${fmt(r.band_mm[0], 1)} – ${fmt(r.band_mm[1], 1)}`, 'num');
  }
  $('diameters-empty').hidden = report.critical_diameters.length > 0;
  const typed = report.input.order_min != null || report.input.order_max != null;
  $('cs-orders').textContent = report.orders.length
    ? `Orders ${report.orders.map((o) => `${o.order_min}–${o.order_max} at ${o.frequency_hz} Hz`).join(', ')}`
      + (typed ? ' (as typed).' : ' (each f1\'s orders whose band reaches the map).')
    : 'No order of any f1 reaches the map.';
}

function renderChart(svgText) {
  // The SVG is the module's own output (numbers and fixed labels), never user text.
  const frag = document.createRange().createContextualFragment(svgText);
  const svg = frag.firstElementChild;
  svg.removeAttribute('height');
  svg.setAttribute('width', '100%');
  $('chart').replaceChildren(svg);
}

// The danger map's size for its box, from the module (always one the chart accepts).
// A phone's box is narrow: the map is drawn taller there (0.9 of its width, not 0.6), so
// its bands and labels keep room.
function chartSize() {
  const w = $('chart').clientWidth || 800;
  return wp.chartBox(w, w < 560 ? 0.9 : 0.6);
}

// A chart that cannot be drawn says so in its own box; it never blocks the answer
// or blames a field.
function chartFailed(box, what, err) {
  const p = Object.assign(document.createElement('p'), { className: 'chart-error', role: 'status' });
  p.textContent = `${what} could not be drawn: ${err?.message ?? err}`;
  box.replaceChildren(p);
}

function writeUrl(report) {
  let q = report.query;
  const rec = $('records').value;
  if (rec.trim() && rec !== SAMPLE_RECORDS) q += `&records=${encodeURIComponent(rec)}`;
  const open = panels?.query();
  if (open) q += `&${open}`;
  const plan = turning?.query();
  if (plan) q += `&${plan}`;
  if (embed) q += '&embed=1';
  history.replaceState(null, '', `${location.pathname}?${q}`);
}

// The URL follows the view a moment after the last change: browsers throttle
// history updates, and the update itself stays fast while typing.
let urlTimer;
function scheduleUrl(report) {
  clearTimeout(urlTimer);
  urlTimer = setTimeout(() => writeUrl(report), 150);
}

// The danger map is drawn in the next animation frame, after the verdicts and
// tables are on screen, so one input never costs one long task for both.
let chartFrame = 0;
function scheduleChart(calculator) {
  cancelAnimationFrame(chartFrame);
  const n = state.updates;
  chartFrame = requestAnimationFrame(() => {
    const t0 = performance.now();
    try {
      const [w, h] = chartSize();
      // state.chartOverride: the page test's way to make the chart fail.
      renderChart(state.chartOverride ? state.chartOverride() : calculator.dangerMapSvg(w, h));
    } catch (err) {
      chartFailed($('chart'), 'The danger map', err);
    }
    state.lastChartMs = performance.now() - t0;
    state.chartDrawn = n;
  });
}

function update() {
  const t0 = performance.now();
  const form = readForm();
  clearErrors(FIELDS);
  let calculator;
  let report;
  try {
    // The form is read and checked once; the chart, the tables' CSV, the planner and
    // the measured wheel take this handle.
    calculator = new wp.Calculator(form);
    report = calculator.report();
  } catch (err) {
    state.calculator = null;
    showErrors(err, 'diameter_mm');
    $('stale').hidden = state.report == null;
    state.lastUpdateMs = performance.now() - t0;
    return;
  }
  renderVerdicts(report);
  renderTables(report);
  scheduleUrl(report);
  $('stale').hidden = true;
  state.report = report;
  state.calculator = calculator;
  state.updates += 1;
  scheduleChart(calculator);
  state.lastUpdateMs = performance.now() - t0;
  if (panels?.isOpen('wheelset')) wheelset?.schedule();
  turning?.update();
  // The fleet is ranked at the calculator's first f1: a new f1 re-ranks it.
  const f1 = report.input.frequencies_hz[0];
  if (fleet && f1 !== state.rankedF1) { state.rankedF1 = f1; fleet.refresh(); }
}

let wheelset = null;
let measured = null;
let fleet = null;
let wear = null;
let turning = null;
let panels = null;

function estimate() {
  clearErrors(['records']);
  const out = $('estimate-result');
  let e;
  try {
    e = wp.estimateFrequencyCsv($('records').value);
  } catch (err) {
    showErrors(err, 'records');
    return;
  }
  state.estimate = e;
  const table = document.createElement('table');
  table.createTHead().insertRow().append(...['Diameter (mm)', 'Speed (km/h)', 'Order N', 'f1 = N v/(πD) (Hz)']
    .map((t) => { const th = document.createElement('th'); th.scope = 'col'; th.textContent = t; return th; }));
  const body = table.createTBody();
  for (const r of e.records) {
    const row = body.insertRow();
    cell(row, r.diameter_mm, 'num'); cell(row, r.speed_kmh, 'num'); cell(row, r.order, 'num');
    cell(row, fmt(r.frequency_hz, 1), 'num');
  }
  const summary = document.createElement('p');
  summary.className = 'estimate';
  summary.textContent = e.std_hz == null
    ? `Estimated f1 = ${fmt(e.frequency_hz, 1)} Hz from one record (no spread: a standard deviation needs at least two).`
    : `Estimated f1 = ${fmt(e.frequency_hz, 1)} Hz, standard deviation ${fmt(e.std_hz, 1)} Hz `
      + `(${e.records.length} records; sample standard deviation, n − 1).`;
  out.replaceChildren(summary, table);
  $('use-estimate').disabled = false;
  $('use-estimate').textContent = `Use ${fmt(e.frequency_hz, 1)} Hz as f1`;
  if (state.report) writeUrl(state.report);
}

function download(name, text, type) {
  const url = URL.createObjectURL(new Blob([text], { type }));
  const a = document.createElement('a');
  a.href = url; a.download = name;
  document.body.append(a); a.click(); a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
}

// The handle for the form as it is now: the last update's, or (when the form has an
// error) a new one, which throws that error for the caller to show.
const currentCalculator = () => state.calculator ?? new wp.Calculator(readForm());

function exportCsv(which) {
  try {
    const t = currentCalculator().tablesCsv();
    if (which === 'speeds') download('critical-speeds.csv', t.critical_speeds_csv, 'text/csv');
    else download('critical-diameters.csv', t.critical_diameters_csv, 'text/csv');
  } catch (err) {
    showErrors(err, 'diameter_mm');
  }
}

function exportSvg() {
  try {
    download('danger-map.svg', currentCalculator().dangerMapSvg(1000, 600), 'image/svg+xml');
  } catch (err) {
    showErrors(err, 'diameter_mm');
  }
}

// The link to this view. Inside a frame (an embed) the clipboard API needs a permission
// the embedding page may not give, so the link is copied from a selected text field.
async function copyLink() {
  if (state.report) writeUrl(state.report);
  const link = location.href;
  const status = $('link-status');
  if (window.top === window && navigator.clipboard?.writeText) {
    try {
      await navigator.clipboard.writeText(link);
      status.textContent = 'Link copied.';
      return;
    } catch { /* fall back to the text field */ }
  }
  const box = Object.assign(document.createElement('input'), { value: link, readOnly: true, className: 'link-box' });
  box.setAttribute('aria-label', 'Link to this view');
  status.replaceChildren(box);
  box.focus();
  box.select();
  let copied = false;
  try { copied = document.execCommand('copy'); } catch { copied = false; }
  status.append(copied ? ' Link copied.' : ' Press Ctrl+C (or long-press, Copy) to copy this link.');
}

// Embedded in a frame: tell the embedding page the height the content needs, so its
// frame can fit it (docs/embedding.md has the listener).
function reportHeight() {
  if (window.parent === window) return;
  let last = 0;
  const send = () => {
    const height = Math.ceil(document.documentElement.getBoundingClientRect().height);
    if (height === last) return;
    last = height;
    window.parent.postMessage({ type: 'wheel-polygon:height', height, href: location.href }, '*');
  };
  new ResizeObserver(send).observe(document.documentElement);
  send();
}

// A print report's parts for each job (report.js lays them out on one A4 page).
function calculatorReport() {
  return {
    title: 'critical speeds and diameters',
    verdicts: state.report?.verdicts.flatMap((v) => [v.action.sentence, v.text]) ?? ['No valid result: correct the marked inputs.'],
    charts: [chartCopy($('chart'))],
    tables: [
      { title: $('speeds-table').closest('section').querySelector('h2').textContent, table: tableCopy($('speeds-table'), 9) },
      { title: $('diameters-table').closest('section').querySelector('h2').textContent, table: tableCopy($('diameters-table'), 9) },
    ],
    inputs: inputsOf(CATALOGUE),
  };
}

function fillForm() {
  for (const f of CATALOGUE) $(f.key).value = params.get(f.key) ?? f.default;
  $('records').value = params.get('records') ?? SAMPLE_RECORDS;
}

async function main() {
  if (embed) document.body.classList.add('embed');
  reportHeight();
  initOffline(state);
  watchScrollers();
  try {
    await init();
  } catch (err) {
    const box = $('load-error');
    box.hidden = false;
    box.textContent = `The calculator could not start (${err?.message ?? err}). Serve this folder over http(s); `
      + 'opening index.html from disk does not load WebAssembly.';
    return;
  }
  CATALOGUE = wp.calculatorFields();
  FIELDS = CATALOGUE.map((f) => f.key);
  $('version').textContent = wp.version();
  renderFields(CATALOGUE);
  fillForm();
  $('inputs').addEventListener('input', update);
  $('turning-form').addEventListener('input', () => { if (state.report) scheduleUrl(state.report); });
  $('inputs').addEventListener('submit', (ev) => ev.preventDefault());
  $('reset').addEventListener('click', () => {
    for (const f of CATALOGUE) $(f.key).value = f.default;
    update();
  });
  $('copy-link').addEventListener('click', copyLink);
  $('estimate').addEventListener('click', estimate);
  $('use-estimate').addEventListener('click', () => {
    if (!state.estimate) return;
    $('frequencies_hz').value = fmt(state.estimate.frequency_hz, 1);
    update();
  });
  $('export-speeds').addEventListener('click', () => exportCsv('speeds'));
  $('export-diameters').addEventListener('click', () => exportCsv('diameters'));
  $('export-svg').addEventListener('click', exportSvg);
  let resizeTimer;
  window.addEventListener('resize', () => { clearTimeout(resizeTimer); resizeTimer = setTimeout(update, 150); });
  panels = initPanels(params, {
    onShown: (name) => {
      // A panel drawn while closed had no width: draw it again now it shows.
      if (name === 'wheelset') wheelset?.refresh();
      else if (name === 'measured') measured?.refresh();
      else if (name === 'wear') wear?.redraw();
    },
    onChange: () => { if (state.report) writeUrl(state.report); },
  });
  const calc = () => ({ form: readForm(), report: state.report, get calculator() { return currentCalculator(); } });
  calc.download = download;
  calc.setFrequency = (hz) => { $('frequencies_hz').value = hz; update(); };
  calc.catalogue = () => CATALOGUE;
  try {
    turning = initTurning(wp, calc);
  } catch (err) {
    $('turning-err').textContent = `The re-profiling planner could not start: ${err?.message ?? err}`;
  }
  try {
    wheelset = initWheelset(wp, calc);
  } catch (err) {
    $('model-err').textContent = `The wheelset panel could not start: ${err?.message ?? err}`;
  }
  let track;
  try {
    track = initTrack(wp, calc);
  } catch (err) {
    $('track-err').textContent = `The Track section could not start: ${err?.message ?? err}`;
  }
  update();
  try {
    measured = initMeasured(wp, calc);
    fleet = initFleet(wp, calc);
    state.rankedF1 = state.report?.input.frequencies_hz[0];
  } catch (err) {
    $('profile-err').textContent = `The measured-wheel panels could not start: ${err?.message ?? err}`;
  }
  try {
    wear = initWear(wp, calc);
  } catch (err) {
    $('wear-err').textContent = `The predicted-polygons panel could not start: ${err?.message ?? err}`;
  }
  if (params.has('records')) estimate();
  initReports({
    calculator: calculatorReport,
    wheelset: () => wheelset.report(),
    track: () => track.report(),
    wear: () => wear.report(),
    measured: () => measured.report(),
    fleet: () => fleet.report(),
    turning: () => turning.report(),
  }, wp.version());
  state.ready = true;
}

main();
