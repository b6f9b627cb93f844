// Page test of the wheelset panel's Track section (issue 15): the coupled modes of the
// wheelsets on the paper's flexible track and the Table 3 comparison, computed in the
// Worker (no long task on the page's main thread), the mode table with its labels, the
// mode-shape chart, errors beside their fields, cancel, keyboard-only use, screenshots
// at a phone's, a tablet's and a desk's width, and the solve's time in Chromium.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { writeFileSync, mkdtempSync } from 'node:fs';
import path from 'node:path';
import os from 'node:os';
import { startServer, openPage, shots, loadFull } from './harness.mjs';

let env;
before(async () => { env = await startServer(); });
after(async () => { await env?.stop(); });

async function ready(page) {
  await page.waitForFunction(() => window.wheelPolygon?.wheelsetReady === true, null, { timeout: 30000 });
}

async function compute(page) {
  await page.evaluate(() => { window.wheelPolygon.trackReady = false; });
  await page.click('#track-run');
  await page.waitForFunction(() => window.wheelPolygon.trackReady === true || document.getElementById('track-err').textContent !== '', null, { timeout: 60000 });
  assert.equal(await page.textContent('#track-err'), '');
}

const rowsOf = (page, sel) => page.$$eval(`${sel} tbody tr`, (rs) => rs.map((r) => [...r.cells].map((c) => c.textContent.trim())));
const chartTexts = (page) => page.$$eval('#coupled-shape svg text', (ts) => ts.map((t) => t.textContent.trim()));

