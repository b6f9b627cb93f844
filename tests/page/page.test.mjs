// Page test: serves www/ on 127.0.0.1, drives Debian's Chromium with playwright-core,
// types inputs, reads the tables, checks the URL state and the chart's labels, fails
// on any console error or request that leaves the page's origin, saves a screenshot
// under target/, and reports the wasm size and the time of a full page update.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync, mkdirSync } from 'node:fs';
import { gzipSync } from 'node:zlib';
import path from 'node:path';
import { startServer, openPage, www, shots } from './harness.mjs';

let env;
before(async () => { env = await startServer(); });
after(async () => { await env?.stop(); });

const tableRows = (page, id) => page.$$eval(`#${id} tbody tr`, (rows) => rows.map((r) => ({
  cells: [...r.cells].map((c) => c.textContent.trim()), hit: r.classList.contains('hit'),
})));

// The page writes its URL shortly after the last change; wait for it.
async function urlMatches(page, re) {
  await page.waitForFunction((src) => new RegExp(src).test(location.href), re.source, { timeout: 5000 });
  return page.url();
}

async function typeInto(page, id, text) {
  await page.fill(`#${id}`, text); // fires an input event, like typing
  // The danger map follows the tables in the next frame.
  await page.waitForFunction(() => window.wheelPolygon.chartDrawn === window.wheelPolygon.updates);
}

test('default view: verdict, tables, danger map labels', async () => {
  const { page, context, problems } = await openPage(env);
  const verdict = await page.textContent('.verdict .verdict-text');
  assert.match(verdict, /^order 20\.1 — on the critical line for 20 lobes/);
  const speeds = await tableRows(page, 'speeds-table');
  assert.equal(speeds.length, 16);
  const n23 = speeds.find((r) => r.cells[1] === '23');
  assert.equal(n23.cells[2], '262.4'); // v_23 = π · 0.92 m · 580 Hz / 23
  const diameters = await tableRows(page, 'diameters-table');
  assert.deepEqual(diameters.map((r) => r.cells[2]), ['914.7', '868.9']);
  const labels = await page.$$eval('#chart svg text', (ts) => ts.map((t) => t.textContent.trim()));
  // The lowest and highest orders and the one at the operating point are always
  // labelled; others may be left out where labels would overlap, and none overlaps.
  for (const n of [15, 20, 30]) assert.ok(labels.includes(`N=${n}`), `label N=${n} missing`);
  const boxes = await page.$$eval('#chart svg text', (ts) => ts.filter((t) => t.textContent.trim().startsWith('N='))
    .map((t) => { const b = t.getBoundingClientRect(); return { n: t.textContent.trim(), l: b.left, t: b.top, r: b.right, b: b.bottom }; }));
  for (const [i, a] of boxes.entries()) {
    for (const b of boxes.slice(i + 1)) {
      assert.ok(a.r <= b.l || b.r <= a.l || a.b <= b.t || b.b <= a.t, `${a.n} overlaps ${b.n}`);
    }
  }
  assert.ok(labels.includes('920 mm, 300 km/h'), 'operating point label missing');
  assert.ok(labels.includes('Speed (km/h)'));
  mkdirSync(shots, { recursive: true });
  await page.screenshot({ path: path.join(shots, 'page.png'), fullPage: true });
  assert.deepEqual(problems, []);
  await context.close();
});

test('typing updates the verdict, the tables and the URL', async () => {
  const { page, context, problems } = await openPage(env);
  await typeInto(page, 'diameter_mm', '915');
  assert.match(await page.textContent('.verdict .verdict-text'), /^order 20\.0 — on the critical line for 20 lobes/);
  await urlMatches(page, /diameter_mm=915(&|$)/);
  await typeInto(page, 'diameter_mm', '920');
  await typeInto(page, 'speed_kmh', '262');
  const speeds = await tableRows(page, 'speeds-table');
  const hits = speeds.filter((r) => r.hit).map((r) => r.cells[1]);
  assert.deepEqual(hits, ['23']); // 262 km/h lies in order 23's band only
  assert.match(await page.textContent('#cd-speed'), /262\.0/);
  await urlMatches(page, /speed_kmh=262/);
  await typeInto(page, 'frequencies_hz', '580, 300');
  assert.equal(await page.$$eval('.verdict', (v) => v.length), 2);
  const labels = await page.$$eval('#chart svg text', (ts) => ts.map((t) => t.textContent.trim()));
  assert.ok(labels.includes('f1 = 300 Hz ± 5 Hz'));
  assert.deepEqual(problems, []);
  await context.close();
});

