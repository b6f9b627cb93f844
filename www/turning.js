// The re-profiling planner panel: its form and the calculator's wheel -> the module's
// plan (candidates, recommendation, CSV) and chart. No physics and no rules here.
import { renderFields, readFields, clearFieldErrors, showFieldErrors } from './fields.js';
import { tableCopy, chartCopy, inputsOf } from './report.js';
import { $, fmt } from './lib/dom.js';

export function initTurning(wp, calc) {
  const catalogue = wp.planFields();
  const keys = catalogue.map((f) => f.key);
  // The calculator's fields whose errors a plan can raise (the wheel comes from there).
  const wheelKeys = ['diameter_mm', 'frequencies_hz', 'tolerance_hz', 'diameter_limit_mm', 'diameter_wear_mm_per_100000km'];
  const params = new URLSearchParams(location.search);
  const st = { plan: null, frame: 0 };

  renderFields(catalogue);
  const rule = $('rule');
  for (const f of catalogue) $(f.key).value = params.get(f.key) ?? f.default;
  if (!rule.value) rule.value = 'pays-back';


  function renderTable(plan) {
    const body = $('turning-table').tBodies[0];
    body.replaceChildren();
    for (const c of plan.candidates) {
      const row = body.insertRow();
      if (c.diameter_mm === plan.recommended.diameter_mm) row.className = 'hit';
      const cells = [
        fmt(c.diameter_mm, 2), fmt(c.cut_mm, 2), c.status,
        c.order == null ? '—' : `${c.order} lobes at ${c.speed_kmh} km/h, ${c.frequency_hz} Hz`,
        `${fmt(c.clear_wear_mm, 2)}${c.clear_to_limit ? ' (to the limit)' : ''}`,
        c.clear_distance_km == null ? '—' : Math.round(c.clear_distance_km).toLocaleString('en'),
      ];
      cells.forEach((t, i) => { const td = row.insertCell(); td.textContent = t; if (i !== 2 && i !== 3) td.className = 'num'; });
    }
  }

  function drawChart(calculator, form) {
    cancelAnimationFrame(st.frame);
    st.frame = requestAnimationFrame(() => {
      const box = $('turning-chart');
      try {
        const w = box.clientWidth || 700;
        const [cw, ch] = wp.chartBox(w, w < 560 ? 0.7 : 0.4);
        const frag = document.createRange().createContextualFragment(calculator.turningSvg(form, cw, ch));
        const svg = frag.firstElementChild;
        svg.removeAttribute('height');
        svg.setAttribute('width', '100%');
        box.replaceChildren(svg);
      } catch (err) {
        const p = Object.assign(document.createElement('p'), { className: 'chart-error', role: 'status' });
        p.textContent = `The re-profiling chart could not be drawn: ${err?.message ?? err}`;
        box.replaceChildren(p);
      }
    });
  }

  // Runs after every valid calculator update and on every planner input.
  function update() {
    const { report } = calc();
    clearFieldErrors(keys);
    $('turning-err').textContent = '';
    if (!report) {
      $('turning-answer').textContent = 'Correct the calculator\'s marked inputs first.';
      return;
    }
    const form = readFields(keys);
    let plan;
    let calculator;
    try {
      calculator = calc().calculator;
      plan = calculator.planTurning(form);
    } catch (err) {
      const rest = showFieldErrors(err, keys);
      const wheel = (err?.errors ?? []).filter((e) => wheelKeys.includes(e.field)).map((e) => e.message);
      $('turning-err').textContent = [...wheel, ...rest.filter((m) => !wheel.includes(m))].join(' ');
      $('turning-answer').textContent = 'No plan: correct the marked field.';
      st.plan = null;
      return;
    }
    st.plan = plan;
    $('turning-answer').textContent = `Recommended: ${plan.recommended.reason}.`;
    renderTable(plan);
    drawChart(calculator, form);
  }

  $('turning-form').addEventListener('input', update);
  $('turning-form').addEventListener('submit', (ev) => ev.preventDefault());
  $('turning-export').addEventListener('click', () => {
    if (st.plan) calc.download('re-profiling-plan.csv', st.plan.csv, 'text/csv');
  });

  return {
    update,
    query: () => keys.map((k) => [k, $(k).value]).filter(([k, v]) => v !== '' && v !== catalogue.find((f) => f.key === k).default)
      .map(([k, v]) => `${k}=${encodeURIComponent(v)}`).join('&'),
    report: () => ({
      title: 're-profiling plan',
      verdicts: st.plan ? [`Recommended: ${st.plan.recommended.reason}.`, `Rule: ${st.plan.recommended.rule_text}.`]
        : ['No valid plan: correct the marked inputs.'],
      charts: [chartCopy($('turning-chart'))],
      tables: [{ title: 'Candidates', table: tableCopy($('turning-table'), 10) }],
      inputs: [...inputsOf(catalogue), ...inputsOf(calc.catalogue().filter((f) => wheelKeys.includes(f.key)))],
    }),
  };
}
