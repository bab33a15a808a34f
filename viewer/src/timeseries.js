// The side panel: the run's time series (steps.csv), each a small plot whose
// cursor follows the slider's step.
import { column } from './data.js';

const SERIES = [
  { column: 'mean_interference_dbm', label: 'interference (dBm)' },
  { column: 'mean_sinr_db', label: 'mean SINR (dB)' },
  { column: 'outage_fraction', label: 'outage' },
  { column: 'mean_energy_j', label: 'energy (J)' },
];
const COLOURS = ['#7fc8ff', '#ffb060'];

export class TimeSeriesPanel {
  constructor(container, runs) {
    this.runs = runs;
    this.plots = [];
    this.cursorStep = null;
    const steps = runs.map((r) => column(r.steps, 'step') || []);
    this.maxStep = Math.max(1, ...steps.map((s) => (s.length ? s[s.length - 1] : 1)));
    for (const s of SERIES) {
      const canvas = document.createElement('canvas');
      canvas.width = 300;
      canvas.height = 110;
      canvas.className = 'st-plot';
      canvas.dataset.series = s.column;
      container.appendChild(canvas);
      const lines = runs.map((r, k) => ({ x: steps[k], y: column(r.steps, s.column) || [] }));
      const ys = lines.flatMap((l) => l.y).filter(Number.isFinite);
      const low = ys.length ? Math.min(...ys) : 0;
      const high = ys.length ? Math.max(...ys) : 1;
      this.plots.push({ canvas, series: s, lines, low, high: high > low ? high : low + 1 });
    }
  }

  xOf(plot, step) { return 30 + (step / this.maxStep) * (plot.canvas.width - 36); }
  stepOfX(plot, x) { return ((x - 30) / (plot.canvas.width - 36)) * this.maxStep; }

  draw(step) {
    for (const plot of this.plots) {
      const ctx = plot.canvas.getContext('2d');
      const { width, height } = plot.canvas;
      ctx.clearRect(0, 0, width, height);
      ctx.fillStyle = '#1b2028';
      ctx.fillRect(0, 0, width, height);
      ctx.fillStyle = '#ccc';
      ctx.font = '11px sans-serif';
      ctx.fillText(`${plot.series.label}  [${plot.low.toPrecision(3)}, ${plot.high.toPrecision(3)}]`, 4, 12);
      const yOf = (v) => height - 8 - ((v - plot.low) / (plot.high - plot.low)) * (height - 26);
      plot.lines.forEach((line, k) => {
        ctx.strokeStyle = COLOURS[k % COLOURS.length];
        ctx.beginPath();
        let pen = false;
        for (let r = 0; r < line.x.length; ++r) {
          if (!Number.isFinite(line.y[r])) { pen = false; continue; }
          const x = this.xOf(plot, line.x[r]);
          if (pen) ctx.lineTo(x, yOf(line.y[r])); else ctx.moveTo(x, yOf(line.y[r]));
          pen = true;
        }
        ctx.stroke();
      });
      const cx = Math.round(this.xOf(plot, step));
      ctx.fillStyle = '#ff4d6d';
      ctx.fillRect(cx, 14, 1, height - 14);
      plot.cursorX = cx;
    }
    // What the cursor shows, read back from where it was drawn (for the tests and the label).
    const p = this.plots[0];
    this.cursorStep = p ? Math.round(this.stepOfX(p, p.cursorX)) : null;
  }
}
