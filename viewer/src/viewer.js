// The kit viewer: the assembled model (three.js) and the pages as printed (SVG), linked. Pointing
// at a piece in either view lights it and its glue partners up in both; pointing at an edge
// label lights up the two edges that glue there. Everything it shows comes from the kit data
// embedded in the page (<script id="kit-data">); it makes no network request.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

const kit = JSON.parse(document.getElementById('kit-data').textContent);
const N = kit.pieces.length;
const SVG_NS = 'http://www.w3.org/2000/svg';

// ------------------------------------------------------------------ glue partners
const partners = Array.from({ length: N }, () => new Set());
for (const g of kit.glue) {
  const [a, b] = g.pieces;
  if (a >= 0 && b >= 0 && a !== b) {
    partners[a].add(b);
    partners[b].add(a);
  }
}

// ------------------------------------------------------------------ the 3D view
const modelBox = document.getElementById('model');

// Without WebGL (a browser with 3D turned off, no GPU and no software fallback) the model is
// painted on a 2D canvas instead: every triangle projected by the same camera, far ones first,
// flat-shaded in its piece's colour. Orbit, zoom and pointing work the same (they are three.js
// maths, not WebGL).
function webglWorks() {
  try {
    const c = document.createElement('canvas');
    return !!(c.getContext('webgl2') || c.getContext('webgl'));
  } catch {
    return false;
  }
}
class CanvasRenderer {
  constructor() {
    this.domElement = document.createElement('canvas');
    this.ratio = 1;
    this.cache = new Map();  // mesh -> its triangles' corners and normals in world space
  }
  setPixelRatio(r) {
    this.ratio = r;
  }
  setSize(w, h) {
    this.domElement.width = Math.round(w * this.ratio);
    this.domElement.height = Math.round(h * this.ratio);
  }
  triangles(mesh) {
    let t = this.cache.get(mesh);
    if (t) return t;
    const pos = mesh.geometry.getAttribute('position'), idx = mesh.geometry.getIndex();
    t = [];
    const v = (i) => new THREE.Vector3(pos.getX(i), pos.getY(i), pos.getZ(i)).applyMatrix4(mesh.matrixWorld);
    for (let f = 0; f < idx.count; f += 3) {
      const a = v(idx.getX(f)), b = v(idx.getX(f + 1)), c = v(idx.getX(f + 2));
      const n = b.clone().sub(a).cross(c.clone().sub(a));
      if (n.lengthSq() > 0) t.push([a, b, c, n.normalize()]);
    }
    this.cache.set(mesh, t);
    return t;
  }
  render(scene, camera) {
    const g = this.domElement.getContext('2d'), w = this.domElement.width, h = this.domElement.height;
    g.fillStyle = '#' + scene.background.getHexString();
    g.fillRect(0, 0, w, h);
    scene.updateMatrixWorld();
    camera.updateMatrixWorld();
    const eye = camera.getWorldDirection(new THREE.Vector3()).negate();
    const faces = [];
    const screen = (p) => {
      const q = p.clone().project(camera);
      return [(q.x + 1) * 0.5 * w, (1 - q.y) * 0.5 * h, q.z];
    };
    for (const mesh of meshes) {
      const m = mesh.material, base = new THREE.Color(m.map ? 0xdddddd : m.color), glow = m.emissive;
      for (const [a, b, c, n] of this.triangles(mesh)) {
        const A = screen(a), B = screen(b), C = screen(c);
        if (A[2] > 1 || B[2] > 1 || C[2] > 1 || A[2] < -1 || B[2] < -1 || C[2] < -1) continue;
        const k = 0.35 + 0.65 * Math.abs(n.dot(eye));
        const col = new THREE.Color(base.r * k + glow.r, base.g * k + glow.g, base.b * k + glow.b);
        faces.push([A[2] + B[2] + C[2], A, B, C, '#' + col.getHexString()]);
      }
    }
    faces.sort((x, y) => y[0] - x[0]);
    for (const [, A, B, C, style] of faces) {
      g.beginPath();
      g.moveTo(A[0], A[1]);
      g.lineTo(B[0], B[1]);
      g.lineTo(C[0], C[1]);
      g.closePath();
      g.fillStyle = style;
      g.strokeStyle = style;
      g.fill();
      g.stroke();
    }
    g.strokeStyle = '#ff00aa';
    g.lineWidth = 2 * this.ratio;
    for (const line of edgeLines.children) {
      const p = line.geometry.getAttribute('position');
      g.beginPath();
      for (let i = 0; i < p.count; ++i) {
        const [x, y] = screen(new THREE.Vector3(p.getX(i), p.getY(i), p.getZ(i)));
        if (i) g.lineTo(x, y);
        else g.moveTo(x, y);
      }
      g.stroke();
    }
  }
}
const webgl = webglWorks();
const renderer = webgl ? new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true }) : new CanvasRenderer();
renderer.setPixelRatio(window.devicePixelRatio || 1);
modelBox.appendChild(renderer.domElement);
const scene = new THREE.Scene();
scene.background = new THREE.Color(0xf3f3f1);

