// The engineering panels (wheelset, predicted polygons, measured wheel, fleet) open on
// demand from the toggle buttons under the calculator, so the page starts with the
// calculator's answer only. Which are open is kept in the link (`open=wheelset,fleet`).

const NAMES = ['wheelset', 'wear', 'measured', 'fleet'];

// `onShown(name)` runs when a panel opens (its charts can then be drawn at their width);
// `onChange()` when the set of open panels changes (the link is rewritten).
export function initPanels(params, { onShown, onChange }) {
  const buttons = new Map([...document.querySelectorAll('.panel-toggles button[data-panel]')]
    .map((b) => [b.dataset.panel, b]));
  const open = new Set();

  function set(name, on, { focus = false, notify = true } = {}) {
    const button = buttons.get(name);
    const panel = document.getElementById(button.getAttribute('aria-controls'));
    button.setAttribute('aria-expanded', String(on));
    panel.hidden = !on;
    if (on) open.add(name); else open.delete(name);
    if (on) {
      onShown(name);
      if (focus) {
        const heading = panel.querySelector('h2');
        heading?.focus({ preventScroll: true });
        panel.scrollIntoView({ block: 'start', behavior: 'instant' });
      }
    }
    if (notify) onChange();
  }

  const asked = (params.get('open') ?? '').split(',').map((s) => s.trim());
  for (const name of NAMES) {
    if (!buttons.has(name)) continue;
    const on = asked.includes(name) || asked.includes('all');
    if (on) set(name, true, { notify: false });
    buttons.get(name).addEventListener('click', () => set(name, !open.has(name), { focus: !open.has(name) }));
  }

  return {
    // The link's part: "open=..." or "" when none is open.
    query: () => (open.size ? `open=${NAMES.filter((n) => open.has(n)).join(',')}` : ''),
    isOpen: (name) => open.has(name),
    open: (name) => { if (!open.has(name)) set(name, true); },
  };
}
