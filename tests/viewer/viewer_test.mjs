// Drives viewer.html of each kit given in headless Chromium (puppeteer-core):
//   node tests/viewer/viewer_test.mjs CHROMIUM KIT_DIR [KIT_DIR ...] [--screenshot FILE]
// and checks, per kit: the page loads from file:// with no request to anything but itself (and
// its own data: URLs) and no JavaScript error; <body> carries data-ready="true" and
// data-pieces = the pieces in report.json; both views draw (screenshots of each with more than
// a few per cent of their pixels unlike the background); pointing the mouse at piece k in the
// 3D view lights up piece k's outline on its page and its glue partners' outlines, for several
// pieces; pointing at an edge label marks the glued pair's two edges.
// Exit code 0 when every check holds, 1 otherwise (each failure printed).
import { createRequire } from 'node:module';
import fs from 'node:fs';
import path from 'node:path';
import { pathToFileURL, fileURLToPath } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
const require = createRequire(path.join(here, '../../viewer/package.json'));
const puppeteer = require('puppeteer-core');

const args = process.argv.slice(2);
let screenshot = null;
const si = args.indexOf('--screenshot');
if (si >= 0) {
  screenshot = args[si + 1];
  args.splice(si, 2);
}
const [chromium, ...kits] = args;
if (!chromium || kits.length === 0) {
  console.error('usage: viewer_test.mjs CHROMIUM KIT_DIR [KIT_DIR ...] [--screenshot FILE]');
  process.exit(2);
}

let failures = 0;
const fail = (kit, what) => {
  console.error(`FAIL ${kit}: ${what}`);
  ++failures;
};

// The share of an image's pixels (a PNG as base64) that differ from its most common colour,
// measured by the browser itself.
async function inkShare(page, pngBase64) {
  return page.evaluate(async (b64) => {
    const img = new Image();
    img.src = 'data:image/png;base64,' + b64;
    await img.decode();
    const c = document.createElement('canvas');
    c.width = img.width;
    c.height = img.height;
    const g = c.getContext('2d');
    g.drawImage(img, 0, 0);
    const d = g.getImageData(0, 0, c.width, c.height).data;
    const count = new Map();
    for (let i = 0; i < d.length; i += 4) {
      const k = (d[i] << 16) | (d[i + 1] << 8) | d[i + 2];
      count.set(k, (count.get(k) || 0) + 1);
    }
    // A loop, not Math.max(...values): a textured page has more colours than a call takes
    // arguments.
    let background = 0;
    for (const n of count.values()) if (n > background) background = n;
    return 1 - background / (d.length / 4);
  }, pngBase64);
}

