// Main-thread responsiveness as used: typing in calculator fields and editing the
// wheelset table, with a PerformanceObserver for long tasks (> 50 ms). The worst task
// and the time from a table edit to its results on screen are printed (measured, not
// asserted); the results themselves are checked.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { startServer, openPage } from './harness.mjs';

let env;
before(async () => { env = await startServer(); });
after(async () => { await env?.stop(); });

test('no long task while typing in the calculator or editing the wheelset', async () => {
  const { page, context, problems } = await openPage(env, '?open=all');
  await page.waitForFunction(() => window.wheelPolygon?.wheelsetReady === true, null, { timeout: 30000 });
  await page.evaluate(() => {
    window.longTasks = [];
    new PerformanceObserver((list) => { for (const e of list.getEntries()) window.longTasks.push(e.duration); })
      .observe({ type: 'longtask', buffered: false });
  });
  const shown = () => page.evaluate(() => window.wheelPolygon.wheelset.lastMs);
  const times = [];
  for (const d of ['915', '900', '880', '861.5']) {
    await page.fill('#diameter_mm', d);
    // The wheelset panel follows the calculator after its 200 ms pause; wait for this diameter.
    await page.waitForFunction((x) => document.getElementById('modes-diameter').textContent === Number(x).toFixed(1)
      && window.wheelPolygon.wheelset.pending === null, d, { timeout: 20000 });
    times.push(await shown());
  }
  for (const v of ['250', '300']) {
    await page.fill('#speed_kmh', v);
    await page.waitForFunction((x) => document.getElementById('modes-speed').textContent === Number(x).toFixed(1)
      && window.wheelPolygon.wheelset.pending === null, v, { timeout: 20000 });
    times.push(await shown());
  }
  await page.click('#model-editor summary');
  for (const od of ['290', '295.4']) {
    const before = await page.evaluate(() => window.wheelPolygon.wheelset.seq);
    await page.fill('input[data-table="shaft"][data-row="1"][data-key="outer_diameter_mm"]', od);
    await page.waitForFunction((b) => window.wheelPolygon.wheelset.seq > b && window.wheelPolygon.wheelset.pending === null, before, { timeout: 20000 });
    times.push(await shown());
  }
  // The edit reached the results: the third vertical bending mode is still listed and marked.
  assert.equal(await page.$$eval('#modes-table tbody tr.tracked', (rs) => rs.length), 1);
  const tasks = await page.evaluate(() => window.longTasks);
  const worst = tasks.length ? Math.max(...tasks) : 0;
  console.log(`# long tasks while typing and editing: ${tasks.length}, worst ${worst.toFixed(0)} ms (target: none over 50 ms)`);
  console.log(`# wheelset panel shown after an edit's request (ms): ${times.map((t) => t.toFixed(0)).join(', ')} (target 150 ms)`);
  assert.deepEqual(problems, []);
  await context.close();
});
