// The wheelset panel's Track section: the wheelsets on the paper's flexible track
// (section 5). Wires its form and the track file to the Worker's "coupled" job
// (track-worker.js) and the answer to the DOM: the coupled
// mode table, each mode's shape (drawn by the module in the Worker) and the paper's
// Table 3 beside the product's. The fields' labels, units, defaults and ranges come
// from the module (trackFields), which also reads and checks the form; no physics here.
import { renderFields, readFields, clearFieldErrors, showFieldErrors, errorList } from './fields.js';
import { inputsOf, tableCopy, chartCopy } from './report.js';
import { $, fmt, cell, drawOrSay, selectRow } from './lib/dom.js';
import { WorkerJobs } from './lib/job.js';

export function initTrack(wp, calc) {
  const fields = wp.trackFields();
  const keys = fields.map((f) => f.key);
  const defaultTrack = wp.defaultTrackJson();
  const st = {
    trackJson: defaultTrack, trackName: 'the paper\'s section 5 track (default)', started: 0,
    coupled: null, shapeSvgs: null, selected: null, table3: null, table3Key: null, lastMs: null, solveMs: null, ready: false,
  };
  window.wheelPolygon.track = st;
  const jobs = new WorkerJobs(new URL('./track-worker.js', import.meta.url), 'track',
    { run: ['track-run'], cancel: 'track-cancel', progress: 'track-progress', progressText: 'track-progress-text', status: 'track-status' });

  renderFields(fields);
  const spinUsed = () => { $('track_speed_rad_s').disabled = $('track_rotation').value !== 'spin'; };
  $('track_rotation').addEventListener('change', spinUsed);
  spinUsed();

  function showTrackName() {
    $('track-name').textContent = st.trackName;
    $('track-default').disabled = st.trackJson === defaultTrack;
  }
  showTrackName();

  function clearErrors() {
    $('track-err').textContent = '';
    clearFieldErrors(keys);
  }

  function showError(err) {
    const rest = showFieldErrors(err, keys);
    if (rest.length) $('track-err').textContent = `${$('track-err').textContent} ${rest.join(' ')}`.trim();
    $('track-status').textContent = st.coupled ? 'Not computed: the last results are still shown.' : 'Not computed.';
  }

  function calcInput() {
    const { report } = calc();
    return report ? { speed_kmh: report.input.speed_kmh, diameter_mm: report.input.diameter_mm } : { speed_kmh: undefined, diameter_mm: undefined };
  }

  // The form is checked here first (no solve), so a bad field is marked at once; the
  // solve and the drawing run in the Worker.
  function run() {
    clearErrors();
    const table = window.wheelPolygon.wheelset?.table;
    if (!table) { showError(new Error('The wheelset model is not ready.')); return; }
    try {
      const form = readFields(keys);
      const { speed_kmh, diameter_mm } = calcInput();
      wp.checkTrackForm(form, speed_kmh, diameter_mm);
      const key = `${JSON.stringify(table)}\n${st.trackJson}`;
      const payload = {
        table, track: st.trackJson, form, speed_kmh, diameter_mm,
        shape_width_px: Math.round($('coupled-shape').clientWidth || 600),
        table3: st.table3Key !== key,
      };
      st.started = performance.now();
      jobs.start('coupled', payload, 'Computing the coupled modes…').then(({ result }) => {
        if (result.table3) st.table3Key = key;
        finish(result);
      }, (e) => {
        if (e?.kind === 'cancelled') $('track-status').textContent = st.coupled ? 'Cancelled: the last results are still shown.' : 'Cancelled.';
        else showError(e);
      });
    } catch (err) {
      showError(err);
    }
  }

  function cancel() {
    jobs.cancel();
  }

  function finish(result) {
    const { coupled, table3 } = result;
    st.coupled = coupled.report;
    st.shapeSvgs = coupled.shapeSvgs;
    st.solveMs = coupled.solveMs;
    if (table3) st.table3 = table3;
    // The most coupled mode first, as the module chooses it.
    st.selected = st.coupled.most_coupled;
    st.lastMs = performance.now() - st.started;
    renderCoupled();
    drawShape();
    if (table3) renderTable3();
    $('track-print').disabled = false;
    const r = st.coupled;
    $('track-status').textContent = `${r.modes.length} modes near ${fmt(r.around_hz, 1)} Hz from ${r.coordinates} coordinates `
      + `(${r.rail_modes_kept} rail modes kept); solved in the Worker in ${fmt(st.solveMs, 0)} ms, shown ${fmt(st.lastMs, 0)} ms after the click.`;
    st.ready = true;
    window.wheelPolygon.trackReady = true;
  }

  const caseWords = { flexible: 'flexible wheelset, flexible track', rigid_track: 'flexible wheelset, rigid track', rigid_wheelset: 'rigid wheelset, flexible track' };

  // Each mode's name is a button (reached by Tab, pressed by Enter or Space); a click
  // anywhere on its row does the same.
  function renderCoupled() {
    const r = st.coupled;
    $('coupled-title').textContent = `Coupled modes: ${caseWords[r.case] ?? r.case}, ${r.wheelsets} wheelset${r.wheelsets === 1 ? '' : 's'}`;
    $('track-rotation-words').textContent = `Rotation: ${r.rotation}.`;
    const body = $('coupled-table').tBodies[0];
    body.replaceChildren();
    r.modes.forEach((m, i) => {
      const tr = body.insertRow();
      const button = Object.assign(document.createElement('button'), { type: 'button', className: 'mode', textContent: m.label });
      button.setAttribute('aria-pressed', String(i === st.selected));
      if (i === st.selected) tr.classList.add('selected');
      tr.insertCell().append(button);
      cell(tr, fmt(m.frequency_hz, 2), 'num'); cell(tr, fmt(m.damped_frequency_hz, 2), 'num');
      cell(tr, m.damping_ratio === 0 ? '0' : Number(m.damping_ratio).toExponential(2), 'num');
      cell(tr, fmt(100 * m.wheelset_energy_fraction, 1), 'num'); cell(tr, fmt(100 * m.track_energy_fraction, 1), 'num');
      tr.addEventListener('click', () => choose(i));
    });
  }

  function choose(i) {
    if (!st.coupled || i === st.selected) return;
    st.selected = i;
    selectRow('coupled-table', i);
    drawShape();
  }

  function drawShape() {
    const svg = st.shapeSvgs?.[st.selected];
    if (!svg) return;
    const m = st.coupled.modes[st.selected];
    $('coupled-shape').setAttribute('aria-label', `Shape of the coupled mode ${m.label} at ${fmt(m.damped_frequency_hz, 1)} Hz: the wheelsets along the axle (m), the rails along the track (m)`);
    drawOrSay('coupled-shape', svg, 'The mode shape');
  }

  function renderTable3() {
    const t = st.table3;
    $('table3-basis').textContent = 'The paper\'s model is a solid finite-element model; the product\'s is a beam model, so the two columns differ mode by mode.';
    $('table3-basis-more').textContent = t.basis;
    const head = document.createElement('thead');
    const h1 = head.insertRow();
    const h2 = head.insertRow();
    h1.append(Object.assign(document.createElement('th'), { scope: 'col', rowSpan: 2, textContent: 'Mode' }));
    for (const c of t.columns) {
      h1.append(Object.assign(document.createElement('th'), { scope: 'colgroup', colSpan: 2, textContent: c.case }));
      h2.append(Object.assign(document.createElement('th'), { scope: 'col', textContent: 'Paper (Hz)' }),
        Object.assign(document.createElement('th'), { scope: 'col', textContent: 'Product (Hz)' }));
    }
    const body = document.createElement('tbody');
    const rows = Math.max(...t.columns.map((c) => Math.max(c.paper_hz.length, c.product_hz.length)));
    for (let k = 0; k < rows; k += 1) {
      const tr = body.insertRow();
      const th = Object.assign(document.createElement('th'), { scope: 'row', textContent: String(k + 1) });
      tr.append(th);
      for (const c of t.columns) {
        cell(tr, c.paper_hz[k] != null ? fmt(c.paper_hz[k], 2) : '—', 'num');
        cell(tr, c.product_hz[k] != null ? fmt(c.product_hz[k], 2) : '—', 'num product');
      }
    }
    $('table3-table').replaceChildren(head, body);
    const paperBand = t.columns.map((c) => c.paper_hz.filter((f) => f >= 565 && f <= 592).length);
    $('table3-band').textContent = 'Modes between 565 and 592 Hz (the paper\'s band of coupled modes), paper / product: '
      + t.columns.map((c, i) => `${c.case} ${paperBand[i]} / ${t.modes_565_to_592_hz[i]}`).join('; ') + '.';
    $('table3-labels').replaceChildren(...t.columns.map((c) => {
      const sec = document.createElement('div');
      const h = Object.assign(document.createElement('p'), { className: 'table3-case' });
      h.textContent = c.case;
      const ol = document.createElement('ol');
      c.product_labels.forEach((label, k) => ol.append(Object.assign(document.createElement('li'), { textContent: `${fmt(c.product_hz[k], 2)} Hz: ${label}` })));
      sec.append(h, ol);
      return sec;
    }));
  }

  // The track file: read and checked by the module (errors name its fields), kept as
  // the module writes it.
  $('track-file').addEventListener('change', async (ev) => {
    const file = ev.target.files?.[0];
    if (!file) return;
    clearErrors();
    try {
      wp.checkModelFileSize(file.size);
      st.trackJson = wp.trackJsonFromFile(new Uint8Array(await file.arrayBuffer()));
      st.trackName = `${file.name} (loaded)`;
      showTrackName();
      $('track-status').textContent = 'Track file loaded: compute again to use it.';
    } catch (err) {
      const list = errorList(err).map((e) => ({ ...e, message: `The track file was not loaded: ${e.message}` }));
      showError({ errors: list });
    } finally {
      ev.target.value = '';
    }
  });
  $('track-save').addEventListener('click', () => calc.download('track.json', st.trackJson, 'application/json'));
  $('track-default').addEventListener('click', () => {
    st.trackJson = defaultTrack;
    st.trackName = 'the paper\'s section 5 track (default)';
    showTrackName();
    $('track-status').textContent = 'Default track: compute again to use it.';
  });
  $('track-run').addEventListener('click', run);
  $('track-cancel').addEventListener('click', cancel);

  // The track's receptance: its own Worker job (the same script), so it runs beside the
  // coupled solve; the fields, the solve, the chart and the CSV come from the module.
  const receptanceFields = wp.receptanceFields();
  const receptanceKeys = receptanceFields.map((f) => f.key);
  renderFields(receptanceFields);
  const receptanceJobs = new WorkerJobs(new URL('./track-worker.js', import.meta.url), 'track',
    { run: ['receptance-run'], cancel: 'receptance-cancel', progress: 'receptance-progress', progressText: 'receptance-progress-text', status: 'receptance-status' });
  function runReceptance() {
    $('receptance-err').textContent = '';
    clearFieldErrors(receptanceKeys);
    const payload = { track: st.trackJson, form: readFields(receptanceKeys), width_px: Math.round($('receptance-chart').clientWidth || 700) };
    receptanceJobs.start('receptance', payload, 'Computing the receptance…').then(({ result }) => {
      st.receptance = result;
      drawOrSay('receptance-chart', result.svg, 'The receptance chart');
      const r = result.report;
      const peaks = r.peaks.slice(0, 3).map((p) => `${fmt(p.frequency_hz, 0)} Hz (${p.receptance_m_per_n.toExponential(2)} m/N)`).join(', ');
      $('receptance-status').textContent = `${r.points.length} frequencies; largest peaks: ${peaks || 'none'}. ${r.note} Solved in ${fmt(result.ms, 0)} ms.`;
      $('receptance-export').disabled = false;
      window.wheelPolygon.receptanceReady = true;
    }, (e) => {
      if (e?.kind === 'cancelled') { $('receptance-status').textContent = 'Cancelled.'; return; }
      const rest = showFieldErrors(e, receptanceKeys);
      $('receptance-err').textContent = rest.join(' ');
      $('receptance-status').textContent = 'Not computed.';
    });
  }
  $('receptance-run').addEventListener('click', runReceptance);
  $('receptance-cancel').addEventListener('click', () => receptanceJobs.cancel());
  $('receptance-export').addEventListener('click', () => calc.download('track-receptance.csv', st.receptance.csv, 'text/csv'));
  for (const k of keys) {
    $(k).addEventListener('keydown', (ev) => { if (ev.key === 'Enter' && ev.target.tagName === 'INPUT') { ev.preventDefault(); run(); } });
  }

  // The print report: the chosen mode's shape, the coupled modes and Table 3.
  function report() {
    const r = st.coupled;
    const tables = [];
    if (r) tables.push({ title: 'Coupled modes', table: tableCopy($('coupled-table'), 6) });
    if (st.table3) tables.push({ title: 'The paper\'s Table 3 beside the product (Hz)', table: tableCopy($('table3-table'), 8) });
    const m = r?.modes[st.selected];
    return {
      title: 'wheelsets on the flexible track',
      verdicts: r ? [`${caseWords[r.case]}, ${r.rotation}: the chosen mode ${m.label} at ${fmt(m.damped_frequency_hz, 2)} Hz `
        + `(wheelset ${fmt(100 * m.wheelset_energy_fraction, 0)} %, track ${fmt(100 * m.track_energy_fraction, 0)} % of its energy).`,
      ] : ['No coupled modes computed yet.'],
      charts: [chartCopy($('coupled-shape'))],
      tables,
      inputs: [...inputsOf(fields), ['Track', st.trackName]],
    };
  }

  return { run, cancel, report };
}
