// A table box that scrolls sideways (a wide table on a phone) can be reached with Tab and
// scrolled with the arrow keys, and is named after its table's heading; one that fits
// is no tab stop. Watched as the tables fill and the window resizes.
// The heading just before the box (or before its closest ancestor that has one).
function headingOf(box) {
  for (let e = box; e && e !== document.body; e = e.parentElement) {
    for (let p = e.previousElementSibling; p; p = p.previousElementSibling) {
      if (/^H[2-4]$/.test(p.tagName)) return p.textContent.trim();
      const inner = p.querySelector?.('h2, h3, h4');
      if (inner) return inner.textContent.trim();
    }
  }
  return 'Table';
}

export function watchScrollers(root = document) {
  const fit = (box) => {
    const scrolls = box.scrollWidth > box.clientWidth + 1;
    if (scrolls && !box.hasAttribute('tabindex')) {
      box.tabIndex = 0;
      box.setAttribute('role', 'region');
      box.setAttribute('aria-label', `${headingOf(box)} (scrolls sideways)`);
    } else if (!scrolls && box.hasAttribute('tabindex')) {
      box.removeAttribute('tabindex');
      box.removeAttribute('role');
      box.removeAttribute('aria-label');
    }
  };
  const observer = new ResizeObserver((entries) => {
    for (const e of entries) fit(e.target.closest('.scroll-x') ?? e.target);
  });
  for (const box of root.querySelectorAll('.scroll-x')) {
    observer.observe(box);
    if (box.firstElementChild) observer.observe(box.firstElementChild);
  }
}
