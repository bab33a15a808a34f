// swarmtrack view: the page. One RunView per embedded run (two with
// --compare), one shared timeline, the side panel, and `window.swarmtrack`,
// a small handle the browser tests drive.
import { loadRun, column, position } from './data.js';
import { RunView } from './scene.js';
import { TimeSeriesPanel } from './timeseries.js';
import { modeScale, drawColourBar } from './colours.js';

const SPEEDS = [0.25, 0.5, 1, 2, 4, 8, 16];

const CSS = `
html,body{margin:0;height:100%;background:#0d1014;color:#ddd;font:13px sans-serif;overflow:hidden}
#st-app{display:flex;height:100%}
#st-main{flex:1;display:flex;flex-direction:column;min-width:0}
#st-views{flex:1;display:flex;min-height:0}
.st-view{flex:1;position:relative;min-width:0;border-right:1px solid #222}
.st-canvas{display:block;width:100%;height:100%}
.st-label{position:absolute;left:8px;top:6px;background:#000a;padding:3px 6px;border-radius:3px}
.st-notice{position:absolute;left:8px;bottom:6px;background:#553a00cc;padding:3px 6px;border-radius:3px;color:#ffd479}
.st-info{position:absolute;right:8px;top:6px;background:#000c;padding:4px 8px;border-radius:3px;white-space:pre;font-family:monospace}
#st-bar{display:flex;gap:8px;align-items:center;padding:6px 8px;background:#161b22;flex-wrap:wrap}
#st-slider{flex:1;min-width:200px}
#st-timeline{position:relative;height:10px;margin:0 8px 4px 8px;background:#1b2028}
.st-mark{position:absolute;top:0;width:2px;height:10px;background:#ffcc00}
#st-side{width:310px;overflow-y:auto;background:#11151b;padding:4px}
.st-plot{display:block;margin:2px 0}
button,select{background:#263040;color:#ddd;border:1px solid #3a475a;border-radius:3px;padding:2px 6px}
`;

function element(tag, attributes, parent) {
  const e = document.createElement(tag);
  Object.assign(e, attributes);
  if (parent) parent.appendChild(e);
  return e;
}

// The timeline's steps: those every run has a frame at (or has ended before),
// so that runs of one scenario at different decimations show the same step.
function timelineSteps(runs) {
  const all = new Set();
  for (const r of runs) for (const f of r.frames) all.add(f.step);
  const has = runs.map((r) => ({ steps: new Set(r.frames.map((f) => f.step)), last: r.frames[r.frames.length - 1].step }));
  return [...all].filter((s) => has.every((h) => h.steps.has(s) || s > h.last)).sort((a, b) => a - b);
}

class App {
  constructor(runs) {
    this.runs = runs;
    this.steps = timelineSteps(runs);
    this.frameIndex = 0;
    this.playing = false;
    this.speed = 1;
    this.simTime = 0;
    this.buildLayout();
    this.views = runs.map((run, k) => this.buildView(run, k));
    this.panel = new TimeSeriesPanel(this.side, runs);
    this.buildTimeline();
    this.bindKeys();
    window.addEventListener('resize', () => this.resize());
    this.resize();
    for (const v of this.views) v.measureBudget();
    this.setFrame(0);
    requestAnimationFrame((t) => this.tick(t));
  }

