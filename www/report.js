// Print reports: one A4 page per job, made of what the job already shows (its verdict,
// chart, key table) and the inputs that produced it, under a head with the wheel or
// vehicle id, the operator and the date. The print style sheet prints this sheet only,
// never the forms. Each panel gives its parts through `report()`; nothing is computed here.
import { $ } from './lib/dom.js';

const STORE = 'wheel-polygon:report-head';

// The inputs of a form as [label, value] pairs, from the module's field catalogue.
export function inputsOf(catalogue) {
  return catalogue.map((f) => {
    const el = $(f.key);
    let value = el?.value ?? '';
    if (el?.tagName === 'SELECT') value = el.selectedOptions[0]?.textContent ?? value;
    if (value.trim() === '') value = f.optional && f.hint ? `blank (${f.hint.replace(/^blank:\s*/, '')})` : '—';
    else if (f.unit) value = `${value} ${f.unit}`;
    return [f.label, value];
  });
}

// A copy of a table with at most `max` body rows and a note of the rest. With
// `largestIn` (a column index) the rows kept are those with the largest numbers there.
export function tableCopy(table, max = 18, { largestIn = null, what = '' } = {}) {
  const copy = table.cloneNode(true);
  copy.removeAttribute('id');
  for (const b of copy.querySelectorAll('button')) b.replaceWith(b.textContent);
  const body = copy.tBodies[0];
  let rows = body ? [...body.rows] : [];
  if (largestIn != null && rows.length > max) {
    const value = (r) => Number(r.cells[largestIn]?.textContent);
    rows.sort((a, b) => value(b) - value(a));
    body.replaceChildren(...rows);
  }
  let note = '';
  if (rows.length > max) {
    for (const r of rows.slice(max)) r.remove();
    note = `${largestIn != null ? `The ${max} ${what || 'largest'}` : `First ${max}`} of ${rows.length} rows; `
      + 'the full table is in the panel\'s CSV export.';
  }
  return { el: copy, note };
}

// A copy of the SVG chart inside a chart box, or null when none is drawn.
export function chartCopy(box) {
  const svg = box?.querySelector('svg');
  return svg ? svg.cloneNode(true) : null;
}

function el(tag, props = {}, ...children) {
  const e = Object.assign(document.createElement(tag), props);
  e.append(...children.filter((c) => c != null));
  return e;
}

function definitionList(cls, pairs) {
  return el('dl', { className: cls }, ...pairs.map(([k, v]) => el('div', {}, el('dt', { textContent: k }), el('dd', { textContent: v }))));
}

// Fills the print sheet from a job's parts and the report head.
export function fillSheet(parts, head) {
  const sheet = $('print-sheet');
  const charts = parts.charts.filter(Boolean);
  const chartBox = charts.length > 1
    ? el('div', { className: 'sheet-charts' }, ...charts.map((c) => el('figure', { className: 'sheet-chart' }, c)))
    : charts.length ? el('figure', { className: 'sheet-chart' }, charts[0]) : null;
  const tables = el('div', { className: 'sheet-tables' }, ...(parts.tables ?? []).map(({ title, table }) => el('section', {},
    el('h2', { textContent: title }), table.el, table.note ? el('p', { className: 'sheet-foot', textContent: table.note }) : null)));
  sheet.replaceChildren(
    el('h1', { textContent: `wheel-polygon report: ${parts.title}` }),
    definitionList('sheet-meta', [['Wheel / vehicle id', head.vehicle || ' '], ['Operator', head.operator || ' '], ['Date', head.date || ' ']]),
    ...(parts.verdicts ?? []).map((t) => el('p', { className: 'sheet-verdict', textContent: t })),
    ...[chartBox].filter(Boolean),
    tables,
    el('h2', { textContent: 'Inputs' }),
    definitionList('sheet-inputs', parts.inputs),
    el('p', { className: 'sheet-foot', textContent: `wheel-polygon ${parts.version} · computed in the browser · ${location.href}` }),
  );
  sheet.dataset.job = parts.job;
}

// The print buttons (`.print-button[data-job]`) open a small dialog for the report's
// head, then print the job's sheet. `jobs[name]()` returns the job's parts. Printing
// from the browser's menu prints the calculator's report (or the last one chosen).
export function initReports(jobs, version) {
  const dialog = $('print-dialog');
  let job = 'calculator';
  const head = () => ({ vehicle: $('report_vehicle').value.trim(), operator: $('report_operator').value.trim(), date: $('report_date').value });
  try {
    const saved = JSON.parse(localStorage.getItem(STORE) ?? '{}');
    $('report_vehicle').value = saved.vehicle ?? '';
    $('report_operator').value = saved.operator ?? '';
  } catch { /* storage blocked (a sandboxed frame): start blank */ }
  $('report_date').value = new Date().toISOString().slice(0, 10);

  const fill = () => fillSheet({ ...jobs[job](), job, version }, head());
  window.addEventListener('beforeprint', fill);

  let opener = null;
  for (const b of document.querySelectorAll('.print-button[data-job]')) {
    b.addEventListener('click', () => {
      job = b.dataset.job;
      opener = b;
      $('print-job').textContent = jobs[job]().title;
      dialog.showModal();
    });
  }
  $('print-cancel').addEventListener('click', () => dialog.close());
  dialog.addEventListener('close', () => opener?.focus());
  $('print-form').addEventListener('submit', (ev) => ev.preventDefault());
  $('print-go').addEventListener('click', () => {
    try { localStorage.setItem(STORE, JSON.stringify({ vehicle: head().vehicle, operator: head().operator })); } catch { /* not kept */ }
    dialog.close();
    fill();
    window.print();
  });
  return { fill: (name) => { job = name; fill(); } };
}