test('coupled modes, their shapes and Table 3, computed in the Worker', async () => {
  const { page, context, problems } = await openPage(env, '?open=wheelset', { width: 1366, height: 900 });
  await ready(page);
  // Long tasks on the main thread while the Worker solves: none may hold the page.
  await page.evaluate(() => {
    window.longTasks = [];
    new PerformanceObserver((l) => { for (const e of l.getEntries()) window.longTasks.push(e.duration); }).observe({ type: 'longtask' });
  });
  await compute(page);
  const longest = await page.evaluate(() => Math.max(0, ...window.longTasks));
  assert.ok(longest < 150, `a ${longest.toFixed(0)} ms task on the main thread`);

  const rows = await rowsOf(page, '#coupled-table');
  assert.equal(rows.length, 20);
  for (const [label, f, fd, zeta, ws, tr] of rows) {
    assert.ok(label.length > 5, `a mode without a label: ${label}`);
    assert.ok(Number(f) > 300 && Number(f) < 1000, `${label}: ${f} Hz`);
    assert.ok(Number.isFinite(Number(fd)) && Number.isFinite(Number(zeta)));
    assert.ok(Math.abs(Number(ws) + Number(tr) - 100) < 0.2, `${label}: energy ${ws} + ${tr} %`);
  }
  assert.equal(new Set(rows.map((r) => r[0])).size, rows.length, 'the labels are unique');
  assert.ok(rows.some((r) => /rail/.test(r[0])), 'a mode names the rails');
  assert.ok(rows.some((r) => /wheelset/.test(r[0])), 'a mode names a wheelset');
  // Both flexible: several coupled modes between 565 and 592 Hz, as in the paper.
  assert.ok(rows.filter((r) => Number(r[1]) >= 565 && Number(r[1]) <= 592).length >= 2, JSON.stringify(rows.map((r) => r[1])));
  assert.match(await page.textContent('#coupled-title'), /flexible wheelset, flexible track, 2 wheelsets/);
  assert.match(await page.textContent('#track-rotation-words'), /standstill/);

  // The shape chart: both panels, their axes in metres, the chosen mode in the title.
  let texts = await chartTexts(page);
  for (const t of ['Axle position (m)', 'Along the track (m)', 'Deflection (normalised)', 'left rail vertical']) assert.ok(texts.includes(t), `${t} in ${texts}`);
  // At first the most coupled mode (the largest smaller share) is chosen.
  const first = await page.$eval('#coupled-table tbody tr.selected button', (b) => b.textContent);
  const coupledMost = await page.evaluate(() => {
    const share = (m) => Math.min(m.wheelset_energy_fraction, m.track_energy_fraction);
    return window.wheelPolygon.track.coupled.modes.reduce((best, m) => (share(m) > share(best) ? m : best)).label;
  });
  assert.equal(first, coupledMost);
  assert.ok(texts.some((t) => t.startsWith(`${first} — `) && t.endsWith(' Hz')), `${texts}`);
  await page.click('#coupled-table tbody tr:nth-child(3)');
  texts = await chartTexts(page);
  assert.ok(texts.some((t) => t.startsWith(`${rows[2][0]} — `)), `${texts}`);
  assert.equal(await page.getAttribute('#coupled-table tbody tr:nth-child(3) button', 'aria-pressed'), 'true');

  // Table 3: eight modes in each of the four cases, the paper's beside the product's.
  const t3 = await rowsOf(page, '#table3-table');
  assert.equal(t3.length, 8);
  for (const r of t3) assert.equal(r.length, 9);
  assert.deepEqual(t3.map((r) => r[5]), ['565.42', '580.73', '583.07', '584.48', '585.47', '586.78', '591.33', '621.80']);
  assert.equal(t3[0][1], '519.40');
  for (const r of t3) for (const k of [2, 4, 6, 8]) assert.ok(Number(r[k]) > 300 && Number(r[k]) < 1000, `product ${r[k]}`);
  const heads = await page.$$eval('#table3-table th[scope="colgroup"]', (hs) => hs.map((h) => h.textContent));
  assert.deepEqual(heads, ['rigid wheelset, flexible track', 'flexible wheelset, rigid track', 'flexible wheelset, flexible track',
    'flexible wheelset, flexible track, turning at 180 rad/s']);
  const basis = await page.textContent('#table3-basis');
  assert.match(basis, /solid finite-element model/);
  assert.match(basis, /beam model/);
  assert.match(await page.textContent('#table3-basis-more'), /Timoshenko beam/);
  assert.match(await page.textContent('#table3-band'), /565 and 592 Hz/);

  // The in-browser time of one coupled solve of the default case: the Worker's own
  // measure, and the same solve on the page's thread (this test's measure only).
  const workerMs = await page.evaluate(() => window.wheelPolygon.track.solveMs);
  await loadFull(page); // the Worker's module, on the page's thread
  const pageMs = await page.evaluate(() => {
    const wp = window.wheelPolygonFull;
    const table = window.wheelPolygon.wheelset.table;
    const track = wp.defaultTrackJson();
    // coupledPanel times its own solve (solveMs), apart from drawing the shapes.
    wp.coupledPanel(table, track, {}, null, null, 800);
    let ms = 0;
    for (let i = 0; i < 3; i += 1) ms += wp.coupledPanel(table, track, {}, null, null, 800).solveMs;
    return ms / 3;
  });
  console.log(`# coupled solve of the default case (flexible, standstill, 20 modes) in Chromium: ${workerMs.toFixed(0)} ms in the Worker (first), ${pageMs.toFixed(0)} ms (mean of 3, warm); target 300 ms`);
  assert.ok(Number.isFinite(workerMs) && workerMs > 0);

  // Another case: the rigid wheelset on the flexible track, turning; its rows and title change.
  await page.selectOption('#track_case', 'rigid_wheelset');
  await page.selectOption('#track_rotation', 'spin');
  await compute(page);
  assert.match(await page.textContent('#coupled-title'), /rigid wheelset, flexible track/);
  assert.match(await page.textContent('#track-rotation-words'), /180 rad\/s/);
  const rigid = await rowsOf(page, '#coupled-table');
  assert.ok(rigid.length > 0 && rigid.some((r) => Number(r[5]) > 50), 'the track holds the energy');
  assert.deepEqual(problems, []);
  await context.close();
});