// Each kit with WebGL (SwiftShader), and the first once more with WebGL turned off: the page
// then paints the model on a 2D canvas, and every check must hold the same.
const launch = (webgl) => puppeteer.launch({
  executablePath: chromium,
  headless: true,
  args: ['--no-sandbox', '--window-size=1400,800',
         ...(webgl ? ['--enable-unsafe-swiftshader', '--use-angle=swiftshader'] : ['--disable-3d-apis'])],
  defaultViewport: { width: 1400, height: 800 },
});
for (const [webgl, list] of [[true, kits], [false, kits.slice(0, 1)]]) {
const browser = await launch(webgl);
try {
  for (const kit of list) {
    const name = path.basename(kit) + (webgl ? '' : ' (no WebGL)');
    const file = path.resolve(kit, 'viewer.html');
    const report = JSON.parse(fs.readFileSync(path.join(kit, 'report.json'), 'utf8'));
    const expected = report.pieces.length;
    const page = await browser.newPage();
    const errors = [], requests = [];
    page.on('pageerror', (e) => errors.push(String(e)));
    page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
    page.on('request', (r) => {
      const u = r.url();
      if (u !== pathToFileURL(file).href && !u.startsWith('data:')) requests.push(u);
    });
    await page.goto(pathToFileURL(file).href, { waitUntil: 'load' });
    try {
      await page.waitForSelector('body[data-ready="true"]', { timeout: 60000 });
    } catch {
      fail(name, 'body never got data-ready="true"');
    }
    const pieces = await page.evaluate(() => document.body.dataset.pieces);
    const drawnBy = await page.evaluate(() => window.quadcraftViewer && window.quadcraftViewer.renderer);
    if (drawnBy !== (webgl ? 'webgl' : 'canvas')) fail(name, `the model is drawn by ${drawnBy}`);
    if (pieces !== String(expected)) fail(name, `data-pieces is ${pieces}, report.json has ${expected} pieces`);

    // Both views draw.
    for (const id of ['model', 'pages']) {
      const box = await page.$('#' + id);
      const shot = await box.screenshot({ encoding: 'base64' });
      const ink = await inkShare(page, shot);
      if (!(ink > 0.03)) fail(name, `the ${id} view is blank (${(100 * ink).toFixed(1)} % of its pixels drawn)`);
      console.log(`${name}: ${id} view ${(100 * ink).toFixed(1)} % drawn`);
    }

    // Pointing at piece k in 3D lights up its outline on its page, and its partners'.
    let tried = 0, lit = 0;
    for (let k = 0; k < expected && tried < 6; ++k) {
      const at = await page.evaluate((k) => window.quadcraftViewer.screenPointOf(k), k);
      if (!at) continue;
      ++tried;
      await page.mouse.move(at.x, at.y);
      const seen = await page.evaluate((k) => {
        const s = window.quadcraftViewer.state();
        const mine = document.querySelector(`path.outline[data-piece="${k}"]`);
        const partners = s.partners.map((j) => document.querySelector(`path.outline[data-piece="${j}"]`));
        return {
          highlighted: s.highlighted,
          outline: !!mine && mine.classList.contains('highlight'),
          others: document.querySelectorAll('path.outline.highlight').length,
          partners: partners.length,
          partnersLit: partners.filter((p) => p && p.classList.contains('partner')).length,
          panel: (document.getElementById('piece-name') || {}).textContent || '',
        };
      }, k);
      const want = report.pieces[k].name || `P${k}`;
      if (seen.highlighted !== k || !seen.outline || seen.others !== 1 || seen.partnersLit !== seen.partners || seen.panel !== want)
        fail(name, `pointing at piece ${k} in 3D: ${JSON.stringify(seen)}`);
      else ++lit;
    }
    // Some pieces may lie hidden behind others from the first view (a bottom cap): two must show.
    if (tried < Math.min(2, expected)) fail(name, `only ${tried} pieces could be pointed at in the 3D view`);
    console.log(`${name}: ${lit} of ${tried} pieces pointed at in 3D lit up on their pages`);

    // Pointing at an edge label marks the two edges of its glued pair.
    const label = await page.$('text.label[data-glue]');
    if (label) {
      await label.hover();
      const marks = await page.evaluate(() => {
        const g = window.quadcraftViewer.state().glue;
        return { glue: g, marks: document.querySelectorAll(`path.edge-mark[data-glue="${g}"]`).length,
                 labels: document.querySelectorAll('text.label.highlight').length };
      });
      if (!(marks.glue >= 0 && marks.marks === 2 && marks.labels >= 1))
        fail(name, `pointing at a label: ${JSON.stringify(marks)}`);
    } else if (report.seams && report.seams.length) {
      fail(name, 'no edge label on any page');
    }

    if (screenshot && webgl && kit === kits[0]) {
      await page.mouse.move(0, 0);
      const at = await page.evaluate(() => window.quadcraftViewer.screenPointOf(0));
      if (at) await page.mouse.move(at.x, at.y);
      await page.screenshot({ path: screenshot });
    }
    if (errors.length) fail(name, 'JavaScript errors: ' + errors.join(' | '));
    if (requests.length) fail(name, 'requests: ' + requests.join(' '));
    await page.close();
  }
} finally {
  await browser.close();
}
}
if (failures) {
  console.error(`${failures} failures`);
  process.exit(1);
}
console.log('viewer: all checks passed');
