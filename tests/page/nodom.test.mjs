// Charts need no DOM: the release package built for the page (wasm-pack --target web,
// www/pkg) is loaded in Node, which has no window or document, and every chart export
// draws an SVG with its labels. Upstream plotters measured text with a <span> in
// document.body and panicked here (vendor/plotters/PATCHED.md). Also reports the time
// of each chart export in Node (median of 7 after one warm-up).
import { test, before } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync, copyFileSync, mkdtempSync } from 'node:fs';
import path from 'node:path';
import os from 'node:os';
import { fileURLToPath, pathToFileURL } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const pkg = path.join(root, 'www', 'pkg');
let wp;
let full;

before(async () => {
  assert.equal(typeof globalThis.window, 'undefined');
  assert.equal(typeof globalThis.document, 'undefined');
  // www/pkg has no package.json (wasm-pack --no-pack): import the glue as .mjs so Node
  // does not warn about reparsing it as an ES module.
  // Both modules: the page's (its main thread's charts) and the full one (the Workers'
  // handles, which draw the wheelset panel's charts).
  const dir = mkdtempSync(path.join(os.tmpdir(), 'wp-nodom-'));
  const load = async (from, name) => {
    const glue = path.join(dir, name);
    copyFileSync(path.join(pkg, from, 'wheel_polygon.js'), glue);
    const m = await import(pathToFileURL(glue).href);
    m.initSync({ module: readFileSync(path.join(pkg, from, 'wheel_polygon_bg.wasm')) });
    return m;
  };
  wp = await load('.', 'wheel_polygon.mjs');
  full = await load('full', 'wheel_polygon_full.mjs');
});

const texts = (svg) => [...svg.matchAll(/<text[^>]*>([^<]*)<\/text>/g)].map((m) => m[1].trim());

function checkSvg(svg, mustHave) {
  assert.equal(typeof svg, 'string');
  assert.match(svg, /^<svg /);
  assert.ok(!/\sstyle=/.test(svg), 'no style attribute in the SVG');
  const t = texts(svg);
  assert.ok(t.length > 3, `text in the SVG: ${t}`);
  for (const m of mustHave) assert.ok(t.includes(m), `label ${m} missing in ${t}`);
  return t;
}

function timeMs(f, runs = 7) {
  f();
  const ts = [];
  for (let i = 0; i < runs; i += 1) {
    const t0 = performance.now();
    f();
    ts.push(performance.now() - t0);
  }
  ts.sort((a, b) => a - b);
  return ts[runs >> 1];
}

test('every chart export draws under Node, without a DOM', (t) => {
  const form = { diameter_mm: '920', speed_kmh: '300' };
  const danger = () => wp.dangerMapSvg(form, 800, 480);
  checkSvg(danger(), ['N=20', '920 mm, 300 km/h', 'Speed (km/h)']);

  const table = wp.wheelsetPresets()[0].table;
  const handle = new full.Wheelset(table);
  const axle = () => handle.axleSvg(900, 260);
  checkSvg(axle(), ['20 MN/m', 'pinned']);

  // The Wheelset handle keeps its last modes and Campbell diagram and draws them.
  const w = new full.Wheelset(table);
  const modes = w.modes(300, 920, 12, true);
  const index = modes.modes.findIndex((m) => m.label === 'vertical bending 3');
  assert.ok(index >= 0, 'vertical bending 3 among the modes');
  const shape = () => w.modeShapeSvg(index, 800, 440);
  const shapeText = checkSvg(shape(), ['vertical', 'longitudinal']);
  assert.ok(shapeText.some((x) => /^vertical bending 3 — 58\d\.\d Hz/.test(x)), `${shapeText}`);

  w.campbell(920, 200, 380, 37, 10, 15, 30);
  const campbell = () => w.campbellSvg(900, 540);
  assert.throws(() => w.modeShapeSvg(99, 800, 440), /index/);
  assert.throws(() => new full.Wheelset(table).campbellSvg(900, 540), /campbell\(\)/);
  checkSvg(campbell(), ['N=18', '18×', 'vertical bending 3', 'Speed (km/h)', 'Frequency (Hz)']);

  const times = {
    dangerMapSvg: timeMs(danger), axleSvg: timeMs(axle), modeShapeSvg: timeMs(shape), campbellSvg: timeMs(campbell),
  };
  t.diagnostic(`chart export times in Node (ms, median of 7): ${Object.entries(times).map(([k, v]) => `${k} ${v.toFixed(2)}`).join(', ')}`);
});

test('the measured-profile charts draw under Node too', () => {
  const rows = [];
  for (let k = 0; k < 720; k += 1) {
    const th = (k * 0.5 * Math.PI) / 180;
    rows.push(`${k * 0.5},${(50 * Math.cos(3 * th) + 14.1421356 * Math.cos(20 * th)).toFixed(4)}`);
  }
  const r = wp.measuredWheel(`angle_deg,deviation_um\n${rows.join('\n')}\n`, { profile_diameter_mm: '915', profile_max_order: '60' }, { speed_kmh: '300' }, 700);
  for (const k of ['polar_svg', 'line_svg', 'spectrum_svg']) checkSvg(r[k], []);
});
