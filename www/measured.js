// The measured-wheel and fleet panels: files read in the browser, wired to the
// wasm calls; results to the DOM. The form's labels, defaults and ranges come from
// the module (measuredFields), which also reads and checks what is typed. No physics here.
import { renderFields, readFields, clearFieldErrors, showFieldErrors, errorList } from './fields.js';
import { inputsOf, tableCopy, chartCopy } from './report.js';
import { $, fmt, cell, svgInto } from './lib/dom.js';


const messages = (err) => errorList(err).map((e) => e.message);

// A file's problems as the module words them (at most five line errors, the count of
// the rest and the likely cause), one per line under a heading.
function showFileErrors(box, heading, list) {
  const ul = document.createElement('ul');
  ul.className = 'file-errors';
  for (const m of list) ul.append(Object.assign(document.createElement('li'), { textContent: m }));
  box.replaceChildren(heading, ul);
}

export function initMeasured(wp, calc) {
  const st = { text: null, name: null, result: null };
  window.wheelPolygon.measured = st;
  // The wheel's diameter starts at the calculator's.
  const catalogue = wp.measuredFields(calc().report?.input.diameter_mm);
  const keys = catalogue.map((f) => f.key);
  renderFields(catalogue);
  for (const f of catalogue) $(f.key).value = f.default;

  function run() {
    if (st.text == null) return;
    $('profile-err').textContent = '';
    clearFieldErrors(keys);
    // The charts' width for their box, from the module (360-1200 px; at most 1000 here).
    const w = Math.min(1000, wp.chartBox($('profile-bars').clientWidth || 700, 0.5)[0]);
    let r;
    try {
      r = calc().calculator.measuredWheel(st.text, readFields(keys), w);
    } catch (err) {
      // Each error under the field it names (the form's keys), the rest under the file.
      const fileErrors = showFieldErrors(err, keys);
      if (fileErrors.length) showFileErrors($('profile-err'), `${st.name}: not read.`, fileErrors);
      if (fileErrors.length) fileFailed(st.name);
      else $('profile-summary').textContent = 'Not updated: correct the marked field. The results below are from the last valid input.';
      return;
    }
    $('measured-panel').classList.remove('stale-result');
    st.result = r;
    const s = r.spectrum;
    const predicted = r.predicted.map((p) => `N = ${p.order} (m = ${fmt(p.exact_order, 2)} at ${p.frequency_hz} Hz, ${p.status})`).join('; ');
    $('profile-summary').textContent = `${st.name}: ${s.samples} samples, ${s.revolutions} revolution${s.revolutions === 1 ? '' : 's'}, `
      + `${s.tracks.length} track${s.tracks.length === 1 ? '' : 's'} (shown: ${s.tracks[0].track}); radial run-out ${fmt(s.runout_um, 1)} µm peak-to-peak. `
      + `Predicted by the calculator at ${fmt(r.diameter_mm, 1)} mm: ${predicted}. ${s.notes.join('. ')}.`;
    svgInto('profile-polar', r.polar_svg);
    svgInto('profile-bars', r.spectrum_svg);
    svgInto('profile-line', r.line_svg);
    const ob = $('orders-table').tBodies[0];
    ob.replaceChildren();
    for (const o of s.orders) {
      const tr = ob.insertRow();
      const pred = r.predicted.some((p) => p.order === o.order);
      if (pred) tr.className = 'hit';
      cell(tr, o.order, 'num'); cell(tr, o.wavelength_mm == null ? '' : fmt(o.wavelength_mm, 1), 'num');
      cell(tr, fmt(o.amplitude_um, 2), 'num'); cell(tr, fmt(o.level_db, 1), 'num'); cell(tr, pred ? 'predicted' : '');
    }
    const bb = $('bands-table').tBodies[0];
    bb.replaceChildren();
    for (const b of s.bands.filter((x) => x.centre_mm >= 1 && x.centre_mm <= 400)) {
      const tr = bb.insertRow();
      cell(tr, fmt(b.centre_mm, 1), 'num'); cell(tr, `${b.orders[0]}–${b.orders[1]}`, 'num'); cell(tr, fmt(b.level_db, 1), 'num');
    }
    const eb = $('exceed-table').tBodies[0];
    eb.replaceChildren();
    for (const e of r.exceedances) {
      const tr = eb.insertRow();
      cell(tr, e.order, 'num'); cell(tr, fmt(e.level_db, 1), 'num'); cell(tr, fmt(e.alarm_db, 1), 'num'); cell(tr, fmt(e.excess_db, 1), 'num');
    }
    $('exceed-none').hidden = r.exceedances.length > 0;
    for (const id of ['export-spectrum', 'export-polar', 'export-bars', 'print-report']) $(id).disabled = false;
    window.wheelPolygon.measuredReady = true;
  }

  // A file that cannot be read clears the last file's results: they would pass for this
  // file's. (A bad field only marks them as not updated.)
  function fileFailed(name) {
    st.result = null;
    for (const id of ['profile-polar', 'profile-bars', 'profile-line']) $(id).replaceChildren();
    for (const id of ['orders-table', 'bands-table', 'exceed-table']) $(id).tBodies[0].replaceChildren();
    $('exceed-none').hidden = true;
    for (const id of ['export-spectrum', 'export-polar', 'export-bars', 'print-report']) $(id).disabled = true;
    $('profile-summary').textContent = `${name} could not be read: the results of the previous file were cleared.`;
  }

  function report() {
    return {
      title: 'measured wheel out-of-roundness',
      verdicts: [$('profile-summary').textContent],
      charts: [chartCopy($('profile-polar')), chartCopy($('profile-bars'))],
      tables: [
        { title: 'Above your alarm levels', table: tableCopy($('exceed-table'), 8) },
        { title: 'Strongest orders', table: tableCopy($('orders-table'), 14, { largestIn: 3, what: 'highest levels' }) },
      ],
      inputs: [['Profile file', st.name ?? '—'], ...inputsOf(catalogue)],
    };
  }

  async function load(file) {
    if (!file) return;
    $('profile-err').textContent = '';
    try {
      wp.checkTableFileSize(file.size, 'profile');
    } catch (err) {
      $('profile-err').textContent = `${file.name}: ${err.message}`;
      st.name = file.name;
      fileFailed(file.name);
      return;
    }
    // The file's bytes: the module decodes them as the command line does (UTF-8 with or
    // without a byte-order mark, UTF-16, Windows-1252; docs/inputs.md).
    st.text = new Uint8Array(await file.arrayBuffer());
    st.name = file.name;
    run();
  }

  $('profile-file').addEventListener('change', async (ev) => { await load(ev.target.files?.[0]); ev.target.value = ''; });
  const zone = $('drop-zone');
  zone.addEventListener('dragover', (ev) => { ev.preventDefault(); zone.classList.add('over'); });
  zone.addEventListener('dragleave', () => zone.classList.remove('over'));
  zone.addEventListener('drop', (ev) => { ev.preventDefault(); zone.classList.remove('over'); load(ev.dataTransfer?.files?.[0]); });
  for (const id of ['profile_diameter_mm', 'profile_max_order', 'profile_alarms']) $(id).addEventListener('input', run);
  $('export-spectrum').addEventListener('click', () => calc.download('order-spectrum.csv', st.result.orders_csv, 'text/csv'));
  $('export-polar').addEventListener('click', () => calc.download('profile-polar.svg', st.result.polar_svg, 'image/svg+xml'));
  $('export-bars').addEventListener('click', () => calc.download('order-spectrum.svg', st.result.spectrum_svg, 'image/svg+xml'));
  return { refresh: run, report };
}

