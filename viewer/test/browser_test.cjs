// Drives Debian's chromium headless (software WebGL) through playwright-core
// on pages written by `swarmtrack view`, and checks the acceptance points of
// issue 16. Usage: node browser_test.cjs VIEW.html COMPARE.html SCREENSHOT_DIR RUN/associations.csv
// Exit 0 when every check passes; each check prints one line.
const { chromium } = require('playwright-core');
const fs = require('fs');
const os = require('os');
const path = require('path');
const { pathToFileURL } = require('url');

const CHROMIUM_ARGS = ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
  '--disable-background-networking', '--disable-component-update', '--disable-sync',
  '--use-gl=angle', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'];

async function launch() {
  const userDataDir = fs.mkdtempSync(path.join(os.tmpdir(), 'swarmtrack-chromium-'));
  const context = await chromium.launchPersistentContext(userDataDir, {
    executablePath: process.env.SWARMTRACK_CHROMIUM || '/usr/bin/chromium',
    headless: true, args: CHROMIUM_ARGS, viewport: { width: 1280, height: 720 },
    offline: true, // the page must need no network
  });
  return { context, userDataDir };
}

// Opens a page, records console errors and failed requests.
async function open(context, file) {
  const page = await context.newPage();
  const errors = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));
  page.on('requestfailed', (r) => errors.push('request failed: ' + r.url()));
  const t0 = Date.now();
  await page.goto(pathToFileURL(file).href);
  await page.waitForFunction(() => document.body.dataset.ready === '1', null, { timeout: 60000 });
  return { page, errors, loadWallMs: Date.now() - t0 };
}

// Mean and variance of the canvas's pixels (luma), read from a PNG screenshot of the canvas element.
async function canvasStats(page, selector) {
  return page.evaluate((sel) => {
    const src = document.querySelector(sel);
    const c = document.createElement('canvas');
    c.width = src.width; c.height = src.height;
    const ctx = c.getContext('2d');
    ctx.drawImage(src, 0, 0);
    const d = ctx.getImageData(0, 0, c.width, c.height).data;
    let sum = 0, sum2 = 0;
    const n = d.length / 4;
    for (let i = 0; i < d.length; i += 4) { const y = 0.299 * d[i] + 0.587 * d[i + 1] + 0.114 * d[i + 2]; sum += y; sum2 += y * y; }
    const mean = sum / n;
    return { mean, variance: sum2 / n - mean * mean, digest: Array.from(d.filter((_, i) => i % 997 === 0)).join(',') };
  }, selector);
}

// One mouse press and release at the button's centre (page.click may retry under load).
async function clickButton(page, selector) {
  const b = await (await page.$(selector)).boundingBox();
  await page.mouse.click(b.x + b.width / 2, b.y + b.height / 2);
}

const results = [];
function check(name, ok, detail) {
  results.push(ok);
  console.log(`${ok ? 'PASS' : 'FAIL'} ${name}: ${detail}`);
}

// The UAV whose projection is in view and farthest (in pixels) from every other UAV's.
async function isolatedUav(page) {
  return page.evaluate(() => {
    const s = window.swarmtrack;
    const pts = [];
    for (let i = 0; i < s.uavs(); ++i) pts.push(s.project(0, i));
    let best = -1, bestGap = -1;
    pts.forEach((p, i) => {
      if (!p.visible) return;
      let gap = Infinity;
      pts.forEach((q, j) => { if (j !== i) gap = Math.min(gap, Math.hypot(p.x - q.x, p.y - q.y)); });
      if (gap > bestGap) { bestGap = gap; best = i; }
    });
    return { uav: best, gap: bestGap, at: pts[best] };
  });
}

