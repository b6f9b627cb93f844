// The page's DOM helpers, one copy for every panel: nothing here knows a panel.

export const $ = (id) => document.getElementById(id);

/// A number with `d` decimals, as the tables show it.
export const fmt = (x, d = 1) => Number(x).toFixed(d);

/// Appends a cell with `text` (and a class) to a table row; gives the cell.
export function cell(row, text, cls) {
  const td = row.insertCell();
  td.textContent = text;
  if (cls) td.className = cls;
  return td;
}

const element = (target) => (typeof target === 'string' ? $(target) : target);

/// Puts an SVG document from the module into `target` (an element or its id), scaled to
/// the box's width. The SVG is the module's own output (numbers and fixed labels), never
/// file text.
export function svgInto(target, svgText) {
  const svg = document.createRange().createContextualFragment(svgText).firstElementChild;
  svg.removeAttribute('height');
  svg.setAttribute('width', '100%');
  element(target).replaceChildren(svg);
}

/// Draws an SVG document into `target` as svgInto does; if it cannot, says so there
/// (`what` names the chart: "The mode shape").
export function drawOrSay(target, svgText, what) {
  try {
    svgInto(target, svgText);
  } catch (err) {
    element(target).textContent = `${what} could not be drawn: ${err?.message ?? err}`;
  }
}

/// Marks row `i` of `table`'s body as the selected one (its mode button pressed).
export function selectRow(table, i) {
  [...element(table).tBodies[0].rows].forEach((tr, k) => {
    tr.classList.toggle('selected', k === i);
    tr.querySelector('button.mode')?.setAttribute('aria-pressed', String(k === i));
  });
}

/// The width to draw a chart at in `target`'s box, px, within [min, max].
export function widthOf(target, min = 320, max = 1200) {
  return Math.round(Math.min(max, Math.max(min, element(target).clientWidth || 800)));
}