export function initFleet(wp, calc) {
  const st = { table: null, sort: 'risk', desc: true, lastMs: NaN };
  window.wheelPolygon.fleet = st;
  const MAX_ROWS = 200;

  function render() {
    if (!st.table) return;
    const t0 = performance.now();
    const view = st.table.view(st.sort, st.desc, $('fleet-filter').value, MAX_ROWS);
    const body = $('fleet-table').tBodies[0];
    const frag = document.createDocumentFragment();
    for (const w of view.rows) {
      const tr = document.createElement('tr');
      if (w.risk >= view.high_risk) tr.className = 'hit';
      for (const [v, cls] of [[w.wheel_id], [fmt(w.diameter_mm, 1), 'num'], [fmt(w.speed_kmh, 0), 'num'], [fmt(w.order, 2), 'num'],
        [fmt(w.detuning_orders, 2), 'num'], [w.next_critical_diameter_mm == null ? '—' : fmt(w.next_critical_diameter_mm, 1), 'num'],
        [w.margin_mm == null ? '—' : fmt(w.margin_mm, 1), 'num'], [fmt(w.risk, 1), 'num'], [w.status, `status-${w.status}`], [fmt(w.band_wear_mm, 1), 'num']]) {
        const td = document.createElement('td'); td.textContent = v; if (cls) td.className = cls; tr.append(td);
      }
      frag.append(tr);
    }
    body.replaceChildren(frag);
    for (const th of document.querySelectorAll('#fleet-table th[data-key]')) {
      if (th.dataset.key === st.sort) th.setAttribute('aria-sort', st.desc ? 'descending' : 'ascending');
      else th.removeAttribute('aria-sort');
    }
    st.renderMs = performance.now() - t0;
    $('fleet-status').textContent = `${view.matched} of ${view.total} wheels${view.matched > MAX_ROWS ? `, first ${MAX_ROWS} shown` : ''}`
      + ` at f1 = ${view.frequency_hz} Hz (status against ± ${view.tolerance_hz} Hz); ranked in ${fmt(st.lastMs, 0)} ms.`;
  }

  // The speed advice: the form's text to the module, its sentence, chart and rows back.
  const adviceFields = wp.fleetAdviceFields();
  const adviceKeys = adviceFields.map((f) => f.key);
  renderFields(adviceFields);
  for (const f of adviceFields) $(f.key).value = f.default;

  function clearAdvice(note) {
    st.advice = null;
    $('advice-text').textContent = note;
    $('advice-chart').replaceChildren();
    $('advice-export').disabled = true;
  }

  function advise() {
    $('advice-err').textContent = '';
    clearFieldErrors(adviceKeys);
    if (!st.table) return;
    try {
      st.advice = st.table.speedAdvice(readFields(adviceKeys));
    } catch (err) {
      const rest = showFieldErrors(err, adviceKeys);
      // A field's problem under it; the job's own (too many wheels × speeds) above the sentence.
      if (rest.length) $('advice-err').textContent = rest.join(' ');
      clearAdvice(rest.length ? 'No speed advice.' : 'No speed advice: correct the marked field.');
      return;
    }
    $('advice-text').textContent = st.advice.text;
    $('advice-export').disabled = false;
    try {
      svgInto('advice-chart', st.table.speedAdviceSvg($('advice-chart').clientWidth || 700));
    } catch (err) {
      // The chart's failure in its own box; the sentence and the CSV stand.
      const p = Object.assign(document.createElement('p'), { className: 'chart-error', role: 'status' });
      p.textContent = `The speed advice chart could not be drawn: ${err?.message ?? err}`;
      $('advice-chart').replaceChildren(p);
    }
  }

  function run() {
    $('fleet-err').textContent = '';
    // The calculator's first f1; without a valid calculator, the module's default.
    const f1 = calc().report?.input.frequencies_hz[0];
    const t0 = performance.now();
    let table;
    try {
      table = new wp.FleetTable($('fleet-text').value, f1, calc().report?.input.tolerance_hz);
    } catch (err) {
      // The old ranking would pass for this file's: it goes.
      showFileErrors($('fleet-err'), 'The fleet file was not read.', messages(err));
      st.table?.free();
      st.table = null;
      $('fleet-table').tBodies[0].replaceChildren();
      $('fleet-status').textContent = 'No ranking: correct the file above.';
      $('fleet-export').disabled = true;
      $('fleet-print').disabled = true;
      clearAdvice('No speed advice: correct the file above.');
      return;
    }
    st.table?.free();
    st.table = table;
    st.lastMs = performance.now() - t0;
    $('fleet-export').disabled = false;
    $('fleet-print').disabled = false;
    render();
    // The advice in the next frame: the ranked table shows first.
    requestAnimationFrame(advise);
  }

  $('fleet-run').addEventListener('click', run);
  $('fleet-filter').addEventListener('input', render);
  $('fleet-file').addEventListener('change', async (ev) => {
    const file = ev.target.files?.[0];
    ev.target.value = '';
    if (!file) return;
    try {
      wp.checkTableFileSize(file.size, 'fleet');
    } catch (err) {
      showFileErrors($('fleet-err'), `${file.name} was not read.`, messages(err));
      return;
    }
    try {
      // Decoded as the command line decodes it (UTF-16, Windows-1252 too), for the editable box.
      $('fleet-text').value = wp.decodeTableFile(new Uint8Array(await file.arrayBuffer()), 'fleet');
    } catch (err) {
      showFileErrors($('fleet-err'), `${file.name} was not read.`, messages(err));
      return;
    }
    run();
  });
  $('fleet-export').addEventListener('click', () => { if (st.table) calc.download('fleet.csv', st.table.csv(), 'text/csv'); });
  $('advice-form').addEventListener('submit', (ev) => { ev.preventDefault(); advise(); });
  $('advice-export').addEventListener('click', () => { if (st.table && st.advice) calc.download('speed-advice.csv', st.table.speedAdviceCsv(), 'text/csv'); });
  for (const th of document.querySelectorAll('#fleet-table th[data-key]')) {
    th.querySelector('button').addEventListener('click', () => {
      // First click: the most urgent end first (highest risk, least wear left, A to Z).
      st.desc = st.sort === th.dataset.key ? !st.desc : !['wheel_id', 'margin_mm'].includes(th.dataset.key);
      st.sort = th.dataset.key;
      render();
    });
  }
  function report() {
    const at = st.table ? $('fleet-status').textContent : 'No ranking.';
    return {
      title: 'fleet ranking',
      verdicts: [at, ...(st.advice ? [st.advice.text] : [])],
      charts: st.advice ? [chartCopy($('advice-chart'))] : [],
      tables: [{ title: 'Wheels by risk', table: tableCopy($('fleet-table'), 30) }],
      inputs: [['Wheels in the file', String(Math.max(0, $('fleet-text').value.trim().split(/\r?\n/).length - 1))],
        ['f1 (the calculator\'s first)', `${calc().report?.input.frequencies_hz[0] ?? '—'} Hz`],
        ['Tolerance', `${calc().report?.input.tolerance_hz ?? '—'} Hz`], ['Filter', $('fleet-filter').value || 'none'],
        ['Sorted by', `${st.sort} (${st.desc ? 'descending' : 'ascending'})`]],
    };
  }

  run();
  return { refresh: run, report };
}
