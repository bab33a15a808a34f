// One run's 3-D view: a renderer on its own canvas, UAVs as one instanced
// mesh, targets with their paths, jammers with their jamming sphere,
// obstacles, optional links and trails.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { position, decodeValue } from './data.js';
import { ramp, paletteColour, modeScale, SILENT } from './colours.js';

// Above these sizes links and trails are off before anything is measured.
const LINK_UAV_LIMIT = 20000;
const TRAIL_VERTEX_LIMIT = 400000;
// Measured: links and trails go off when a frame with them takes longer than this.
const FRAME_BUDGET_MS = 40;

export function obstacleMesh(shape, material) {
  let geometry;
  if (shape.kind === 'box') {
    const [lx, ly, lz] = shape.lower;
    const [ux, uy, uz] = shape.upper;
    geometry = new THREE.BoxGeometry(Math.max(ux - lx, 0.01), Math.max(uy - ly, 0.01), Math.max(uz - lz, 0.01));
    geometry.translate((lx + ux) / 2, (ly + uy) / 2, (lz + uz) / 2);
  } else if (shape.kind === 'prism') {
    const s = new THREE.Shape(shape.footprint.map(([x, y]) => new THREE.Vector2(x, y)));
    geometry = new THREE.ExtrudeGeometry(s, { depth: shape.top - shape.base, bevelEnabled: false });
    geometry.translate(0, 0, shape.base);
  } else if (shape.kind === 'cylinder') {
    geometry = new THREE.CylinderGeometry(shape.radius, shape.radius, shape.top - shape.base, 32);
    geometry.rotateX(Math.PI / 2); // three's cylinders stand on y; the world's z is up
    geometry.translate(shape.centre[0], shape.centre[1], (shape.base + shape.top) / 2);
  } else {
    return null;
  }
  return new THREE.Mesh(geometry, material);
}

export class RunView {
  constructor(run, container, options) {
    this.run = run;
    this.h = run.header;
    this.n = this.h.uavs;
    this.trailLength = options.trailLength || 20;
    this.mode = 'subswarm';
    this.frameIndex = 0;
    this.follow = -1;
    this.tmp = [0, 0, 0];
    this.buildRenderer(container);
    this.buildWorld();
    this.buildUavs();
    this.buildLinksAndTrails(options);
    this.fitAll();
  }