const box = new THREE.Box3();
for (const p of kit.pieces)
  for (let i = 0; i < p.positions.length; i += 3)
    box.expandByPoint(new THREE.Vector3(p.positions[i], p.positions[i + 1], p.positions[i + 2]));
const centre = box.getCenter(new THREE.Vector3());
const radius = Math.max(box.getSize(new THREE.Vector3()).length() / 2, 1e-9);

// The model's up axis up, seen from the front right and above (as assembled.png).
const up = [new THREE.Vector3(1, 0, 0), new THREE.Vector3(0, 1, 0), new THREE.Vector3(0, 0, 1)][kit.up_axis];
const turn = (x, y, z) => (kit.up_axis === 1 ? new THREE.Vector3(x, z, -y) : kit.up_axis === 0 ? new THREE.Vector3(z, x, y) : new THREE.Vector3(x, y, z));
const camera = new THREE.PerspectiveCamera(30, 1, radius / 100, radius * 100);
camera.up.copy(up);
camera.position.copy(centre).add(turn(1, -1.4, 0.9).normalize().multiplyScalar(radius * 4));
scene.add(camera);
scene.add(new THREE.HemisphereLight(0xffffff, 0x666666, 1.6));
const sun = new THREE.DirectionalLight(0xffffff, 1.6);
sun.position.set(0.3, 0.5, 1);
camera.add(sun);

let texture = null;
const meshes = [];
function pieceMaterial(p) {
  const m = new THREE.MeshLambertMaterial({ side: THREE.DoubleSide });
  if (texture && p.tex) {
    m.map = texture;
  } else {
    m.color.setRGB(p.colour[0], p.colour[1], p.colour[2], THREE.SRGBColorSpace);
  }
  return m;
}
function buildMeshes() {
  kit.pieces.forEach((p, k) => {
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.Float32BufferAttribute(p.positions, 3));
    if (p.tex) g.setAttribute('uv', new THREE.Float32BufferAttribute(p.tex, 2));
    g.setIndex(p.triangles);
    g.computeVertexNormals();
    const mesh = new THREE.Mesh(g, pieceMaterial(p));
    mesh.userData.piece = k;
    meshes.push(mesh);
    scene.add(mesh);
  });
}

const controls = new OrbitControls(camera, renderer.domElement);
controls.target.copy(centre);
controls.update();
controls.addEventListener('change', render);

function resize() {
  const w = Math.max(1, modelBox.clientWidth), h = Math.max(1, modelBox.clientHeight);
  renderer.setSize(w, h, false);
  camera.aspect = w / h;
  camera.updateProjectionMatrix();
  render();
}
function render() {
  renderer.render(scene, camera);
}

