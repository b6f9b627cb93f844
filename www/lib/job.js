// The one way a panel runs a long job in a module Web Worker (every long job uses it):
// the job and its payload posted with an id, progress reported, the result or the
// module's error given back. Cancel terminates the Worker; the next job starts a fresh one.
import { $, fmt } from './dom.js';

let lastId = 0;

/// Runs `kind` with `payload` on `worker`; `onProgress({fraction, what})` on each step.
/// Resolves with the job's result, rejects with the error the Worker reports
/// (`{kind: 'error', message, errors}`, as the module throws it).
export function runJob(worker, kind, payload, onProgress) {
  const id = ++lastId;
  return new Promise((resolve, reject) => {
    worker.onmessage = (ev) => {
      const m = ev.data;
      if (m.id !== id) return;
      if (m.kind === 'progress') onProgress?.(m);
      else if (m.kind === 'error') reject(m);
      else resolve(m.result);
    };
    worker.postMessage({ id, job: kind, payload });
  });
}

/// A panel's Worker and its busy controls. `ids`: `run` (buttons disabled while a job
/// runs), `cancel`, `progress` (a <progress>), `progressText` and `status`; `timeLeft`
/// adds the estimate to the progress text.
export class WorkerJobs {
  constructor(script, name, ids, { timeLeft = false } = {}) {
    Object.assign(this, { script, name, ids, timeLeft, worker: null, running: null, started: 0, fail: null });
  }

  ensureWorker() {
    if (!this.worker) {
      this.worker = new Worker(this.script, { type: 'module' });
      // A worker script that cannot load (no network before the page was kept offline)
      // gives an error event without a message.
      this.worker.onerror = (ev) => {
        this.worker = null;
        this.fail?.({ kind: 'error', message: ev.message
          ? `The ${this.name} worker failed: ${ev.message}.`
          : `The ${this.name} worker could not be loaded: the page has no network and was not kept for offline use yet. Reload it once online.` });
      };
    }
    return this.worker;
  }

  busy(on, label) {
    const { run, cancel, progress, progressText, status } = this.ids;
    for (const id of run) $(id).disabled = on;
    $(cancel).disabled = !on;
    $(progress).hidden = !on;
    $(progress).value = 0;
    $(progressText).textContent = '';
    if (on) $(status).textContent = label;
  }

  progress(m) {
    $(this.ids.progress).value = m.fraction;
    let text = `${m.what} · ${fmt(100 * m.fraction, 0)} %`;
    if (this.timeLeft) {
      const elapsed = (performance.now() - this.started) / 1000;
      const left = m.fraction > 0.02 ? elapsed * (1 - m.fraction) / m.fraction : NaN;
      text += ` · ${Number.isFinite(left) ? `about ${fmt(left, 0)} s left` : 'estimating the time left…'}`;
    }
    // Beside the bar, not in the announced status: a screen reader hears the start and
    // the end, not every step.
    $(this.ids.progressText).textContent = text;
  }

  /// Runs a job; resolves with `{result, seconds}`, rejects with the module's error, or
  /// with `{kind: 'cancelled'}` when cancelled. One job at a time per panel.
  start(kind, payload, label = 'Starting…') {
    this.running = kind;
    this.started = performance.now();
    this.busy(true, label);
    const worker = this.ensureWorker();
    return new Promise((resolve, reject) => {
      const done = (f) => (x) => {
        if (this.fail !== onFail) return;
        this.fail = null;
        this.running = null;
        this.busy(false);
        f(x);
      };
      const onFail = done(reject);
      this.fail = onFail;
      runJob(worker, kind, payload, (m) => this.progress(m))
        .then(done((result) => resolve({ result, seconds: (performance.now() - this.started) / 1000 })), onFail);
    });
  }

  /// Cancels the running job (its promise rejects with `{kind: 'cancelled'}`); false when none ran.
  cancel() {
    if (!this.running) return false;
    this.worker?.terminate();
    this.worker = null;
    this.fail?.({ kind: 'cancelled' });
    return true;
  }
}
