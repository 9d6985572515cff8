// The Recipe page: a constituents table (kg/m3, with the material library's densities), the
// live evaluation (total volume, paste/solids, w/b, the viscosity's steps, strength,
// predicted flow times and classes), loading (reference mix, file, database), saving and
// exports (JSON, CSV batch ticket).
import { api, download } from './api.js';
import { h, fixed, field, value, clearErrors, showError, objectTable, setStatus } from './dom.js';

let materials = null;
let current = null; // the recipe JSON v1 being edited
let timer = null;

async function library() {
  if (!materials) materials = (await api('GET', '/api/materials')).materials;
  return materials;
}

function densityOf(name) {
  const m = materials.find((x) => x.name === name) ||
    materials.find((x) => name.startsWith(`${x.name}_`));
  return m ? m.density_kg_m3 : null;
}

/** The recipe of the editor: the loaded JSON with the table's masses and the fields. */
function recipeOf(root) {
  const r = JSON.parse(JSON.stringify(current || {}));
  const kg = {};
  root.querySelectorAll('#constituents tbody tr').forEach((tr) => {
    const name = tr.querySelector('.c-name').value.trim();
    const input = tr.querySelector('.c-mass');
    // the exact mass until the field is edited (it shows the mass rounded as the CLI does)
    const mass = input.dataset.exact ?? input.value;
    if (name) kg[name] = mass === '' ? 0 : Number(mass);
  });
  r.kg_per_m3 = kg;
  const form = root.querySelector('#recipe-extra');
  for (const key of ['superplasticiser_to_water', 'paste_viscosity_pa_s']) {
    const el = form.elements[key];
    const v = el.dataset.exact !== undefined ? Number(el.dataset.exact) : value(form, key);
    if (v === undefined) delete r[key];
    else r[key] = v;
  }
  const name = value(form, 'name');
  if (name) r.name = name;
  return r;
}

function constituentRow(name, mass) {
  const tr = h('tr', {},
    h('td', {}, h('input', { class: 'c-name', value: name, list: 'material-names', 'aria-label': 'constituent' })),
    h('td', { class: 'num' }, h('input', { class: 'c-mass num', type: 'number', step: 'any', min: 0, value: fixed(mass, 2), 'data-exact': mass, 'aria-label': `${name} kg/m3`, oninput: (e) => { delete e.target.dataset.exact; } })),
    h('td', { class: 'num c-density' }, fixed(densityOf(name), 0)),
    h('td', { class: 'num c-volume' }, '-'),
    h('td', {}, h('button', { type: 'button', class: 'small', 'aria-label': `remove ${name}`, onclick: () => { tr.remove(); schedule(); } }, 'Remove')));
  tr.querySelector('.c-name').addEventListener('change', (e) => {
    tr.querySelector('.c-density').textContent = fixed(densityOf(e.target.value), 0);
  });
  return tr;
}

function fillEditor(root, recipe) {
  current = recipe;
  const body = root.querySelector('#constituents tbody');
  body.replaceChildren(...Object.entries(recipe.kg_per_m3 || {}).map(([n, m]) => constituentRow(n, m)));
  const form = root.querySelector('#recipe-extra');
  form.elements.name.value = recipe.name || recipe.id || '';
  for (const [key, digits] of [['superplasticiser_to_water', 3], ['paste_viscosity_pa_s', 3]]) {
    const el = form.elements[key];
    const v = recipe[key];
    el.value = v === undefined || v === null ? '' : fixed(v, digits);
    if (v === undefined || v === null) delete el.dataset.exact;
    else el.dataset.exact = v;
    el.oninput = () => { delete el.dataset.exact; };
  }
  root.querySelector('#recipe-title').textContent = recipe.name || recipe.id || 'Recipe';
  schedule(0);
}

function schedule(delay = 300) {
  clearTimeout(timer);
  timer = setTimeout(() => evaluate(document.getElementById('recipe-page')), delay);
}

function figures(s) {
  const rows = [
    ['total volume', fixed(s.total_volume_m3, 4), 'm3'],
    ['total mass', fixed(s.total_mass_kg_per_m3, 1), 'kg/m3'],
    ['binder', fixed(s.binder_kg_m3, 1), 'kg/m3'],
    ['water/binder', fixed(s.water_to_binder, 3), '-'],
    ['water/cement', fixed(s.water_to_cement, 3), '-'],
    ['SP/water', fixed(s.superplasticiser_to_water, 3), '-'],
    ['paste volume', fixed(s.paste_volume_m3, 4), 'm3'],
    ['solids volume', fixed(s.solids_volume_m3, 4), 'm3'],
    ['paste/solids', fixed(s.paste_to_solids, 3), '-'],
    ['fresh density', fixed(s.fresh_density_kg_m3, 1), 'kg/m3'],
  ];
  if (s.strength) {
    rows.push(['cube strength', fixed(s.strength.cube_strength_mpa, 1), 'MPa'],
      ['cube sigma', fixed(s.strength.cube_strength_uncertainty_mpa, 1), 'MPa'],
      ['cylinder strength', fixed(s.strength.cylinder_strength_mpa, 1), 'MPa'],
      ['cylinder sigma', fixed(s.strength.cylinder_strength_uncertainty_mpa, 1), 'MPa'],
      ['strength class', s.strength.strength_class || '< C8/10', 'EN 206']);
  }
  return h('table', { class: 'data', id: 'recipe-figures' },
    h('thead', {}, h('tr', {}, h('th', { scope: 'col' }, 'figure'), h('th', { class: 'num', scope: 'col' }, 'value'), h('th', { scope: 'col' }, 'unit'))),
    h('tbody', {}, rows.map(([a, b, c]) => h('tr', { 'data-figure': a }, h('th', { scope: 'row' }, a), h('td', { class: 'num' }, b), h('td', {}, c)))));
}

