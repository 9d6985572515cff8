// The Mix table page: the grades' typical-mix tables as `sccmix mix-table` prints them, with
// exports (CSV, JSON, Markdown).
import { api, download } from './api.js';
import { h, fixed, field, value, clearErrors, showError, cliTable, setStatus } from './dom.js';

function request(form) {
  const grades = (value(form, 'grades') || '').split(',').map((g) => g.trim()).filter((g) => g);
  const body = { grades, count: value(form, 'count'), objective: value(form, 'objective') };
  if (body.count === undefined) delete body.count;
  return body;
}

export function mixTablePage(main) {
  const form = h('form', { id: 'mix-table-form', class: 'grid', novalidate: true },
    field({ form: 't', name: 'grades', label: 'Grades', value: '35,45,60,80,100', unit: 'MPa, comma list' }),
    field({ form: 't', name: 'count', label: 'Mixes per grade', type: 'number', step: 1, value: 4, unit: 'count' }),
    field({ form: 't', name: 'objective', label: 'Objective', options: ['closest', 'min-cement', 'min-cost', 'min-co2'], value: 'closest' }),
    h('div', { class: 'actions' }, h('button', { type: 'submit' }, 'Compute'),
      ...[['csv', 'CSV'], ['json', 'JSON'], ['markdown', 'Markdown']].map(([f, label]) => h('button', { type: 'button', onclick: () => {
        download('POST', '/api/mix-table', { ...request(form), format: f }, `mix-table.${f}`).catch((e) => showError(form, e));
      } }, `Export ${label}`)),
      h('span', { class: 'form-error', role: 'alert' })));
  const out = h('section', { id: 'mix-table-results', 'aria-live': 'polite' });
  form.addEventListener('submit', async (e) => {
    e.preventDefault();
    clearErrors(form);
    setStatus('designing every grade…');
    try {
      const t = await api('POST', '/api/mix-table', request(form));
      out.replaceChildren(...t.grades.map((g) => h('section', { class: 'grade' },
        h('h3', {}, `Grade ${g.grade} (${fixed(g.cube_strength_mpa, 0)} MPa${g.strength_class ? `, ${g.strength_class}` : ''}): w/b ${fixed(g.water_to_binder_grade, 2)}, SP/w ${fixed(g.superplasticiser_to_water_grade, 3)}, target ${fixed(g.target_viscosity_pa_s, 2)} Pa s without fibres, reference ${g.reference_mix}`),
        g.mixes.length ? cliTable(g.table) : h('p', { class: 'form-error' }, `infeasible: ${g.info}`))),
      h('p', { class: 'note' }, `Predicted flow times from correlation table ${t.correlation_table.name} (* = extrapolated)${t.correlation_table.source ? `: ${t.correlation_table.source}` : ''}`),
      t.failures.length ? h('ul', { class: 'warnings' }, t.failures.map((f) => h('li', {}, f))) : null);
      setStatus('');
    } catch (err) {
      showError(form, err);
      setStatus('');
    }
  });
  main.replaceChildren(h('div', { id: 'mix-table-page', class: 'page' }, h('h2', {}, 'Mix table'), form, out));
}
