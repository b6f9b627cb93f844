// The wasm boundary under hostile values: every exported function and class is
// called with NaN, ±Infinity, negatives, zero, strings, null, missing arguments,
// wrong shapes and arrays of a million entries. Each call must either answer or
// throw a JavaScript Error with a readable message — never trap the module — and
// the module must still answer correctly afterwards.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { startServer, openPage, loadFull } from './harness.mjs';

let env;
before(async () => { env = await startServer(); });
after(async () => { await env?.stop(); });

test('every export survives hostile values', async () => {
  const { page, context, problems } = await openPage(env, '?open=all');
  await page.waitForFunction(() => window.wheelPolygon?.wheelsetReady === true, null, { timeout: 30000 });
  await loadFull(page);
  const result = await page.evaluate(() => {
    // Both modules: the page's own (its main thread) and the full one (its Workers,
    // embedding pages), which has every export.
    const pageModule = window.wheelPolygon.wasm;
    const wp = window.wheelPolygonFull;
    const table = window.wheelPolygon.wheelset.table;
    const big = new Array(1_000_000).fill(1);
    const hostile = [undefined, null, NaN, Infinity, -Infinity, -1, 0, 1e308, 'abc', '', true, {}, [], big,
      { diameter_mm: NaN, speed_kmh: 'fast' }, { shaft: 'x' }, new Float64Array(3)];
    const sane = () => {
      for (const mod of [pageModule, wp]) {
        const r = mod.order(920, 300, 580);
        if (r.nearest_order !== 20) throw new Error(`order() now answers ${JSON.stringify(r)}`);
      }
      const w = new wp.Wheelset(table);
      const m = w.modes(0, 920, 4, false);
      w.free();
      if (m.modes.length !== 4) throw new Error('Wheelset.modes no longer answers');
    };
    const skip = new Set(['default', 'initSync', 'start', 'Calculator', 'FleetTable', 'WearSweep', 'PolygonsJob', 'Wheelset']);
    const report = { calls: 0, threw: 0, answered: 0, bad: [], functions: [] };
    const judge = (name, args, fn) => {
      report.calls += 1;
      try {
        fn();
        report.answered += 1;
      } catch (e) {
        report.threw += 1;
        const msg = String(e?.message ?? '');
        const isError = e instanceof Error;
        const trapped = e instanceof WebAssembly.RuntimeError || /unreachable|RuntimeError|memory access out of bounds/i.test(msg);
        if (!isError || msg.length < 8 || trapped) report.bad.push(`${name}(${args}): ${isError ? '' : 'not an Error: '}${msg.slice(0, 160)}`);
      }
      try { sane(); } catch (e) { report.bad.push(`after ${name}(${args}): ${e.message}`); throw e; }
    };
    const label = (v) => (Array.isArray(v) && v.length > 10 ? `[${v.length} entries]` : (() => { try { return JSON.stringify(v) ?? String(v); } catch { return String(v); } })());
    for (const [where, name, f] of [...Object.entries(pageModule).map(([n, f]) => ['page', n, f]), ...Object.entries(wp).map(([n, f]) => ['full', n, f])]) {
      if (typeof f !== 'function' || skip.has(name)) continue;
      report.functions.push(`${where} ${name}`);
      const k = Math.max(f.length, 1);
      for (const v of hostile) {
        // All arguments hostile, then each one alone hostile with a valid table elsewhere.
        judge(name, `all ${label(v)}`, () => f(...Array(k).fill(v)));
        for (let i = 0; i < k; i++) {
          const args = Array(k).fill(table).map((a, j) => (j === i ? v : (j === 0 ? table : 400)));
          judge(name, `arg ${i} ${label(v)}`, () => f(...args));
        }
      }
      judge(name, 'no arguments', () => f());
    }
    const calculator = new pageModule.Calculator({ diameter_mm: '920' });
    for (const v of hostile) {
      judge('new Calculator', label(v), () => new wp.Calculator(v).free());
      judge('new Calculator (page module)', label(v), () => new pageModule.Calculator(v).free());
      judge('Calculator.dangerMapSvg', label(v), () => calculator.dangerMapSvg(v, v));
      judge('Calculator.planTurning', label(v), () => calculator.planTurning(v));
      judge('Calculator.turningSvg', label(v), () => calculator.turningSvg(v, v, v));
      judge('Calculator.measuredWheel', label(v), () => calculator.measuredWheel(v, v, v));
      judge('new FleetTable', label(v), () => new wp.FleetTable(v, v).free());
      judge('new FleetTable (page module)', label(v), () => new pageModule.FleetTable(v, v).free());
      judge('new WearSweep', label(v), () => new wp.WearSweep(v, v, v).free());
      judge('new WearSweep', `speeds ${label(v)}`, () => new wp.WearSweep(table, wp.wearDefaults('paper'), v).free());
    }
    // The predicted-polygons form: hostile arguments, then each field hostile in a valid form.
    const form = Object.fromEntries(wp.wearFields('feedback').map((f) => [f.key, f.default]));
    for (const v of hostile) {
      judge('new PolygonsJob', label(v), () => new wp.PolygonsJob(v, v, v).free());
      judge('new PolygonsJob', `diameter ${label(v)}`, () => new wp.PolygonsJob(table, form, v).free());
      judge('WearSweep.fromForm', label(v), () => wp.WearSweep.fromForm(v, v, v).free());
      judge('new Wheelset', label(v), () => new wp.Wheelset(v).free());
      for (const key of Object.keys(form)) {
        for (const text of [v, 'NaN', '1e999', '-0', '', ' 5 ', 'x'.repeat(20000), '240,' .repeat(50)]) {
          const f = { ...form, [key]: text };
          judge('new PolygonsJob', `${key} = ${label(text).slice(0, 40)}`, () => new wp.PolygonsJob(table, f, 920).free());
          judge('WearSweep.fromForm', `${key} = ${label(text).slice(0, 40)}`, () => wp.WearSweep.fromForm(table, f, 920).free());
        }
      }
    }
    // Hostile fields inside otherwise valid inputs (the JSON-input functions).
    {
      for (const [path, v] of [['revolutions', 1e9], ['bins', -1], ['bins', 1e9], ['max_order', 0], ['distance_km', NaN], ['step_km', 0],
        ['simulation.time_step_s', 0], ['simulation.duration_s', Infinity], ['simulation.eccentricity_m', -1], ['simulation.creep', null],
        ['simulation.speed_kmh', 'fast'], ['law.band_width_m', 0], ['law.form', 'magic'], ['mode', 'both'], ['extra_field', 1]]) {
        const w = wp.wearDefaults('paper');
        const keys = path.split('.');
        let o = w;
        for (const key of keys.slice(0, -1)) o = o[key];
        o[keys.at(-1)] = v;
        judge('wearPredict', `${path} = ${label(v)}`, () => wp.wearPredict(table, w, () => {}));
        judge('transientRun', `${path} = ${label(v)}`, () => wp.transientRun(table, w.simulation));
      }
    }
    return report;
  });
  console.log(`# hostile calls: ${result.calls} (${result.threw} threw a readable Error, ${result.answered} answered) over ${result.functions.length} functions of the two modules and 5 classes`);
  assert.deepEqual(result.bad, []);
  assert.ok(result.functions.filter((f) => f.startsWith('page ')).length >= 30, `${result.functions}`);
  assert.ok(result.functions.filter((f) => f.startsWith('full ')).length >= 50, `${result.functions}`);
  assert.deepEqual(problems.filter((p) => !p.startsWith('console warning')), []);
  await context.close();
});
