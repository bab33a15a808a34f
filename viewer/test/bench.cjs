// Viewer benchmark (reported, never asserted): load time, file size and
// frames per second of `swarmtrack view` pages in headless chromium with
// software WebGL. Usage: node bench.cjs PAGE.html...   (one CSV line each)
const { chromium } = require('playwright-core');
const fs = require('fs');
const os = require('os');
const path = require('path');
const { pathToFileURL } = require('url');

const ARGS = ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
  '--disable-background-networking', '--disable-component-update', '--disable-sync',
  '--use-gl=angle', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'];

(async () => {
  const userDataDir = fs.mkdtempSync(path.join(os.tmpdir(), 'swarmtrack-bench-'));
  const context = await chromium.launchPersistentContext(userDataDir, {
    executablePath: '/usr/bin/chromium', headless: true, args: ARGS, viewport: { width: 1280, height: 720 }, offline: true });
  console.log('page,bytes,uavs,frames,load_wall_ms,load_script_ms,fps,notice');
  for (const file of process.argv.slice(2)) {
    const page = await context.newPage();
    const t0 = Date.now();
    await page.goto(pathToFileURL(path.resolve(file)).href);
    await page.waitForFunction(() => document.body.dataset.ready === '1', null, { timeout: 600000, polling: 200 });
    const loadWall = Date.now() - t0;
    // Frames per second: each animation frame shows the next replay frame (instances, links, trails, render).
    const r = await page.evaluate(() => new Promise((done) => {
      const s = window.swarmtrack;
      const count = s.frameCount();
      let shown = 0;
      const start = performance.now();
      const loop = () => {
        s.setFrame(shown % count);
        ++shown;
        if (performance.now() - start < 4000) requestAnimationFrame(loop);
        else done({ fps: (shown * 1000) / (performance.now() - start), uavs: s.uavs(), frames: count, loadMs: s.loadMs, notice: s.notices().join(' ') });
      };
      requestAnimationFrame(loop);
    }));
    console.log([path.basename(file), fs.statSync(file).size, r.uavs, r.frames, loadWall, r.loadMs.toFixed(0), r.fps.toFixed(1), JSON.stringify(r.notice)].join(','));
    await page.close();
  }
  await context.close();
  fs.rmSync(userDataDir, { recursive: true, force: true });
})().catch((e) => { console.error(e); process.exit(1); });
