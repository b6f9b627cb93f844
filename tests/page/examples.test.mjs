// Every code example in README.md and docs/embedding.md runs as written against the
// shipped module (www/pkg, the page's build). A ```js block that imports the module is
// run as a module script in a page that serves www/pkg beside it: it must throw nothing,
// log nothing to console.error, and each `console.log(x);  // y` prints y (or starts as y
// does up to its "…"). A ```js block that is a message or object example must parse as
// one JavaScript expression. The ```html snippets run in embed.test.mjs.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { cpSync, mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { startServer, serve } from './harness.mjs';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const blocks = ['README.md', 'docs/embedding.md'].flatMap((f) =>
  [...readFileSync(path.join(root, f), 'utf8').matchAll(/```js\n([\s\S]*?)```/g)].map((m, i) => ({ file: f, n: i + 1, code: m[1] })));

let env;
let site;
let dir;
before(async () => {
  env = await startServer();
  dir = mkdtempSync(path.join(os.tmpdir(), 'wp-examples-'));
  cpSync(path.join(root, 'www/pkg'), path.join(dir, 'pkg'), { recursive: true });
  writeFileSync(path.join(dir, 'index.html'), '<!doctype html><title>examples</title>');
  site = await serve(dir);
});
after(async () => { await env?.stop(); await site?.stop(); });

test('the README and embedding examples are found', () => {
  assert.ok(blocks.some((b) => b.code.includes("from './pkg/wheel_polygon.js'")), 'no module example found');
  assert.ok(blocks.length >= 2, `${blocks.length} js blocks`);
});

for (const b of blocks) {
  test(`${b.file} js example ${b.n} runs as written`, async () => {
    if (!b.code.includes('import ')) {
      // A data example: one expression.
      assert.doesNotThrow(() => new Function(`return (${b.code});`), `${b.file} example ${b.n} is not an expression`);
      return;
    }
    const name = `example-${b.file.replace(/\W/g, '_')}-${b.n}`;
    writeFileSync(path.join(dir, `${name}.mjs`), `${b.code}\nwindow.exampleDone = true;\n`);
    writeFileSync(path.join(dir, `${name}.html`), `<!doctype html><title>${name}</title><link rel="icon" href="data:,"><script type="module" src="./${name}.mjs"></script>`);
    const context = await env.browser.newContext();
    const page = await context.newPage();
    const logs = [];
    const problems = [];
    page.on('console', (m) => { if (m.type() === 'log') logs.push(m.text()); else if (m.type() === 'error') problems.push(m.text()); });
    page.on('pageerror', (e) => problems.push(`uncaught: ${e.message}`));
    await page.goto(`${site.base}/${name}.html`);
    await page.waitForFunction(() => window.exampleDone === true || false, null, { timeout: 15000 }).catch(() => {});
    assert.deepEqual(problems, [], `${b.file} example ${b.n}`);
    assert.equal(await page.evaluate(() => window.exampleDone === true), true, `${b.file} example ${b.n} did not finish`);
    // Each console.log with a comment says what it prints.
    const expected = [...b.code.matchAll(/console\.log\(.*\);\s*\/\/\s*(.*)$/gm)].map((m) => m[1].trim());
    assert.equal(logs.length, [...b.code.matchAll(/console\.log\(/g)].length, `logs: ${JSON.stringify(logs)}`);
    expected.forEach((want, i) => {
      const w = want.replace(/^"|"$/g, '');
      const prefix = w.includes('…') ? w.slice(0, w.indexOf('…')).trimEnd() : w;
      assert.ok(w.includes('…') ? logs[i].startsWith(prefix) : logs[i] === w, `${b.file} example ${b.n}, log ${i + 1}: '${logs[i]}', the comment says '${want}'`);
    });
    await context.close();
  });
}
