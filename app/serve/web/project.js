// The Project page: the project database's recipes, designs, runs and correlation tables;
// show, open, report, export and delete.
import { api, download } from './api.js';
import { h, fixed, setStatus } from './dom.js';

const KINDS = [
  ['recipe', 'Recipes', [['name', 'name'], ['source', 'source'], ['created_utc', 'created (UTC)']]],
  ['design', 'Designs', [['grade', 'grade (MPa)'], ['objective', 'objective'], ['mixes', 'mixes (count)'], ['created_utc', 'created (UTC)']]],
  ['run', 'Runs', [['scene', 'test'], ['wall_time_s', 'wall time (s)'], ['created_utc', 'created (UTC)']]],
  ['table', 'Correlation tables', [['name', 'name'], ['default', 'default'], ['source', 'source']]],
];

function actions(kind, id, root) {
  const n = id.split(':')[1];
  const buttons = [
    h('button', { type: 'button', onclick: async () => {
      const j = await api('GET', `/api/project/${kind}/${n}`);
      root.querySelector('#project-show').replaceChildren(h('h3', {}, id), h('pre', { class: 'json' }, JSON.stringify(j, null, 2)));
    } }, 'Show'),
    h('button', { type: 'button', onclick: () => download('GET', `/api/project/${kind}/${n}/export`, undefined, `${kind}-${n}.json`).catch((e) => setStatus(e.message)) }, 'Export'),
  ];
  if (kind === 'recipe' || kind === 'design') buttons.push(h('a', { class: 'button', href: `#recipe?ref=${kind}:${n}${kind === 'design' ? ':1' : ''}` }, 'Open'));
  if (kind !== 'table') buttons.push(h('a', { class: 'button', href: `/api/report/${kind}/${n}`, target: '_blank' }, 'Report'));
  buttons.push(h('button', { type: 'button', class: 'danger', onclick: async () => {
    if (!window.confirm(`Delete ${id}${kind === 'design' ? ' and its mixes' : ''}?`)) return;
    try { await api('DELETE', `/api/project/${kind}/${n}`); setStatus(`deleted ${id}`); await render(root); } catch (e) { setStatus(e.message); }
  } }, 'Delete'));
  return buttons;
}

async function render(root) {
  const p = await api('GET', '/api/project');
  root.querySelector('#project-db').textContent = `database ${p.database} (schema ${p.schema_version})`;
  const sections = [];
  for (const [kind, title, cols] of KINDS) {
    const rows = (await api('GET', `/api/project/${kind}s`))[`${kind}s`];
    sections.push(h('section', { class: 'kind' }, h('h3', {}, `${title} (${rows.length})`),
      h('table', { class: 'data', id: `project-${kind}s` },
        h('thead', {}, h('tr', {}, h('th', { scope: 'col' }, 'id'), cols.map(([, l]) => h('th', { scope: 'col' }, l)), h('th', {}, ''))),
        h('tbody', {}, rows.slice().reverse().map((r) => h('tr', {}, h('td', {}, r.id),
          cols.map(([k]) => h('td', { class: typeof r[k] === 'number' ? 'num' : '' },
            typeof r[k] === 'number' ? (k === 'wall_time_s' ? fixed(r[k], 2) : r[k]) : typeof r[k] === 'boolean' ? (r[k] ? 'yes' : '') : r[k])),
          h('td', { class: 'row-actions' }, actions(kind, r.id, root))))))));
  }
  root.querySelector('#project-kinds').replaceChildren(...sections);
}

export async function projectPage(main) {
  const root = h('div', { id: 'project-page', class: 'page' }, h('h2', {}, 'Project'), h('p', { class: 'note', id: 'project-db' }),
    h('div', { id: 'project-kinds' }), h('section', { id: 'project-show' }));
  main.replaceChildren(root);
  await render(root);
}
