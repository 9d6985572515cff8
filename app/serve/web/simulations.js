// The Simulations page: a slump-flow, J-ring or L-box run of a recipe started in the
// background (one runs at a time, the others wait), its progress by polling (time, spread or
// front, ETA), cancelling, the result with the report's charts and particle views, and the
// runs of the project database.
import { api } from './api.js';
import { h, fixed, field, value, clearErrors, showError, setStatus } from './dom.js';

let poll = null;

function request(form) {
  const body = { scene: value(form, 'scene') };
  const ref = value(form, 'ref');
  const editor = sessionStorage.getItem('sccmix-sim-recipe');
  if (ref === 'editor' && editor) body.recipe = JSON.parse(editor);
  else body.ref = ref;
  for (const k of ['until_s', 'particles', 'tau_y_pa', 'bars']) {
    const v = value(form, k);
    if (v !== undefined) body[k] = v;
  }
  return body;
}

function jobRow(j, root) {
  const busy = j.state === 'queued' || j.state === 'running';
  return h('tr', { 'data-job': j.id, 'data-state': j.state },
    h('td', { class: 'num' }, j.id), h('td', {}, j.scene), h('td', {}, j.recipe), h('td', { class: 'state' }, j.state),
    h('td', { class: 'num' }, fixed(j.time_s, 2)), h('td', { class: 'num' }, j.end_time_s === null ? '-' : fixed(j.end_time_s, 2)),
    h('td', { class: 'num' }, j.length_name ? `${fixed(j.length_mm, 0)} (${j.length_name})` : '-'),
    h('td', { class: 'num' }, j.eta || '-'),
    h('td', {}, j.run_id || (j.error ? h('span', { class: 'form-error' }, j.error) : '-')),
    h('td', {}, busy ? h('button', { type: 'button', onclick: () => api('POST', `/api/simulations/${j.id}/cancel`).then(() => refresh(root)).catch((e) => setStatus(e.message)) }, 'Cancel') : null,
      j.run_id ? h('button', { type: 'button', 'data-show-run': j.run_id, onclick: () => showRun(root, j.run_id, j.id) }, 'Result') : null));
}

const FIGURES = [
  ['t500_s', 't500', 's', 2], ['spread_mm', 'spread', 'mm', 0], ['final_spread_mm', 'final spread', 'mm', 0],
  ['stop_time_s', 'stop time', 's', 2], ['t200_s', 't200', 's', 2], ['t400_s', 't400', 's', 2],
  ['level_off_s', 'level-off', 's', 2], ['passing_ratio', 'H2/H1', '-', 3], ['blocking_step_mm', 'blocking step', 'mm', 1],
  ['simulated_time_s', 'simulated time', 's', 2], ['wall_time_s', 'wall time', 's', 1], ['particles', 'particles', 'count', 0],
  ['plastic_viscosity_pa_s', 'plastic viscosity', 'Pa s', 2], ['yield_stress_pa', 'yield stress', 'Pa', 1],
  ['volume_error_pct', 'volume error', '%', 2]];

async function showRun(root, runId, jobId) {
  const out = root.querySelector('#run-result');
  const n = runId.split(':')[1];
  let results = null;
  if (jobId) results = (await api('GET', `/api/simulations/${jobId}`)).result;
  if (!results) results = (await api('GET', `/api/project/run/${n}`)).results;
  const rows = FIGURES.filter(([k]) => results && k in results).map(([k, label, unit, d]) =>
    h('tr', {}, h('th', { scope: 'row' }, label), h('td', { class: 'num' }, results[k] === null ? '-' : fixed(results[k], d)), h('td', {}, unit)));
  out.replaceChildren(h('h3', {}, `Result of ${runId}${results && results.interrupted ? ' (interrupted)' : ''}`),
    h('table', { class: 'data', id: 'run-figures' },
      h('thead', {}, h('tr', {}, h('th', { scope: 'col' }, 'figure'), h('th', { class: 'num', scope: 'col' }, 'value'), h('th', { scope: 'col' }, 'unit'))),
      h('tbody', {}, rows)),
    h('iframe', { src: `/api/report/run/${n}`, title: `report of ${runId}`, class: 'report', id: 'run-report' }));
}

