// Page test of the measured-wheel and fleet panels: a synthetic profile loaded
// through the file input, its spectrum, predicted orders, alarms; the fleet table
// and the time to rank 10,000 wheels in Chromium.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { writeFileSync, mkdtempSync } from 'node:fs';
import path from 'node:path';
import os from 'node:os';
import { startServer, openPage, shots } from './harness.mjs';

let env;
before(async () => { env = await startServer(); });
after(async () => { await env?.stop(); });

function synthetic() {
  // 50 µm at order 3, a 20 dB order 20 (14.142 µm), two revolutions at 0.5°, shuffled.
  const rows = [];
  for (let k = 0; k < 1440; k += 1) {
    const deg = k * 0.5; const th = (deg * Math.PI) / 180;
    rows.push(`${deg},${(50 * Math.cos(3 * th) + 14.1421356 * Math.cos(20 * th)).toFixed(4)}`);
  }
  let seed = 7;
  for (let i = rows.length - 1; i > 0; i -= 1) {
    seed = (seed * 1103515245 + 12345) % 2147483648;
    const j = seed % (i + 1);
    [rows[i], rows[j]] = [rows[j], rows[i]];
  }
  return `angle_deg,deviation_um\n${rows.join('\n')}\n`;
}

test('a profile loaded through the file input shows its spectrum', async () => {
  const { page, context, problems } = await openPage(env, '?diameter_mm=915&speed_kmh=300&open=all');
  const dir = mkdtempSync(path.join(os.tmpdir(), 'wp-profile-'));
  const file = path.join(dir, 'wheel-17.csv');
  writeFileSync(file, synthetic());
  // The form starts from the module's catalogue, the wheel at the calculator's diameter.
  assert.deepEqual(await page.$eval('.measured-inputs', () => ['profile_diameter_mm', 'profile_max_order', 'profile_alarms']
    .map((k) => document.getElementById(k).value)), ['915', '60', '15-30: 20; 1-5: 30']);
  assert.match(await page.getAttribute('#profile_max_order', 'title'), /Allowed: between 1 and 359/);
  await page.fill('#profile_diameter_mm', '915');
  await page.setInputFiles('#profile-file', file);
  await page.waitForFunction(() => window.wheelPolygon?.measuredReady === true, null, { timeout: 15000 });
  const rows = await page.$$eval('#orders-table tbody tr', (rs) => rs.map((r) => [...r.cells].map((c) => c.textContent)));
  assert.equal(rows.length, 60);
  assert.equal(rows[2][2], '50.00'); // order 3 amplitude, µm
  assert.equal(rows[19][3], '20.0'); // order 20 level, dB re 1 µm
  assert.equal(rows[19][4], 'predicted'); // 915 mm at 300 km/h: order 20 (paper, Table 1)
  assert.match(await page.textContent('#profile-summary'), /1440 samples, 2 revolutions/);
  const barLabels = await page.$$eval('#profile-bars svg text', (ts) => ts.map((t) => t.textContent.trim()));
  assert.ok(barLabels.includes('predicted N=20'), `${barLabels}`);
  const polar = await page.$$eval('#profile-polar svg text', (ts) => ts.map((t) => t.textContent.trim()));
  assert.ok(polar.some((t) => t.startsWith('Measured profile, deviation ×')));
  // The default alarm "15-30: 20" is not exceeded at 20.0 dB; "15-30: 15" is.
  await page.fill('#profile_alarms', '15-30: 15');
  await page.waitForFunction(() => document.querySelectorAll('#exceed-table tbody tr').length === 1);
  assert.equal(await page.$eval('#exceed-table tbody tr td', (td) => td.textContent), '20');
  await page.fill('#profile_alarms', 'rubbish');
  assert.match(await page.textContent('#profile_alarms-err'), /alarm levels look like/);
  // Each bad field under its own input, marked invalid; the rest stay clear.
  await page.fill('#profile_max_order', '20.5');
  assert.match(await page.textContent('#profile_max_order-err'), /highest order must be a whole number between 1 and 359 lobes/);
  assert.equal(await page.getAttribute('#profile_max_order', 'aria-invalid'), 'true');
  assert.match(await page.textContent('#profile_alarms-err'), /alarm levels look like/);
  assert.equal(await page.textContent('#profile_diameter_mm-err'), '');
  await page.fill('#profile_max_order', '60');
  await page.fill('#profile_alarms', '15-30: 15');
  await page.waitForFunction(() => document.getElementById('profile_max_order-err').textContent === ''
    && document.querySelectorAll('#exceed-table tbody tr').length === 1);
  const [dl] = await Promise.all([page.waitForEvent('download'), page.click('#export-spectrum')]);
  assert.equal(dl.suggestedFilename(), 'order-spectrum.csv');
  await (await page.$('#measured-panel')).screenshot({ path: path.join(shots, 'measured.png') });
  // A malformed file: a line-numbered error, and the last file's spectrum is cleared
  // (it would pass for this file's), saying so.
  writeFileSync(file, 'angle_deg,deviation_um\n0,1\n0.5,oops\n');
  await page.setInputFiles('#profile-file', file);
  await page.waitForFunction(() => document.getElementById('profile-err').textContent.length > 0);
  assert.match(await page.textContent('#profile-err'), /line 3: column 'deviation_um': 'oops' is not a number/);
  assert.equal((await page.$$eval('#orders-table tbody tr', (rs) => rs.length)), 0);
  assert.match(await page.textContent('#profile-summary'), /the results of the previous file were cleared/);
  assert.deepEqual(problems, []);
  await context.close();
});

