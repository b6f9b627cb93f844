// Page test of the predicted-polygons panel: polygons at the paper's Figure 7
// speeds in the Web Worker (progress, cancel, errors that keep the inputs and the
// last results), the speed sweep's heat map, exports, and the in-browser timings
// of the speed targets.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import { startServer, openPage, shots, loadFull } from './harness.mjs';

let env;
before(async () => { env = await startServer(); });
after(async () => { await env?.stop(); });

async function ready(page) {
  await page.waitForFunction(() => window.wheelPolygon?.wheelsetReady === true, null, { timeout: 30000 });
}

test('Figure 7 polygons in the worker, with progress, cancel and errors', async () => {
  const { page, context, problems } = await openPage(env, '?open=all');
  await ready(page);
  // The paper's speeds at D = 920 mm; 263 km/h is the model's own v_23.
  await page.fill('#wear_speeds_kmh', '240, 262, 263, 335');
  await page.click('#wear-run');
  await page.waitForFunction(() => window.wheelPolygon.wearReady === true, null, { timeout: 120000 });
  const rows = await page.$$eval('#wear-table tbody tr', (rs) => rs.map((r) => [...r.cells].map((c) => c.textContent)));
  assert.equal(rows.length, 4);
  const orders = rows.map((r) => Number(r[3]));
  assert.deepEqual(orders.slice(1), [23, 23, 18], `${orders}`);
  const amps = rows.map((r) => Number(r[4]));
  assert.ok(amps[0] < amps[2] / 3, `240 km/h ${amps[0]} against 263 km/h ${amps[2]}`);
  // Each polygon says its speed, ratio, order and exaggeration.
  const caps = await page.$$eval('#wear-polars figcaption', (cs) => cs.map((c) => c.textContent));
  assert.equal(caps.length, 4);
  assert.ok(/v = 263 km\/h · f1\/f2 = 2[23]\.\d\d · N = 23 · .* wear × /.test(caps[2]), caps[2]);
  assert.ok((await page.textContent('#wear-law')).includes('K_w = 5.300e-9'));
  const spectraText = await page.$$eval('#wear-spectra svg text', (ts) => ts.map((t) => t.textContent.trim()));
  assert.ok(spectraText.includes('Amplitude (µm)') && spectraText.includes('263 km/h'));
  // Exports: profiles and the first speed's time histories.
  const [dl] = await Promise.all([page.waitForEvent('download'), page.click('#wear-export-profiles')]);
  assert.equal(dl.suggestedFilename(), 'predicted-profiles.csv');
  const [hist] = await Promise.all([page.waitForEvent('download'), page.click('#wear-export-history')]);
  assert.ok(hist.suggestedFilename().startsWith('time-histories-240'));
  await (await page.$('#wear-panel')).screenshot({ path: path.join(shots, 'page-wear.png') });

  // A bad input: a readable message, the input kept, the last results still there.
  await page.fill('#wear_eccentricity_mm', '-3');
  await page.click('#wear-run');
  await page.waitForFunction(() => document.getElementById('wear_eccentricity_mm-err').textContent !== '', null, { timeout: 30000 });
  assert.ok((await page.textContent('#wear_eccentricity_mm-err')).includes('eccentricity must be between 0 and 10 mm'));
  assert.equal(await page.inputValue('#wear_eccentricity_mm'), '-3');
  assert.equal((await page.$$('#wear-polars figure')).length, 4);
  await page.fill('#wear_eccentricity_mm', '0.1');
  await page.fill('#wear_revolutions', 'many');
  await page.click('#wear-run');
  assert.ok((await page.textContent('#wear_revolutions-err')).includes('whole number'));
  await page.fill('#wear_revolutions', '20');

  // Cancel a long run: the buttons come back and the results stay.
  await page.fill('#wear_speeds_kmh', '240, 250, 260, 270, 280, 290, 300, 310');
  await page.click('#wear-run');
  await page.waitForFunction(() => Number(document.getElementById('wear-progress').value) > 0, null, { timeout: 30000 });
  const status = await page.textContent('#wear-progress-text');
  assert.ok(/%/.test(status), status);
  assert.equal(await page.textContent('#wear-status'), 'Starting…', 'progress steps are not announced');
  await page.click('#wear-cancel');
  assert.ok((await page.textContent('#wear-status')).startsWith('Cancelled'));
  assert.equal(await page.isDisabled('#wear-run'), false);
  assert.equal((await page.$$('#wear-polars figure')).length, 4);
  assert.deepEqual(problems, []);
  await context.close();
});

test('speed sweep heat map in the feedback mode, and the in-browser timings', async () => {
  const { page, context, problems } = await openPage(env, '?open=all');
  await ready(page);
  await page.selectOption('#wear_mode', 'feedback');
  await page.selectOption('#wear_engine', 'frequency');
  const t0 = Date.now();
  await page.click('#wear-sweep-run');
  await page.waitForFunction(() => window.wheelPolygon.wearSweepReady === true, null, { timeout: 120000 });
  const sweepSeconds = (Date.now() - t0) / 1000;
  const s = await page.evaluate(() => window.wheelPolygon.wear.sweep);
  assert.equal(s.speeds_kmh.length, 111);
  const at = (v) => s.dominant_order[s.speeds_kmh.findIndex((x) => Math.abs(x - v) < 1e-9)];
  assert.equal(at(263), 23);
  assert.equal(at(336), 18);
  const labels = await page.$$eval('#wear-map svg text', (ts) => ts.map((t) => t.textContent.trim()));
  assert.ok(labels.includes('Speed (km/h)') && labels.includes('Order (lobes)') && labels.includes('dB re 1 µm'));
  assert.ok(labels.some((t) => t.startsWith('v23 = 263')), labels.join('|'));
  await (await page.$('#wear-map')).screenshot({ path: path.join(shots, 'page-wear-sweep.png') });
  // The targets, measured in this browser (reported, not asserted):
  // one simulated second at 2e-5 s, and the feedback sweep above.
  // One simulated second: a paper-mode prediction at 300 km/h of 29 revolutions
  // (29 × π × 0.92 m / 83.3 m/s = 1.006 s at the form's 2e-5 s step), as the page runs it.
  await loadFull(page); // the Worker's module, on the page's thread
  const sim = await page.evaluate(() => {
    const wp = window.wheelPolygonFull;
    const table = window.wheelPolygon.wheelset.table;
    const form = Object.fromEntries(wp.wearFields('paper').map((f) => [f.key, f.default]));
    Object.assign(form, { wear_mode: 'paper', wear_speeds_kmh: '300', wear_revolutions: '29', wear_distance_km: '' });
    const job = new wp.PolygonsJob(table, form, 920);
    const t = performance.now();
    while (job.step(() => {})) { /* one speed */ }
    const ms = performance.now() - t;
    job.free();
    return { ms, seconds: (29 * Math.PI * 0.92) / (300 / 3.6) };
  });
  console.log(`# in-browser: ${sim.seconds.toFixed(3)} s simulated (steps of 2e-5 s, with the wear mapping) in ${sim.ms.toFixed(0)} ms; feedback sweep 240-350 km/h at 1 km/h (frequency engine) in ${sweepSeconds.toFixed(1)} s`);
  assert.deepEqual(problems, []);
  await context.close();
});