async function refresh(root) {
  const s = await api('GET', '/api/simulations');
  root.querySelector('#jobs tbody').replaceChildren(...s.jobs.map((j) => jobRow(j, root)));
  root.querySelector('#queue-note').textContent = `one run at a time; at most ${s.max_queued} wait`;
  root.querySelector('#runs tbody').replaceChildren(...s.runs.slice().reverse().map((r) => h('tr', {},
    h('td', {}, r.id), h('td', {}, r.scene), h('td', { class: 'num' }, fixed(r.wall_time_s, 2)), h('td', {}, r.created_utc),
    h('td', {}, h('button', { type: 'button', onclick: () => showRun(root, r.id) }, 'Result')))));
  const busy = s.jobs.some((j) => j.state === 'queued' || j.state === 'running');
  clearTimeout(poll);
  if (busy && document.body.contains(root)) poll = setTimeout(() => refresh(root).catch(() => {}), 500);
}

export async function simulationsPage(main, params) {
  const mixes = (await api('GET', '/api/mixes')).mixes;
  const refs = mixes.map((m) => [m.id, `${m.id}: ${m.name}`]);
  if (params.get('recipe') === 'editor' && sessionStorage.getItem('sccmix-sim-recipe')) refs.unshift(['editor', 'the recipe page\'s recipe']);
  const form = h('form', { id: 'sim-form', class: 'grid', novalidate: true },
    field({ form: 's', name: 'ref', label: 'Recipe', options: refs, value: refs[0][0] }),
    field({ form: 's', name: 'ref_id', label: 'or database id', placeholder: 'recipe:N or design:N:K' }),
    field({ form: 's', name: 'scene', label: 'Test', options: [['slump', 'slump flow (EN 12350-8)'], ['jring', 'J-ring (EN 12350-12)'], ['lbox', 'L-box (EN 12350-10)']], value: 'slump' }),
    field({ form: 's', name: 'until_s', label: 'Simulated time', type: 'number', step: 'any', unit: 's', help: 'empty: until the flow stops' }),
    field({ form: 's', name: 'particles', label: 'Particles', type: 'number', step: 1, unit: 'count', help: 'empty: the default resolution (minutes per run)' }),
    field({ form: 's', name: 'tau_y_pa', label: 'Yield stress', type: 'number', step: 'any', unit: 'Pa', help: 'empty: the default' }),
    field({ form: 's', name: 'bars', label: 'Bars', type: 'number', step: 1, unit: 'count', help: 'L-box 2 or 3; J-ring 4 to 32' }),
    h('div', { class: 'actions' }, h('button', { type: 'submit', id: 'sim-start' }, 'Start'), h('span', { class: 'form-error', role: 'alert' })));
  const root = h('div', { id: 'simulations-page', class: 'page' }, h('h2', {}, 'Simulations'), form,
    h('h3', {}, 'Queue'), h('p', { class: 'note', id: 'queue-note' }),
    h('table', { class: 'data', id: 'jobs' }, h('thead', {}, h('tr', {}, ['job', 'test', 'recipe', 'state', 'time (s)', 'until (s)', 'length (mm)', 'ETA', 'run', ''].map((c) => h('th', { scope: 'col' }, c)))), h('tbody', {})),
    h('section', { id: 'run-result' }),
    h('h3', {}, 'Runs in the project database'),
    h('table', { class: 'data', id: 'runs' }, h('thead', {}, h('tr', {}, ['run', 'test', 'wall time (s)', 'created (UTC)', ''].map((c) => h('th', { scope: 'col' }, c)))), h('tbody', {})));
  form.addEventListener('submit', async (e) => {
    e.preventDefault();
    clearErrors(form);
    const body = request(form);
    const id = value(form, 'ref_id');
    if (id) { delete body.recipe; body.ref = id; }
    try {
      await api('POST', '/api/simulations', body);
      await refresh(root);
    } catch (err) {
      showError(form, err, (f) => (f === 'ref' && id ? 'ref_id' : f === 'recipe' ? 'ref' : f));
    }
  });
  main.replaceChildren(root);
  await refresh(root);
}
