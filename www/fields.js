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

// A thrown module error as its list of {field, message}.
export function errorList(err) {
  return Array.isArray(err?.errors) ? err.errors : [{ field: null, message: String(err?.message ?? err) }];
}

// The box a field's message goes in: the one its input names by aria-describedby.
function errorBox(input) {
  return document.getElementById(input.getAttribute('aria-describedby') ?? `${input.id}-err`);
}

export function clearFieldErrors(keys) {
  for (const k of keys) {
    const input = document.getElementById(k);
    const box = errorBox(input);
    if (box) box.textContent = '';
    input.removeAttribute('aria-invalid');
  }
}

// Each error under the field of `keys` it names, the field marked invalid; returns the
// messages that name none of them, for the caller's own box.
export function showFieldErrors(err, keys) {
  const rest = [];
  for (const { field, message } of errorList(err)) {
    const input = field && keys.includes(field) ? document.getElementById(field) : null;
    const box = input && errorBox(input);
    if (!box) { rest.push(message); continue; }
    box.textContent = box.textContent ? `${box.textContent}\n${message}` : message;
    input.setAttribute('aria-invalid', 'true');
  }
  return rest;
}