const raycaster = new THREE.Raycaster();
function pieceAt(clientX, clientY) {
  const r = renderer.domElement.getBoundingClientRect();
  const ndc = new THREE.Vector2(((clientX - r.left) / r.width) * 2 - 1, -((clientY - r.top) / r.height) * 2 + 1);
  raycaster.setFromCamera(ndc, camera);
  const hit = raycaster.intersectObjects(meshes, false)[0];
  return hit ? hit.object.userData.piece : -1;
}
renderer.domElement.addEventListener('pointermove', (e) => {
  if (e.buttons) return;  // orbiting
  point(pieceAt(e.clientX, e.clientY));
});
renderer.domElement.addEventListener('pointerleave', () => point(-1));
renderer.domElement.addEventListener('click', (e) => pin(pieceAt(e.clientX, e.clientY)));

// Lines in 3D along the two sides of a glued pair, drawn over everything.
const edgeLines = new THREE.Group();
scene.add(edgeLines);
const edgeMaterial = new THREE.LineBasicMaterial({ color: 0xff00aa, depthTest: false });

// ------------------------------------------------------------------ the 2D view
const pagesBox = document.getElementById('pages');
const svg = document.createElementNS(SVG_NS, 'svg');
pagesBox.appendChild(svg);
const W = kit.paper.width_mm, H = kit.paper.height_mm, GAP = 12;
const el = (name, attrs, parent) => {
  const e = document.createElementNS(SVG_NS, name);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (parent) parent.appendChild(e);
  return e;
};
const pathOf = (flat, closed) => {
  let d = '';
  for (let i = 0; i < flat.length; i += 2) d += (i ? 'L' : 'M') + flat[i].toFixed(3) + ' ' + flat[i + 1].toFixed(3);
  return closed ? d + 'Z' : d;
};
const pageGroups = [];
for (let pg = 0; pg < kit.pages; ++pg) {
  const g = el('g', { transform: `translate(${pg * (W + GAP)} 0)`, 'data-page': pg + 1 }, svg);
  el('rect', { class: 'page-sheet', x: 0, y: 0, width: W, height: H }, g);
  if (kit.texture) {
    // This page's cell of the kit's texture (the pages in a grid), clipped to the sheet.
    const t = kit.texture, col = pg % t.columns, row = Math.floor(pg / t.columns);
    const cell = el('svg', { x: 0, y: 0, width: W, height: H, viewBox: `${(col * t.page_px[0]) / t.px_per_mm} ${(row * t.page_px[1]) / t.px_per_mm} ${W} ${H}` }, g);
    el('image', { x: 0, y: 0, width: t.width / t.px_per_mm, height: t.height / t.px_per_mm, preserveAspectRatio: 'none', href: 'data:image/png;base64,' + t.png }, cell);
  }
  el('text', { x: 2, y: H + 6, 'font-size': 5, fill: '#555' }, g).textContent = `page ${pg + 1}`;
  pageGroups.push(g);
}
const outlines = [], labelEls = [];
kit.pieces.forEach((p, k) => {
  if (p.page < 0 || p.page >= kit.pages) return;
  const g = el('g', { class: 'piece', 'data-piece': k }, pageGroups[p.page]);
  const c = p.colour.map((x) => Math.round(255 * x));
  const outline = el('path', {
    class: 'outline', 'data-piece': k,
    d: p.cut.map((loop) => pathOf(loop, true)).join(' '),
    fill: `rgb(${c[0]},${c[1]},${c[2]})`, 'fill-opacity': kit.texture && p.tex ? 0 : 0.45,
  }, g);
  outlines[k] = outline;
  for (const f of p.folds) el('path', { class: 'fold', d: pathOf(f, false) }, g);
  for (const l of p.labels) {
    const t = el('text', {
      class: 'label', x: l.x.toFixed(3), y: l.y.toFixed(3), 'font-size': l.em.toFixed(3),
      'text-anchor': 'middle', 'dominant-baseline': 'central',
      transform: `rotate(${((l.angle * 180) / Math.PI).toFixed(3)} ${l.x.toFixed(3)} ${l.y.toFixed(3)})`,
    }, g);
    t.textContent = l.text;
    if (l.glue >= 0) {
      t.dataset.glue = l.glue;
      labelEls.push(t);
      t.addEventListener('pointerenter', () => pointGlue(l.glue));
      t.addEventListener('pointerleave', () => pointGlue(-1));
    }
  }
  g.addEventListener('pointerenter', () => point(k));
  g.addEventListener('pointerleave', () => point(-1));
  g.addEventListener('click', () => pin(k));
});
const edgeMarks = el('g', {}, svg);

