// Page test of the wheelset panel: model tables, modes, mode shape, Campbell
// diagram and its crossings against the calculator, presets, load/save, errors.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { writeFileSync, readFileSync, mkdtempSync, mkdirSync } from 'node:fs';
import path from 'node:path';
import os from 'node:os';
import { startServer, openPage, shots, loadFull } from './harness.mjs';

let env;
before(async () => { env = await startServer(); });
after(async () => { await env?.stop(); });

async function ready(page) {
  await page.waitForFunction(() => window.wheelPolygon?.wheelsetReady === true, null, { timeout: 30000 });
}

test('modes, shape and Campbell diagram of the default wheelset', async () => {
  const { page, context, problems } = await openPage(env, '?open=all');
  await ready(page);
  const rows = await page.$$eval('#modes-table tbody tr', (rs) => rs.map((r) => [...r.cells].map((c) => c.textContent)));
  assert.equal(rows.length, 12);
  // At 300 km/h on 920 mm wheels, on the track, the third bending pair is 581.24 / 581.76 Hz
  // (docs/wheelset.md; the free rotor's gyroscopic split was 578.7 / 584.0 Hz).
  const b3 = rows.filter((r) => r[0].endsWith('bending 3')).map((r) => Number(r[2]));
  assert.equal(b3.length, 2);
  assert.ok(b3.every((f) => f > 575 && f < 590), `${b3}`);
  // Issue 14: the constant frequency is shown as calibrated to field data, with the calibration.
  const basis = await page.textContent('#f1-basis');
  // Issue 25: 581.6 Hz is the paper's beam-model value (its Figure 8), not a measurement.
  assert.match(basis, /calibrated to the paper's beam-model constant frequency \(581\.6 Hz/);
  assert.match(basis, /575\.6–580\.1 Hz/);
  assert.match(basis, /295\.4 mm/);
  assert.match(basis, /469\.3 Hz/);
  const labels = await page.$$eval('#campbell svg text', (ts) => ts.map((t) => t.textContent.trim()));
  assert.ok(labels.includes('vertical bending 3'));
  assert.ok(labels.includes('N=18'));
  const shapeTitle = await page.$$eval('#mode-shape svg text', (ts) => ts.map((t) => t.textContent.trim()));
  assert.ok(shapeTitle.some((t) => /bending 3 — 58\d\.\d Hz/.test(t)), `${shapeTitle}`);
  // Crossings against the calculator's table: within 1.5 % (the mode moves from 580 to ≈584 Hz).
  const crossings = await page.$$eval('#crossings-table tbody tr', (rs) => rs.map((r) => [...r.cells].map((c) => Number(c.textContent))));
  assert.ok(crossings.length >= 10);
  for (const [n, v, f, calc] of crossings) {
    assert.ok(Math.abs(v - calc) / calc < 0.015, `order ${n}: ${v} vs ${calc}`);
    // The table shows v to 0.1 km/h and f to 0.1 Hz: each rounding half a digit.
    const rounding = 0.05 + (0.05 * Math.PI * 0.92 * 3.6) / n;
    assert.ok(Math.abs(v - (Math.PI * 0.92 * f * 3.6) / n) <= rounding + 1e-9, `order ${n}: v_N = π D f / N`);
  }
  const axleLabels = await page.$$eval('#axle svg text', (ts) => ts.map((t) => t.textContent.trim()));
  assert.equal(axleLabels.filter((t) => t === '20 MN/m').length, 2);
  // Clicking a mode shows its shape.
  await page.click('#modes-table tbody tr:nth-child(1)');
  const first = await page.$$eval('#mode-shape svg text', (ts) => ts.map((t) => t.textContent.trim()));
  assert.ok(first.some((t) => /^(longitudinal|vertical) bending 1 — /.test(t)), `${first}`);
  await (await page.$('#wheelset-panel')).screenshot({ path: path.join(shots, 'wheelset.png') });
  assert.deepEqual(problems, []);
  await context.close();
});

test("use the model's f1 in the calculator", async () => {
  const { page, context, problems } = await openPage(env, '?open=all');
  await ready(page);
  const label = await page.textContent('#use-model-f1');
  assert.match(label, /^Use 58\d\.\d Hz/);
  await page.click('#use-model-f1');
  const f = Number(await page.inputValue('#frequencies_hz'));
  assert.ok(f > 575 && f < 590, `${f}`);
  assert.match(await page.textContent('.verdict .verdict-text'), /^order /);
  assert.deepEqual(problems, []);
  await context.close();
});

test('editing, presets, bad values, save and load', async () => {
  const { page, context, problems } = await openPage(env, '?open=all');
  await ready(page);
  await page.click('#model-editor summary');
  // A bad node number is reported and marked; the last results stay.
  const before3 = await page.$$eval('#modes-table tbody tr', (rs) => rs.length);
  await page.fill('input[data-table="disks"][data-row="0"][data-key="node"]', '99');
  await page.waitForFunction(() => document.getElementById('model-err').textContent.length > 0);
  assert.match(await page.textContent('#model-err'), /disks\[0\]\.node: node must be between 0 and 14/);
  assert.equal(await page.getAttribute('input[data-table="disks"][data-row="0"][data-key="node"]', 'aria-invalid'), 'true');
  assert.equal(await page.$$eval('#modes-table tbody tr', (rs) => rs.length), before3);
  await page.fill('input[data-table="disks"][data-row="0"][data-key="node"]', '2');
  await page.waitForFunction(() => document.getElementById('model-err').textContent === '');
  // The equal-diameter preset moves the third vertical bending down to ≈469 Hz at standstill,
  // so the calculator's speed is set to a crawl to read standstill-like modes.
  await page.selectOption('#preset', 'equal-diameter');
  await page.waitForFunction(() => [...document.querySelectorAll('#modes-table tbody tr')]
    .some((r) => r.cells[0].textContent.endsWith('bending 3') && Number(r.cells[2].textContent) < 500));
  // Save, then load the saved file back.
  const [dl] = await Promise.all([page.waitForEvent('download'), page.click('#save-model')]);
  const saved = JSON.parse(readFileSync(await dl.path(), 'utf8'));
  assert.equal(saved.shaft[1].outer_diameter_m, 0.19);
  await page.selectOption('#preset', 'default');
  const dir = mkdtempSync(path.join(os.tmpdir(), 'wp-model-'));
  const file = path.join(dir, 'model.json');
  writeFileSync(file, JSON.stringify(saved));
  await page.setInputFiles('#model-file', file);
  // The loaded model's cell, or the message that says why it was not loaded (a CI run
  // once timed out here with no clue: the state is now reported either way).
  const cellSel = 'input[data-table="shaft"][data-row="1"][data-key="outer_diameter_mm"]';
  const loaded = await page.waitForFunction((sel) => {
    const v = Number(document.querySelector(sel).value);
    const err = document.getElementById('model-err').textContent;
    return v === 190 || err ? { v, err } : null;
  }, cellSel, { timeout: 15000 }).then((h) => h.jsonValue()).catch(async (e) => ({
    timeout: String(e), v: await page.inputValue(cellSel), err: await page.textContent('#model-err'),
    status: await page.textContent('#model-status'), problems,
  }));
  assert.equal(loaded.v, 190, `the saved model did not load: ${JSON.stringify(loaded)}`);
  // A broken file gives a message and keeps the model.
  writeFileSync(file, '{"name": 1}');
  await page.setInputFiles('#model-file', file);
  await page.waitForFunction(() => document.getElementById('model-err').textContent.includes('model file is not valid'));
  assert.deepEqual(problems, []);
  await context.close();
});

test('measured: wheelset modes and a 100-speed Campbell diagram in Chromium', async () => {
  const { page, context, problems } = await openPage(env, '?open=all');
  await ready(page);
  await loadFull(page); // the Worker's module, on the page's thread
  const t = await page.evaluate(() => {
    const wp = window.wheelPolygonFull;
    const table = window.wheelPolygon.wheelset.table;
    const time = (fn, n) => { fn(); const t0 = performance.now(); for (let i = 0; i < n; i += 1) fn(); return (performance.now() - t0) / n; };
    // The Wheelset handle, as the page's Worker holds it (the table parsed once).
    const w = new wp.Wheelset(table);
    const out = {
      standstill: time(() => w.modes(0, 920, 12, false), 10),
      at300: time(() => w.modes(300, 920, 12, false), 10),
      named300: time(() => w.modes(300, 920, 12, true), 5),
      campbell100: time(() => w.campbell(920, 1, 400, 100, 12, 15, 30), 2),
    };
    w.free();
    return out;
  });
  console.log(`# wheelset modal solve in Chromium: ${t.standstill.toFixed(1)} ms at standstill, ${t.at300.toFixed(1)} ms at 300 km/h (12 modes, with shapes; target 15 ms); ${t.named300.toFixed(1)} ms with standstill names`);
  console.log(`# 100-speed Campbell diagram in Chromium: ${t.campbell100.toFixed(0)} ms (12 modes; target 300 ms)`);
  assert.ok(Number.isFinite(t.campbell100));
  assert.deepEqual(problems, []);
  await context.close();
});
