// Small DOM helpers: elements, form fields with their unit and error text, tables of
// numbers rounded as the CLI rounds them.

/** An element: h('td', {class: 'num'}, 'text', child, ...). */
export function h(tag, attrs = {}, ...children) {
  const el = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs || {})) {
    if (v === undefined || v === null || v === false) continue;
    if (k.startsWith('on')) el.addEventListener(k.slice(2), v);
    else if (k === 'class') el.className = v;
    else if (v === true) el.setAttribute(k, '');
    else el.setAttribute(k, v);
  }
  for (const c of children.flat()) {
    if (c === undefined || c === null || c === false) continue;
    el.append(c instanceof Node ? c : document.createTextNode(String(c)));
  }
  return el;
}

/** Fixed-point as the CLI's tables print it; '-' for a missing value. */
export function fixed(v, digits) {
  if (v === null || v === undefined || Number.isNaN(v)) return '-';
  const s = Number(v).toFixed(digits);
  return /^-0(\.0*)?$/.test(s) ? s.slice(1) : s;
}

/**
 * A labelled field with its unit and a place for its error:
 * field({name, label, unit, type, value, options, step, help}).
 */
export function field(spec) {
  const id = `f-${spec.form}-${spec.name}`;
  let input;
  if (spec.options) {
    input = h('select', { id, name: spec.name },
      spec.options.map((o) => {
        const [value, text] = Array.isArray(o) ? o : [o, o];
        return h('option', { value, selected: String(value) === String(spec.value ?? '') }, text);
      }));
  } else if (spec.type === 'checkbox') {
    input = h('input', { id, name: spec.name, type: 'checkbox', checked: !!spec.value });
  } else {
    input = h('input', {
      id, name: spec.name, type: spec.type || 'text', value: spec.value ?? '',
      step: spec.step, min: spec.min, max: spec.max, placeholder: spec.placeholder,
      inputmode: spec.type === 'number' ? 'decimal' : undefined,
      'aria-describedby': `${id}-err`,
    });
  }
  return h('div', { class: 'field', 'data-field': spec.name },
    h('label', { for: id }, spec.label),
    h('span', { class: 'control' }, input, spec.unit ? h('span', { class: 'unit' }, spec.unit) : null),
    spec.help ? h('span', { class: 'help' }, spec.help) : null,
    h('span', { class: 'err', id: `${id}-err`, role: 'alert' }));
}

/** The value of a form's field: a number for number inputs ('' is undefined). */
export function value(form, name) {
  const el = form.elements[name];
  if (!el) return undefined;
  if (el.type === 'checkbox') return el.checked;
  if (el.value === '') return undefined;
  if (el.type === 'number') return Number(el.value);
  return el.value;
}

/** Clears a form's errors. */
export function clearErrors(root) {
  root.querySelectorAll('.err').forEach((e) => { e.textContent = ''; });
  root.querySelectorAll('.invalid').forEach((e) => e.classList.remove('invalid'));
}

/**
 * Shows an API error next to the field it names (the request's JSON key), else in the
 * form's general error box. `fieldOf` maps an API field to the form's field name.
 */
export function showError(root, error, fieldOf = (f) => f) {
  const name = error.field ? fieldOf(error.field) : null;
  const box = name && root.querySelector(`.field[data-field="${CSS.escape(name)}"] .err`);
  if (box) {
    box.textContent = error.message;
    box.closest('.field').classList.add('invalid');
    const input = box.closest('.field').querySelector('input, select');
    if (input) input.setAttribute('aria-invalid', 'true');
  } else {
    const general = root.querySelector('.form-error');
    if (general) general.textContent = error.message;
  }
}

/** A table of {header, rows} as the CLI prints it (first column text, the others numbers). */
export function cliTable(t, attrs = {}) {
  return h('table', { class: 'data', ...attrs },
    h('thead', {}, h('tr', {}, t.header.map((c, i) => h('th', { class: i ? 'num' : '', scope: 'col' }, c)))),
    h('tbody', {}, t.rows.map((r) => h('tr', { 'data-quantity': r[0] },
      r.map((c, i) => (i ? h('td', { class: 'num' }, c) : h('th', { scope: 'row' }, c)))))));
}

/** A table of objects: columns [{key, label, digits, unit, render}]. */
export function objectTable(rows, columns, attrs = {}) {
  return h('table', { class: 'data', ...attrs },
    h('thead', {}, h('tr', {}, columns.map((c) => h('th', { scope: 'col', class: c.digits !== undefined ? 'num' : '' },
      c.unit ? `${c.label} (${c.unit})` : c.label)))),
    h('tbody', {}, rows.map((r) => h('tr', {}, columns.map((c) => {
      const v = c.render ? c.render(r) : r[c.key];
      return h('td', { class: c.digits !== undefined ? 'num' : '' },
        c.digits !== undefined && typeof v === 'number' ? fixed(v, c.digits) : v ?? '-');
    })))));
}

export function setStatus(text) {
  document.getElementById('status').textContent = text;
}
