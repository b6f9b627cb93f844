// Keyboard only: with every panel open and filled, Tab reaches every control of the page
// (inputs, selects, buttons, file buttons, the mode names, the fleet's sort headers, the
// predicted wheels), each shows a focus ring, and the keys operate them: Enter or Space
// opens a panel, chooses a mode, sorts the fleet, picks a predicted wheel; Escape closes
// the print dialog and gives the focus back.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { startServer, openPage, fillPanels } from './harness.mjs';

let env;
before(async () => { env = await startServer(); });
after(async () => { await env?.stop(); });

// A name for the focused element, and whether a focus ring shows on it (or, for a
// file input hidden inside its label, on the label).
const focused = () => {
  const e = document.activeElement;
  if (!e || e === document.body) return null;
  const ringed = (x) => { const s = getComputedStyle(x); return s.outlineStyle !== 'none' && parseFloat(s.outlineWidth) >= 1; };
  const ring = ringed(e) || (e.type === 'file' && ringed(e.closest('label'))) || (e.closest('.with-unit') && ringed(e.closest('.with-unit')));
  return { key: e.dataset.testKey, ring };
};

test('Tab reaches and shows every control; the keys operate them', async () => {
  const { page, context, problems } = await openPage(env, '', { width: 1366, height: 900 });
  // Open every panel from the keyboard: Tab to the first toggle, then Enter / Space.
  await page.focus('.panel-toggles button[data-panel="wheelset"]');
  await page.keyboard.press('Enter');
  assert.equal(await page.getAttribute('.panel-toggles button[data-panel="wheelset"]', 'aria-expanded'), 'true');
  assert.equal(await page.evaluate(() => document.activeElement.id), 'wheelset-title', 'the opened panel takes the focus');
  for (const name of ['wear', 'measured', 'fleet']) {
    await page.focus(`.panel-toggles button[data-panel="${name}"]`);
    await page.keyboard.press('Space');
  }
  assert.deepEqual(await page.$$eval('.panel-toggles button', (bs) => bs.map((b) => b.getAttribute('aria-expanded'))), ['true', 'true', 'true', 'true']);
  await page.waitForFunction(() => /open=wheelset,wear,measured,fleet/.test(location.search), null, { timeout: 5000 });
  await page.waitForFunction(() => window.wheelPolygon.wheelsetReady === true
    && document.querySelectorAll('#fleet-table tbody tr').length > 0, null, { timeout: 30000 });
  await fillPanels(page, '300, 320');
  await page.mouse.click(5, 5);

  // Every control that is shown and enabled, tagged so the walk can name it.
  const wanted = await page.evaluate(() => {
    const sel = 'input:not([type=hidden]), select, textarea, button, summary, a[href], [tabindex="0"]';
    return [...document.querySelectorAll(sel)]
      .filter((e) => !e.disabled && !e.closest('[hidden], dialog:not([open]), #print-sheet')
        && (e.getClientRects().length > 0 || (e.type === 'file' && e.closest('label').getClientRects().length > 0)))
      .map((e, i) => { e.dataset.testKey = `${i}:${e.tagName.toLowerCase()}${e.id ? `#${e.id}` : ''}${e.className ? `.${String(e.className).split(' ')[0]}` : ''}`; return e.dataset.testKey; });
  });
  assert.ok(wanted.length > 150, `only ${wanted.length} controls found`);
  const reached = new Set();
  const noRing = [];
  await page.evaluate(() => document.activeElement?.blur());
  for (let i = 0; i < wanted.length + 40; i += 1) {
    await page.keyboard.press('Tab');
    const f = await page.evaluate(focused);
    if (!f?.key) continue;
    if (reached.has(f.key)) break;
    reached.add(f.key);
    if (!f.ring) noRing.push(f.key);
  }
  const missed = wanted.filter((k) => !reached.has(k));
  assert.deepEqual(missed, [], 'controls Tab never reaches');
  assert.deepEqual(noRing, [], 'controls that show no focus ring');
  console.log(`# keyboard: ${reached.size} controls reached by Tab, each with a focus ring`);

  // Enter on a mode's name chooses it.
  const mode = '#modes-table tbody tr:nth-child(3) button.mode';
  await page.focus(mode);
  await page.keyboard.press('Enter');
  assert.equal(await page.getAttribute(mode, 'aria-pressed'), 'true');
  // Enter on a sort header sorts by it; again reverses.
  const th = '#fleet-table th[data-key="diameter_mm"]';
  await page.focus(`${th} button`);
  await page.keyboard.press('Enter');
  assert.equal(await page.getAttribute(th, 'aria-sort'), 'descending');
  await page.keyboard.press('Enter');
  assert.equal(await page.getAttribute(th, 'aria-sort'), 'ascending');
  const ds = await page.$$eval('#fleet-table tbody tr td:nth-child(2)', (c) => c.map((x) => Number(x.textContent)));
  assert.deepEqual(ds, [...ds].sort((a, b) => a - b));
  // Space on the second predicted wheel shows its order spectrum.
  await page.focus('#wear-polars figure:nth-child(2)');
  await page.keyboard.press('Space');
  await page.waitForFunction(() => /320 km\/h/.test(document.querySelector('#wear-orders svg')?.textContent ?? ''));
  // The print dialog: Enter opens it, Escape closes it and the focus returns.
  await page.focus('.print-button[data-job="calculator"]');
  await page.keyboard.press('Enter');
  await page.waitForSelector('#print-dialog[open]');
  assert.equal(await page.evaluate(() => document.activeElement.id), 'report_vehicle');
  await page.keyboard.press('Escape');
  await page.waitForSelector('#print-dialog:not([open])', { state: 'attached' });
  assert.equal(await page.evaluate(() => document.activeElement.dataset.job), 'calculator');
  // Closing a panel from its toggle.
  await page.focus('.panel-toggles button[data-panel="fleet"]');
  await page.keyboard.press('Enter');
  assert.equal(await page.isVisible('#fleet-panel'), false);
  assert.deepEqual(problems, []);
  await context.close();
});
