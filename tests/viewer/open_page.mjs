// Opens a plan page from file:// in headless Chromium (Debian's, driven by
// puppeteer-core) and checks that it loads without a console error or page
// error, that WebGL drew the terrain (pixels that are not the background
// where the terrain's vertices project) and not everywhere, and keeps a
// screenshot.
//
// node open_page.mjs VIEWER_DIR PAGE.html SCREENSHOT.png
// Exit 0: passed; 1: failed; 77: skipped (no Chromium here), said on stdout.
import { createRequire } from 'node:module';
import { existsSync, mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';

const [viewerDir, page, screenshot] = process.argv.slice(2);
const chromium = process.env.FOOTFALL_CHROMIUM || '/usr/bin/chromium';
if (!existsSync(chromium)) {
  console.log(`SKIPPED: no Chromium at ${chromium} (scripts/install-deps.sh installs Debian's)`);
  process.exit(77);
}
const puppeteer = createRequire(join(resolve(viewerDir), 'package.json'))('puppeteer-core');

const failures = [];
const fail = (what) => { failures.push(what); console.log(`FAIL: ${what}`); };
const profile = mkdtempSync(join(tmpdir(), 'footfall-chromium-'));
const started = Date.now();
let browser;
try {
  browser = await puppeteer.launch({
    executablePath: chromium,
    headless: true,
    args: ['--headless=new', '--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
           `--user-data-dir=${profile}`, '--no-first-run', '--disable-background-networking',
           '--window-size=1000,700'],
    defaultViewport: { width: 1000, height: 700 },
    timeout: 30000,
  });
  const tab = await browser.newPage();
  tab.on('console', (m) => {
    if (m.type() === 'error') fail(`console error: ${m.text()}`);
    else if (m.type() === 'warning') console.log(`console warning: ${m.text()}`);
  });
  let pageFailed;  // a page error ends the wait for the first frame at once
  const failedPage = new Promise((_, reject) => { pageFailed = reject; });
  failedPage.catch(() => {});  // raced below; failing early is not an unhandled rejection
  tab.on('pageerror', (e) => {
    fail(`page error: ${e.message}`);
    pageFailed(new Error('the page failed before its first frame'));
  });
  tab.on('requestfailed', (r) => fail(`request failed: ${r.url().slice(0, 100)}`));
  tab.on('request', (r) => {
    const url = r.url();
    if (!url.startsWith('file:') && !url.startsWith('data:')) fail(`the page fetched ${url}`);
  });
  await tab.goto(pathToFileURL(resolve(page)).href, { waitUntil: 'load', timeout: 30000 });
  await Promise.race([
    tab.waitForFunction('window.footfallView && window.footfallView.ready', { timeout: 20000 }),
    failedPage]);

  const result = await tab.evaluate(() => {
    const view = window.footfallView;
    const canvas = document.getElementById('view');
    const points = view.terrainScreenPoints(300);
    // The WebGL canvas (its drawing buffer is kept) read through a 2-D canvas.
    const copy = document.createElement('canvas');
    copy.width = canvas.clientWidth;
    copy.height = canvas.clientHeight;
    const g = copy.getContext('2d');
    g.drawImage(canvas, 0, 0, copy.width, copy.height);
    const bg = [(view.background >> 16) & 255, (view.background >> 8) & 255, view.background & 255];
    const isBackground = (x, y) => {
      const p = g.getImageData(Math.round(x), Math.round(y), 1, 1).data;
      return Math.abs(p[0] - bg[0]) + Math.abs(p[1] - bg[1]) + Math.abs(p[2] - bg[2]) < 12;
    };
    const drawn = points.filter(([x, y]) => !isBackground(x, y)).length;
    // The corners of the canvas: the map is framed with room around it.
    const w = copy.width - 2, h = copy.height - 2;
    const corners = [[1, h], [w, h], [w, 1]].filter(([x, y]) => isBackground(x, y)).length;
    return { webgl2: !!canvas.getContext('webgl2'), triangles: view.terrainTriangles,
             points: points.length, drawn, corners, title: document.getElementById('title').textContent,
             legend: document.querySelectorAll('#legend li').length };
  });
  console.log(`page: "${result.title}", ${result.triangles} terrain triangles, ${result.legend} legend entries`);
  console.log(`terrain: ${result.drawn} of ${result.points} projected vertices drawn; ` +
              `${result.corners} of 3 corners background`);
  if (result.triangles < 1000) fail(`only ${result.triangles} terrain triangles`);
  if (result.points < 100) fail(`only ${result.points} terrain vertices in view`);
  if (result.drawn < 0.9 * result.points) fail('the terrain is not drawn where its vertices are');
  if (result.corners < 3) fail('the canvas is not background at its corners: the check cannot tell');
  if (result.legend < 8) fail(`the legend has ${result.legend} entries`);
  await tab.screenshot({ path: screenshot });
  console.log(`screenshot: ${screenshot}`);
} catch (e) {
  fail(`${e.message}`);
} finally {
  if (browser) await browser.close();
  rmSync(profile, { recursive: true, force: true });
}
console.log(`${failures.length ? 'FAILED' : 'passed'} in ${((Date.now() - started) / 1000).toFixed(1)} s`);
process.exit(failures.length ? 1 : 0);