// Pan and zoom by the viewBox.
const view = { x: -GAP, y: -GAP, w: kit.pages * (W + GAP) + GAP, h: H + 2 * GAP };
const setView = () => svg.setAttribute('viewBox', `${view.x} ${view.y} ${view.w} ${view.h}`);
setView();
svg.setAttribute('preserveAspectRatio', 'xMidYMid meet');
function svgPoint(clientX, clientY) {
  const m = svg.getScreenCTM().inverse();
  return new DOMPoint(clientX, clientY).matrixTransform(m);
}
svg.addEventListener('wheel', (e) => {
  e.preventDefault();
  const p = svgPoint(e.clientX, e.clientY), f = Math.exp(e.deltaY * 0.0015);
  view.x = p.x - (p.x - view.x) * f;
  view.y = p.y - (p.y - view.y) * f;
  view.w *= f;
  view.h *= f;
  setView();
}, { passive: false });
let drag = null;
svg.addEventListener('pointerdown', (e) => {
  drag = { p: svgPoint(e.clientX, e.clientY) };
  svg.classList.add('dragging');
});
window.addEventListener('pointerup', () => {
  drag = null;
  svg.classList.remove('dragging');
});
svg.addEventListener('pointermove', (e) => {
  if (!drag) return;
  const p = svgPoint(e.clientX, e.clientY);
  view.x -= p.x - drag.p.x;
  view.y -= p.y - drag.p.y;
  setView();
});

// ------------------------------------------------------------------ the side panel
const panel = document.getElementById('panel');
const pct = (x) => (typeof x === 'number' ? (100 * x).toFixed(2) + ' %' : '—');
function showPanel(k) {
  let html = `<h2>${kit.title}</h2><table><tr><td>pieces</td><td>${N} on ${kit.pages} pages</td></tr>` +
    `<tr><td>glued pairs</td><td>${kit.glue.length}</td></tr></table>`;
  if (k >= 0) {
    const p = kit.pieces[k];
    const names = [...partners[k]].sort((a, b) => a - b).map((j) => kit.pieces[j].name).join(', ') || '—';
    html += `<h2 id="piece-name">${p.name}</h2><table>` +
      `<tr><td>surface</td><td>${p.type}</td></tr>` +
      `<tr><td>flattened by</td><td>${p.method}</td></tr>` +
      `<tr><td>stretch</td><td>${pct(p.stretch_p95)} (95th pct.), ${pct(p.stretch_max)} largest</td></tr>` +
      `<tr><td>page</td><td>${p.page + 1}</td></tr>` +
      `<tr><td>area</td><td>${(p.area_mm2 / 100).toFixed(1)} cm²</td></tr>` +
      `<tr><td>glued to</td><td>${names}</td></tr></table>`;
  }
  html += '<h2>Build order</h2><ol id="order">' +
    kit.build_order.map((j) => `<li data-piece="${j}"${j === k ? ' class="current"' : ''}>${kit.pieces[j].name} (page ${kit.pieces[j].page + 1})</li>`).join('') + '</ol>';
  panel.innerHTML = html;
  for (const li of panel.querySelectorAll('#order li')) {
    const j = Number(li.dataset.piece);
    li.addEventListener('pointerenter', () => point(j));
    li.addEventListener('pointerleave', () => point(-1));
    li.addEventListener('click', () => pin(j));
  }
}

