// Page test of the fleet's speed advice (issue 13): a generated fleet loaded through
// the fleet panel's file input; the sentence against a direct count of the closed
// form (on: some whole N with |f1 − N v/(π D)| ≤ tol; near: not on, within 2 tol),
// the chart, field errors under their fields, the CSV download, the keyboard, and
// the panel at 390 px without horizontal scroll.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { writeFileSync, readFileSync, mkdtempSync } from 'node:fs';
import path from 'node:path';
import os from 'node:os';
import { startServer, openPage, shots } from './harness.mjs';

let env;
before(async () => { env = await startServer(); });
after(async () => { await env?.stop(); });

// 80 wheels, diameters 830 … 920 mm, speeds 260 … 330 km/h, by a simple rule.
const wheels = Array.from({ length: 80 }, (_, i) => [830 + ((i * 37) % 91) + 0.5, 260 + ((i * 13) % 71)]);

function fleetFile() {
  const dir = mkdtempSync(path.join(os.tmpdir(), 'wp-advice-'));
  const file = path.join(dir, 'depot-fleet.csv');
  writeFileSync(file, `wheel_id,diameter_mm,speed_kmh\n${wheels.map(([d, v], i) => `A${i},${d},${v}`).join('\n')}\n`);
  return file;
}

function status(d, v, f1, tol) {
  const f2 = v / 3.6 / (Math.PI * d / 1000);
  let off = Infinity;
  for (let n = 1; n <= Math.ceil((f1 + 2 * tol) / f2) + 1; n += 1) off = Math.min(off, Math.abs(f1 - n * f2));
  return off <= tol ? 'on' : off <= 2 * tol ? 'near' : 'clear';
}

// The expected sentence for speeds from..to (count of them) at 580 ± 5 Hz.
function expected(from, to, count) {
  const speeds = wheels.map((w) => w[1]).sort((a, b) => a - b);
  const median = (speeds[speeds.length / 2 - 1] + speeds[speeds.length / 2]) / 2;
  const rows = Array.from({ length: count }, (_, k) => {
    const v = from + ((to - from) * k) / (count - 1);
    const c = { on: 0, near: 0, clear: 0 };
    for (const [d] of wheels) c[status(d, v, 580, 5)] += 1;
    return { v, ...c };
  });
  const fewest = Math.min(...rows.map((r) => r.on));
  const best = rows.filter((r) => r.on === fewest)
    .sort((a, b) => Math.abs(a.v - median) - Math.abs(b.v - median) || a.v - b.v)[0];
  const t = (x) => String(Math.round(x * 10) / 10);
  return { rows, text: `Fewest wheels on a band at ${t(best.v)} km/h: ${best.on} on, ${best.near} near, ${best.clear} clear (fleet median ${t(median)} km/h).` };
}

test('the speed advice of a loaded fleet: sentence, chart, errors, CSV', async () => {
  const { page, context, problems } = await openPage(env, '?open=all', { width: 1366, height: 1000 });
  // The form starts from the module's catalogue.
  assert.deepEqual(await page.$eval('#advice-form', () => ['advice_from_kmh', 'advice_to_kmh', 'advice_count']
    .map((k) => document.getElementById(k).value)), ['200', '350', '31']);
  assert.match(await page.getAttribute('#advice_count', 'title'), /Allowed: between 1 and 601/);
  await page.setInputFiles('#fleet-file', fleetFile());
  await page.waitForFunction(() => document.querySelectorAll('#fleet-table tbody tr').length === 80);
  const want = expected(200, 350, 31);
  await page.waitForFunction((t) => document.getElementById('advice-text').textContent === t, want.text, { timeout: 10000 });
  // Each wheel's status in the table, by the same rule.
  const shown = await page.$$eval('#fleet-table tbody tr', (rs) => rs.map((r) => [r.cells[1].textContent, r.cells[2].textContent, r.cells[8].textContent]));
  for (const [d, v, s] of shown) {
    const w = wheels.find(([wd, wv]) => wd.toFixed(1) === d && String(wv) === v);
    assert.equal(s, status(w[0], w[1], 580, 5), `${d} mm ${v} km/h`);
  }
  // The chart: its axis titles, the best and median marks.
  const labels = await page.$$eval('#advice-chart svg text', (ts) => ts.map((t) => t.textContent.trim()));
  assert.ok(labels.includes('Cruise speed (km/h)') && labels.includes('Wheels'), `${labels}`);
  assert.ok(labels.some((l) => l.startsWith('best ')) && labels.some((l) => l.startsWith('median ')), `${labels}`);
  // The CSV download: the rows of the direct count.
  const [dl] = await Promise.all([page.waitForEvent('download'), page.click('#advice-export')]);
  assert.equal(dl.suggestedFilename(), 'speed-advice.csv');
  const lines = readFileSync(await dl.path(), 'utf8').trim().split('\n');
  assert.equal(lines[1], 'speed_kmh,wheels_on,wheels_near,wheels_clear');
  assert.deepEqual(lines.slice(2), want.rows.map((r) => `${r.v},${r.on},${r.near},${r.clear}`));
  await (await page.$('#fleet-panel')).screenshot({ path: path.join(shots, 'fleet-advice-1366.png') });
  // A bad field: its message under it, marked invalid, the old advice gone.
  await page.fill('#advice_count', 'many');
  await page.click('#advice-run');
  assert.match(await page.textContent('#advice_count-err'), /number of speeds must be a number between 1 and 601/);
  assert.equal(await page.getAttribute('#advice_count', 'aria-invalid'), 'true');
  assert.equal(await page.textContent('#advice_from_kmh-err'), '');
  assert.equal(await page.$$eval('#advice-chart svg', (s) => s.length), 0);
  assert.ok(await page.isDisabled('#advice-export'));
  await page.fill('#advice_to_kmh', '250');
  await page.fill('#advice_from_kmh', '300');
  await page.fill('#advice_count', '11');
  await page.click('#advice-run');
  assert.match(await page.textContent('#advice_to_kmh-err'), /must rise/);
  // By keyboard: Enter in a field asks again; decimal commas are read.
  await page.fill('#advice_from_kmh', '262,5');
  await page.fill('#advice_to_kmh', '312,5');
  await page.focus('#advice_count');
  await page.keyboard.press('Enter');
  const again = expected(262.5, 312.5, 11);
  await page.waitForFunction((t) => document.getElementById('advice-text').textContent === t, again.text);
  assert.equal(await page.getAttribute('#advice_to_kmh', 'aria-invalid'), null);
  assert.equal(await page.$$eval('#advice-chart svg', (s) => s.length), 1);
  assert.deepEqual(problems, []);
  await context.close();
});

test('the fleet panel with its advice fits 390 px', async () => {
  const { page, context, problems } = await openPage(env, '?open=all', { width: 390, height: 900 });
  await page.setInputFiles('#fleet-file', fleetFile());
  await page.waitForFunction(() => /^Fewest wheels/.test(document.getElementById('advice-text').textContent), null, { timeout: 10000 });
  const { scroll, client, chart } = await page.evaluate(() => ({
    scroll: document.documentElement.scrollWidth,
    client: document.documentElement.clientWidth,
    chart: document.querySelector('#advice-chart svg').getBoundingClientRect().right,
  }));
  assert.ok(scroll <= client, `the page scrolls sideways: ${scroll} > ${client}`);
  assert.ok(chart <= client, `the chart ends at ${chart} px`);
  await (await page.$('#fleet-panel')).screenshot({ path: path.join(shots, 'fleet-advice-390.png') });
  assert.deepEqual(problems, []);
  await context.close();
});
