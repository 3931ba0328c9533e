// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
//
// The code of network.html (write_network_html.h; doc/manual.md, "The interactive viewer"),
// embedded by cmake/FlowRepViewerAssets.cmake. It reads the JSON block #flowrep-data (base64
// typed arrays, each with its FNV-1a checksum), loads the embedded three.js, OrbitControls and
// the wide-line classes as modules from blob: URLs, their imports rewritten to those URLs (so
// the page works from file:// without network access), and
// draws the shaded mesh, the curves of the selected d_max level, and the region colours.
// The URL may name a level, #dmax=<d>, and turn the region colours on, #dmax=<d>&regions=1
// (&probe=1: the browser test's hover and click, see probe()).
// Once drawn, document.title is "flowrep <d_max>\u00b0 <n> curves"; on any error it starts with
// "flowrep error:" and the error is logged with console.error.

const el = (id) => document.getElementById(id);

function fail(message) {
  document.title = 'flowrep error: ' + message;
  const box = el('flowrep-status');
  if (box) box.textContent = 'Error: ' + message;
  console.error('flowrep viewer Error: ' + message);
}

function fnv1a(bytes) {
  let h = 0x811c9dc5;
  for (let i = 0; i < bytes.length; ++i) {
    h ^= bytes[i];
    h = Math.imul(h, 0x01000193) >>> 0;
  }
  return h >>> 0;
}

// A typed array of the JSON block: {type, count, fnv1a, base64}; throws when it is damaged.
function decode(name, a) {
  const types = { f32: Float32Array, u32: Uint32Array, i32: Int32Array };
  if (!a || !types[a.type]) throw new Error(name + ': not a typed array');
  const bin = atob(a.base64);
  const bytes = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; ++i) bytes[i] = bin.charCodeAt(i);
  if (bytes.length !== 4 * a.count) throw new Error(name + ': ' + bytes.length + ' bytes for ' + a.count + ' values');
  if (fnv1a(bytes) !== a.fnv1a) throw new Error(name + ': checksum mismatch (damaged data)');
  return new types[a.type](bytes.buffer);
}

function moduleUrl(source) {
  return URL.createObjectURL(new Blob([source], { type: 'text/javascript' }));
}

// Imports the embedded module #flowrep-<id>, its import specifiers replaced by the blob: URLs
// of `urls` (specifier -> URL); returns [its URL, the module].
async function loadModule(id, urls) {
  const source = el('flowrep-' + id).textContent.replace(/from\s*'([^']+)'/g, (match, spec) => {
    if (!(spec in urls)) throw new Error(id + ': unresolved import ' + spec);
    return "from '" + urls[spec] + "'";
  });
  const url = moduleUrl(source);
  return [url, await import(url)];
}

const style = `
html, body { margin: 0; height: 100%; overflow: hidden; font: 13px/1.4 system-ui, sans-serif; background: #fff; }
#flowrep-canvas { position: absolute; inset: 0; }
#flowrep-panel { position: absolute; left: 10px; top: 10px; background: rgba(255,255,255,0.88); padding: 8px 10px;
  border: 1px solid #ccc; border-radius: 4px; max-width: 320px; }
#flowrep-panel h1 { font-size: 14px; margin: 0 0 4px 0; }
#flowrep-tip { position: absolute; pointer-events: none; background: rgba(20,20,20,0.85); color: #fff;
  padding: 3px 6px; border-radius: 3px; display: none; white-space: pre; }
#flowrep-notice { color: #a33; }
.flowrep-help { color: #666; font-size: 12px; }`;

function buildPage(data) {
  const s = document.createElement('style');
  s.textContent = style;
  document.head.appendChild(s);
  document.body.insertAdjacentHTML('beforeend', `
<canvas id="flowrep-canvas"></canvas>
<div id="flowrep-panel">
  <h1 id="flowrep-name"></h1>
  <div id="flowrep-stats"></div>
  <div><label>d<sub>max</sub> <input id="flowrep-level" type="range" min="0" step="1"> <span id="flowrep-level-label"></span></label></div>
  <div><label><input id="flowrep-regions" type="checkbox"> region colours</label></div>
  <div id="flowrep-notice"></div>
  <div id="flowrep-status"></div>
  <div class="flowrep-help">drag: orbit &middot; right-drag or shift-drag: pan &middot; wheel: zoom<br>
  hover a curve: its id, kind, length, importance &middot; click a region: its d<sub>c</sub></div>
</div>
<div id="flowrep-tip"></div>`);
  el('flowrep-name').textContent = data.title || 'FlowRep network';
}

