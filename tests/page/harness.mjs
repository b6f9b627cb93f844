// Shared by the page tests: serves www/ on 127.0.0.1 and opens pages in Debian's
// Chromium that record console errors, uncaught exceptions and off-origin requests.
import { spawn } from 'node:child_process';
import { mkdtempSync, writeFileSync } from 'node:fs';
import os from 'node:os';
import net from 'node:net';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
export const www = path.join(root, 'www');
export const shots = path.join(root, 'target');

function freePort() {
  return new Promise((resolve, reject) => {
    const s = net.createServer();
    s.listen(0, '127.0.0.1', () => { const { port } = s.address(); s.close(() => resolve(port)); });
    s.on('error', reject);
  });
}

async function waitForServer(url, ms = 10000) {
  const t0 = Date.now();
  for (;;) {
    try { const r = await fetch(url); if (r.ok) return; } catch { /* not yet */ }
    if (Date.now() - t0 > ms) throw new Error(`server at ${url} did not start`);
    await new Promise((r) => setTimeout(r, 100));
  }
}

// Serves `dir` (www/ by default) on a free port of 127.0.0.1.
export async function serve(dir = www, file = 'index.html') {
  const port = await freePort();
  const base = `http://127.0.0.1:${port}`;
  const server = spawn('python3', ['-m', 'http.server', String(port), '--bind', '127.0.0.1', '--directory', dir],
    { stdio: 'ignore' });
  await waitForServer(`${base}/${file}`);
  const exited = new Promise((r) => server.once('exit', r));
  return { base, stop: async () => { server.kill(); await exited; } };
}

export async function startServer(dir = www) {
  const { base, stop: stopServer } = await serve(dir);
  const browser = await chromium.launch({
    executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
    args: ['--no-sandbox', '--disable-gpu', '--disable-dev-shm-usage', '--disable-background-networking',
      '--disable-component-update', '--disable-sync', '--no-first-run', '--disable-quic'],
  });
  return { base, browser, stopServer, stop: async () => { await browser.close(); await stopServer(); } };
}

// `viewport` opens the page at that size from the start (a reload to resize would abort
// the first load's requests, the favicon's among them, and report them as failures).
export async function openPage({ base, browser }, query = '', viewport = { width: 1280, height: 1100 }) {
  const context = await browser.newContext({ viewport, acceptDownloads: true });
  const page = await context.newPage();
  const problems = [];
  page.on('console', (m) => { if (m.type() === 'error' || m.type() === 'warning') problems.push(`console ${m.type()}: ${m.text()}`); });
  page.on('pageerror', (e) => problems.push(`uncaught: ${e.message}`));
  page.on('request', (r) => {
    const u = r.url();
    if (!u.startsWith(base) && !u.startsWith('blob:') && !u.startsWith('data:')) problems.push(`off-origin request: ${u}`);
  });
  page.on('requestfailed', (r) => {
    // A reload (the CSP test's, to install its listener first) aborts the browser's own
    // favicon fetch of the first load: not a failure of the page.
    if (r.url().endsWith('/favicon.svg') && r.failure()?.errorText === 'net::ERR_ABORTED') return;
    problems.push(`request failed: ${r.url()} (${r.failure()?.errorText ?? '?'})`);
  });
  await page.goto(`${base}/index.html${query}`);
  await page.waitForFunction(() => window.wheelPolygon?.ready === true, null, { timeout: 15000 });
  // The danger map is drawn in the frame after the verdicts and tables.
  await page.waitForFunction(() => window.wheelPolygon.updates === 0 || window.wheelPolygon.chartDrawn === window.wheelPolygon.updates);
  return { page, context, problems };
}


// Loads the full module (pkg/full: the solving handles and Worker jobs, the whole API)
// into the page as `window.wheelPolygonFull`, beside the page's own module, for tests that
// call the Workers' exports on the page's thread.
export async function loadFull(page) {
  await page.evaluate(async () => {
    if (window.wheelPolygonFull) return;
    const m = await import('./pkg/full/wheel_polygon.js');
    await m.default();
    window.wheelPolygonFull = m;
  });
}

// With the panels open: a measured profile loaded (a 20-lobe wheel), a quick polygon
// prediction at `speeds`, the Track section's coupled modes and the model editor open,
// so every panel shows results.
export async function fillPanels(page, speeds = '300') {
  await page.waitForFunction(() => window.wheelPolygon.wheelsetReady === true, null, { timeout: 30000 });
  const dir = mkdtempSync(path.join(os.tmpdir(), 'wp-panels-'));
  let csv = 'angle_deg,deviation_um\n';
  for (let k = 0; k < 360; k += 1) csv += `${k},${(20 * Math.cos((20 * k * Math.PI) / 180)).toFixed(4)}\n`;
  writeFileSync(path.join(dir, 'wheel.csv'), csv);
  await page.setInputFiles('#profile-file', path.join(dir, 'wheel.csv'));
  await page.waitForFunction(() => window.wheelPolygon.measuredReady === true);
  await page.fill('#wear_speeds_kmh', speeds);
  await page.fill('#wear_revolutions', '4');
  await page.click('#wear-run');
  await page.waitForFunction(() => window.wheelPolygon.wearReady === true, null, { timeout: 60000 });
  // The wheelset panel's Track section: coupled modes, their shapes and Table 3.
  await page.click('#track-run');
  await page.waitForFunction(() => window.wheelPolygon.trackReady === true, null, { timeout: 60000 });
  await page.click('#model-editor summary');
}
