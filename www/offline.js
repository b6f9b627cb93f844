// Offline use: registers the service worker (sw.js) and shows "a new version is
// available" with a Reload button when a newer build has been fetched.
import { $ } from './lib/dom.js';


export function initOffline(state) {
  if (!('serviceWorker' in navigator)) return;
  let reloading = false;
  const offer = (worker) => {
    if (!worker || !navigator.serviceWorker.controller) return; // the first install needs no reload
    state.updateWaiting = true;
    $('update-notice').hidden = false;
    $('update-reload').onclick = () => { reloading = true; worker.postMessage('skip-waiting'); };
  };
  navigator.serviceWorker.addEventListener('controllerchange', () => {
    state.offlineReady = true;
    if (reloading) location.reload();
  });
  navigator.serviceWorker.register('sw.js', { updateViaCache: 'none' }).then((reg) => {
    state.serviceWorker = reg;
    if (reg.waiting) offer(reg.waiting);
    reg.addEventListener('updatefound', () => {
      const w = reg.installing;
      w?.addEventListener('statechange', () => { if (w.state === 'installed') offer(w); });
    });
    navigator.serviceWorker.ready.then(() => {
      state.offlineReady = true;
      $('offline-ready').textContent = ' · kept in this browser for offline use';
    });
  }).catch((err) => {
    // A frame or browser that refuses service workers: the page still works online.
    const box = $('offline-status');
    box.hidden = false;
    box.textContent = `This page will not work offline here (${err?.message ?? err}).`;
  });
}
