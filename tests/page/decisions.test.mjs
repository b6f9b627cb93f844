// Page test of issue 13's decisions: the verdict's lead sentence, the nearest bands
// outlined in the tables, the wheel's life on the danger map, and the re-profiling
// planner (its recommendation, chart, candidates, CSV and errors), at a phone's and a
// desktop's width; prints the in-browser time of a plan.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { startServer, openPage } from './harness.mjs';

let env;
before(async () => { env = await startServer(); });
after(async () => { await env?.stop(); });

const ready = (page) => page.waitForFunction(() => window.wheelPolygon.ready && window.wheelPolygon.chartDrawn === window.wheelPolygon.updates);

test('the verdict leads with what to do: the issue example, 880 mm at 300 km/h', async () => {
  const { page, context, problems } = await openPage(env, '?diameter_mm=880&diameter_wear_mm_per_100000km=2');
  await ready(page);
  const lead = await page.textContent('.verdict .verdict-lead');
  assert.match(lead, /^880 mm at 300 km\/h: near, 1\.2 km\/h below the 19-lobe band\./);
  assert.match(lead, /Avoid 301–307 km\/h \(19 lobes\) and 286–292 km\/h \(20 lobes\)\./);
  assert.match(lead, /enters the 19-lobe band at 876\.5 mm: 3\.5 mm of wear, about 175,000 km at 2 mm per 100,000 km\./);
  // The lead is larger than the numbers under it.
  const sizes = await page.evaluate(() => ['.verdict-lead', '.verdict-text', '.verdict dd']
    .map((s) => parseFloat(getComputedStyle(document.querySelector(s)).fontSize)));
  assert.ok(sizes[0] > sizes[1] && sizes[0] > sizes[2], `${sizes}`);
  assert.equal(await page.textContent('#verdict-live'), lead);
  // The tables outline the nearest bands: orders 19 and 20 at 580 Hz among the speeds,
  // order 19 (the next band) among the diameters.
  const marked = (id) => page.$$eval(`#${id} tbody tr.near-band`, (rows) => rows.map((r) => r.cells[1].textContent));
  assert.deepEqual(await marked('speeds-table'), ['19', '20']);
  assert.deepEqual(await marked('diameters-table'), ['19']);
  // The danger map: the life at 300 km/h, red inside bands, with its share in the legend.
  const svg = await page.innerHTML('#chart');
  assert.match(svg, /life at 300 km\/h inside a band \(32%\)/);
  // A wheel on a band: the lead says so and names the band it leaves.
  await page.fill('#speed_kmh', '304');
  await ready(page);
  assert.match(await page.textContent('.verdict .verdict-lead'), /^880 mm at 304 km\/h: on the 19-lobe band.*leaves the 19-lobe band at 873 mm: 7 mm of wear/);
  assert.deepEqual(problems, []);
  await context.close();
});

test('re-profiling planner: recommendation, chart, candidates, CSV and errors', async () => {
  for (const width of [390, 1366]) {
    const { page, context, problems } = await openPage(env, '?diameter_mm=880&min_cut_mm=6&max_extra_cut_mm=20', { width, height: 900 });
    await ready(page);
    await page.waitForFunction(() => document.querySelector('#turning-chart svg'));
    // 874 mm is inside order 19's band (861.5–876.5 mm at 300 km/h): the first cut past it pays back.
    assert.match(await page.textContent('#turning-answer'), /^Recommended: turn to 861\.5 mm \(12\.5 mm more than the minimum cut\): 31\.1 mm of clear wear/);
    assert.equal(await page.$$eval('#turning-table tbody tr', (r) => r.length), 41);
    assert.equal(await page.$$eval('#turning-table tbody tr.hit', (r) => r.map((x) => x.cells[0].textContent).join()), '861.50');
    const svg = await page.innerHTML('#turning-chart');
    assert.match(svg, /Clear wear \(mm of diameter\)/);
    assert.match(svg, /turn to 861\.5 mm/);
    const scroll = await page.evaluate(() => document.documentElement.scrollWidth);
    assert.ok(scroll <= width, `${width} px: the page is ${scroll} px wide`);
    if (width === 1366) {
      const [dl] = await Promise.all([page.waitForEvent('download'), page.click('#turning-export')]);
      const csv = readFileSync(await dl.path(), 'utf8').trim().split('\n');
      assert.equal(csv.length, 43);
      assert.match(csv[1], /^diameter_mm,cut_mm,extra_cut_mm,status,order,/);
      assert.match(csv[2], /^874\.00,6\.00,0\.00,on,19,300,580,0\.000,/);
      // The line's speed mix counts together; the rule can be changed.
      await page.fill('#plan_speeds_kmh', '300, 250');
      await page.waitForFunction(() => /250 km\/h/.test(document.querySelector('#turning-table').textContent));
      await page.selectOption('#rule', 'most-clear');
      await page.waitForFunction(() => /Recommended: turn to/.test(document.getElementById('turning-answer').textContent));
      // A bad step is refused under its field, naming its range; the calculator is untouched.
      await page.fill('#step_mm', '0');
      await page.waitForFunction(() => document.getElementById('step_mm-err').textContent.length > 0);
      assert.match(await page.textContent('#step_mm-err'), /candidate step must be between 0\.01 and 50 mm/);
      assert.match(await page.textContent('#turning-answer'), /No plan/);
      assert.equal(await page.getAttribute('#step_mm', 'aria-invalid'), 'true');
      assert.match(await page.textContent('.verdict .verdict-lead'), /^880 mm at 300 km\/h/);
      await page.fill('#step_mm', '0.5');
      // A cut below the limit diameter.
      await page.fill('#min_cut_mm', '60');
      await page.waitForFunction(() => document.getElementById('min_cut_mm-err').textContent.includes('below its limit diameter'));
      await page.fill('#min_cut_mm', '6');
      await page.waitForFunction(() => document.getElementById('min_cut_mm-err').textContent === '');
      const ms = await page.evaluate(() => {
        const wp = window.wheelPolygon.wasm;
        const calc = Object.fromEntries(wp.calculatorFields().map((f) => [f.key, document.getElementById(f.key).value]));
        const plan = { min_cut_mm: '6', max_extra_cut_mm: '20', step_mm: '0.05', plan_speeds_kmh: '300, 250, 200', rule: 'pays-back' };
        wp.planTurning(calc, plan);
        const t0 = performance.now();
        for (let i = 0; i < 5; i += 1) wp.planTurning(calc, plan);
        return (performance.now() - t0) / 5;
      });
      console.log(`# in-browser: re-profiling plan of 401 candidates at 3 speeds in ${ms.toFixed(1)} ms`);
      assert.ok(Number.isFinite(ms));
    }
    assert.deepEqual(problems, []);
    await context.close();
  }
});