const fmt = (x, d = 3) => (Math.round(x * 10 ** d) / 10 ** d).toString();

// The level for "#dmax=<d>": the largest d_max not above d; the finest level when d is below all.
function levelForDmax(levels, d) {
  let best = 0;
  for (let i = 0; i < levels.length; ++i)
    if (levels[i].dmax_deg <= d && levels[i].dmax_deg >= levels[best].dmax_deg) best = i;
  return best;
}

async function main() {
  const data = JSON.parse(el('flowrep-data').textContent);
  buildPage(data);
  const [threeUrl, THREE] = await loadModule('three', {});
  const { OrbitControls } = (await loadModule('orbit-controls', { three: threeUrl }))[1];
  const [geometryUrl, { LineSegmentsGeometry }] = await loadModule('line-segments-geometry', { three: threeUrl });
  const [materialUrl, { LineMaterial }] = await loadModule('line-material', { three: threeUrl });
  const { LineSegments2 } = (await loadModule('line-segments2', { three: threeUrl,
    '../lines/LineSegmentsGeometry.js': geometryUrl, '../lines/LineMaterial.js': materialUrl }))[1];

  // Levels, finest (smallest d_max) first.
  const levels = data.levels.map((l, i) => ({ ...l, index: i }));
  levels.sort((a, b) => a.dmax_deg - b.dmax_deg);
  for (const l of levels) {
    l.visible = new Set(l.curves);
    l.faceRegion = decode('level ' + l.dmax_deg + ' face_region', l.face_region);
    l.regionById = new Map(l.regions.map((r) => [r.id, r]));
  }

  const canvas = el('flowrep-canvas');
  const renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.setClearColor(0xffffff, 1);
  const scene = new THREE.Scene();
  const camera = new THREE.PerspectiveCamera(30, 1, 1e-3, 1e3);
  camera.up.set(0, 0, 1); // z is up, as in network.svg
  scene.add(new THREE.HemisphereLight(0xffffff, 0x444444, 1.2));
  const light = new THREE.DirectionalLight(0xffffff, 1.8);
  light.position.set(0.4, 0.3, 1);
  camera.add(light);
  scene.add(camera);

  const box = data.bbox;
  const center = new THREE.Vector3((box[0] + box[3]) / 2, (box[1] + box[4]) / 2, (box[2] + box[5]) / 2);
  const radius = Math.max(1e-9, 0.5 * Math.hypot(box[3] - box[0], box[4] - box[1], box[5] - box[2]));

  // The mesh: smooth normals from the indexed triangles, then one vertex per triangle corner so
  // that each face can take its region's colour.
  let meshObject = null, triangleFace = null, colours = null;
  const grey = 0.82;
  if (!data.mesh_omitted) {
    const positions = decode('positions', data.positions);
    const triangles = decode('triangles', data.triangles);
    triangleFace = decode('triangle_face', data.triangle_face);
    if (positions.length !== 3 * data.vertices) throw new Error('positions: ' + positions.length / 3 + ' vertices, expected ' + data.vertices);
    for (let i = 0; i < triangles.length; ++i)
      if (triangles[i] >= data.vertices) throw new Error('triangles: vertex index out of range');
    if (3 * triangleFace.length !== triangles.length) throw new Error('triangle_face: wrong size');
    for (const l of levels)
      if (l.faceRegion.length !== data.faces) throw new Error('face_region: wrong size');
    let geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.BufferAttribute(positions, 3));
    geometry.setIndex(new THREE.BufferAttribute(triangles, 1));
    geometry.computeVertexNormals();
    geometry = geometry.toNonIndexed();
    colours = new Float32Array(geometry.attributes.position.count * 3).fill(grey);
    geometry.setAttribute('color', new THREE.BufferAttribute(colours, 3));
    const material = new THREE.MeshStandardMaterial({ vertexColors: true, roughness: 0.75, metalness: 0.0,
      side: THREE.DoubleSide, polygonOffset: true, polygonOffsetFactor: 1, polygonOffsetUnits: 1 });
    meshObject = new THREE.Mesh(geometry, material);
    scene.add(meshObject);
  } else {
    const edges = decode('feature_edges', data.feature_edges);
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.BufferAttribute(edges, 3));
    scene.add(new THREE.LineSegments(g, new THREE.LineBasicMaterial({ color: 0x9a9a9a })));
    el('flowrep-notice').textContent = 'The mesh has ' + data.faces + ' faces, more than the face budget of ' +
      data.face_budget + ': the shaded mesh is omitted; its boundary and feature edges (' + data.feature_edges_count +
      ') are drawn instead, and regions cannot be clicked.';
    el('flowrep-regions').disabled = true;
  }

  // The curves: one wide line each (pixels), trims dark, flowlines coloured.
  const points = decode('curve_points', data.curve_points);
  const kindColour = { trim: 0x1a1a1a, flowline: 0x2f6fd0 };
  const kindWidth = { trim: 3.0, flowline: 2.2 };
  const curveObjects = [];
  for (const c of data.curves) {
    if (c.first + c.count > points.length / 3 || c.count < 2) throw new Error('curve ' + c.id + ': bad polyline');
    const n = c.closed ? c.count : c.count - 1;
    const segments = new Float32Array(6 * n);
    for (let i = 0; i < n; ++i) {
      const a = c.first + i, b = c.first + ((i + 1) % c.count);
      segments.set(points.subarray(3 * a, 3 * a + 3), 6 * i);
      segments.set(points.subarray(3 * b, 3 * b + 3), 6 * i + 3);
    }
    const g = new LineSegmentsGeometry();
    g.setPositions(segments);
    const material = new LineMaterial({ color: kindColour[c.kind] ?? 0x808080, linewidth: kindWidth[c.kind] ?? 2 });
    const line = new LineSegments2(g, material);
    line.userData.curve = c;
    line.userData.colour = material.color.getHex();
    curveObjects.push(line);
    scene.add(line);
  }

  const controls = new OrbitControls(camera, canvas);
  controls.target.copy(center);
  const az = THREE.MathUtils.degToRad(45), el30 = THREE.MathUtils.degToRad(30);
  const distance = radius / Math.sin(THREE.MathUtils.degToRad(camera.fov / 2)) * 1.05;
  camera.position.set(center.x + distance * Math.cos(el30) * Math.cos(az), center.y + distance * Math.cos(el30) * Math.sin(az),
    center.z + distance * Math.sin(el30));
  camera.near = distance / 100;
  camera.far = distance * 10;
  controls.update();

  let level = levels.findIndex((l) => l.index === data.initial_level);
  const slider = el('flowrep-level');
  slider.max = String(levels.length - 1);
  slider.disabled = levels.length < 2;
  const regionToggle = el('flowrep-regions');

  function applyColours() {
    if (!meshObject) return;
    const l = levels[level];
    const rank = new Map(l.regions.map((r, i) => [r.id, r]));
    for (let t = 0; t < triangleFace.length; ++t) {
      const r = regionToggle.checked ? rank.get(l.faceRegion[triangleFace[t]]) : undefined;
      const c = r ? r.colour.map((x) => x / 255) : [grey, grey, grey];
      for (let k = 0; k < 3; ++k) colours.set(c, 9 * t + 3 * k);
    }
    meshObject.geometry.attributes.color.needsUpdate = true;
  }

  function visibleCount() {
    return curveObjects.filter((o) => o.visible).length;
  }

  function render() {
    renderer.render(scene, camera);
  }

  function showLevel(i) {
    level = i;
    slider.value = String(i);
    const l = levels[i];
    for (const o of curveObjects) o.visible = l.visible.has(o.userData.curve.id);
    const shown = curveObjects.filter((o) => o.visible).map((o) => o.userData.curve);
    const trims = shown.filter((c) => c.kind === 'trim').length;
    el('flowrep-level-label').textContent = fmt(l.dmax_deg) + '\u00b0' + (levels.length > 1 ? ' (' + (i + 1) + ' of ' + levels.length + ')' : '');
    el('flowrep-stats').textContent = data.faces + ' faces; ' + shown.length + ' curves (' + trims + ' trim, ' +
      (shown.length - trims) + ' flowlines), ' + l.regions.length + ' regions, max d_c ' + fmt(l.max_d_c_deg, 2) + '\u00b0';
    applyColours();
    render();
    document.title = 'flowrep ' + fmt(l.dmax_deg) + '\u00b0 ' + visibleCount() + ' curves';
  }

  function fromHash() {
    if (/regions=1/.test(window.location.hash)) regionToggle.checked = true;
    const m = /dmax=([0-9.eE+-]+)/.exec(window.location.hash);
    const d = m ? parseFloat(m[1]) : NaN;
    return Number.isFinite(d) ? levelForDmax(levels, d) : level;
  }

  function resize() {
    const w = window.innerWidth, h = window.innerHeight;
    renderer.setSize(w, h, false);
    for (const o of curveObjects) o.material.resolution.set(w, h);
    camera.aspect = w / Math.max(1, h);
    camera.updateProjectionMatrix();
    render();
  }

  // Hover: the nearest visible curve under the pointer; click (without drag): the region's d_c.
  const raycaster = new THREE.Raycaster();
  raycaster.params.Line2 = { threshold: 4 }; // pixels beyond the line's width
  const pointer = new THREE.Vector2();
  const tip = el('flowrep-tip');
  let hovered = null, down = null;
  function pick(event, objects) {
    const r = canvas.getBoundingClientRect();
    pointer.set(((event.clientX - r.left) / r.width) * 2 - 1, -((event.clientY - r.top) / r.height) * 2 + 1);
    raycaster.setFromCamera(pointer, camera);
    return raycaster.intersectObjects(objects, false);
  }
  function hoverAt(x, y) {
    const hits = pick({ clientX: x, clientY: y }, curveObjects.filter((o) => o.visible));
    const hit = hits.length ? hits[0].object : null;
    if (hit !== hovered) {
      if (hovered) hovered.material.color.setHex(hovered.userData.colour);
      if (hit) hit.material.color.setHex(0xffb000);
      hovered = hit;
      render();
    }
    if (hit) {
      const c = hit.userData.curve;
      tip.textContent = 'curve ' + c.id + ' (' + c.kind + (c.closed ? ', closed' : '') + ')\nlength ' + fmt(c.length, 4) +
        '\nimportance ' + (c.importance_deg !== undefined ? fmt(c.importance_deg, 2) + '\u00b0' : 'unknown');
      tip.style.left = x + 14 + 'px';
      tip.style.top = y + 10 + 'px';
      tip.style.display = 'block';
    } else {
      tip.style.display = 'none';
    }
  }
  function clickAt(x, y) {
    const status = el('flowrep-status');
    const hits = meshObject ? pick({ clientX: x, clientY: y }, [meshObject]) : [];
    if (!hits.length) { status.textContent = ''; return; }
    const face = triangleFace[hits[0].faceIndex];
    const l = levels[level];
    const region = l.regionById.get(l.faceRegion[face]);
    status.textContent = region ? 'region ' + region.id + ': d_c ' + fmt(region.d_c_deg, 2) + '\u00b0 (d_max ' +
      fmt(l.dmax_deg) + '\u00b0), ' + region.faces + ' faces' : 'face ' + face + ': no region';
  }
  canvas.addEventListener('pointermove', (event) => hoverAt(event.clientX, event.clientY));
  canvas.addEventListener('pointerdown', (event) => { down = [event.clientX, event.clientY]; });
  canvas.addEventListener('pointerup', (event) => {
    if (down && Math.hypot(event.clientX - down[0], event.clientY - down[1]) <= 4) clickAt(event.clientX, event.clientY);
  });

  // For the browser test, "#...&probe=1": hover the middle of the first visible curve and click
  // the middle of the view, and write what the page shows into #flowrep-probe.
  function probe() {
    const r = canvas.getBoundingClientRect();
    const out = [];
    const o = curveObjects.find((x) => x.visible);
    if (o) {
      const seg = o.geometry.attributes.instanceStart.data.array;
      const i = 6 * Math.floor(seg.length / 12);
      const p = new THREE.Vector3((seg[i] + seg[i + 3]) / 2, (seg[i + 1] + seg[i + 4]) / 2, (seg[i + 2] + seg[i + 5]) / 2);
      p.project(camera);
      hoverAt(r.left + ((p.x + 1) / 2) * r.width, r.top + ((1 - p.y) / 2) * r.height);
      out.push('hover ' + (tip.style.display === 'block' ? tip.textContent.split('\n')[0] : 'nothing') +
        ' (probed curve ' + o.userData.curve.id + ')');
    }
    clickAt(r.left + r.width / 2, r.top + r.height / 2);
    out.push('click ' + el('flowrep-status').textContent);
    const pre = document.createElement('pre');
    pre.id = 'flowrep-probe';
    pre.style.display = 'none';
    pre.textContent = out.join('\n');
    document.body.appendChild(pre);
  }
  controls.addEventListener('change', render);
  slider.addEventListener('input', () => showLevel(Number(slider.value)));
  regionToggle.addEventListener('change', () => { applyColours(); render(); });
  window.addEventListener('resize', resize);
  window.addEventListener('hashchange', () => showLevel(fromHash()));

  resize();
  showLevel(fromHash());
  if (/probe=1/.test(window.location.hash)) probe();
}

main().catch((e) => fail(e && e.message ? e.message : String(e)));
