// A form's fields written from the module's field catalogue (calculatorFields,
// planFields, trackFields, wearFields, measuredFields, fleetAdviceFields): the page
// holds only a placeholder <div class="field" data-field="key"> where each goes. Every
// word, unit, choice and range comes from the catalogue; the markup is the same for all:
// a label (with its hint), a select or an input with its unit, and the box its errors
// go in.
const el = (tag, props = {}, ...children) => {
  const e = Object.assign(document.createElement(tag), props);
  e.append(...children);
  return e;
};

export function renderFields(catalogue) {
  for (const f of catalogue) {
    const box = document.querySelector(`[data-field="${f.key}"]`);
    if (!box) continue;
    const label = el('label', { htmlFor: f.key }, f.label);
    if (f.hint) label.append(' ', el('span', { className: 'hint', textContent: `(${f.hint})` }));
    let control;
    if (f.choices.length) {
      control = el('select', { id: f.key, name: f.key }, ...f.choices.map((c) => new Option(c.label, c.value)));
    } else {
      control = el('input', { id: f.key, name: f.key });
      if (!f.list) control.inputMode = f.integer ? 'numeric' : 'decimal';
      if (f.range) control.title = `Allowed: ${f.range}${f.optional ? ', or blank' : ''}`;
    }
    control.setAttribute('aria-describedby', `${f.key}-err`);
    const field = f.choices.length ? control : el('div', { className: 'with-unit' }, control);
    if (!f.choices.length && f.unit) field.append(el('span', { className: 'unit', textContent: f.unit }));
    box.replaceChildren(label, field, el('p', { className: 'error', id: `${f.key}-err` }));
    box.lastChild.setAttribute('role', 'alert');
    control.value = f.default;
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
