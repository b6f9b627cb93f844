// A walk through every panel with valid and then invalid inputs. It fails on any
// console error or warning, uncaught exception, unhandled rejection or request off
// the page's origin; after each error the user's input must still be in its field
// and the last good result still on screen.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { writeFileSync, mkdtempSync } from 'node:fs';
import path from 'node:path';
import os from 'node:os';
import { startServer, openPage } from './harness.mjs';

let env;
before(async () => { env = await startServer(); });
after(async () => { await env?.stop(); });

const rows = (page, sel) => page.$$eval(`${sel} tbody tr`, (rs) => rs.length);

test('every panel, valid then invalid inputs, nothing leaks or breaks', async () => {
  const { page, context, problems } = await openPage(env, '?open=all');
  await page.evaluate(() => window.addEventListener('unhandledrejection', (e) => console.error(`unhandled rejection: ${e.reason}`)));
  await page.waitForFunction(() => window.wheelPolygon?.wheelsetReady === true, null, { timeout: 30000 });
  const dir = mkdtempSync(path.join(os.tmpdir(), 'wp-walk-'));

  // Calculator.
  const verdict = await page.textContent('#verdicts');
  assert.ok(verdict.length > 20);
  await page.fill('#diameter_mm', '9200');
  await page.waitForFunction(() => document.getElementById('diameter_mm-err').textContent !== '');
  assert.ok((await page.textContent('#diameter_mm-err')).includes('between 300 and 1500 mm, got 9200'));
  assert.equal(await page.inputValue('#diameter_mm'), '9200');
  assert.equal(await page.textContent('#verdicts'), verdict);
  await page.fill('#diameter_mm', '920');
  await page.waitForFunction(() => document.getElementById('diameter_mm-err').textContent === '');

  // Wheelset model: a bad section length.
  await page.click('#model-editor summary');
  const modes = await rows(page, '#modes-table');
  const cellSel = 'input[data-table="shaft"][data-row="3"]';
  await page.fill(cellSel, 'abc');
  await page.waitForFunction(() => document.getElementById('model-err').textContent !== '', null, { timeout: 10000 });
  assert.equal(await page.inputValue(cellSel), 'abc');
  assert.equal(await rows(page, '#modes-table'), modes);
  // Choosing a mode while the typed model is invalid shows the last valid model's shape.
  await page.click('#modes-table tbody tr:nth-child(2) button.mode');
  assert.equal(await page.getAttribute('#modes-table tbody tr:nth-child(2) button.mode', 'aria-pressed'), 'true');
  assert.ok(await page.$('#mode-shape svg'));
  await page.fill(cellSel, '0.1');
  await page.waitForFunction(() => document.getElementById('model-err').textContent === '', null, { timeout: 10000 });

  // Measured profile: a good file, then a broken one.
  let csv = 'angle_deg,deviation_um\n';
  for (let k = 0; k < 360; k++) csv += `${k},${(20 * Math.cos((20 * k * Math.PI) / 180)).toFixed(4)}\n`;
  writeFileSync(path.join(dir, 'good.csv'), csv);
  writeFileSync(path.join(dir, 'bad.csv'), 'angle_deg,deviation_um\n0,<img src=x onerror=alert(1)>\n');
  await page.setInputFiles('#profile-file', path.join(dir, 'good.csv'));
  await page.waitForFunction(() => document.querySelectorAll('#orders-table tbody tr').length > 0);
  const orderRows = await rows(page, '#orders-table');
  await page.setInputFiles('#profile-file', path.join(dir, 'bad.csv'));
  await page.waitForFunction(() => document.getElementById('profile-err').textContent !== '');
  assert.ok((await page.textContent('#profile-err')).includes('line 2'));
  assert.equal(await page.$$eval('#profile-err img', (x) => x.length), 0, 'file text is never inserted as HTML');
  // The previous file's results would pass for this file's: they are cleared, and said so.
  assert.ok(orderRows > 0);
  assert.equal(await rows(page, '#orders-table'), 0);
  assert.match(await page.textContent('#profile-summary'), /could not be read: the results of the previous file were cleared/);
  assert.equal(await page.isDisabled('#export-spectrum'), true);

  // Fleet: a good table, then a broken one.
  await page.click('#fleet-run');
  await page.waitForFunction(() => document.querySelectorAll('#fleet-table tbody tr').length > 0);
  const fleetRows = await rows(page, '#fleet-table');
  const broken = 'wheel_id,diameter_mm,speed_kmh\nA,banana,300\n';
  await page.fill('#fleet-text', broken);
  await page.click('#fleet-run');
  await page.waitForFunction(() => document.getElementById('fleet-err').textContent !== '');
  assert.equal(await page.inputValue('#fleet-text'), broken);
  assert.ok(fleetRows > 0);
  assert.equal(await rows(page, '#fleet-table'), 0, 'the old ranking is not left as if it were this file\'s');
  assert.match(await page.textContent('#fleet-status'), /No ranking/);
  assert.equal(await page.isDisabled('#fleet-export'), true);

  // Predicted polygons: one quick run, then a bad value.
  await page.fill('#wear_speeds_kmh', '300');
  await page.fill('#wear_revolutions', '4');
  await page.click('#wear-run');
  await page.waitForFunction(() => window.wheelPolygon.wearReady === true, null, { timeout: 60000 });
  await page.fill('#wear_band_mm', '0');
  await page.click('#wear-run');
  await page.waitForFunction(() => document.getElementById('wear_band_mm-err').textContent !== '', null, { timeout: 30000 });
  assert.ok((await page.textContent('#wear_band_mm-err')).includes('wear band width'));
  assert.equal(await page.inputValue('#wear_band_mm'), '0');
  assert.equal(await rows(page, '#wear-table'), 1);
  await page.fill('#wear_sweep_step_kmh', '0');
  await page.click('#wear-sweep-run');
  assert.ok((await page.textContent('#wear_sweep_from_kmh-err')).includes('speed step'));

  assert.deepEqual(problems, []);
  await context.close();
});