async function single(context, file, shots, associationsCsv) {
  const { page, errors } = await open(context, file);
  const last = await page.evaluate(() => window.swarmtrack.frameCount() - 1);
  const first = await canvasStats(page, '#st-view-0 canvas');
  await page.screenshot({ path: path.join(shots, 'view-step0.png') });
  check('canvas not blank', first.variance > 20, `pixel variance ${first.variance.toFixed(1)} (threshold 20)`);
  await page.evaluate((f) => window.swarmtrack.setFrame(f), last);
  const end = await canvasStats(page, '#st-view-0 canvas');
  await page.screenshot({ path: path.join(shots, 'view-last.png') });
  check('step 0 differs from the last step', first.digest !== end.digest, `frame ${last}: canvas samples differ`);

  // The slider: set it as a user would, then read the step counter.
  const slider = await page.$('#st-slider');
  const box = await slider.boundingBox();
  await page.mouse.click(box.x + box.width * 0.5, box.y + box.height / 2);
  const mid = await page.evaluate(() => ({ frame: window.swarmtrack.frameIndex(), step: window.swarmtrack.step(), text: document.getElementById('st-step').textContent }));
  check('slider moves the step counter', mid.frame > 0 && mid.frame < last && mid.text.startsWith(`step ${mid.step} `), `clicked mid-slider: frame ${mid.frame}, "${mid.text}"`);
  const cursor = await page.evaluate(() => ({ c: window.swarmtrack.cursorStep(), s: window.swarmtrack.step(), tol: window.swarmtrack.cursorTolerance() }));
  check('time-series cursor matches the slider step', Math.abs(cursor.c - cursor.s) <= cursor.tol, `cursor at step ${cursor.c}, slider step ${cursor.s} (one pixel = ${cursor.tol.toFixed(1)} steps)`);

  // Play at 16x until the counter moves (a loaded machine may start late), pause; the counter must then stay.
  await page.evaluate(() => { window.swarmtrack.setFrame(0); window.swarmtrack.setSpeed(16); });
  await clickButton(page, '#st-play');
  const moved = await page.waitForFunction(() => window.swarmtrack.step() > 0, null, { timeout: 10000 }).then(() => true, () => false);
  await page.waitForTimeout(300);
  await clickButton(page, '#st-play');
  const stopped = await page.waitForFunction(() => !window.swarmtrack.app.playing, null, { timeout: 5000 }).then(() => true, () => false);
  const paused = await page.evaluate(() => window.swarmtrack.step());
  await page.waitForTimeout(600);
  const later = await page.evaluate(() => window.swarmtrack.step());
  check('play moves the step counter', moved && paused > 0, `playing at 16x: step ${paused} when paused`);
  check('pause stops it', stopped && later === paused, `0.6 s after pause: step ${later} (was ${paused})`);
  const before = await page.evaluate(() => window.swarmtrack.frameIndex());
  await page.keyboard.press('ArrowRight');
  const stepped = await page.evaluate(() => window.swarmtrack.frameIndex());
  check('→ key advances one frame', stepped === before + 1, `frame ${before} → ${stepped}`);

  // Click on an isolated UAV's projected position.
  await page.evaluate(() => window.swarmtrack.setFrame(0));
  const target = await isolatedUav(page);
  await page.mouse.click(target.at.x, target.at.y);
  const info = await page.evaluate(() => { const e = document.getElementById('st-info-0'); return { hidden: e.hidden, text: e.textContent }; });
  await page.screenshot({ path: path.join(shots, 'view-click.png') });
  check('click on a UAV shows its id', !info.hidden && info.text.startsWith(`UAV ${target.uav}\n`), `clicked UAV ${target.uav} at (${target.at.x.toFixed(0)}, ${target.at.y.toFixed(0)}): "${info.text.split('\n')[0]}"`);
  // Decoded positions against trajectories.csv (the run's own output) at the last frame's step.
  const lastStep = await page.evaluate((f) => { window.swarmtrack.setFrame(f); return window.swarmtrack.step(); }, last);
  const rows = fs.readFileSync(path.join(path.dirname(associationsCsv), 'trajectories.csv'), 'utf8').trim().split('\n').slice(1)
    .map((l) => l.split(',').map(Number)).filter((r) => r[0] === lastStep);
  const worst = await page.evaluate((rs) => Math.max(...rs.map((r) => {
    const p = window.swarmtrack.positionOf(0, r[1]);
    return Math.max(Math.abs(p[0] - r[2]), Math.abs(p[1] - r[3]), Math.abs(p[2] - r[4]));
  })), rows);
  const quantum = await page.evaluate(() => window.swarmtrack.quantum());
  check('decoded positions match trajectories.csv', rows.length > 0 && worst <= quantum, `${rows.length} UAVs at step ${lastStep}: worst error ${worst.toFixed(4)} m, quantisation step ${quantum.toFixed(4)} m`);
  await page.evaluate(() => window.swarmtrack.setFrame(0));
  const events = await page.evaluate(() => document.querySelectorAll('#st-timeline .st-mark').length);
  const csv = fs.readFileSync(associationsCsv, 'utf8').trim().split('\n').slice(1).filter((l) => !l.endsWith(',1'));
  check('re-association markers on the timeline', events === csv.length, `${events} markers, ${csv.length} re-associations in associations.csv`);
  check('no console error (single page)', errors.length === 0, errors.length ? errors.join(' | ') : 'none');
  await page.close();
}

async function compare(context, file, shots) {
  const { page, errors } = await open(context, file);
  const canvases = await page.$$eval('.st-canvas', (cs) => cs.length);
  check('compare page has two canvases', canvases === 2, `${canvases} canvases`);
  await page.evaluate(() => window.swarmtrack.setSpeed(4));
  await clickButton(page, '#st-play');
  const seen = [];
  for (let k = 0; k < 6; ++k) {
    await page.waitForTimeout(200);
    seen.push(await page.evaluate(() => window.swarmtrack.counters()));
  }
  await clickButton(page, '#st-play');
  await page.screenshot({ path: path.join(shots, 'compare.png') });
  const equal = seen.every(([a, b]) => a === b);
  const moved = seen[seen.length - 1][0] > seen[0][0] || seen[0][0] > 0;
  check('compare step counters stay equal while playing', equal && moved, seen.map((c) => c.join('=')).join(' '));
  check('no console error (compare page)', errors.length === 0, errors.length ? errors.join(' | ') : 'none');
  await page.close();
}

(async () => {
  const [viewFile, compareFile, shots, associationsCsv] = process.argv.slice(2);
  fs.mkdirSync(shots, { recursive: true });
  const { context, userDataDir } = await launch();
  try {
    await single(context, path.resolve(viewFile), shots, associationsCsv);
    await compare(context, path.resolve(compareFile), shots);
  } finally {
    await context.close();
    fs.rmSync(userDataDir, { recursive: true, force: true });
  }
  const failed = results.filter((ok) => !ok).length;
  console.log(`${results.length - failed}/${results.length} checks passed; screenshots in ${shots}`);
  process.exit(failed === 0 ? 0 : 1);
})().catch((e) => { console.error(e); process.exit(1); });
