// Accessibility: an axe-core scan (the npm package pinned in package.json) of the page as
// it starts, with every panel open and filled with results, and with input errors shown,
// at a phone's and a desk's width. No serious or critical violation may remain.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { startServer, openPage, fillPanels } from './harness.mjs';

const axeSource = readFileSync(createRequire(import.meta.url).resolve('axe-core/axe.min.js'), 'utf8');

let env;
before(async () => { env = await startServer(); });
after(async () => { await env?.stop(); });

// axe runs through the DevTools protocol (page.evaluate), which the page's CSP does not
// govern, so the page is scanned under its real policy.
async function scan(page, what) {
  await page.evaluate(axeSource);
  const result = await page.evaluate(async () => {
    const r = await window.axe.run(document, { resultTypes: ['violations'] });
    return r.violations.map((v) => ({ id: v.id, impact: v.impact, help: v.help, nodes: v.nodes.slice(0, 4).map((n) => n.target.join(' ')) }));
  });
  const serious = result.filter((v) => v.impact === 'serious' || v.impact === 'critical');
  const minor = result.filter((v) => !serious.includes(v));
  console.log(`# axe ${what}: ${serious.length} serious or critical, ${minor.length} minor or moderate`
    + (minor.length ? ` (${minor.map((v) => v.id).join(', ')})` : ''));
  assert.deepEqual(serious, [], `${what}: ${JSON.stringify(serious, null, 1)}`);
}

for (const [width, height] of [[390, 844], [1366, 900]]) {
  test(`axe finds no serious violation at ${width} px`, async () => {
    const { page, context, problems } = await openPage(env, '', { width, height });
    await scan(page, `${width} px, as it starts`);

    // Every panel open, with results.
    for (const b of await page.$$('.panel-toggles button')) await b.click();
    await fillPanels(page, '300');
    await page.evaluate(() => {
      for (const e of document.querySelectorAll('body *')) if (getComputedStyle(e).contentVisibility === 'auto') e.style.contentVisibility = 'visible';
    });
    await scan(page, `${width} px, every panel open with results`);

    // Errors shown beside their fields.
    await page.fill('#diameter_mm', '9200');
    await page.fill('#wear_band_mm', '0');
    await page.click('#wear-run');
    await page.waitForFunction(() => document.getElementById('wear_band_mm-err').textContent !== '');
    await scan(page, `${width} px, with input errors`);

    // The print dialog.
    await page.click('.print-button[data-job="calculator"]');
    await page.waitForSelector('#print-dialog[open]');
    await scan(page, `${width} px, print dialog open`);
    assert.deepEqual(problems, []);
    await context.close();
  });
}