function predictions(p, classes) {
  const star = p.extrapolated ? '*' : '';
  const t = (v) => (v === null ? '-' : fixed(v, 2) + star);
  return h('div', {},
    h('table', { class: 'data', id: 'recipe-predicted' },
      h('thead', {}, h('tr', {}, ['t500 (s)', 'L-box t200 (s)', 'L-box t400 (s)', 'L-box level-off (s)', 'EN 206 classes'].map((c) => h('th', { class: 'num', scope: 'col' }, c)))),
      h('tbody', {}, h('tr', {}, h('td', { class: 'num' }, t(p.t500_s)), h('td', { class: 'num' }, t(p.t200_s)),
        h('td', { class: 'num' }, t(p.t400_s)), h('td', { class: 'num' }, t(p.level_off_s)),
        h('td', { class: 'num' }, Object.values(classes).join(' ') || '-')))),
    h('p', { class: 'note' }, `predictions from table ${p.table}${p.extrapolated ? ' (* extrapolated beyond the table)' : ''}`));
}

async function evaluate(root) {
  if (!root || !current) return;
  const out = root.querySelector('#recipe-results');
  clearErrors(root);
  try {
    const r = await api('POST', '/api/recipe/evaluate', { recipe: recipeOf(root) });
    const vol = new Map(r.summary.constituents.map((c) => [c.constituent, c.volume_m3]));
    root.querySelectorAll('#constituents tbody tr').forEach((tr) => {
      const name = tr.querySelector('.c-name').value.trim();
      tr.querySelector('.c-volume').textContent = vol.has(name) ? fixed(vol.get(name), 4) : '-';
    });
    root.querySelector('#total-volume').textContent = `${fixed(r.summary.total_volume_m3, 4)} m3`;
    const v = r.viscosity;
    out.replaceChildren(
      h('section', {}, h('h3', {}, 'Figures'), figures(r.summary)),
      h('section', {}, h('h3', {}, 'Plastic viscosity, step by step'),
        h('p', {}, `paste ${fixed(v.paste_volume_m3, 4)} m3, ${fixed(v.paste_viscosity_pa_s, 3)} Pa s (${v.paste_viscosity_source})`),
        objectTable(v.steps.map((s, i) => ({ ...s, step: i + 1 })), [
          { key: 'step', label: 'step' }, { key: 'phase', label: 'phase' },
          { key: 'phi', label: 'phi', digits: 4, unit: '-' }, { key: 'factor', label: 'factor', digits: 4, unit: '-' },
          { key: 'model', label: 'model' }, { key: 'viscosity_pa_s', label: 'viscosity', digits: 3, unit: 'Pa s' }],
        { id: 'viscosity-steps' }),
        h('p', { id: 'viscosity-result' }, `plastic viscosity without fibres ${fixed(v.plastic_viscosity_without_fibres_pa_s, 2)} Pa s, with fibres ${fixed(v.plastic_viscosity_pa_s, 2)} Pa s`)),
      h('section', {}, h('h3', {}, 'Predicted flow times and classes'), predictions(r.predicted, r.classes)),
      r.warnings.length || r.summary.warnings.length
        ? h('ul', { class: 'warnings' }, [...r.warnings, ...r.summary.warnings].map((w) => h('li', {}, w))) : null);
    setStatus('');
  } catch (e) {
    showError(root, e, () => null);
    out.replaceChildren(h('p', { class: 'form-error' }, e.message));
  }
}

async function load(root, body) {
  const msg = root.querySelector('#load-error');
  msg.textContent = '';
  try {
    if (body.ref && /^mix[0-9]+$/.test(body.ref)) fillEditor(root, await api('GET', `/api/mixes/${body.ref}`));
    else if (body.ref) {
      const m = body.ref.match(/^(recipe|design):([0-9]+)(?::([0-9]+))?$/);
      if (!m) throw new Error(`${body.ref}: give mix1 ... mix8, recipe:N or design:N:K`);
      const path = m[1] === 'design' ? `/api/project/design/${m[2]}/${m[3] || 1}` : `/api/project/recipe/${m[2]}`;
      fillEditor(root, await api('GET', path));
    } else fillEditor(root, body.recipe);
  } catch (e) {
    msg.textContent = e.message;
  }
}