  buildLayout() {
    element('style', { textContent: CSS }, document.head);
    const app = element('div', { id: 'st-app' }, document.body);
    const main = element('div', { id: 'st-main' }, app);
    this.viewsBox = element('div', { id: 'st-views' }, main);
    this.timeline = element('div', { id: 'st-timeline', title: 're-association events' }, main);
    const bar = element('div', { id: 'st-bar' }, main);
    this.playButton = element('button', { id: 'st-play', textContent: 'play' }, bar);
    this.playButton.onclick = () => (this.playing ? this.pause() : this.play());
    element('button', { id: 'st-back', textContent: '◀', title: 'step back (←)' }, bar).onclick = () => this.stepBy(-1);
    element('button', { id: 'st-forward', textContent: '▶', title: 'step forward (→)' }, bar).onclick = () => this.stepBy(1);
    this.speedSelect = element('select', { id: 'st-speed', title: 'speed' }, bar);
    for (const s of SPEEDS) element('option', { value: String(s), textContent: `${s}×`, selected: s === 1 }, this.speedSelect);
    this.speedSelect.onchange = () => { this.speed = Number(this.speedSelect.value); };
    this.slider = element('input', { id: 'st-slider', type: 'range', min: '0', max: String(this.steps.length - 1), value: '0' }, bar);
    this.slider.oninput = () => this.setFrame(Number(this.slider.value));
    this.stepLabel = element('span', { id: 'st-step' }, bar);
    this.modeSelect = element('select', { id: 'st-colour', title: 'colour UAVs by' }, bar);
    for (const [v, t] of [['subswarm', 'sub-swarm'], ['sinr', 'SINR'], ['power', 'power'], ['energy', 'energy']]) element('option', { value: v, textContent: t }, this.modeSelect);
    this.modeSelect.onchange = () => this.setMode(this.modeSelect.value);
    this.linksBox = this.toggle(bar, 'st-links', 'links', (on) => this.views.forEach((v) => { v.showLinks = on && v.linksAllowed; }));
    this.trailsBox = this.toggle(bar, 'st-trails', 'trails', (on) => this.views.forEach((v) => { v.showTrails = on && v.trailsAllowed; }));
    this.followSelect = element('select', { id: 'st-follow', title: 'follow sub-swarm' }, bar);
    element('option', { value: '-1', textContent: 'free camera' }, this.followSelect);
    for (let k = 0; k < this.runs[0].header.targets; ++k) element('option', { value: String(k), textContent: `follow sub-swarm ${k}` }, this.followSelect);
    this.followSelect.onchange = () => { for (const v of this.views) v.follow = Number(this.followSelect.value); this.setFrame(this.frameIndex); };
    element('button', { id: 'st-fit', textContent: 'fit all' }, bar).onclick = () => { this.followSelect.value = '-1'; for (const v of this.views) v.fitAll(); this.setFrame(this.frameIndex); };
    this.colourBar = element('canvas', { id: 'st-colourbar', width: 200, height: 42 }, bar);
    this.side = element('div', { id: 'st-side' }, document.getElementById('st-app'));
  }

  toggle(parent, id, text, onChange) {
    const label = element('label', {}, parent);
    const box = element('input', { id, type: 'checkbox', checked: true }, label);
    label.append(' ' + text);
    box.onchange = () => { onChange(box.checked); this.setFrame(this.frameIndex); };
    return box;
  }

  buildView(run, k) {
    const box = element('div', { className: 'st-view', id: `st-view-${k}` }, this.viewsBox);
    const view = new RunView(run, box, {});
    const m = run.meta;
    view.label = element('div', { className: 'st-label' }, box);
    view.labelText = `${run.name}: ${m.scenario} (${m.algorithms}), seed ${m.seed}, ${run.header.uavs} UAVs`;
    view.counter = element('span', { className: 'st-counter', id: `st-counter-${k}` });
    view.notices = element('div', { className: 'st-notice', id: `st-notice-${k}` }, box);
    view.info = element('div', { className: 'st-info', id: `st-info-${k}`, hidden: true }, box);
    view.canvas.addEventListener('click', (e) => this.clickUav(view, e.clientX, e.clientY));
    return view;
  }

  buildTimeline() {
    const run = this.runs[0];
    const last = Math.max(this.steps[this.steps.length - 1], 1);
    const steps = column(run.associations, 'step') || [];
    const initial = column(run.associations, 'initial') || [];
    steps.forEach((s, r) => {
      if (initial[r] === 1) return;
      const mark = element('div', { className: 'st-mark', title: `re-association at step ${s}` }, this.timeline);
      mark.style.left = `${(100 * s) / last}%`;
    });
    this.timeline.dataset.events = String(this.timeline.children.length);
  }

  bindKeys() {
    window.addEventListener('keydown', (e) => {
      if (e.key === 'ArrowRight') this.stepBy(1);
      else if (e.key === 'ArrowLeft') this.stepBy(-1);
      else if (e.key === ' ') { e.preventDefault(); this.playing ? this.pause() : this.play(); }
      else return;
      e.preventDefault();
    });
  }

  resize() {
    for (const v of this.views) {
      const r = v.canvas.parentElement.getBoundingClientRect();
      v.resize(Math.max(r.width, 1), Math.max(r.height, 1));
    }
    this.setFrame(this.frameIndex);
  }

  setMode(mode) {
    for (const v of this.views) v.mode = mode;
    drawColourBar(this.colourBar, modeScale(mode, this.runs[0].header));
    this.setFrame(this.frameIndex);
  }

