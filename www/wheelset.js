// The wheelset panel: model tables, axle drawing, modes, mode shape, Campbell
// diagram. Wires inputs to the wheelset worker and its results to the DOM; no physics here.

import { tableCopy, chartCopy } from './report.js';
import { $, fmt, cell, svgInto, widthOf, drawOrSay, selectRow } from './lib/dom.js';


export function initWheelset(wp, calc) {
  const columns = wp.modelColumns();
  const presets = wp.wheelsetPresets();
  const st = { table: structuredClone(presets[0].table), modes: null, shapeSvgs: null, selected: null, campbell: null, timer: null, pending: null, seq: 0 };
  window.wheelPolygon.wheelset = st;

  const select = $('preset');
  for (const p of presets) {
    const o = document.createElement('option');
    o.value = p.id; o.textContent = p.name;
    select.append(o);
  }

  function showModelError(err) {
    const list = Array.isArray(err?.errors) ? err.errors : [{ field: null, message: String(err?.message ?? err) }];
    $('model-err').textContent = list.map((e) => e.message).join(' ');
    for (const input of document.querySelectorAll('.model-tables input')) input.removeAttribute('aria-invalid');
    for (const { field } of list) {
      // "shaft[3].length_mm" names the table, row and column of the cell typed.
      const m = /^(shaft|disks|supports)\[(\d+)\]\.(\w+)$/.exec(field ?? '');
      if (!m) continue;
      document.querySelector(`input[data-table="${m[1]}"][data-row="${m[2]}"][data-key="${m[3]}"]`)?.setAttribute('aria-invalid', 'true');
    }
  }

  function renderTables() {
    for (const name of ['shaft', 'disks', 'supports']) {
      const table = $(`${name}-table`);
      const head = document.createElement('thead');
      const hr = head.insertRow();
      if (name === 'shaft') hr.append(Object.assign(document.createElement('th'), { textContent: 'Element' }));
      for (const [, label, unit] of columns[name]) {
        const th = document.createElement('th');
        th.scope = 'col';
        th.textContent = unit ? `${label} (${unit})` : label;
        hr.append(th);
      }
      const body = document.createElement('tbody');
      st.table[name].forEach((row, i) => {
        const tr = body.insertRow();
        if (name === 'shaft') cell(tr, `${i} (${i}→${i + 1})`);
        for (const [key, label, unit] of columns[name]) {
          const input = document.createElement('input');
          input.inputMode = 'decimal';
          input.value = String(Number(row[key].toPrecision(10)));
          input.dataset.table = name; input.dataset.row = String(i); input.dataset.key = key;
          input.setAttribute('aria-label', `${name} ${i} ${label}${unit ? ` (${unit})` : ''}`);
          tr.insertCell().append(input);
        }
      });
      table.replaceChildren(head, body);
    }
  }

  function onEdit(ev) {
    const t = ev.target;
    if (!t.dataset?.table) return;
    const text = t.value.trim();
    // The module's number rule: a decimal point or one decimal comma (0,5 from a German keypad).
    st.table[t.dataset.table][Number(t.dataset.row)][t.dataset.key] = text === '' ? NaN : wp.parseNumber(text);
    schedule();
  }

  // Each mode's name is a button (reached by Tab, pressed by Enter or Space); a click
  // anywhere on its row does the same. The rows are the last valid model's, so choosing
  // one while the typed model is invalid still shows that model's shape.
  function renderModes(report) {
    const body = $('modes-table').tBodies[0];
    body.replaceChildren();
    report.modes.forEach((m, i) => {
      const tr = body.insertRow();
      if (m.constant_frequency) tr.classList.add('tracked');
      const button = Object.assign(document.createElement('button'), { type: 'button', className: 'mode', textContent: m.label });
      button.setAttribute('aria-pressed', String(i === st.selected));
      if (i === st.selected) tr.classList.add('selected');
      tr.insertCell().append(button);
      cell(tr, fmt(m.frequency_hz, 2), 'num'); cell(tr, fmt(m.damped_frequency_hz, 2), 'num');
      cell(tr, fmt(m.log_dec, 4), 'num'); cell(tr, m.whirl); cell(tr, m.plane);
      tr.addEventListener('click', () => choose(i));
    });
  }

  function choose(i) {
    if (!st.modes || i === st.selected) return;
    st.selected = i;
    selectRow('modes-table', i);
    drawShape();
  }

  function drawShape() {
    const svg = st.shapeSvgs?.[st.selected];
    if (!svg) return;
    drawOrSay('mode-shape', svg, 'The mode shape');
  }

  // The print report's parts: the constant-frequency mode, the Campbell diagram and the
  // mode shape, the modes and crossings, and the model's inputs.
  function report() {
    const tracked = st.modes?.modes.find((m) => m.constant_frequency);
    const { report: calcReport } = calc();
    const counts = ['shaft', 'disks', 'supports'].map((n) => `${st.table[n].length} ${n === 'shaft' ? 'shaft sections' : n}`).join(', ');
    return {
      title: 'wheelset model',
      verdicts: [tracked
        ? `Constant-frequency mode: ${tracked.label} at ${fmt(tracked.frequency_hz, 1)} Hz (damped ${fmt(tracked.damped_frequency_hz, 1)} Hz).`
        : 'No mode of the model was recognised as the constant-frequency mode (vertical bending 3).'],
      charts: [chartCopy($('campbell')), chartCopy($('mode-shape'))],
      tables: [
        { title: 'Modes', table: tableCopy($('modes-table'), 8) },
        { title: 'Crossings with N × f2', table: tableCopy($('crossings-table'), 10) },
      ],
      inputs: [
        ['Preset', select.selectedOptions[0]?.textContent ?? ''],
        ['Model', counts],
        ['Speed', calcReport ? `${fmt(calcReport.input.speed_kmh, 1)} km/h` : '—'],
        ['Wheel diameter', calcReport ? `${fmt(calcReport.input.diameter_mm, 1)} mm` : '—'],
        ['Campbell speeds', calcReport ? `${calcReport.input.speed_min_kmh} – ${calcReport.input.speed_max_kmh} km/h` : '—'],
      ],
    };
  }

  function renderCrossings(c, report) {
    const body = $('crossings-table').tBodies[0];
    body.replaceChildren();
    for (const x of c.crossings) {
      const tr = body.insertRow();
      const calcRow = report?.critical_speeds.find((r) => r.order === x.order
        && r.frequency_hz === report.input.frequencies_hz[0]);
      cell(tr, x.order, 'num'); cell(tr, fmt(x.speed_kmh, 1), 'num'); cell(tr, fmt(x.frequency_hz, 1), 'num');
      cell(tr, calcRow ? fmt(calcRow.speed_kmh, 1) : '—', 'num');
    }
  }

  // The model is built and solved in a Web Worker (wheelset-worker.js); only the
  // latest request's answer is shown.
  const worker = new Worker(new URL('./wheelset-worker.js', import.meta.url), { type: 'module' });
  worker.onerror = (ev) => {
    $('model-err').textContent = `The wheelset worker failed: ${ev.message || 'it could not be loaded'}. Reload the page.`;
  };
  worker.onmessage = (ev) => {
    const { id, kind, result, message, errors } = ev.data;
    const pending = st.pending;
    if (!pending || id !== pending.id) return;
    if (kind === 'error') {
      st.pending = null;
      showModelError({ message, errors });
      $('model-status').textContent = 'Showing the last valid model results: correct the marked value.';
      return;
    }
    show(result, pending);
  };

  function refresh() {
    const { report } = calc();
    if (!report) return;
    const { diameter_mm, speed_kmh, speed_min_kmh, speed_max_kmh } = report.input;
    // The calculator's orders (typed, or each f1's own): the Campbell diagram's lines.
    const spans = report.orders ?? [];
    const order_min = spans.length ? Math.min(...spans.map((o) => o.order_min)) : null;
    const order_max = spans.length ? Math.max(...spans.map((o) => o.order_max)) : null;
    const id = (st.seq = (st.seq ?? 0) + 1);
    st.pending = { id, report, t0: performance.now() };
    worker.postMessage({
      id,
      table: st.table,
      view: {
        speed_kmh, diameter_mm, speed_min_kmh, speed_max_kmh, order_min, order_max,
        axle_width_px: widthOf('axle'), shape_width_px: widthOf('mode-shape', 320, 900), campbell_width_px: widthOf('campbell'),
      },
    });
  }

  // The answer goes on screen in two animation frames (numbers, axle and mode shape;
  // then the Campbell diagram), so no single task re-lays out and paints all of it
  // (each frame stays far below 50 ms; longtask.test.mjs measures it).
  let frame = 0;
  function show(result, { id, report, t0 }) {
    const { diameter_mm, speed_kmh } = report.input;
    st.modes = result.modes;
    st.shapeSvgs = result.shapeSvgs;
    st.campbell = result.campbell;
    if (st.selected == null || st.selected >= st.modes.modes.length) {
      const k = st.modes.modes.findIndex((m) => m.constant_frequency);
      st.selected = k >= 0 ? k : 0;
    }
    $('model-err').textContent = '';
    for (const input of document.querySelectorAll('.model-tables input')) input.removeAttribute('aria-invalid');
    $('modes-speed').textContent = fmt(speed_kmh, 1);
    $('modes-diameter').textContent = fmt(diameter_mm, 1);
    renderModes(st.modes);
    $('f1-basis').textContent = st.modes.constant_frequency_basis || '';
    renderCrossings(st.campbell, report);
    const tracked = st.modes.modes.find((m) => m.constant_frequency);
    const use = $('use-model-f1');
    use.disabled = !tracked;
    if (tracked) {
      use.textContent = `Use ${fmt(tracked.damped_frequency_hz, 1)} Hz (${tracked.label}) as f1`;
      use.dataset.hz = fmt(tracked.damped_frequency_hz, 1);
    }
    const steps = [
      () => { svgInto('axle', result.axleSvg); drawShape(); },
      () => {
        svgInto('campbell', result.campbellSvg);
        st.lastMs = performance.now() - t0;
        if (st.pending?.id === id) st.pending = null;
        $('model-status').textContent = `${st.modes.degrees_of_freedom} degrees of freedom, `
          + `${st.modes.basis_modes} basis modes; solved off the page in ${fmt(result.ms, 0)} ms, shown ${fmt(st.lastMs, 0)} ms after the edit.`;
        window.wheelPolygon.wheelsetReady = true;
      },
    ];
    const mine = ++frame;
    const next = () => {
      if (mine !== frame) return; // a newer answer took over
      steps.shift()();
      if (steps.length) requestAnimationFrame(next);
    };
    requestAnimationFrame(next);
  }

  function schedule() {
    clearTimeout(st.timer);
    st.timer = setTimeout(refresh, 200);
  }

  select.addEventListener('change', () => {
    const p = presets.find((x) => x.id === select.value);
    st.table = structuredClone(p.table);
    st.selected = null;
    renderTables();
    refresh();
  });
  $('model-editor').addEventListener('input', onEdit);
  $('model-file').addEventListener('change', async (ev) => {
    const file = ev.target.files?.[0];
    if (!file) return;
    try {
      wp.checkModelFileSize(file.size);
      st.table = wp.modelTableFromJson(new Uint8Array(await file.arrayBuffer()));
    } catch (err) {
      showModelError(err);
      return;
    } finally {
      ev.target.value = '';
    }
    st.selected = null;
    renderTables();
    refresh();
  });
  $('save-model').addEventListener('click', () => {
    try {
      calc.download('wheelset-model.json', wp.modelJsonFromTable(st.table), 'application/json');
    } catch (err) {
      showModelError(err);
    }
  });
  $('use-model-f1').addEventListener('click', (ev) => calc.setFrequency(ev.currentTarget.dataset.hz));

  renderTables();
  return { refresh, schedule, report };
}