test('one keystroke is read once: every calculator view comes from one handle', async () => {
  const { page, context, problems } = await openPage(env);
  await typeInto(page, 'diameter_mm', '915');
  const same = await page.evaluate(() => {
    const st = window.wheelPolygon;
    const wp = st.wasm;
    const form = Object.fromEntries([...document.querySelectorAll('#inputs [data-field] input, #inputs [data-field] select')].map((e) => [e.id, e.value]));
    const calc = st.calculator;
    return {
      isHandle: calc instanceof wp.Calculator,
      report: JSON.stringify(calc.report()) === JSON.stringify(wp.calculateForm(form)),
      shown: calc.report().input.diameter_mm,
      map: calc.dangerMapSvg(640, 400) === wp.dangerMapSvg(form, 640, 400),
      csv: JSON.stringify(calc.tablesCsv()) === JSON.stringify(wp.tablesCsv(form)),
    };
  });
  assert.deepEqual(same, { isHandle: true, report: true, shown: 915, map: true, csv: true });
  // Every field is written from the module's catalogue: the page types no label or unit.
  const fields = await page.evaluate(() => window.wheelPolygon.wasm.calculatorFields().map((f) => [f.key, f.label, f.unit]));
  for (const [key, label, unit] of fields) {
    assert.equal(await page.evaluate((k) => document.querySelector(`label[for="${k}"]`).firstChild.textContent, key), label, key);
    assert.equal(await page.evaluate((k) => document.getElementById(k).parentElement.querySelector('.unit')?.textContent ?? '', key), unit, key);
  }
  assert.deepEqual(problems, []);
  await context.close();
});

test('an input error shows by its field and keeps the last good result', async () => {
  const { page, context, problems } = await openPage(env);
  await typeInto(page, 'diameter_mm', '915');
  const urlBefore = await urlMatches(page, /diameter_mm=915(&|$)/);
  await typeInto(page, 'diameter_mm', '9200');
  await page.waitForTimeout(400);
  assert.equal(await page.textContent('#diameter_mm-err'), 'wheel diameter must be between 300 and 1500 mm, got 9200');
  assert.equal(await page.getAttribute('#diameter_mm', 'aria-invalid'), 'true');
  assert.equal(await page.inputValue('#diameter_mm'), '9200'); // the user's text survives
  assert.equal(await page.isVisible('#stale'), true);
  assert.match(await page.textContent('.verdict .verdict-text'), /^order 20\.0/); // last good result
  assert.equal((await tableRows(page, 'speeds-table')).length, 16);
  assert.equal(page.url(), urlBefore);
  await typeInto(page, 'speed_kmh', 'fast');
  assert.match(await page.textContent('#speed_kmh-err'), /speed must be a number/);
  await typeInto(page, 'diameter_mm', '915');
  await typeInto(page, 'speed_kmh', '300');
  assert.equal(await page.isVisible('#stale'), false);
  assert.equal(await page.textContent('#diameter_mm-err'), '');
  await typeInto(page, 'diameter_limit_mm', '950');
  assert.match(await page.textContent('#diameter_limit_mm-err'), /smaller than the new-wheel diameter/);
  assert.deepEqual(problems, []);
  await context.close();
});

test('a link reproduces the view; embed mode hides the chrome', async () => {
  const { page, context, problems } = await openPage(env, '?diameter_mm=875&speed_kmh=300&frequencies_hz=576&embed=1');
  assert.equal(await page.inputValue('#diameter_mm'), '875');
  assert.match(await page.textContent('.verdict .verdict-text'), /^order 19\.0 — on the critical line for 19 lobes/);
  assert.equal(await page.isVisible('header.chrome'), false);
  assert.equal(await page.isVisible('#records-panel'), false);
  await urlMatches(page, /embed=1/);
  assert.deepEqual(problems, []);
  await context.close();
});

