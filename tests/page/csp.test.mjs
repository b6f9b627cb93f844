// Page test of the Content-Security-Policy: at 1366 px every chart is drawn (danger
// map, axle, mode shape, Campbell diagram, the measured-wheel charts) with no
// `securitypolicyviolation` event, the policy has no 'unsafe-inline', and no chart SVG
// carries a style attribute. Also reports the time of each chart export in the page
// and how far the bundled text metrics (vendor/plotters/src/style/font/metrics.rs) are
// from the browser's own sans-serif font.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync, writeFileSync, mkdtempSync } from 'node:fs';
import path from 'node:path';
import os from 'node:os';
import { fileURLToPath } from 'node:url';
import { startServer, openPage } from './harness.mjs';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
let env;
before(async () => { env = await startServer(); });
after(async () => { await env?.stop(); });

function recordViolations() {
  window.__cspViolations = [];
  document.addEventListener('securitypolicyviolation', (e) => {
    window.__cspViolations.push(`${e.violatedDirective} ${e.blockedURI || ''} ${e.sourceFile || ''}:${e.lineNumber || ''} ${e.sample || ''}`);
  });
}

// Opens the page at 1366 px with the violation listener installed before any script runs.
async function openAt1366(query = '?open=all') {
  const opened = await openPage(env, query);
  await opened.page.addInitScript(recordViolations);
  await opened.page.setViewportSize({ width: 1366, height: 900 });
  await opened.page.reload();
  await opened.page.waitForFunction(() => window.wheelPolygon?.ready === true
    && window.wheelPolygon.chartDrawn === window.wheelPolygon.updates, null, { timeout: 15000 });
  return opened;
}

function synthetic() {
  const rows = [];
  for (let k = 0; k < 720; k += 1) {
    const th = (k * 0.5 * Math.PI) / 180;
    rows.push(`${k * 0.5},${(50 * Math.cos(3 * th) + 14.1421356 * Math.cos(20 * th)).toFixed(4)}`);
  }
  return `angle_deg,deviation_um\n${rows.join('\n')}\n`;
}

const svgLabels = (page, sel) => page.$$eval(`${sel} svg text`, (ts) => ts.map((t) => t.textContent.trim()));

test('every chart draws under the CSP without a violation', async () => {
  const { page, context, problems } = await openAt1366();
  const csp = await page.getAttribute('meta[http-equiv="Content-Security-Policy"]', 'content');
  assert.ok(csp && csp.includes("default-src 'self'"), csp);
  assert.ok(!csp.includes('unsafe-inline'), `CSP allows inline code or styles: ${csp}`);
  assert.ok(!/style-src-attr/.test(csp), csp);

  // Calculator: the danger map, then redrawn after typing.
  assert.ok((await svgLabels(page, '#chart')).includes('N=20'));
  await page.fill('#diameter_mm', '915');
  await page.waitForFunction(() => [...document.querySelectorAll('#chart svg text')].some((t) => t.textContent.includes('915 mm')));

  // Wheelset: axle, modes, mode shape, Campbell diagram; another mode's shape on click.
  // (The diameter typed above asked for a new panel: wait until it is all on screen.)
  await page.waitForFunction(() => window.wheelPolygon?.wheelsetReady === true
    && window.wheelPolygon.wheelset.pending === null
    && document.getElementById('modes-diameter').textContent === '915.0', null, { timeout: 30000 });
  assert.ok((await svgLabels(page, '#axle')).includes('20 MN/m'));
  assert.ok((await svgLabels(page, '#campbell')).includes('vertical bending 3'));
  await page.click('#modes-table tbody tr:nth-child(1)');
  assert.ok((await svgLabels(page, '#mode-shape')).some((t) => / bending 1 — /.test(t)));

  // Measured wheel: polar, line and spectrum charts of a loaded profile.
  const dir = mkdtempSync(path.join(os.tmpdir(), 'wp-csp-'));
  const file = path.join(dir, 'wheel.csv');
  writeFileSync(file, synthetic());
  await page.fill('#profile_diameter_mm', '915');
  await page.setInputFiles('#profile-file', file);
  await page.waitForFunction(() => window.wheelPolygon?.measuredReady === true, null, { timeout: 15000 });

  const charts = await page.$$eval('svg', (ss) => ss.filter((s) => s.querySelector('text')).length);
  assert.ok(charts >= 7, `${charts} charts with text`);
  const styled = await page.$$eval('svg[style], svg [style]', (es) => es.map((e) => e.outerHTML.slice(0, 120)));
  assert.deepEqual(styled, [], 'no style attribute in the chart SVGs');
  await page.waitForTimeout(300);
  assert.deepEqual(await page.evaluate(() => window.__cspViolations), []);
  assert.deepEqual(problems, []);
  await context.close();
});