test('errors beside their fields; a bad track file; cancel', async () => {
  const { page, context, problems } = await openPage(env, '?open=wheelset');
  await ready(page);
  await page.selectOption('#track_rotation', 'spin');
  await page.fill('#track_speed_rad_s', '5000');
  await page.fill('#track_count', '0');
  await page.click('#track-run');
  await page.waitForFunction(() => document.getElementById('track_speed_rad_s-err').textContent !== '');
  assert.match(await page.textContent('#track_speed_rad_s-err'), /rad\/s/);
  assert.equal(await page.getAttribute('#track_speed_rad_s', 'aria-invalid'), 'true');
  assert.match(await page.textContent('#track_count-err'), /number of modes/);
  assert.equal(await page.textContent('#track-status'), 'Not computed.');
  assert.equal(await page.$$eval('#coupled-table tbody tr', (r) => r.length), 0);

  // A track file with a bad fastener width is refused with a message naming the field.
  const dir = mkdtempSync(path.join(os.tmpdir(), 'wp-track-'));
  const track = JSON.parse(await page.evaluate(() => window.wheelPolygon.wasm.defaultTrackJson()));
  track.fastener.width_m = -1;
  writeFileSync(path.join(dir, 'bad.json'), JSON.stringify(track));
  await page.setInputFiles('#track-file', path.join(dir, 'bad.json'));
  await page.waitForFunction(() => document.getElementById('track-err').textContent !== '');
  assert.match(await page.textContent('#track-err'), /track file was not loaded.*width/);
  writeFileSync(path.join(dir, 'broken.json'), '{"name": 1');
  await page.setInputFiles('#track-file', path.join(dir, 'broken.json'));
  await page.waitForFunction(() => /not loaded/.test(document.getElementById('track-err').textContent));
  // A good one loads and names itself.
  track.fastener.width_m = 0.17;
  writeFileSync(path.join(dir, 'mine.json'), JSON.stringify(track));
  await page.setInputFiles('#track-file', path.join(dir, 'mine.json'));
  await page.waitForFunction(() => /mine\.json/.test(document.getElementById('track-name').textContent));

  // Corrected, the run starts; cancelled, the Worker is stopped and a new run works.
  await page.fill('#track_speed_rad_s', '180');
  await page.fill('#track_count', '8');
  await page.click('#track-run');
  assert.equal(await page.getAttribute('#track_speed_rad_s', 'aria-invalid'), null);
  await page.click('#track-cancel');
  assert.match(await page.textContent('#track-status'), /^Cancelled/);
  assert.equal(await page.isDisabled('#track-run'), false);
  await compute(page);
  assert.equal(await page.$$eval('#coupled-table tbody tr', (r) => r.length), 8);
  assert.deepEqual(problems, []);
  await context.close();
});

test('keyboard only: choose the case, compute, choose a mode', async () => {
  const { page, context, problems } = await openPage(env, '?open=wheelset');
  await ready(page);
  await page.focus('#track_case');
  await page.keyboard.press('ArrowDown'); // rigid track
  assert.equal(await page.inputValue('#track_case'), 'rigid_track');
  await page.keyboard.press('Tab');
  assert.equal(await page.evaluate(() => document.activeElement.id), 'track_rotation');
  // The spin field is skipped while unused; the count takes Enter to compute.
  await page.keyboard.press('Tab');
  assert.equal(await page.evaluate(() => document.activeElement.id), 'track_count');
  await page.keyboard.press('Enter');
  await page.waitForFunction(() => window.wheelPolygon.trackReady === true, null, { timeout: 60000 });
  assert.match(await page.textContent('#coupled-title'), /flexible wheelset, rigid track/);
  await page.focus('#coupled-table tbody tr:nth-child(1) button');
  await page.keyboard.press('Tab');
  await page.keyboard.press('Space');
  assert.equal(await page.getAttribute('#coupled-table tbody tr:nth-child(2) button', 'aria-pressed'), 'true');
  await page.keyboard.press('Tab');
  await page.keyboard.press('Enter');
  assert.equal(await page.getAttribute('#coupled-table tbody tr:nth-child(3) button', 'aria-pressed'), 'true');
  assert.deepEqual(problems, []);
  await context.close();
});

