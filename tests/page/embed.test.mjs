// Embedded in a documentation page of another origin with docs/embedding.md's snippet: the
// frame grows to the page's content (the height messages), nothing scrolls inside it,
// a longer result grows it again, and "Copy link" works in the frame with no permission
// error in the console.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { startServer, serve } from './harness.mjs';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
let env;
let docs;
before(async () => {
  env = await startServer();
  // The documentation page: the snippet from docs/embedding.md, pointed at the page's origin.
  const md = readFileSync(path.join(root, 'docs/embedding.md'), 'utf8');
  const snippet = /```html\n([\s\S]*?)```/.exec(md)[1].replace('/tools/wheel-polygon/index.html', `${env.base}/index.html`);
  const dir = mkdtempSync(path.join(os.tmpdir(), 'wp-docs-'));
  writeFileSync(path.join(dir, 'index.html'), `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>Depot handbook</title><link rel="icon" href="data:,"></head>
<body style="margin:0;font-family:sans-serif"><h1>Depot handbook</h1><p>The calculator:</p>${snippet}<p id="after">Text after the frame.</p></body></html>`);
  docs = await serve(dir);
});
after(async () => { await env?.stop(); await docs?.stop(); });

test('the frame fits the content, follows its changes, and Copy link works inside it', async () => {
  const context = await env.browser.newContext({ viewport: { width: 1000, height: 800 } });
  const page = await context.newPage();
  const problems = [];
  page.on('console', (m) => { if (m.type() === 'error' || m.type() === 'warning') problems.push(`console ${m.type()}: ${m.text()}`); });
  page.on('pageerror', (e) => problems.push(`uncaught: ${e.message}`));
  await page.goto(`${docs.base}/index.html`);
  const frame = await (await page.waitForSelector('#wheel-polygon')).contentFrame();
  await frame.waitForFunction(() => window.wheelPolygon?.ready === true, null, { timeout: 15000 });

  const fits = async () => {
    const inner = await frame.evaluate(() => ({ content: Math.ceil(document.documentElement.getBoundingClientRect().height),
      scroll: document.documentElement.scrollHeight, client: document.documentElement.clientHeight }));
    const outer = await page.evaluate(() => document.getElementById('wheel-polygon').getBoundingClientRect().height);
    return { inner, outer };
  };
  await page.waitForFunction(() => document.getElementById('wheel-polygon').getBoundingClientRect().height !== 700, null, { timeout: 10000 });
  await page.waitForTimeout(300);
  let f = await fits();
  assert.ok(Math.abs(f.outer - f.inner.content) <= 2, `frame ${f.outer} px, content ${f.inner.content} px`);
  assert.ok(f.inner.scroll <= f.inner.client + 1, `the frame scrolls inside: ${JSON.stringify(f.inner)}`);
  const before = f.outer;

  // A second f1 doubles the tables: the frame grows with them.
  await frame.fill('#frequencies_hz', '580, 600');
  await page.waitForFunction((h) => document.getElementById('wheel-polygon').getBoundingClientRect().height > h + 50, before, { timeout: 10000 });
  await page.waitForTimeout(300);
  f = await fits();
  assert.ok(Math.abs(f.outer - f.inner.content) <= 2, `after the change: frame ${f.outer} px, content ${f.inner.content} px`);

  // Copy link inside the frame: the link is shown selected, with no permission error.
  await frame.click('#copy-link');
  const status = await frame.textContent('#link-status');
  assert.match(status, /copied|Ctrl\+C/);
  const link = await frame.inputValue('#link-status input');
  assert.match(link, /frequencies_hz=580(%2C|,)(%20)?600/);
  assert.deepEqual(problems, []);
  await context.close();
});
