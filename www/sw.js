// The service worker: keeps every file the page and its Workers need in a cache named
// after the build, so the page loads and computes with no network after one visit.
// scripts/build.sh writes pkg/precache.js (the build's id and its file list). A new
// build installs beside the old one and waits until the page's "Reload" asks for it.
importScripts('./pkg/precache.js');

const { build, files } = self.PRECACHE;
const PREFIX = 'wheel-polygon-';
const CACHE = `${PREFIX}${build}`;

self.addEventListener('install', (ev) => {
  ev.waitUntil((async () => {
    const cache = await caches.open(CACHE);
    // 'reload': straight from the server, never an older copy in the HTTP cache.
    await cache.addAll(files.map((f) => new Request(f, { cache: 'reload' })));
    // The first install serves at once; an update waits for the page to ask.
    if (!self.registration.active) await self.skipWaiting();
  })());
});

self.addEventListener('message', (ev) => {
  if (ev.data === 'skip-waiting') self.skipWaiting();
});

self.addEventListener('activate', (ev) => {
  ev.waitUntil((async () => {
    for (const name of await caches.keys()) {
      if (name.startsWith(PREFIX) && name !== CACHE) await caches.delete(name);
    }
    await self.clients.claim();
  })());
});

self.addEventListener('fetch', (ev) => {
  const req = ev.request;
  if (req.method !== 'GET') return;
  const url = new URL(req.url);
  if (url.origin !== self.location.origin) return;
  ev.respondWith((async () => {
    const cache = await caches.open(CACHE);
    // The page's state is in its query (?diameter_mm=…): the file is the same.
    const key = req.mode === 'navigate' && url.pathname.endsWith('/') ? new URL('index.html', url) : req;
    return (await cache.match(key, { ignoreSearch: true })) ?? fetch(req);
  })());
});
