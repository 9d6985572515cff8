// The Design page: grade or strength, viscosity or flow-time target, fibres, objective and
// count; the designed mixes as the CLI's table, each opening in the recipe page, and
// `verify`: a slump-flow run of each in the simulation queue.
import { api } from './api.js';
import { h, fixed, field, value, clearErrors, showError, cliTable, setStatus } from './dom.js';

const GRADES = ['35', '45', '60', '80', '100', '100f', '140', '160'];

function request(form) {
  const mode = value(form, 'mode');
  const body = {};
  if (mode === 'grade') body.grade = value(form, 'grade');
  if (mode === 'strength') body.strength_mpa = value(form, 'strength_mpa');
  if (mode === 'class') body.class = value(form, 'class');
  const target = value(form, 'target');
  if (target === 'viscosity') body.target_viscosity_pa_s = value(form, 'target_viscosity_pa_s');
  if (target === 't500') body.target_t500_s = value(form, 'target_t500_s');
  for (const k of ['fibres_volume_fraction', 'count', 'air_pct', 'tolerance_pct', 'objective']) {
    const v = value(form, k);
    if (v !== undefined) body[k] = v;
  }
  return body;
}

function results(root, d) {
  const out = root.querySelector('#design-results');
  const header = h('p', { id: 'design-summary' },
    `Grade ${d.grade} (${fixed(d.cube_strength_mpa, 0)} MPa): ${d.mixes.length} mixes, objective ${d.objective}, target ${fixed(d.target_viscosity_pa_s, 2)} Pa s without fibres; stored as ${d.design_id}`);
  const id = d.design_id.split(':')[1];
  const actions = h('table', { class: 'data', id: 'design-mixes' },
    h('thead', {}, h('tr', {}, ['mix', 'name', 'volume (m3)', 'eta (Pa s)', ''].map((c) => h('th', { scope: 'col' }, c)))),
    h('tbody', {}, d.mixes.map((m, k) => h('tr', {},
      h('th', { scope: 'row' }, `mix ${k + 1}`), h('td', {}, m.name), h('td', { class: 'num' }, fixed(m.volume_m3, 4)),
      h('td', { class: 'num' }, fixed(m.plastic_viscosity_pa_s, 2)),
      h('td', {}, h('a', { href: `#recipe?ref=design:${id}:${k + 1}`, class: 'button', 'data-open-mix': k + 1 }, 'Open in recipe'), ' ',
        h('button', { type: 'button', onclick: () => verify(id, [k + 1]) }, 'Verify (slump)'))))));
  out.replaceChildren(header,
    cliTable(d.table, { id: 'design-table' }),
    h('p', { class: 'note' }, `predictions from table ${d.mixes[0].predicted.table} (* extrapolated beyond the table); strengths: mean 28-day and 1 sigma`),
    (d.warnings || []).length ? h('ul', { class: 'warnings' }, d.warnings.map((w) => h('li', {}, w))) : null,
    h('h3', {}, 'Mixes'), actions,
    h('p', {}, h('button', { type: 'button', onclick: () => verify(id, d.mixes.map((_, k) => k + 1)) }, 'Verify all (slump-flow runs)'),
      ' ', h('a', { href: `/api/report/design/${id}`, target: '_blank', class: 'button' }, 'Report (HTML)')));
}

async function verify(id, mixes) {
  try {
    for (const k of mixes) await api('POST', '/api/simulations', { scene: 'slump', ref: `design:${id}:${k}` });
    location.hash = '#simulations';
  } catch (e) {
    setStatus(e.message);
  }
}

export function designPage(main) {
  const form = h('form', { id: 'design-form', class: 'grid', novalidate: true },
    h('fieldset', {}, h('legend', {}, 'Strength'),
      field({ form: 'd', name: 'mode', label: 'Give', options: [['grade', 'a grade'], ['strength', 'a strength f_ck,cube'], ['class', 'an EN 206 class']], value: 'grade' }),
      field({ form: 'd', name: 'grade', label: 'Grade', options: GRADES, value: '60', unit: 'MPa' }),
      field({ form: 'd', name: 'strength_mpa', label: 'Strength f_ck,cube', type: 'number', step: 'any', unit: 'MPa' }),
      field({ form: 'd', name: 'class', label: 'Class', placeholder: 'C55/67', unit: 'EN 206' })),
    h('fieldset', {}, h('legend', {}, 'Flow target'),
      field({ form: 'd', name: 'target', label: 'Target', options: [['grade', "the grade's viscosity"], ['viscosity', 'a plastic viscosity'], ['t500', 'a slump-flow t500']], value: 'grade' }),
      field({ form: 'd', name: 'target_viscosity_pa_s', label: 'Viscosity without fibres', type: 'number', step: 'any', unit: 'Pa s' }),
      field({ form: 'd', name: 'target_t500_s', label: 't500', type: 'number', step: 'any', unit: 's' })),
    h('fieldset', {}, h('legend', {}, 'Search'),
      field({ form: 'd', name: 'fibres_volume_fraction', label: 'Steel fibres', type: 'number', step: 'any', unit: 'volume fraction', help: "empty: the grade's" }),
      field({ form: 'd', name: 'objective', label: 'Objective', options: ['closest', 'min-cement', 'min-cost', 'min-co2'], value: 'closest' }),
      field({ form: 'd', name: 'count', label: 'Mixes', type: 'number', step: 1, value: 4, unit: 'count' }),
      field({ form: 'd', name: 'air_pct', label: 'Entrapped air', type: 'number', step: 'any', value: 0, unit: '%' }),
      field({ form: 'd', name: 'tolerance_pct', label: 'Tolerance on the viscosity', type: 'number', step: 'any', value: 5, unit: '%' })),
    h('div', { class: 'actions' }, h('button', { type: 'submit', id: 'design-submit' }, 'Design'),
      h('span', { class: 'form-error', role: 'alert' })));
  const root = h('div', { id: 'design-page', class: 'page' }, h('h2', {}, 'Design'), form,
    h('section', { id: 'design-results', 'aria-live': 'polite' }));
  const sync = () => {
    const mode = value(form, 'mode');
    const target = value(form, 'target');
    const show = (name, on) => { form.querySelector(`.field[data-field="${name}"]`).hidden = !on; };
    show('grade', mode === 'grade');
    show('strength_mpa', mode === 'strength');
    show('class', mode === 'class');
    show('target_viscosity_pa_s', target === 'viscosity');
    show('target_t500_s', target === 't500');
  };
  form.addEventListener('change', sync);
  form.addEventListener('submit', async (e) => {
    e.preventDefault();
    clearErrors(form);
    const button = form.querySelector('#design-submit');
    button.disabled = true;
    setStatus('designing…');
    try {
      results(root, await api('POST', '/api/design', request(form)));
      setStatus('');
    } catch (err) {
      showError(form, err, (f) => f);
      setStatus('');
    } finally {
      button.disabled = false;
    }
  });
  sync();
  main.replaceChildren(root);
}