  step() { return this.steps[this.frameIndex]; }

  setFrame(index) {
    const last = this.steps.length - 1;
    this.frameIndex = Math.min(Math.max(Math.round(index), 0), last);
    const step = this.step();
    this.slider.value = String(this.frameIndex);
    this.stepLabel.textContent = `step ${step} / ${this.steps[last]}`;
    for (const v of this.views) {
      // Runs of one scenario are synchronised by step: each shows its frame at or before it.
      const frames = v.run.frames;
      let f = 0;
      while (f + 1 < frames.length && frames[f + 1].step <= step) ++f;
      v.setFrame(f);
      v.counter.textContent = String(frames[f].step);
      v.label.textContent = `${v.labelText} · step `;
      v.label.appendChild(v.counter);
      if (frames[f].step < step) v.label.append(' (run ended)');
      v.notices.textContent = v.notice;
      v.notices.hidden = v.notice === '';
    }
    if (this.panel) this.panel.draw(step);
    this.simTime = step * this.runs[0].meta.step_duration_s;
  }

  stepBy(delta) { this.pause(); this.setFrame(this.frameIndex + delta); }

  play() {
    if (this.frameIndex >= this.steps.length - 1) this.setFrame(0);
    this.playing = true;
    this.playButton.textContent = 'pause';
    this.lastTick = null;
  }

  pause() { this.playing = false; this.playButton.textContent = 'play'; }

  // Playback at `speed` × simulated time.
  tick(now) {
    if (this.playing) {
      if (this.lastTick !== null) {
        this.simTime += ((now - this.lastTick) / 1000) * this.speed;
        const steps = this.steps;
        const dt = this.runs[0].meta.step_duration_s;
        let f = this.frameIndex;
        while (f + 1 < steps.length && steps[f + 1] * dt <= this.simTime) ++f;
        const t = this.simTime;
        if (f !== this.frameIndex) this.setFrame(f);
        this.simTime = t;
        if (f >= steps.length - 1) this.pause();
      }
      this.lastTick = now;
    }
    this.frames = (this.frames || 0) + 1;
    requestAnimationFrame((t) => this.tick(t));
  }

  clickUav(view, x, y) {
    const i = view.pick(x, y);
    if (i < 0) { view.info.hidden = true; return; }
    const d = view.describe(i);
    const f = (v, unit, digits) => (v === null ? '—' : `${v.toFixed(digits)} ${unit}`);
    view.info.textContent = `UAV ${d.id}\ntarget    ${d.target}\nreceiver  ${d.receiver === null ? '—' : d.receiver}\npower     ${f(d.power, 'W', 4)}\nenergy    ${f(d.energy, 'J', 3)}\nSINR      ${f(d.sinrDb, 'dB', 1)}\nk_rep     ${d.kRep.toPrecision(4)}`;
    view.info.dataset.uav = String(d.id);
    view.info.hidden = false;
  }
}

function start() {
  const t0 = performance.now();
  const runs = [];
  for (let k = 0; ; ++k) {
    const run = loadRun(k);
    if (!run) break;
    runs.push(run);
  }
  if (runs.length === 0) throw new Error('swarmtrack view: no run in this page');
  const app = new App(runs);
  app.setMode('subswarm');
  const loadMs = performance.now() - t0;
  window.swarmtrack = {
    app,
    loadMs,
    frameCount: () => app.steps.length,
    frameIndex: () => app.frameIndex,
    step: () => app.step(),
    counters: () => app.views.map((v) => Number(v.counter.textContent)),
    cursorStep: () => app.panel.cursorStep,
    cursorTolerance: () => app.panel.maxStep / (app.panel.plots[0].canvas.width - 36),
    setFrame: (i) => app.setFrame(i),
    setSpeed: (s) => { app.speedSelect.value = String(s); app.speed = s; },
    project: (view, i) => app.views[view].project(i),
    positionOf: (view, i) => { const v = app.views[view]; return position(v.h, v.run.frames[v.frameIndex], i, [0, 0, 0]); },
    quantum: () => { const h = runs[0].header; return Math.max(...[0, 1, 2].map((d) => (h.upper[d] - h.lower[d]) / 65535)); },
    uavs: () => runs[0].header.uavs,
    notices: () => app.views.map((v) => v.notice),
    measuredMs: () => app.views.map((v) => v.measuredMs),
    rafCount: () => app.frames || 0,
  };
  document.body.dataset.ready = '1';
}

start();