export async function recipePage(main, params) {
  await library();
  const mixes = (await api('GET', '/api/mixes')).mixes;
  const root = h('div', { id: 'recipe-page', class: 'page' });
  const extra = h('form', { id: 'recipe-extra', class: 'grid', onsubmit: (e) => e.preventDefault(), oninput: () => schedule() },
    field({ form: 'r', name: 'name', label: 'Name' }),
    field({ form: 'r', name: 'superplasticiser_to_water', label: 'SP/water', unit: '-', type: 'number', step: 'any', help: 'superplasticiser as a ratio of the water' }),
    field({ form: 'r', name: 'paste_viscosity_pa_s', label: 'Paste viscosity', unit: 'Pa s', type: 'number', step: 'any', help: 'measured; empty: the paste model' }));
  const table = h('table', { class: 'data edit', id: 'constituents', oninput: () => schedule() },
    h('thead', {}, h('tr', {}, h('th', { scope: 'col' }, 'constituent'), h('th', { class: 'num', scope: 'col' }, 'mass (kg/m3)'),
      h('th', { class: 'num', scope: 'col' }, 'density (kg/m3)'), h('th', { class: 'num', scope: 'col' }, 'volume (m3)'), h('th', {}, ''))),
    h('tbody', {}),
    h('tfoot', {}, h('tr', {}, h('th', { scope: 'row' }, 'total'), h('td', {}), h('td', {}), h('td', { class: 'num', id: 'total-volume' }, '-'), h('td', {}))));
  const loadForm = h('form', { class: 'toolbar', onsubmit: (e) => {
    e.preventDefault();
    const ref = value(e.target, 'ref');
    if (ref) load(root, { ref });
  } },
    field({ form: 'rl', name: 'ref', label: 'Load', options: [['', 'a reference mix…'], ...mixes.map((m) => [m.id, `${m.id}: ${m.name}`])] }),
    h('button', { type: 'submit' }, 'Load mix'),
    h('label', { for: 'f-db-ref' }, 'or database id'),
    h('input', { id: 'f-db-ref', placeholder: 'recipe:N or design:N:K', size: 18 }),
    h('button', { type: 'button', onclick: () => load(root, { ref: root.querySelector('#f-db-ref').value.trim() }) }, 'Load id'),
    h('label', { for: 'f-file' }, 'or file'),
    h('input', { id: 'f-file', type: 'file', accept: '.json,application/json', onchange: async (e) => {
      const f = e.target.files[0];
      if (!f) return;
      try { load(root, { recipe: JSON.parse(await f.text()) }); } catch (err) { root.querySelector('#load-error').textContent = `${f.name}: ${err.message}`; }
    } }),
    h('span', { class: 'form-error', id: 'load-error', role: 'alert' }));
  const actions = h('form', { class: 'toolbar', id: 'recipe-actions', onsubmit: (e) => e.preventDefault() },
    h('button', { type: 'button', onclick: () => constituentAdd(root) }, 'Add constituent'),
    h('button', { type: 'button', id: 'recipe-save', onclick: async () => {
      try { const r = await api('POST', '/api/recipes', { recipe: recipeOf(root) }); setStatus(`saved as ${r.id}`); } catch (e) { setStatus(e.message); }
    } }, 'Save to project'),
    h('button', { type: 'button', onclick: () => download('POST', '/api/recipe/export', { recipe: recipeOf(root), format: 'json' }, 'recipe.json').catch((e) => setStatus(e.message)) }, 'Export JSON'),
    field({ form: 'ra', name: 'batch_volume_m3', label: 'Batch', unit: 'm3', type: 'number', step: 'any', value: 1, min: 0 }),
    h('button', { type: 'button', onclick: () => download('POST', '/api/recipe/export', { recipe: recipeOf(root), format: 'csv', batch_volume_m3: value(actions, 'batch_volume_m3') }, 'batch.csv').catch((e) => showError(actions, e)) }, 'Batch ticket CSV'),
    h('button', { type: 'button', id: 'recipe-simulate', onclick: () => {
      sessionStorage.setItem('sccmix-sim-recipe', JSON.stringify(recipeOf(root)));
      location.hash = '#simulations?recipe=editor';
    } }, 'Simulate…'),
    h('span', { class: 'form-error' }));
  root.append(h('h2', { id: 'recipe-title' }, 'Recipe'), loadForm,
    h('div', { class: 'columns' },
      h('section', { class: 'editor' }, table, h('datalist', { id: 'material-names' }, materials.map((m) => h('option', { value: m.name }))), extra, actions),
      h('section', { id: 'recipe-results', class: 'results', 'aria-live': 'polite' })));
  main.replaceChildren(root);
  await load(root, { ref: params.get('ref') || 'mix4' });
}

function constituentAdd(root) {
  const tr = constituentRow('', 0);
  root.querySelector('#constituents tbody').append(tr);
  tr.querySelector('.c-name').focus();
}