test('the fleet table ranks, sorts, filters; 10,000 wheels are timed', async () => {
  const { page, context, problems } = await openPage(env, '?open=all');
  await page.waitForFunction(() => document.querySelectorAll('#fleet-table tbody tr').length === 5);
  const first = await page.$eval('#fleet-table tbody tr td', (td) => td.textContent);
  assert.match(first, /^EMU-0101-1[LR]$/); // on order 20's line at 300 km/h
  await page.fill('#fleet-filter', '0103');
  assert.equal(await page.$$eval('#fleet-table tbody tr', (r) => r.length), 1);
  await page.fill('#fleet-filter', '');
  await page.click('#fleet-table th[data-key="diameter_mm"]');
  assert.equal(await page.$eval('#fleet-table tbody tr td:nth-child(2)', (td) => td.textContent), '915.0');
  // A new f1 in the calculator re-ranks the fleet at it.
  assert.match(await page.textContent('#fleet-status'), /at f1 = 580 Hz/);
  await page.fill('#frequencies_hz', '570');
  await page.waitForFunction(() => /at f1 = 570 Hz/.test(document.getElementById('fleet-status').textContent));
  await page.fill('#frequencies_hz', '580');
  await page.waitForFunction(() => /at f1 = 580 Hz/.test(document.getElementById('fleet-status').textContent));
  await page.fill('#fleet-text', 'wheel_id,diameter_mm,speed_kmh\nX,9200,300\n');
  await page.click('#fleet-run');
  assert.match(await page.textContent('#fleet-err'), /line 2: wheel diameter must be between 300 and 1500 mm, got 9200/);
  const t = await page.evaluate(() => {
    const rows = ['wheel_id,diameter_mm,speed_kmh,measured_order,measured_level_db'];
    for (let i = 0; i < 10000; i += 1) rows.push(`W${i},${830 + (i % 900) / 10},${250 + (i % 11) * 10},${18 + (i % 4)},${i % 25}`);
    const text = rows.join('\n');
    const wp = window.wheelPolygon.wasm;
    new wp.FleetTable(text, 580).free();
    const n = 5; const t0 = performance.now();
    for (let i = 0; i < n; i += 1) { const t = new wp.FleetTable(text, 580); t.view('risk', true, '', 200); t.free(); }
    const compute = (performance.now() - t0) / n;
    document.getElementById('fleet-text').value = text;
    const t1 = performance.now();
    document.getElementById('fleet-run').click();
    return { compute, full: performance.now() - t1, shown: document.querySelectorAll('#fleet-table tbody tr').length };
  });
  console.log(`# fleet of 10,000 wheels in Chromium: ${t.compute.toFixed(1)} ms to parse, rank and take the first 200 rows, ${t.full.toFixed(1)} ms with the table update (target 100 ms)`);
  assert.equal(t.shown, 200);
  assert.deepEqual(problems, []);
  await context.close();
});

// The spreadsheet corpus (crates/app/tests/data, issue 12) through the page's file inputs: a
// German Excel export (Windows-1252, ';', decimal commas, CRLF) and Excel's "Unicode
// text" (UTF-16 LE, tabs) give the plain file's spectrum and fleet, as on the command line.
test('spreadsheet exports read through the page as the plain file', async () => {
  const { page, context, problems } = await openPage(env, '?diameter_mm=915&speed_kmh=300&open=all');
  const data = path.resolve(path.dirname(new URL(import.meta.url).pathname), '..', '..', 'crates', 'app', 'tests', 'data');
  const spectrumOf = async (name) => {
    await page.evaluate(() => { window.wheelPolygon.measuredReady = false; });
    await page.setInputFiles('#profile-file', path.join(data, name));
    await page.waitForFunction(() => window.wheelPolygon?.measuredReady === true
      || document.getElementById('profile-err').textContent !== '', null, { timeout: 15000 });
    assert.equal(await page.textContent('#profile-err'), '', `${name} was not read`);
    return page.$$eval('#orders-table tbody tr', (rs) => rs.map((r) => [...r.cells].slice(0, 4).map((c) => c.textContent)));
  };
  const plain = await spectrumOf('profile-plain.csv');
  assert.ok(plain.length > 10);
  for (const name of ['profile-excel-de.csv', 'profile-unicode-text.txt', 'profile-utf16be.csv', 'profile-utf8-bom.csv']) {
    assert.deepEqual(await spectrumOf(name), plain, name);
  }
  const fleetOf = async (name) => {
    await page.setInputFiles('#fleet-file', path.join(data, name));
    await page.waitForFunction(() => document.querySelectorAll('#fleet-table tbody tr').length > 0
      || document.getElementById('fleet-err').textContent !== '', null, { timeout: 15000 });
    assert.equal(await page.textContent('#fleet-err'), '', `${name} was not read`);
    const rows = await page.$$eval('#fleet-table tbody tr', (rs) => rs.map((r) => [...r.cells].map((c) => c.textContent)));
    await page.$eval('#fleet-table', (t) => t.tBodies[0].replaceChildren());
    return rows;
  };
  const fleet = await fleetOf('fleet-plain.csv');
  assert.ok(fleet.some((r) => r.some((c) => c.includes('Tz 401 "Süd", axle 1'))), JSON.stringify(fleet));
  for (const name of ['fleet-excel-de.csv', 'fleet-unicode-text.txt']) {
    assert.deepEqual(await fleetOf(name), fleet, name);
  }
  assert.deepEqual(problems, []);
  await context.close();
});