for (const [width, height] of [[390, 844], [768, 1024], [1366, 900]]) {
  test(`the Track section lays out at ${width} px`, async () => {
    const { page, context, problems } = await openPage(env, '?open=wheelset', { width, height });
    await ready(page);
    await compute(page);
    const over = await page.evaluate(() => document.documentElement.scrollWidth - document.documentElement.clientWidth);
    assert.ok(over <= 0, `the page scrolls sideways by ${over} px`);
    const box = await page.evaluate(() => {
      const s = document.getElementById('coupled-shape').getBoundingClientRect();
      const sec = document.getElementById('track-section').getBoundingClientRect();
      return { shape: s.width, section: sec.width, right: s.right, secRight: sec.right };
    });
    assert.ok(box.shape > 250 && box.right <= box.secRight + 1, JSON.stringify(box));
    await (await page.$('#track-section')).screenshot({ path: path.join(shots, `track-${width}.png`) });
    assert.deepEqual(problems, []);
    await context.close();
  });
}

test('the track receptance: chart, peaks, CSV and errors by their fields', async () => {
  const { page, context, problems } = await openPage(env, '?open=wheelset', { width: 1366, height: 900 });
  await ready(page);
  const receptance = async () => {
    await page.evaluate(() => { window.wheelPolygon.receptanceReady = false; });
    await page.click('#receptance-run');
    await page.waitForFunction(() => window.wheelPolygon.receptanceReady === true || document.getElementById('receptance-status').textContent === 'Not computed.', null, { timeout: 30000 });
  };
  // The fields come from the module's catalogue.
  assert.equal(await page.inputValue('#track_receptance_hz'), '20:3000:300');
  assert.equal(await page.inputValue('#track_receptance_position'), 'mid_span');
  const t0 = Date.now();
  await receptance();
  const ms = Date.now() - t0;
  const texts = await page.$$eval('#receptance-chart svg text', (ts) => ts.map((t) => t.textContent.trim()));
  assert.ok(texts.includes('Receptance (m/N)') && texts.includes('Frequency (Hz)'), JSON.stringify(texts.slice(0, 8)));
  assert.ok(texts.some((t) => /^Track receptance mid-span/.test(t)), JSON.stringify(texts.slice(0, 8)));
  // The paper's track (undamped pads given a run's damping, and said so): the
  // pinned–pinned peak near 1.05 kHz.
  const status = await page.textContent('#receptance-status');
  assert.match(status, /largest peaks: 10[4-7]\d Hz/);
  assert.match(status, /undamped/);
  const [download] = await Promise.all([page.waitForEvent('download'), page.click('#receptance-export')]);
  assert.equal(download.suggestedFilename(), 'track-receptance.csv');
  console.log(`# track receptance (300 frequencies, 30 m of rail) in the Worker, click to chart: ${ms} ms`);
  await (await page.$('#receptance-chart')).screenshot({ path: path.join(shots, 'track-receptance.png') });
  // Over a sleeper; then a bad field is marked where it was typed.
  await page.selectOption('#track_receptance_position', 'over_sleeper');
  await receptance();
  assert.ok((await page.$$eval('#receptance-chart svg text', (ts) => ts.map((t) => t.textContent))).some((t) => /over a sleeper/.test(t)));
  await page.fill('#track_receptance_hz', '3000:20:10');
  await receptance();
  assert.match(await page.textContent('#track_receptance_hz-err'), /frequencies must rise from START to STOP/);
  assert.equal(await page.getAttribute('#track_receptance_hz', 'aria-invalid'), 'true');
  assert.deepEqual(problems, []);
  await context.close();
});
