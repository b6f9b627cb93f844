// The page at the widths depot staff meet it on: a phone (320 and 390 px), a tablet
// (768 px), a depot PC (1366 px) and a wide screen (1920 px). At each: the calculator's
// answer is there with the defaults (verdict, both tables, the danger map), no field
// shows an error, no chart reports a failure, nothing makes the page scroll sideways,
// and the console stays clean. Screenshots of 390, 768 and 1366 px go to target/.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { mkdtempSync, writeFileSync } from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { startServer, openPage, shots } from './harness.mjs';

let env;
let profile;
before(async () => {
  env = await startServer();
  let csv = 'angle_deg,deviation_um\n';
  for (let k = 0; k < 360; k += 1) csv += `${k},${(20 * Math.cos((20 * k * Math.PI) / 180)).toFixed(4)}\n`;
  profile = path.join(mkdtempSync(path.join(os.tmpdir(), 'wp-layout-')), 'wheel.csv');
  writeFileSync(profile, csv);
});
after(async () => { await env?.stop(); });

const WIDTHS = [[320, 640], [390, 844], [768, 1024], [1366, 900], [1920, 1080]];

for (const [width, height] of WIDTHS) {
  test(`at ${width} px the answer shows and nothing scrolls sideways`, async () => {
    const { page, context, problems } = await openPage(env, '?open=all', { width, height });
    await page.waitForFunction(() => window.wheelPolygon?.ready === true
      && window.wheelPolygon.chartDrawn === window.wheelPolygon.updates
      && window.wheelPolygon.wheelset?.pending === null && window.wheelPolygon.wheelsetReady === true, null, { timeout: 30000 });
    // The model editor open: its three tables must not overlap (at 768 px the Supports
    // table was drawn over the Disks table).
    await page.click('#model-editor summary');
    await page.evaluate(() => document.getElementById('model-editor').scrollIntoView());
    // A measured profile too: its charts must draw at this width.
    await page.setInputFiles('#profile-file', profile);
    await page.waitForFunction(() => window.wheelPolygon.measuredReady === true
      || document.getElementById('profile-err').textContent !== '');
    // Panels below the first screen skip layout until scrolled to (content-visibility:
    // auto): lay every one out, so their width is measured and they show in the screenshot.
    await page.evaluate(() => {
      for (const e of document.querySelectorAll('body *')) {
        if (getComputedStyle(e).contentVisibility === 'auto') e.style.contentVisibility = 'visible';
      }
    });
    const seen = await page.evaluate(() => {
      const errors = [...document.querySelectorAll('.error, .chart-error')].filter((e) => e.textContent.trim())
        .map((e) => `${e.id || e.className}: ${e.textContent.trim()}`);
      const invalid = [...document.querySelectorAll('[aria-invalid="true"]')].map((e) => e.id);
      // The widest elements past the right edge, to say what overflows.
      const vw = document.documentElement.clientWidth;
      const over = [...document.querySelectorAll('body *')]
        .filter((e) => e.getBoundingClientRect().right > vw + 0.5 && getComputedStyle(e).position !== 'absolute'
          && !e.closest('.scroll-x') && !e.closest('svg') && e.getClientRects().length)
        .slice(0, 8)
        .map((e) => `${e.tagName.toLowerCase()}${e.id ? `#${e.id}` : ''}${e.className ? `.${String(e.className).split(' ')[0]}` : ''}`
          + ` in #${e.parentElement?.closest('[id]')?.id ?? '?'} → ${Math.round(e.getBoundingClientRect().right)} px`);
      return {
        scrollWidth: document.documentElement.scrollWidth,
        clientWidth: vw,
        errors,
        invalid,
        over,
        verdicts: document.querySelectorAll('#verdicts .verdict').length,
        speeds: document.querySelectorAll('#speeds-table tbody tr').length,
        chartTexts: document.querySelectorAll('#chart svg text').length,
        campbell: document.querySelectorAll('#campbell svg').length,
        // Each model cell that shows in its box can be clicked: nothing lies over it.
        overlaps: [...document.querySelectorAll('.model-tables input')].filter((e) => {
          const r = e.getBoundingClientRect();
          const box = e.closest('.scroll-x').getBoundingClientRect();
          const [x, y] = [r.left + r.width / 2, r.top + r.height / 2];
          if (x < box.left || x > box.right || y < 0 || y > window.innerHeight) return false; // scrolled out of its box or off screen
          return document.elementFromPoint(x, y) !== e;
        }).map((e) => e.getAttribute('aria-label')),
      };
    });
    assert.deepEqual(seen.errors, [], `errors shown at ${width} px`);
    assert.deepEqual(seen.overlaps, [], `model cells covered by something else at ${width} px`);
    assert.deepEqual(seen.invalid, [], `fields marked invalid at ${width} px`);
    assert.ok(seen.verdicts >= 1 && seen.speeds > 0, `no answer at ${width} px: ${JSON.stringify(seen)}`);
    assert.ok(seen.chartTexts > 0 && seen.campbell === 1, `charts missing at ${width} px`);
    assert.ok(seen.scrollWidth <= seen.clientWidth, `the page scrolls sideways at ${width} px: `
      + `${seen.scrollWidth} px of content in ${seen.clientWidth} px; past the edge: ${seen.over.join(', ')}`);
    if ([390, 768, 1366].includes(width)) {
      const file = path.join(shots, `page-${width}.png`);
      await page.screenshot({ path: file, fullPage: true });
      console.log(`# screenshot ${file}`);
    }
    assert.deepEqual(problems, []);
    await context.close();
  });
}

test('a chart that cannot be drawn says so in its own box and the answer stays', async () => {
  const { page, context, problems } = await openPage(env);
  // The module refuses a chart over its largest side; the page asks for one here.
  await page.evaluate(() => {
    const wp = window.wheelPolygon.wasm;
    window.wheelPolygon.chartOverride = () => { throw wp.dangerMapSvg({}, 1e9, 1e9); };
  });
  await page.fill('#speed_kmh', '250');
  await page.waitForFunction(() => document.querySelector('#chart .chart-error')?.textContent.length > 0, null, { timeout: 10000 });
  assert.match(await page.textContent('#chart .chart-error'), /The danger map could not be drawn/);
  assert.equal(await page.$$eval('[aria-invalid="true"]', (es) => es.length), 0, 'no field is blamed for the chart');
  assert.ok((await page.$$eval('#speeds-table tbody tr', (rs) => rs.length)) > 0, 'the tables stay');
  assert.deepEqual(problems, []);
  await context.close();
});

test('the answer comes first and the engineering panels wait to be opened', async () => {
  for (const [width, height] of [[390, 844], [1366, 900]]) {
    const { page, context, problems } = await openPage(env, '', { width, height });
    const seen = await page.evaluate(() => ({
      verdictTop: document.getElementById('verdicts').getBoundingClientRect().top,
      formTop: document.getElementById('inputs').getBoundingClientRect().top,
      shown: [...document.querySelectorAll('#wheelset-panel, #wear-panel, #measured-panel, #fleet-panel')].filter((p) => !p.hidden).length,
      length: document.documentElement.scrollHeight,
    }));
    console.log(`# page length at ${width} px with the panels closed: ${seen.length} px`);
    assert.equal(seen.shown, 0);
    assert.ok(seen.verdictTop < height, `at ${width} px the verdict starts ${seen.verdictTop} px down, below the first screen`);
    if (width < 760) assert.ok(seen.verdictTop < seen.formTop, 'on a phone the verdict comes before the form');
    await context.close();
    assert.deepEqual(problems, []);
  }
});