// ------------------------------------------------------------------ linking
const state = { highlighted: -1, pinned: -1, partners: [], glue: -1 };
function point(k) {
  highlight(k >= 0 ? k : state.pinned);
}
function pin(k) {
  state.pinned = k;
  highlight(k);
}
function highlight(k) {
  if (k === state.highlighted) return;
  state.highlighted = k;
  state.partners = k >= 0 ? [...partners[k]].sort((a, b) => a - b) : [];
  const near = new Set(state.partners);
  meshes.forEach((m, j) => {
    m.material.emissive.setHex(j === k ? 0x884400 : near.has(j) ? 0x005544 : 0x000000);
  });
  outlines.forEach((o, j) => {
    if (!o) return;
    o.classList.toggle('highlight', j === k);
    o.classList.toggle('partner', near.has(j));
  });
  if (k >= 0) showPanel(k);
  render();
}
function pointGlue(g) {
  state.glue = g;
  for (const t of labelEls) t.classList.toggle('highlight', Number(t.dataset.glue) === g);
  edgeMarks.replaceChildren();
  edgeLines.clear();
  if (g >= 0) {
    kit.pieces.forEach((p, k) => {
      for (const e of p.edges) {
        if (e.glue !== g) continue;
        const x = (W + GAP) * p.page;
        el('path', { class: 'edge-mark', 'data-glue': g, d: pathOf(e.poly.map((v, i) => (i % 2 ? v : v + x)), false) }, edgeMarks);
        const pts = e.vertices.map((v) => new THREE.Vector3(p.positions[3 * v], p.positions[3 * v + 1], p.positions[3 * v + 2]));
        const line = new THREE.Line(new THREE.BufferGeometry().setFromPoints(pts), edgeMaterial);
        line.renderOrder = 1;
        edgeLines.add(line);
      }
    });
  }
  render();
}

// Where piece k shows in the 3D view (client pixels), at one of its largest triangles that no
// other piece hides; null when none shows.
function screenPointOf(k) {
  const p = kit.pieces[k], t = p.triangles, pos = p.positions;
  const order = [];
  const v = (i) => new THREE.Vector3(pos[3 * i], pos[3 * i + 1], pos[3 * i + 2]);
  for (let f = 0; f < t.length; f += 3) {
    const a = v(t[f]), b = v(t[f + 1]), c = v(t[f + 2]);
    order.push([b.clone().sub(a).cross(c.clone().sub(a)).length(), a.add(b).add(c).multiplyScalar(1 / 3)]);
  }
  order.sort((x, y) => y[0] - x[0]);
  const r = renderer.domElement.getBoundingClientRect();
  for (const [, c] of order.slice(0, 400)) {
    const ndc = c.clone().project(camera);
    if (Math.abs(ndc.x) > 0.95 || Math.abs(ndc.y) > 0.95) continue;
    const x = r.left + ((ndc.x + 1) / 2) * r.width, y = r.top + ((1 - ndc.y) / 2) * r.height;
    if (pieceAt(x, y) === k) return { x, y };
  }
  return null;
}

window.quadcraftViewer = {
  pieces: N,
  renderer: webgl ? 'webgl' : 'canvas',
  state: () => ({ ...state }),
  highlight: pin,
  highlightGlue: pointGlue,
  screenPointOf,
};

// ------------------------------------------------------------------ start
function start() {
  buildMeshes();
  showPanel(-1);
  new ResizeObserver(resize).observe(modelBox);
  resize();
  requestAnimationFrame(() => {
    render();
    document.body.dataset.pieces = String(N);
    document.body.dataset.ready = 'true';
  });
}
if (kit.texture) {
  new THREE.TextureLoader().load('data:image/png;base64,' + kit.texture.png, (t) => {
    t.colorSpace = THREE.SRGBColorSpace;
    texture = t;
    start();
  }, undefined, () => start());
} else {
  start();
}
