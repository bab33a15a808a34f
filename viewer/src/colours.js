// Colour maps for the UAVs and links, and the colour bar.
import * as THREE from 'three';

const PALETTE = ['#e6194b', '#3cb44b', '#4363d8', '#f58231', '#911eb4', '#42d4f4', '#f032e6', '#bfef45',
  '#fabed4', '#469990', '#dcbeff', '#9a6324', '#800000', '#aaffc3', '#808000', '#000075'];

// Viridis-like ramp, t in [0, 1].
const RAMP = [[0.267, 0.005, 0.329], [0.229, 0.322, 0.546], [0.128, 0.567, 0.551], [0.369, 0.789, 0.383], [0.993, 0.906, 0.144]];

export function ramp(t, out) {
  const x = Math.min(Math.max(Number.isFinite(t) ? t : 0, 0), 1) * (RAMP.length - 1);
  const k = Math.min(Math.floor(x), RAMP.length - 2);
  const u = x - k;
  for (let d = 0; d < 3; ++d) out[d] = RAMP[k][d] * (1 - u) + RAMP[k + 1][d] * u;
  return out;
}

const PALETTE_COLOURS = PALETTE.map((c) => new THREE.Color(c));

// Shared instances: read them, never change them.
export function paletteColour(k) {
  return PALETTE_COLOURS[((k % PALETTE.length) + PALETTE.length) % PALETTE.length];
}

export const SILENT = [0.55, 0.55, 0.55];

// The colour modes: how a UAV's byte maps to [0, 1] and the bar's labels.
export function modeScale(mode, h) {
  switch (mode) {
    case 'sinr': return { label: 'SINR (dB)', low: h.sinrLow, high: h.sinrHigh, t: (b) => (b === 0 ? NaN : (b - 1) / 254) };
    case 'power': return { label: 'transmit power (W)', low: 0, high: h.powerMax, t: (b) => b / 255 };
    case 'energy': return { label: 'energy (J)', low: 0, high: h.energyMax, t: (b) => b / 255 };
    default: return { label: 'sub-swarm (target)', categorical: true, count: h.targets };
  }
}

export function drawColourBar(canvas, scale) {
  const ctx = canvas.getContext('2d');
  const w = canvas.width;
  const hgt = canvas.height;
  ctx.clearRect(0, 0, w, hgt);
  ctx.font = '11px sans-serif';
  ctx.fillStyle = '#ddd';
  ctx.fillText(scale.label, 4, 11);
  const c = [0, 0, 0];
  if (scale.categorical) {
    const cell = Math.max(Math.floor((w - 8) / Math.max(scale.count, 1)), 6);
    for (let k = 0; k < scale.count; ++k) {
      ctx.fillStyle = '#' + paletteColour(k).getHexString();
      ctx.fillRect(4 + k * cell, 16, cell - 2, 10);
      if (scale.count <= 16) { ctx.fillStyle = '#ddd'; ctx.fillText(String(k), 4 + k * cell, 38); }
    }
    return;
  }
  for (let x = 0; x < w - 8; ++x) {
    ramp(x / (w - 9), c);
    ctx.fillStyle = `rgb(${255 * c[0]},${255 * c[1]},${255 * c[2]})`;
    ctx.fillRect(4 + x, 16, 1, 10);
  }
  ctx.fillStyle = '#ddd';
  ctx.fillText(scale.low.toPrecision(3), 4, 38);
  const hi = scale.high.toPrecision(3);
  ctx.fillText(hi, w - 4 - ctx.measureText(hi).width, 38);
}
