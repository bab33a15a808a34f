// Reads one run embedded in the page by `swarmtrack view`: the JSON element
// (frames.json, steps.csv, associations.csv) and the base64 frames.bin
// (layout in docs/viewer.md).

function decodeBase64(text) {
  const binary = atob(text.trim());
  const bytes = new Uint8Array(binary.length);
  for (let i = 0; i < binary.length; ++i) bytes[i] = binary.charCodeAt(i);
  return bytes.buffer;
}

export function parseCsv(text) {
  const lines = text.split('\n').filter((l) => l.length > 0);
  if (lines.length === 0) return { columns: [], rows: [] };
  const columns = lines[0].split(',');
  const rows = lines.slice(1).map((l) => l.split(',').map((c) => (c === '' ? NaN : Number(c))));
  return { columns, rows };
}

export function column(table, name) {
  const k = table.columns.indexOf(name);
  return k < 0 ? null : table.rows.map((r) => r[k]);
}

const HEADER_BYTES = 4 * 8 + 4 * 10;

// frames.bin: a header, then fixed-size frames.
export function decodeFrames(buffer) {
  const view = new DataView(buffer);
  const magic = String.fromCharCode(...new Uint8Array(buffer, 0, 4));
  if (magic !== 'STVF') throw new Error('not a swarmtrack frames file');
  const u32 = (k) => view.getUint32(4 * k, true);
  const f32 = (k) => view.getFloat32(4 * k, true);
  const h = {
    version: u32(1), uavs: u32(2), targets: u32(3), jammers: u32(4), frames: u32(5),
    indexBytes: u32(6), targetBytes: u32(7),
    lower: [f32(8), f32(9), f32(10)], upper: [f32(11), f32(12), f32(13)],
    powerMax: f32(14), energyMax: f32(15), sinrLow: f32(16), sinrHigh: f32(17),
  };
  if (h.version !== 1) throw new Error('frames version ' + h.version + ' not supported');
  const n = h.uavs;
  const pad4 = (x) => (x + 3) & ~3;
  const fixed = 12 + 12 * h.targets + 12 * h.jammers;
  const posBytes = pad4(6 * n);
  const tail = pad4(n * h.indexBytes + n * h.targetBytes + 3 * n);
  h.frameBytes = fixed + posBytes + tail;
  const expected = HEADER_BYTES + h.frames * h.frameBytes;
  if (buffer.byteLength !== expected) throw new Error(`frames.bin is ${buffer.byteLength} bytes, expected ${expected}`);
  const frames = [];
  for (let f = 0; f < h.frames; ++f) {
    const base = HEADER_BYTES + f * h.frameBytes;
    const fr = { step: view.getUint32(base, true), kRep: view.getFloat32(base + 4, true),
      medianInterference: view.getFloat32(base + 8, true) };
    fr.targets = new Float32Array(buffer.slice(base + 12, base + 12 + 12 * h.targets));
    fr.jammers = new Float32Array(buffer.slice(base + 12 + 12 * h.targets, base + fixed));
    fr.q = new Uint16Array(buffer, base + fixed, 3 * n);
    let at = base + fixed + posBytes;
    fr.receiver = h.indexBytes === 2 ? new Uint16Array(buffer.slice(at, at + 2 * n)) : new Uint32Array(buffer.slice(at, at + 4 * n));
    at += n * h.indexBytes;
    fr.target = h.targetBytes === 1 ? new Uint8Array(buffer, at, n) : new Uint16Array(buffer.slice(at, at + 2 * n));
    at += n * h.targetBytes;
    fr.sinr = new Uint8Array(buffer, at, n);
    fr.power = new Uint8Array(buffer, at + n, n);
    fr.energy = new Uint8Array(buffer, at + 2 * n, n);
    frames.push(fr);
  }
  h.noReceiver = h.indexBytes === 2 ? 0xffff : 0xffffffff;
  return { header: h, frames };
}

// Dequantised position of UAV i in frame fr, into out[0..2].
export function position(h, fr, i, out) {
  for (let d = 0; d < 3; ++d) out[d] = h.lower[d] + (fr.q[3 * i + d] / 65535) * (h.upper[d] - h.lower[d]);
  return out;
}

export const decodeValue = {
  sinrDb: (h, b) => (b === 0 ? NaN : h.sinrLow + ((b - 1) / 254) * (h.sinrHigh - h.sinrLow)),
  power: (h, b) => (b / 255) * h.powerMax,
  energy: (h, b) => (b / 255) * h.energyMax,
};

export function loadRun(index) {
  const json = document.getElementById('st-run-' + index);
  const bin = document.getElementById('st-frames-' + index);
  if (!json || !bin) return null;
  const data = JSON.parse(json.textContent);
  const { header, frames } = decodeFrames(decodeBase64(bin.textContent));
  const steps = parseCsv(data.steps_csv);
  const associations = parseCsv(data.associations_csv || '');
  return { name: data.name, meta: data.meta, header, frames, steps, associations };
}
