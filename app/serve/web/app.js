// The page router: #recipe, #design, #mix-table, #simulations, #project (with ?key=value).
import { recipePage } from './recipe.js';
import { designPage } from './design.js';
import { mixTablePage } from './mixtable.js';
import { simulationsPage } from './simulations.js';
import { projectPage } from './project.js';

const PAGES = {
  recipe: recipePage, design: designPage, 'mix-table': mixTablePage,
  simulations: simulationsPage, project: projectPage,
};

async function route() {
  const [name, query] = (location.hash.slice(1) || 'design').split('?');
  const page = PAGES[name] ? name : 'design';
  document.querySelectorAll('nav a').forEach((a) => {
    if (a.dataset.page === page) a.setAttribute('aria-current', 'page');
    else a.removeAttribute('aria-current');
  });
  const main = document.getElementById('main');
  try {
    await PAGES[page](main, new URLSearchParams(query || ''));
    document.documentElement.dataset.page = page;
  } catch (e) {
    main.textContent = `This page could not load: ${e.message}`;
  }
}

window.addEventListener('hashchange', route);
route();
