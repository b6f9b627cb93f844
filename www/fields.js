// A form's labels, hints, units and allowed ranges, as the module's field
// catalogue gives them (calculatorFields, wearFields, measuredFields). No values
// of its own: every word and number here comes from the catalogue.

export function describeFields(catalogue) {
  for (const f of catalogue) {
    const input = document.getElementById(f.key);
    if (!input) continue;
    const label = document.querySelector(`label[for="${f.key}"]`);
    if (label) {
      label.replaceChildren(f.label);
      if (f.hint) label.append(' ', Object.assign(document.createElement('span'), { className: 'hint', textContent: `(${f.hint})` }));
    }
    const unit = input.parentElement.querySelector('.unit');
    if (unit && f.unit) unit.textContent = f.unit;
    if (f.range) input.title = `Allowed: ${f.range}${f.optional ? ', or blank' : ''}`;
  }
}

// The form's text by key, as typed.
export function readFields(keys) {
  const form = {};
  for (const k of keys) form[k] = document.getElementById(k).value;
  return form;
}
