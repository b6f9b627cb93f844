// Shows one of the project's docs/*.md files (copied beside the page by scripts/build.sh)
// as plain text, so the page's references can be followed, offline too.
const name = new URLSearchParams(location.search).get('name') ?? '';
const title = document.getElementById('doc-title');
const text = document.getElementById('doc-text');
if (!/^[a-z-]+$/.test(name)) {
  text.textContent = 'No such document.';
} else {
  title.textContent = `docs/${name}.md`;
  document.title = `docs/${name}.md · wheel-polygon`;
  fetch(`docs/${name}.md`).then((r) => (r.ok ? r.text() : Promise.reject(new Error(`${r.status} ${r.statusText}`))))
    .then((t) => { text.textContent = t; })
    .catch((err) => { text.textContent = `docs/${name}.md could not be loaded (${err.message}).`; });
}
// Back to the view the reader came from (its link holds the inputs), when it was this page's.
try {
  const from = new URL(document.referrer);
  if (from.origin === location.origin && from.pathname.endsWith('/index.html')) document.getElementById('doc-back').href = from.href;
} catch { /* no referrer */ }