test('time of each chart export in the page', async (t) => {
  const { page, context, problems } = await openAt1366();
  await page.waitForFunction(() => window.wheelPolygon?.wheelsetReady === true, null, { timeout: 30000 });
  const times = await page.evaluate(async () => {
    const wp = await import('./pkg/wheel_polygon.js'); // the page's own, initialised instance
    const full = await import('./pkg/full/wheel_polygon.js'); // the Workers' module
    await full.default();
    const st = window.wheelPolygon.wheelset;
    // A handle of its own: it keeps the modes and the Campbell diagram it draws.
    const w = new full.Wheelset(st.table);
    const modes = w.modes(300, 920, 12, true);
    const index = modes.modes.findIndex((m) => m.label === 'vertical bending 3');
    w.campbell(920, 200, 380, 37, 10, 15, 30);
    const median = (f) => {
      f();
      const ts = [];
      for (let i = 0; i < 7; i += 1) { const t0 = performance.now(); f(); ts.push(performance.now() - t0); }
      return ts.sort((a, b) => a - b)[3];
    };
    return {
      dangerMapSvg: median(() => wp.dangerMapSvg({ diameter_mm: '920', speed_kmh: '300' }, 800, 480)),
      axleSvg: median(() => w.axleSvg(900, 260)),
      modeShapeSvg: median(() => w.modeShapeSvg(index, 800, 440)),
      campbellSvg: median(() => w.campbellSvg(900, 540)),
    };
  });
  for (const [k, v] of Object.entries(times)) assert.ok(v >= 0 && v < 2000, `${k} ${v} ms`);
  t.diagnostic(`chart export times in Chromium (ms, median of 7): ${Object.entries(times).map(([k, v]) => `${k} ${v.toFixed(2)}`).join(', ')}`);
  assert.deepEqual(problems, []);
  await context.close();
});

// The width tables of metrics.rs, read from the Rust source so there is one copy.
function metricsWidth() {
  const src = readFileSync(path.join(root, 'vendor/plotters/src/style/font/metrics.rs'), 'utf8');
  const array = (name) => src.split(`const ${name}:`)[1].split('];')[0].split('\n').slice(1)
    .filter((l) => !l.trim().startsWith('//')).join(' ').match(/\d+/g).map(Number);
  const ascii = array('ASCII');
  const latin1 = array('LATIN1');
  assert.equal(ascii.length, 95);
  assert.equal(latin1.length, 96);
  const other = new Map();
  const otherSrc = src.split('const OTHER:')[1].split('];')[0];
  for (const m of otherSrc.matchAll(/\('(\\u\{([0-9A-F]+)\}|[^'])', (\d+)\)/g)) {
    other.set(m[2] ? String.fromCodePoint(parseInt(m[2], 16)) : m[1], Number(m[3]));
  }
  const fallback = Number(src.match(/FALLBACK_WIDTH: u16 = (\d+)/)[1]);
  return (text, size) => [...text].reduce((sum, c) => {
    const u = c.codePointAt(0);
    const w = u >= 0x20 && u <= 0x7e ? ascii[u - 0x20] : u >= 0xa0 && u <= 0xff ? latin1[u - 0xa0] : other.get(c) ?? fallback;
    return sum + w;
  }, 0) * size / 1000;
}

test("bundled text metrics against the browser's sans-serif", async (t) => {
  const width = metricsWidth();
  const labels = [
    ['Speed (km/h)', 15], ['Wheel diameter (mm)', 15], ['N=20', 14], ['920 mm, 300 km/h', 14], ['f1 = 580 Hz ± 5 Hz', 14],
    ['vertical bending 3', 11], ['Frequency (Hz)', 14], ['Axial position (mm)', 12], ['20 MN/m', 12], ['287 kg', 12],
    ['Campbell diagram at D = 920 mm', 18], ['Order spectrum, level in dB re 1 µm (rms)', 15], ['18×', 11],
    ['vertical bending 3 — 581.6 Hz (forward)', 16], ['1000', 14], ['0.5', 12],
  ];
  const { page, context } = await openAt1366();
  const measure = (family) => page.evaluate(([ls, fam]) => {
    const ctx = document.createElement('canvas').getContext('2d');
    return ls.map(([s, size]) => { ctx.font = `${size}px ${fam}`; return ctx.measureText(s).width; });
  }, [labels, family]);
  const browser = await measure('sans-serif');
  // For comparison only: DejaVu Sans, the sans-serif of a Linux without Arial-metric fonts.
  const dejavu = await measure('"DejaVu Sans", sans-serif');
  const rows = labels.map(([s, size], i) => ({ s, size, metrics: width(s, size), browser: browser[i] }))
    .map((r) => ({ ...r, diff: r.metrics - r.browser, rel: (r.metrics - r.browser) / r.browser }));
  const worst = rows.reduce((a, b) => (Math.abs(b.rel) > Math.abs(a.rel) ? b : a));
  for (const r of rows) t.diagnostic(`${JSON.stringify(r.s)} at ${r.size}px: metrics ${r.metrics.toFixed(1)} px, Chromium ${r.browser.toFixed(1)} px (${(100 * r.rel).toFixed(1)} %)`);
  t.diagnostic(`largest difference: ${JSON.stringify(worst.s)} ${worst.diff.toFixed(1)} px (${(100 * worst.rel).toFixed(1)} %)`);
  const dv = labels.map(([s, size], i) => (width(s, size) - dejavu[i]) / dejavu[i]);
  t.diagnostic(`against DejaVu Sans: ${(100 * Math.min(...dv)).toFixed(1)} % to ${(100 * Math.max(...dv)).toFixed(1)} %`);
  // Helvetica/Arial widths against whatever sans-serif this machine has (DejaVu Sans on
  // Debian, about 10 % wider): a loose bound, the numbers above are the measurement.
  assert.ok(Math.abs(worst.rel) < 0.25, `${worst.s}: ${(100 * worst.rel).toFixed(1)} %`);
  await context.close();
});