test('field records estimate f1 and set it', async () => {
  const { page, context, problems } = await openPage(env);
  await page.click('#estimate');
  assert.match(await page.textContent('.estimate'), /Estimated f1 = 577\.0 Hz, standard deviation 2\.4 Hz \(3 records/);
  const rows = await page.$$eval('#estimate-result tbody tr', (rs) => rs.map((r) => r.cells[3].textContent));
  assert.deepEqual(rows, ['579.8', '576.0', '575.3']); // paper, Table 1, exact
  await page.click('#use-estimate');
  assert.equal(await page.inputValue('#frequencies_hz'), '577.0');
  await urlMatches(page, /frequencies_hz=577/);
  await page.fill('#records', 'diameter_mm,speed_kmh,order\n915,300,20\n875,abc,19\n');
  await page.click('#estimate');
  assert.match(await page.textContent('#records-err'), /^line 3: speed must be a number/);
  assert.match(await page.textContent('.estimate'), /577\.0 Hz/); // previous estimate stays
  assert.deepEqual(problems, []);
  await context.close();
});

test('exports: tables as CSV, chart as SVG', async () => {
  const { page, context, problems } = await openPage(env);
  const grab = async (button) => {
    const [dl] = await Promise.all([page.waitForEvent('download'), page.click(button)]);
    const file = await dl.path();
    return { name: dl.suggestedFilename(), text: readFileSync(file, 'utf8') };
  };
  const speeds = await grab('#export-speeds');
  assert.equal(speeds.name, 'critical-speeds.csv');
  assert.match(speeds.text, /\n580,23,262\.39,/);
  const diameters = await grab('#export-diameters');
  assert.match(diameters.text, /\n580,20,914\.68,/);
  const svg = await grab('#export-svg');
  assert.equal(svg.name, 'danger-map.svg');
  assert.match(svg.text, /^<svg/);
  assert.match(svg.text, /N=23/);
  assert.deepEqual(problems, []);
  await context.close();
});

test('measured: release wasm size and full page update time', async () => {
  // The page's module (its main thread: the first answer) and the full module (its
  // Workers and embedding pages), docs/architecture.md "Two modules".
  for (const [file, budget] of [['wheel_polygon_bg.wasm', 300_000], ['full/wheel_polygon_bg.wasm', 450_000]]) {
    const wasm = readFileSync(path.join(www, 'pkg', file));
    const gz = gzipSync(wasm, { level: 9 }).length;
    console.log(`# release wasm pkg/${file}: ${wasm.length} bytes, ${gz} bytes gzipped (budget ${budget})`);
    assert.ok(gz <= budget, `gzipped pkg/${file} is ${gz} bytes, over its budget of ${budget} bytes`);
  }
  const { page, context, problems } = await openPage(env);
  const times = await page.evaluate(async () => {
    const input = document.getElementById('diameter_mm');
    const out = [];
    for (let i = 0; i < 60; i += 1) {
      input.value = String(830 + (i * 1.5));
      const t0 = performance.now();
      input.dispatchEvent(new Event('input', { bubbles: true }));
      await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(() => r())));
      out.push({ update: window.wheelPolygon.lastUpdateMs, chart: window.wheelPolygon.lastChartMs, frame: performance.now() - t0 });
    }
    return out;
  });
  const med = (xs) => { const s = [...xs].sort((a, b) => a - b); return s[Math.floor(s.length / 2)]; };
  const upd = times.map((t) => t.update);
  const chart = times.map((t) => t.chart);
  console.log(`# page update on input (calculate + verdicts + tables): median ${med(upd).toFixed(2)} ms, `
    + `max ${Math.max(...upd).toFixed(2)} ms; danger map in the next frame: median ${med(chart).toFixed(2)} ms, `
    + `max ${Math.max(...chart).toFixed(2)} ms; over ${upd.length} input changes (target < 16 ms each)`);
  assert.ok(upd.every(Number.isFinite) && chart.every(Number.isFinite));
  assert.deepEqual(problems, []);
  await context.close();
});