  buildRenderer(container) {
    this.canvas = document.createElement('canvas');
    this.canvas.className = 'st-canvas';
    container.appendChild(this.canvas);
    this.renderer = new THREE.WebGLRenderer({ canvas: this.canvas, antialias: false, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(1);
    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color('#12161c');
    this.camera = new THREE.PerspectiveCamera(50, 1, 1, 1e6);
    this.camera.up.set(0, 0, 1); // the world's z is up
    this.controls = new OrbitControls(this.camera, this.canvas);
    this.scene.add(new THREE.AmbientLight(0xffffff, 0.6));
    const sun = new THREE.DirectionalLight(0xffffff, 1.6);
    sun.position.set(1, -2, 3);
    this.scene.add(sun);
  }

  extent() {
    const h = this.h;
    return Math.max(h.upper[0] - h.lower[0], h.upper[1] - h.lower[1], h.upper[2] - h.lower[2], 1);
  }

  buildWorld() {
    const { frames, meta } = this.run;
    const size = this.extent();
    // Ground grid at z = 0 over the run's bounding box (and the targets' paths).
    const box = new THREE.Box3(new THREE.Vector3(...this.h.lower), new THREE.Vector3(...this.h.upper));
    for (const fr of frames) for (let k = 0; k < this.h.targets; ++k) box.expandByPoint(new THREE.Vector3(fr.targets[3 * k], fr.targets[3 * k + 1], 0));
    this.worldBox = box;
    const span = Math.max(box.max.x - box.min.x, box.max.y - box.min.y) * 1.2;
    const grid = new THREE.GridHelper(span, 20, 0x33404d, 0x222a33);
    grid.rotateX(Math.PI / 2);
    grid.position.set((box.min.x + box.max.x) / 2, (box.min.y + box.max.y) / 2, 0);
    this.scene.add(grid);
    const buildingMaterial = new THREE.MeshLambertMaterial({ color: 0x8899aa, transparent: true, opacity: 0.85 });
    for (const shape of meta.obstacles || []) {
      const mesh = obstacleMesh(shape, buildingMaterial);
      if (mesh) this.scene.add(mesh);
    }
    const r = size / 120;
    this.targetMeshes = [];
    this.jammerMeshes = [];
    this.jammerSpheres = [];
    const targetGeometry = new THREE.OctahedronGeometry(r * 2.2);
    const jammerGeometry = new THREE.TetrahedronGeometry(r * 2);
    // Hundreds of jammers at large N: coarser spheres (the rasteriser may be software).
    const sphereGeometry = this.h.jammers > 50 ? new THREE.SphereGeometry(1, 10, 6) : new THREE.SphereGeometry(1, 24, 16);
    for (let k = 0; k < this.h.targets; ++k) {
      const colour = paletteColour(k);
      const t = new THREE.Mesh(targetGeometry, new THREE.MeshLambertMaterial({ color: colour, emissive: colour, emissiveIntensity: 0.4 }));
      this.scene.add(t);
      this.targetMeshes.push(t);
      const path = new Float32Array(frames.length * 3);
      frames.forEach((fr, f) => path.set(fr.targets.subarray(3 * k, 3 * k + 3), 3 * f));
      const pathGeometry = new THREE.BufferGeometry();
      pathGeometry.setAttribute('position', new THREE.BufferAttribute(path, 3));
      this.scene.add(new THREE.Line(pathGeometry, new THREE.LineBasicMaterial({ color: colour, transparent: true, opacity: 0.6 })));
    }
    for (let k = 0; k < this.h.jammers; ++k) {
      const j = new THREE.Mesh(jammerGeometry, new THREE.MeshLambertMaterial({ color: 0xff3333, emissive: 0x661111 }));
      this.scene.add(j);
      this.jammerMeshes.push(j);
      const s = new THREE.Mesh(sphereGeometry, new THREE.MeshBasicMaterial({ color: 0xff4444, transparent: true, opacity: 0.12, depthWrite: false }));
      this.scene.add(s);
      this.jammerSpheres.push(s);
    }
  }

  buildUavs() {
    const r = this.extent() / 200;
    // Software WebGL fills triangles on the CPU: 8 per UAV from 1000 UAVs on, 160 below.
    const geometry = this.n >= 1000 ? new THREE.OctahedronGeometry(r) : new THREE.SphereGeometry(r, 10, 8);
    this.uavMesh = new THREE.InstancedMesh(geometry, new THREE.MeshLambertMaterial({ color: 0xffffff }), this.n);
    this.uavMesh.instanceMatrix.setUsage(THREE.DynamicDrawUsage);
    this.uavMesh.setColorAt(0, new THREE.Color(1, 1, 1));
    this.uavMesh.frustumCulled = false;
    this.scene.add(this.uavMesh);
    this.matrix = new THREE.Matrix4();
    this.colour = new THREE.Color();
  }

  buildLinksAndTrails(options) {
    const n = this.n;
    this.notice = '';
    this.linksAllowed = n <= LINK_UAV_LIMIT;
    this.trailsAllowed = n * (this.trailLength - 1) * 2 <= TRAIL_VERTEX_LIMIT;
    const dropped = [];
    if (!this.linksAllowed) dropped.push('links');
    if (!this.trailsAllowed) dropped.push('trails');
    if (dropped.length > 0) this.notice = `${dropped.join(' and ')} off: ${n} UAVs is above the limit (${LINK_UAV_LIMIT} UAVs for links, ${TRAIL_VERTEX_LIMIT} trail vertices)`;
    this.showLinks = this.linksAllowed && options.links !== false;
    this.showTrails = this.trailsAllowed && options.trails !== false;
    if (this.linksAllowed) {
      const g = new THREE.BufferGeometry();
      g.setAttribute('position', new THREE.BufferAttribute(new Float32Array(n * 6), 3).setUsage(THREE.DynamicDrawUsage));
      g.setAttribute('color', new THREE.BufferAttribute(new Float32Array(n * 6), 3).setUsage(THREE.DynamicDrawUsage));
      this.links = new THREE.LineSegments(g, new THREE.LineBasicMaterial({ vertexColors: true, transparent: true, opacity: 0.7 }));
      this.links.frustumCulled = false;
      this.scene.add(this.links);
    }
    if (this.trailsAllowed) {
      const count = n * (this.trailLength - 1) * 2;
      const g = new THREE.BufferGeometry();
      g.setAttribute('position', new THREE.BufferAttribute(new Float32Array(count * 3), 3).setUsage(THREE.DynamicDrawUsage));
      g.setAttribute('color', new THREE.BufferAttribute(new Float32Array(count * 3), 3).setUsage(THREE.DynamicDrawUsage));
      this.trails = new THREE.LineSegments(g, new THREE.LineBasicMaterial({ vertexColors: true, transparent: true, opacity: 0.5 }));
      this.trails.frustumCulled = false;
      this.scene.add(this.trails);
    }
  }

  // Times frames with links and trails; above the budget they go off (and the page says so).
  measureBudget() {
    if (!this.showLinks && !this.showTrails) return;
    const last = this.run.frames.length - 1;
    const t0 = performance.now();
    const probes = [0, Math.floor(last / 2), last];
    for (const f of probes) this.setFrame(f);
    this.renderer.getContext().finish();
    const ms = (performance.now() - t0) / probes.length;
    this.measuredMs = ms;
    if (ms > FRAME_BUDGET_MS) {
      this.linksAllowed = this.trailsAllowed = this.showLinks = this.showTrails = false;
      if (this.links) this.links.visible = false;
      if (this.trails) this.trails.visible = false;
      this.notice = `links and trails off: a frame with them took ${ms.toFixed(0)} ms (budget ${FRAME_BUDGET_MS} ms) at ${this.n} UAVs`;
    }
    this.setFrame(0);
  }

  resize(width, height) {
    this.renderer.setSize(width, height, true);
    this.camera.aspect = width / Math.max(height, 1);
    this.camera.updateProjectionMatrix();
  }

  fitAll() {
    const box = this.worldBox.clone();
    const centre = box.getCenter(new THREE.Vector3());
    const radius = Math.max(box.getSize(new THREE.Vector3()).length() / 2, 10);
    const distance = radius / Math.sin((this.camera.fov * Math.PI) / 360);
    this.follow = -1;
    this.controls.target.copy(centre);
    this.camera.position.set(centre.x, centre.y - distance * 0.8, centre.z + distance * 0.6);
    this.camera.near = distance / 1000;
    this.camera.far = distance * 10;
    this.camera.updateProjectionMatrix();
    this.controls.update();
  }

  // Centroid of sub-swarm k (the UAVs tracking target k) in the current frame.
  centroid(k) {
    const fr = this.run.frames[this.frameIndex];
    const c = new THREE.Vector3();
    let count = 0;
    for (let i = 0; i < this.n; ++i) {
      if (fr.target[i] !== k) continue;
      position(this.h, fr, i, this.tmp);
      c.x += this.tmp[0]; c.y += this.tmp[1]; c.z += this.tmp[2];
      ++count;
    }
    return count > 0 ? c.divideScalar(count) : null;
  }

  colourOf(fr, i, scale, out) {
    if (scale.categorical) {
      const c = paletteColour(fr.target[i]);
      out[0] = c.r; out[1] = c.g; out[2] = c.b;
      return out;
    }
    const byte = this.mode === 'sinr' ? fr.sinr[i] : this.mode === 'power' ? fr.power[i] : fr.energy[i];
    const t = scale.t(byte);
    if (!Number.isFinite(t)) { out[0] = SILENT[0]; out[1] = SILENT[1]; out[2] = SILENT[2]; return out; }
    return ramp(t, out);
  }

  setFrame(index) {
    const frames = this.run.frames;
    this.frameIndex = Math.min(Math.max(index, 0), frames.length - 1);
    const fr = frames[this.frameIndex];
    const scale = modeScale(this.mode, this.h);
    const p = this.tmp;
    const c = [0, 0, 0];
    for (let i = 0; i < this.n; ++i) {
      position(this.h, fr, i, p);
      this.matrix.makeTranslation(p[0], p[1], p[2]);
      this.uavMesh.setMatrixAt(i, this.matrix);
      this.colourOf(fr, i, scale, c);
      this.uavMesh.setColorAt(i, this.colour.setRGB(c[0], c[1], c[2]));
    }
    this.uavMesh.instanceMatrix.needsUpdate = true;
    this.uavMesh.instanceColor.needsUpdate = true;
    this.placeTargetsAndJammers(fr);
    if (this.links) { this.links.visible = this.showLinks; if (this.showLinks) this.updateLinks(fr); }
    if (this.trails) { this.trails.visible = this.showTrails; if (this.showTrails) this.updateTrails(); }
    if (this.follow >= 0) this.followSubswarm();
    this.render();
  }

  placeTargetsAndJammers(fr) {
    for (let k = 0; k < this.h.targets; ++k) this.targetMeshes[k].position.set(fr.targets[3 * k], fr.targets[3 * k + 1], fr.targets[3 * k + 2]);
    const ch = this.run.meta.channel;
    // Radius where the mean jamming p^J Omega d^-alpha equals the median inter-UAV interference.
    const radius = fr.medianInterference > 0 ? Math.max(Math.pow((ch.jammer_power_w * ch.omega) / fr.medianInterference, 1 / ch.alpha), ch.d_ref) : 0;
    for (let k = 0; k < this.h.jammers; ++k) {
      this.jammerMeshes[k].position.set(fr.jammers[3 * k], fr.jammers[3 * k + 1], fr.jammers[3 * k + 2]);
      this.jammerSpheres[k].position.copy(this.jammerMeshes[k].position);
      this.jammerSpheres[k].scale.setScalar(Math.max(radius, 1e-3));
      this.jammerSpheres[k].visible = radius > 0;
    }
    this.jammerRadius = radius;
  }

  updateLinks(fr) {
    const pos = this.links.geometry.attributes.position.array;
    const col = this.links.geometry.attributes.color.array;
    const a = [0, 0, 0];
    const b = [0, 0, 0];
    const c = [0, 0, 0];
    for (let i = 0; i < this.n; ++i) {
      const j = fr.receiver[i];
      position(this.h, fr, i, a);
      if (j === this.h.noReceiver || fr.sinr[i] === 0) { b[0] = a[0]; b[1] = a[1]; b[2] = a[2]; } else position(this.h, fr, j, b);
      pos.set(a, 6 * i); pos.set(b, 6 * i + 3);
      ramp((fr.sinr[i] - 1) / 254, c);
      col.set(c, 6 * i); col.set(c, 6 * i + 3);
    }
    this.links.geometry.attributes.position.needsUpdate = true;
    this.links.geometry.attributes.color.needsUpdate = true;
  }

  updateTrails() {
    const frames = this.run.frames;
    const K = this.trailLength;
    const pos = this.trails.geometry.attributes.position.array;
    const col = this.trails.geometry.attributes.color.array;
    const a = [0, 0, 0];
    const b = [0, 0, 0];
    let v = 0;
    for (let s = 0; s < K - 1; ++s) {
      const f1 = Math.max(this.frameIndex - s, 0);
      const f0 = Math.max(f1 - 1, 0);
      const fade = 1 - s / (K - 1);
      for (let i = 0; i < this.n; ++i) {
        position(this.h, frames[f0], i, a);
        position(this.h, frames[f1], i, b);
        const c = paletteColour(frames[f1].target[i]);
        pos.set(a, 3 * v); col[3 * v] = c.r * fade; col[3 * v + 1] = c.g * fade; col[3 * v + 2] = c.b * fade; ++v;
        pos.set(b, 3 * v); col[3 * v] = c.r * fade; col[3 * v + 1] = c.g * fade; col[3 * v + 2] = c.b * fade; ++v;
      }
    }
    this.trails.geometry.attributes.position.needsUpdate = true;
    this.trails.geometry.attributes.color.needsUpdate = true;
  }

  followSubswarm() {
    const c = this.centroid(this.follow);
    if (!c) return;
    const delta = c.clone().sub(this.controls.target);
    this.controls.target.add(delta);
    this.camera.position.add(delta);
    this.controls.update();
  }

  render() {
    this.renderer.render(this.scene, this.camera);
  }

  // Screen position (client pixels) of UAV i in the current frame.
  project(i) {
    const p = position(this.h, this.run.frames[this.frameIndex], i, [0, 0, 0]);
    const v = new THREE.Vector3(p[0], p[1], p[2]).project(this.camera);
    const rect = this.canvas.getBoundingClientRect();
    return { x: rect.left + ((v.x + 1) / 2) * rect.width, y: rect.top + ((1 - v.y) / 2) * rect.height, depth: v.z,
      visible: Math.abs(v.x) < 1 && Math.abs(v.y) < 1 && v.z < 1 };
  }

  // The UAV under a client position, or -1.
  pick(clientX, clientY) {
    const rect = this.canvas.getBoundingClientRect();
    const ndc = new THREE.Vector2(((clientX - rect.left) / rect.width) * 2 - 1, -((clientY - rect.top) / rect.height) * 2 + 1);
    const ray = new THREE.Raycaster();
    ray.setFromCamera(ndc, this.camera);
    this.uavMesh.computeBoundingSphere();
    const hits = ray.intersectObject(this.uavMesh, false);
    return hits.length > 0 ? hits[0].instanceId : -1;
  }

  describe(i) {
    const fr = this.run.frames[this.frameIndex];
    const h = this.h;
    const j = fr.receiver[i];
    const sinr = decodeValue.sinrDb(h, fr.sinr[i]);
    return {
      id: i, target: fr.target[i], receiver: j === h.noReceiver ? null : j,
      power: decodeValue.power(h, fr.power[i]), energy: decodeValue.energy(h, fr.energy[i]),
      sinrDb: Number.isFinite(sinr) ? sinr : null, kRep: fr.kRep,
    };
  }
}
