// Offline after one visit: the service worker keeps every file the page, its Workers
// and the docs viewer need. The server is then stopped (no network at all) and the page
// reloads, answers, and runs a polygon prediction in its wear worker. A new build shows
// the "new version available" notice and, on Reload, replaces the old cache.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { cpSync, mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { startServer, openPage, www } from './harness.mjs';

let env;
let dir;
before(async () => {
  // A copy of www/, so the update test can change the build without touching the tree.
  dir = mkdtempSync(path.join(os.tmpdir(), 'wp-offline-'));
  cpSync(www, dir, { recursive: true });
  env = await startServer(dir);
});
after(async () => { await env?.stop(); });

async function controlled(page) {
  await page.waitForFunction(() => window.wheelPolygon.offlineReady === true && navigator.serviceWorker.controller !== null,
    null, { timeout: 30000 });
}

test('after one visit the page reloads, answers and predicts polygons with no network', async () => {
  const { page, context, problems } = await openPage(env, '?open=wear&diameter_mm=915');
  await controlled(page);
  const cached = await page.evaluate(async () => {
    const names = await caches.keys();
    const c = await caches.open(names[0]);
    return { names, files: (await c.keys()).map((r) => new URL(r.url).pathname.replace(/^\//, '')) };
  });
  assert.equal(cached.names.length, 1);
  assert.match(cached.names[0], /^wheel-polygon-[0-9a-f]{16}$/);
  for (const f of ['index.html', 'main.js', 'wear-worker.js', 'track-worker.js', 'lib/job.js', 'lib/worker.js', 'lib/dom.js', 'wheelset-worker.js', 'pkg/wheel_polygon.js',
    'pkg/wheel_polygon_bg.wasm', 'pkg/full/wheel_polygon.js', 'pkg/full/wheel_polygon_bg.wasm', 'style.css', 'manifest.webmanifest', 'icon-192.png', 'docs/wear.md']) {
    assert.ok(cached.files.includes(f), `${f} is not kept for offline use (kept: ${cached.files.join(', ')})`);
  }

  // Everything the first visit loads has arrived (the page's Workers fetch the module
  // themselves, outside the service worker that did not control them yet): only then
  // the network goes, so no request of the first visit is cut off half-way.
  await page.waitForFunction(() => window.wheelPolygon?.ready === true,
    null, { timeout: 30000 });
  await page.waitForLoadState('networkidle');
  // No network: the server is gone and the browser is offline.
  await env.stopServer();
  await context.setOffline(true);
  await page.reload();
  await page.waitForFunction(() => window.wheelPolygon?.ready === true, null, { timeout: 15000 });
  assert.match(await page.textContent('#verdicts'), /order/);
  assert.equal(await page.inputValue('#diameter_mm'), '915', 'the view in the link survives');
  assert.equal(await page.isVisible('#wear-panel'), true, 'the open panel is remembered');
  await page.fill('#wear_speeds_kmh', '300');
  await page.fill('#wear_revolutions', '4');
  await page.click('#wear-run');
  await page.waitForFunction(() => window.wheelPolygon.wearReady === true || document.getElementById('wear-err').textContent !== '',
    null, { timeout: 60000 });
  assert.equal(await page.textContent('#wear-err'), '');
  assert.equal(await page.$$eval('#wear-table tbody tr', (r) => r.length), 1);

  // The docs the page links to open offline too.
  await page.goto(page.url().replace(/index\.html.*$/, 'doc.html?name=wear'));
  await page.waitForFunction(() => document.getElementById('doc-text').textContent.length > 200);
  assert.match(await page.textContent('#doc-title'), /docs\/wear\.md/);
  assert.deepEqual(problems, []);
  await context.close();
});

test('a new build shows "new version available" and Reload swaps the cache', async () => {
  const restarted = await startServer(dir);
  try {
    const { page, context, problems } = await openPage(restarted, '');
    await controlled(page);
    const [oldName] = await page.evaluate(() => caches.keys());
    assert.equal(await page.isVisible('#update-notice'), false);
    // A new build: another id in the service worker's list.
    const file = path.join(dir, 'pkg', 'precache.js');
    writeFileSync(file, readFileSync(file, 'utf8').replace(/"build": "[0-9a-f]+"/, '"build": "00000000000000aa"'));
    await page.evaluate(() => window.wheelPolygon.serviceWorker.update());
    await page.waitForSelector('#update-notice:not([hidden])', { timeout: 30000 });
    assert.match(await page.textContent('#update-notice'), /new version/);
    await Promise.all([page.waitForNavigation(), page.click('#update-reload')]);
    await page.waitForFunction(() => window.wheelPolygon?.ready === true, null, { timeout: 15000 });
    await page.waitForFunction(async () => (await caches.keys()).join() === 'wheel-polygon-00000000000000aa', null, { timeout: 15000 });
    assert.notEqual(oldName, 'wheel-polygon-00000000000000aa');
    assert.equal(await page.isVisible('#update-notice'), false);
    assert.deepEqual(problems, []);
    await context.close();
  } finally {
    await restarted.stop();
  }
});
