// The browser test of `sccmix serve`: Debian's headless Chromium, driven by playwright-core,
// loads the app at 1280x800, designs grade 60 from the keyboard, checks the results table
// (four mixes of 1.000 m3), opens a mix in the recipe page, starts a coarse slump-flow run of
// it and waits for its result (the report's charts), checks the print layout, and takes
// screenshots that must not be blank (tests/app/png_stats.py: size, colours, ink).
//   node serve.test.mjs SCCMIX DATA_DIR OUTPUT_DIR
import { spawn, execFileSync } from 'node:child_process';
import { mkdtempSync, rmSync, mkdirSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';
import assert from 'node:assert/strict';
import { chromium } from 'playwright-core';

const [exe, dataDir, outDir] = process.argv.slice(2);
if (!exe || !dataDir || !outDir) {
  console.error('usage: node serve.test.mjs SCCMIX DATA_DIR OUTPUT_DIR');
  process.exit(2);
}
const here = dirname(fileURLToPath(import.meta.url));
const pngStats = join(here, '..', 'app', 'png_stats.py');
mkdirSync(outDir, { recursive: true });
const work = mkdtempSync(join(tmpdir(), 'sccmix-browser-'));
const started = Date.now();

function startServer() {
  const server = spawn(exe, ['--data-dir', dataDir, '--db', join(work, 'browser.db'), 'serve', '--port', '0'],
    { stdio: ['ignore', 'pipe', 'inherit'] });
  return new Promise((resolve, reject) => {
    let text = '';
    const timer = setTimeout(() => reject(new Error(`no address from sccmix serve: ${text}`)), 20000);
    server.stdout.on('data', (d) => {
      text += d;
      const m = text.match(/http:\/\/127\.0\.0\.1:([0-9]+)\//);
      if (m) { clearTimeout(timer); resolve({ server, url: m[0] }); }
    });
    server.on('exit', (code) => reject(new Error(`sccmix serve exited ${code}: ${text}`)));
  });
}

/** Saves a screenshot and checks that it shows something: its size and png_stats.py's figures. */
async function screenshot(page, name) {
  const file = join(outDir, `serve_${name}.png`);
  const png = await page.screenshot({ path: file, fullPage: false });
  const stats = execFileSync('python3', [pngStats, file], { encoding: 'utf8' });
  const m = stats.match(/width=(\d+) height=(\d+) colours=(\d+) non_white=([0-9.]+)/);
  assert.ok(m, stats);
  const [w, hgt, colours, ink] = [Number(m[1]), Number(m[2]), Number(m[3]), Number(m[4])];
  console.log(`screenshot ${file}: ${png.length} bytes, ${w}x${hgt}, ${colours} colours, ${(100 * ink).toFixed(1)} % ink`);
  assert.equal(w, 1280);
  assert.equal(hgt, 800);
  assert.ok(png.length > 20000, `${name}: ${png.length} bytes looks blank`);
  assert.ok(colours > 40, `${name}: ${colours} colours looks blank`);
  assert.ok(ink > 0.02 && ink < 0.95, `${name}: ${ink} of the pixels inked`);
}

let browser;
let server;
const problems = [];
try {
  const s = await startServer();
  server = s.server;
  const profile = mkdtempSync(join(tmpdir(), 'sccmix-chromium-'));
  browser = await chromium.launchPersistentContext(profile, {
    executablePath: '/usr/bin/chromium',
    headless: true,
    viewport: { width: 1280, height: 800 },
    acceptDownloads: false,
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
      '--disable-background-networking', '--disable-component-update', '--disable-sync'],
  });
  const page = browser.pages()[0] || await browser.newPage();
  // The one error the test provokes (a count of 0, answered 400) is the browser's to log.
  let expected400 = false;
  page.on('console', (m) => {
    if (m.type() !== 'error') return;
    if (expected400 && /status of 400/.test(m.text())) return;
    problems.push(`console: ${m.text()} (${m.location().url})`);
  });
  page.on('pageerror', (e) => problems.push(`page error: ${e.message}`));
  page.setDefaultTimeout(60000);

  // Design: grade 60 (the default) from the keyboard: focus the count and press Enter.
  await page.goto(`${s.url}#design`);
  await page.waitForSelector('#design-form');
  await page.selectOption('#f-d-grade', '60');
  await page.focus('#f-d-count');
  await page.keyboard.press('Enter');
  await page.waitForSelector('#design-table', { timeout: 120000 });
  const header = await page.$$eval('#design-table thead th', (ths) => ths.map((t) => t.textContent));
  assert.deepEqual(header, ['quantity', 'mix 1', 'mix 2', 'mix 3', 'mix 4']);
  const volumes = await page.$$eval('#design-table tr[data-quantity="volume (m3)"] td', (tds) => tds.map((t) => t.textContent));
  assert.equal(volumes.length, 4);
  for (const v of volumes) assert.equal(Number(v).toFixed(3), '1.000', `volume ${v}`);
  // a field's error shows next to it: a count of 0
  await page.fill('#f-d-count', '0');
  expected400 = true;
  await page.click('#design-submit');
  await page.waitForSelector('.field[data-field="count"].invalid');
  expected400 = false;
  const countError = await page.textContent('.field[data-field="count"] .err');
  assert.match(countError, /count/);
  await page.fill('#f-d-count', '4');
  await screenshot(page, 'design');

  // Open mix 1 in the recipe page.
  await page.click('[data-open-mix="1"]');
  await page.waitForSelector('#recipe-figures');
  await page.waitForSelector('#viscosity-steps');
  const total = await page.textContent('#total-volume');
  assert.equal(Number(total.split(' ')[0]).toFixed(3), '1.000', `total volume ${total}`);
  const title = await page.textContent('#recipe-title');
  assert.match(title, /Grade 60 mix 1/);
  await screenshot(page, 'recipe');

  // A coarse slump-flow run of it, in the background; wait for its result.
  await page.click('#recipe-simulate');
  await page.waitForSelector('#sim-form');
  await page.fill('#f-s-particles', '2000');
  await page.fill('#f-s-until_s', '0.3');
  await page.click('#sim-start');
  await page.waitForSelector('#jobs tr[data-state="done"]', { timeout: 120000 });
  await page.click('#jobs tr[data-state="done"] [data-show-run]');
  await page.waitForSelector('#run-figures');
  const frame = page.frameLocator('#run-report');
  await frame.locator('svg.chart').first().waitFor();
  const charts = await frame.locator('svg.chart').count();
  assert.ok(charts >= 3, `${charts} charts in the run's report`);
  await page.locator('#run-result').scrollIntoViewIfNeeded();
  await screenshot(page, 'simulation');

  // Printable: the navigation and the buttons are not printed.
  await page.emulateMedia({ media: 'print' });
  const navShown = await page.$eval('nav', (n) => getComputedStyle(n).display !== 'none');
  assert.equal(navShown, false, 'the navigation is printed');
  await page.emulateMedia({ media: 'screen' });

  assert.deepEqual(problems, [], problems.join('\n'));
  console.log(`serve browser test: passed in ${((Date.now() - started) / 1000).toFixed(1)} s`);
} catch (e) {
  console.error(`serve browser test: FAILED: ${e.stack || e}`);
  if (problems.length) console.error(problems.join('\n'));
  process.exitCode = 1;
} finally {
  if (browser) await browser.close();
  if (server) {
    const exited = new Promise((r) => server.on('exit', r));
    server.kill('SIGTERM');
    await exited;
  }
  rmSync(work, { recursive: true, force: true });
}
