// sphereguard's 3D viewer: the page's script, inlined into REPORT_DIR/viewer.html after
// three.js (r111, global THREE) and its OrbitControls. Data: SG_FIT (sphere model) and SG_SIM
// (replays), either may be null (see src/report/viewer.h for what they hold).
//
// The page publishes what it did in <body data-viewer-status="{...}">: the number of
// non-background pixels of its first frame, the objects drawn and every error or
// console.error, so that a headless browser test can check that it drew and did not fail.
(function () {
  'use strict';

  const status = { mode: '', drawn: 0, meshes: 0, spheres: 0, runs: 0, errors: [] };
  function publish() { document.body.setAttribute('data-viewer-status', JSON.stringify(status)); }
  window.addEventListener('error', function (e) { status.errors.push(String(e.message)); publish(); });
  const consoleError = console.error;
  console.error = function () {
    status.errors.push(Array.prototype.join.call(arguments, ' '));
    publish();
    consoleError.apply(console, arguments);
  };

  const BACKGROUND = 0xf4f5f7;
  const MESH_COLOR = 0xaab1bc;
  const GAP_COLOR = 0xd62ad6;      // worst uncovered point (magenta, as in the PNG figures)
  const PROBLEM_COLOR = 0xd62728;  // the sphere that sticks out farthest
  const PAIR_COLOR = 0xe6a000;     // closest pair in a replay

  // ---- page ----------------------------------------------------------------------------
  const css = document.createElement('style');
  css.textContent = [
    'html,body{margin:0;height:100%;font:14px/1.45 -apple-system,"Segoe UI",Roboto,Arial,sans-serif;color:#212529}',
    'body{display:flex;overflow:hidden}',
    '#side{width:320px;min-width:320px;height:100%;overflow:auto;padding:12px 14px;box-sizing:border-box;border-right:1px solid #dde1e7;background:#fff}',
    '#view{flex:1;position:relative;min-width:0}',
    '#hud{position:absolute;left:12px;bottom:10px;background:rgba(255,255,255,.88);padding:6px 10px;border-radius:4px;font-size:13px;pointer-events:none}',
    'h1{font-size:17px;margin:0 0 2px} .muted{color:#646a74;font-size:12.5px}',
    'h2{font-size:14px;margin:14px 0 4px;border-bottom:1px solid #dde1e7}',
    'label{display:block;cursor:pointer} .row{display:flex;gap:6px;align-items:center}',
    '.tabs button{margin-right:4px} button.on{background:#1f77b4;color:#fff;border-color:#1f77b4}',
    'button{font:inherit;padding:2px 8px;border:1px solid #b9c0ca;border-radius:3px;background:#f7f8fa;cursor:pointer}',
    '.links label{display:flex;justify-content:space-between;gap:6px;font-size:12.5px}',
    '.links span.v{color:#646a74;font-variant-numeric:tabular-nums;white-space:nowrap}',
    '.swatch{display:inline-block;width:10px;height:10px;border-radius:2px;margin-right:4px}',
    '#ramp{height:10px;border-radius:2px;background:linear-gradient(90deg,#2c7bb6,#abd9e9,#ffffbf,#fdae61,#d7191c)}',
    'input[type=range]{width:100%} select{width:100%;font:inherit}',
  ].join('\n');
  document.head.appendChild(css);

  function el(tag, attrs, children) {
    const node = document.createElement(tag);
    Object.keys(attrs || {}).forEach(function (k) {
      if (k === 'text') node.textContent = attrs[k];
      else if (k === 'on') Object.keys(attrs.on).forEach(function (ev) { node.addEventListener(ev, attrs.on[ev]); });
      else node.setAttribute(k, attrs[k]);
    });
    (children || []).forEach(function (c) { node.appendChild(c); });
    return node;
  }
  function mm(metres) { return metres === null || metres === undefined ? 'n/a' : (metres * 1000).toFixed(1) + ' mm'; }

  const side = el('div', { id: 'side' });
  const view = el('div', { id: 'view' });
  const hud = el('div', { id: 'hud' });
  document.body.appendChild(side);
  document.body.appendChild(view);
  view.appendChild(hud);

  // ---- three.js scene ------------------------------------------------------------------
  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.setClearColor(BACKGROUND, 1);
  view.appendChild(renderer.domElement);
  const scene = new THREE.Scene();
  const camera = new THREE.PerspectiveCamera(40, 1, 0.002, 200);
  camera.up.set(0, 0, 1);  // ROS: z up
  const controls = new THREE.OrbitControls(camera, renderer.domElement);
  controls.addEventListener('change', requestRender);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x777777, 0.85));
  const sun = new THREE.DirectionalLight(0xffffff, 0.55);
  sun.position.set(2, -3, 5);
  scene.add(sun);
  const grid = new THREE.GridHelper(2, 20, 0xc4c9d1, 0xdde1e7);
  grid.rotation.x = Math.PI / 2;  // the XY plane
  scene.add(grid);
  const axes = new THREE.AxesHelper(0.15);
  scene.add(axes);

  const unitSphere = new THREE.SphereBufferGeometry(1, 24, 16);
  const markerSphere = new THREE.SphereBufferGeometry(1, 12, 8);

  function meshGeometry(body) {
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.Float32BufferAttribute(body.v, 3));
    geometry.setIndex(body.f);
    geometry.computeVertexNormals();
    return geometry;
  }
  function applyPose(object, p, offset) {
    const k = offset || 0;
    object.position.set(p[k], p[k + 1], p[k + 2]);
    object.quaternion.set(p[k + 3], p[k + 4], p[k + 5], p[k + 6]);
  }
  function sphereMesh(x, y, z, r, color, opacity) {
    const material = new THREE.MeshPhongMaterial({ color: color, transparent: true, opacity: opacity, depthWrite: false });
    const mesh = new THREE.Mesh(unitSphere, material);
    mesh.position.set(x, y, z);
    mesh.scale.setScalar(Math.max(r, 1e-5));
    mesh.renderOrder = 1;
    return mesh;
  }
  function marker(x, y, z, color, size) {
    const mesh = new THREE.Mesh(markerSphere, new THREE.MeshBasicMaterial({ color: color, depthTest: false }));
    mesh.position.set(x, y, z);
    mesh.scale.setScalar(size);
    mesh.renderOrder = 3;
    return mesh;
  }
  function line(a, b, color) {
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.Float32BufferAttribute([a[0], a[1], a[2], b[0], b[1], b[2]], 3));
    const object = new THREE.Line(geometry, new THREE.LineBasicMaterial({ color: color, depthTest: false }));
    object.renderOrder = 3;
    return object;
  }
  // Protrusion colour ramp (0 → blue, max → red), as the legend shows it.
  const RAMP = [[0x2c, 0x7b, 0xb6], [0xab, 0xd9, 0xe9], [0xff, 0xff, 0xbf], [0xfd, 0xae, 0x61], [0xd7, 0x19, 0x1c]];
  function rampColor(t) {
    const x = Math.min(Math.max(t, 0), 1) * (RAMP.length - 1);
    const i = Math.min(Math.floor(x), RAMP.length - 2);
    const f = x - i;
    const c = RAMP[i].map(function (v, k) { return Math.round(v + (RAMP[i + 1][k] - v) * f); });
    return new THREE.Color(c[0] / 255, c[1] / 255, c[2] / 255);
  }

  let renderPending = false;
  function requestRender() {
    if (renderPending) return;
    renderPending = true;
    requestAnimationFrame(function () { renderPending = false; renderer.render(scene, camera); });
  }
  function resize() {
    const w = Math.max(view.clientWidth, 50), h = Math.max(view.clientHeight, 50);
    renderer.setSize(w, h);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
    requestRender();
  }
  window.addEventListener('resize', resize);

  function frame(root) {
    root.updateMatrixWorld(true);
    const box = new THREE.Box3().setFromObject(root);
    if (box.isEmpty()) return;
    const center = box.getCenter(new THREE.Vector3());
    const radius = Math.max(box.getSize(new THREE.Vector3()).length() / 2, 0.05);
    controls.target.copy(center);
    const direction = new THREE.Vector3(1.6, -1.15, 0.85).normalize();
    camera.position.copy(center).addScaledVector(direction, radius * 2.6);
    camera.near = radius / 200;
    camera.far = radius * 50;
    camera.updateProjectionMatrix();
    controls.update();
  }

  // ---- sphere model --------------------------------------------------------------------
  function FitView(data) {
    const root = new THREE.Group();
    const bodies = {};        // link → { group, mesh, sets: [Group per set], marks: [Group per set] }
    let maxProtrusion = 0;
    data.sets.forEach(function (set) {
      Object.keys(set.links).forEach(function (link) {
        set.links[link].s.forEach(function (s) { if (s[4] !== null) maxProtrusion = Math.max(maxProtrusion, s[4]); });
      });
    });
    data.bodies.forEach(function (body) {
      const group = new THREE.Group();
      applyPose(group, body.pose);
      const mesh = new THREE.Mesh(meshGeometry(body),
        new THREE.MeshPhongMaterial({ color: MESH_COLOR, side: THREE.DoubleSide, flatShading: true }));
      group.add(mesh);
      status.meshes += 1;
      bodies[body.link] = { group: group, mesh: mesh, color: body.color, sets: [], marks: [], visible: true };
      root.add(group);
    });
    data.sets.forEach(function (set, index) {
      Object.keys(set.links).forEach(function (link) {
        const body = bodies[link];
        if (!body) return;
        const spheres = new THREE.Group();
        const marks = new THREE.Group();
        const entry = set.links[link];
        entry.s.forEach(function (s) {
          const mesh = sphereMesh(s[0], s[1], s[2], s[3], body.color, 0.33);
          mesh.userData = { linkColor: new THREE.Color(body.color), protrusion: s[4] };
          spheres.add(mesh);
          status.spheres += 1;
        });
        const scale = Math.max(0.004, Math.min(0.012, entry.s.reduce(function (m, s) { return Math.max(m, s[3]); }, 0) * 0.12));
        if (entry.gap) marks.add(marker(entry.gap[0], entry.gap[1], entry.gap[2], GAP_COLOR, scale));
        if (entry.protrusion) {
          const p = entry.protrusion;
          marks.add(marker(p[0], p[1], p[2], PROBLEM_COLOR, scale * 0.8));
          marks.add(line([p[0], p[1], p[2]], [p[3], p[4], p[5]], PROBLEM_COLOR));
        }
        body.sets[index] = spheres;
        body.marks[index] = marks;
        body.group.add(spheres);
        body.group.add(marks);
      });
    });
    this.root = root;

    const state = { set: 0, colorBy: 'link', meshes: true, spheres: true, marks: true };
    function apply() {
      Object.keys(bodies).forEach(function (link) {
        const body = bodies[link];
        body.group.visible = body.visible;
        body.mesh.visible = state.meshes;
        body.sets.forEach(function (group, index) {
          if (!group) return;
          group.visible = state.spheres && index === state.set;
          group.children.forEach(function (mesh) {
            const p = mesh.userData.protrusion;
            mesh.material.color.copy(state.colorBy === 'protrusion'
              ? (p === null ? new THREE.Color(0x999999) : rampColor(maxProtrusion > 0 ? p / maxProtrusion : 0))
              : mesh.userData.linkColor);
          });
        });
        body.marks.forEach(function (group, index) { if (group) group.visible = state.marks && index === state.set; });
      });
      legend.style.display = state.colorBy === 'protrusion' ? 'block' : 'none';
      renderLinkList();
      requestRender();
    }

    // Side panel.
    this.panel = el('div');
    const panel = this.panel;
    panel.appendChild(el('p', { class: 'muted', text: 'Meshes at the ' + data.configuration + ' (decimated for display). Drag to turn, wheel to zoom, right-drag to pan.' }));
    panel.appendChild(el('h2', { text: 'Sphere set' }));
    data.sets.forEach(function (set, index) {
      const input = el('input', { type: 'radio', name: 'set', value: String(index) });
      if (index === 0) input.checked = true;
      input.addEventListener('change', function () { state.set = index; apply(); });
      panel.appendChild(el('label', {}, [input, el('span', { class: 'swatch', style: 'background:' + set.color }),
        document.createTextNode(set.name)]));
    });
    panel.appendChild(el('h2', { text: 'Colour' }));
    [['link', 'by link'], ['protrusion', 'by protrusion past the surface']].forEach(function (option) {
      const input = el('input', { type: 'radio', name: 'color', value: option[0] });
      if (option[0] === 'link') input.checked = true;
      input.addEventListener('change', function () { state.colorBy = option[0]; apply(); });
      panel.appendChild(el('label', {}, [input, document.createTextNode(' ' + option[1])]));
    });
    const legend = el('div', {}, [el('div', { id: 'ramp' }),
      el('div', { class: 'row muted', style: 'justify-content:space-between' },
        [el('span', { text: '0 mm' }), el('span', { text: mm(maxProtrusion) })])]);
    panel.appendChild(legend);
    panel.appendChild(el('h2', { text: 'Show' }));
    [['meshes', 'link meshes'], ['spheres', 'spheres'], ['marks', 'marks: worst uncovered point (magenta), farthest protrusion (red)']].forEach(function (option) {
      const input = el('input', { type: 'checkbox' });
      input.checked = true;
      input.addEventListener('change', function () { state[option[0]] = input.checked; apply(); });
      panel.appendChild(el('label', {}, [input, document.createTextNode(' ' + option[1])]));
    });
    panel.appendChild(el('h2', { text: 'Links' }));
    panel.appendChild(el('div', { class: 'row' }, [
      el('button', { text: 'all', on: { click: function () { Object.keys(bodies).forEach(function (l) { bodies[l].visible = true; }); apply(); } } }),
      el('button', { text: 'none', on: { click: function () { Object.keys(bodies).forEach(function (l) { bodies[l].visible = false; }); apply(); } } }),
      el('span', { class: 'muted', text: 'value: protrusion max of the set' })]));
    const list = el('div', { class: 'links' });
    panel.appendChild(list);
    function renderLinkList() {
      list.innerHTML = '';
      const set = data.sets[state.set];
      Object.keys(bodies).forEach(function (link) {
        const body = bodies[link];
        const input = el('input', { type: 'checkbox' });
        input.checked = body.visible;
        input.addEventListener('change', function () { body.visible = input.checked; apply(); });
        const entry = set.links[link];
        let value = 'no spheres';
        if (entry) {
          value = entry.s.length + ' · ' + mm(entry.metrics ? entry.metrics.protrusion_max : entry.protrusion ? entry.protrusion[6] : 0);
          if (entry.gap) value += ' · gap ' + mm(entry.gap[3]);
        }
        list.appendChild(el('label', {}, [el('span', {}, [input, el('span', { class: 'swatch', style: 'background:' + body.color }),
          document.createTextNode(link)]), el('span', { class: 'v', text: value })]));
      });
    }
    this.show = function () { apply(); hud.textContent = data.title; };
    this.hide = function () {};
  }

  // ---- simulation replay ---------------------------------------------------------------
  function SimView(data) {
    const root = new THREE.Group();
    const bodyGroups = data.bodies.map(function (body) {
      const group = new THREE.Group();
      group.add(new THREE.Mesh(meshGeometry(body),
        new THREE.MeshPhongMaterial({ color: MESH_COLOR, side: THREE.DoubleSide, flatShading: true })));
      root.add(group);
      return group;
    });
    data.body_spheres.forEach(function (s) { root.add(sphereMesh(s[0], s[1], s[2], s[3], 0x888888, 0.18)); });
    const runRoot = new THREE.Group();
    root.add(runRoot);
    this.root = root;
    status.runs = data.runs.length;

    let run = null, armSpheres = [[], []], pairLine = null, index = 0, playing = false, timer = null;
    const slider = el('input', { type: 'range', min: '0', max: '0', value: '0' });
    const readout = el('div', { class: 'muted' });
    const select = el('select');
    data.runs.forEach(function (r, i) {
      select.appendChild(el('option', { value: String(i), text: r.scenario + ' · ' + r.controller + ' (' + r.result + ')' }));
    });

    function load(runIndex) {
      run = data.runs[runIndex];
      while (runRoot.children.length) runRoot.remove(runRoot.children[0]);
      armSpheres = run.arms.map(function (arm) {
        const color = new THREE.Color(arm.color);
        runRoot.add(marker(arm.target[0], arm.target[1], arm.target[2], color.getHex(), 0.012));
        return arm.radii.map(function (r) {
          const mesh = sphereMesh(0, 0, 0, r, color.getHex(), 0.28);
          mesh.userData.base = color;
          runRoot.add(mesh);
          return mesh;
        });
      });
      pairLine = line([0, 0, 0], [0, 0, 0], PAIR_COLOR);
      runRoot.add(pairLine);
      slider.max = String(run.frames.length - 1);
      const closest = run.frames.findIndex(function (f) { return f.closest; });
      show(closest >= 0 ? closest : 0);
    }
    function show(k) {
      index = Math.max(0, Math.min(k, run.frames.length - 1));
      slider.value = String(index);
      const f = run.frames[index];
      [0, 1].forEach(function (arm) {
        armSpheres[arm].forEach(function (mesh, i) {
          mesh.position.set(f.c[arm][3 * i], f.c[arm][3 * i + 1], f.c[arm][3 * i + 2]);
          const active = f.pair[arm] === i;
          mesh.material.color.copy(active ? new THREE.Color(PAIR_COLOR) : mesh.userData.base);
          mesh.material.opacity = active ? 0.6 : 0.28;
        });
      });
      if (f.poses) bodyGroups.forEach(function (group, b) { applyPose(group, f.poses, 7 * b); });
      const a = f.pair[0], b = f.pair[1];
      pairLine.visible = a >= 0 && b >= 0;
      if (pairLine.visible) {
        const p = pairLine.geometry.attributes.position;
        p.setXYZ(0, f.c[0][3 * a], f.c[0][3 * a + 1], f.c[0][3 * a + 2]);
        p.setXYZ(1, f.c[1][3 * b], f.c[1][3 * b + 1], f.c[1][3 * b + 2]);
        p.needsUpdate = true;
        pairLine.geometry.computeBoundingSphere();
      }
      const text = 't = ' + f.t.toFixed(2) + ' s · beta ' + (f.beta === null ? 'n/a' : f.beta.toFixed(2)) +
        ' · sphere gap ' + mm(f.gap) + ' · mesh distance ' + mm(f.distance) + ' · ' + f.status + (f.closest ? ' · closest approach' : '');
      readout.textContent = text;
      hud.textContent = run.scenario + ' · ' + run.controller + ' · ' + text;
      requestRender();
    }
    function step() {
      if (!playing) return;
      if (index >= run.frames.length - 1) { toggle(); return; }
      const dt = run.frames[index + 1].t - run.frames[index].t;
      show(index + 1);
      timer = setTimeout(step, Math.max(dt, 0.01) * 1000);
    }
    const play = el('button', { text: 'play' });
    function toggle() {
      playing = !playing;
      play.textContent = playing ? 'pause' : 'play';
      clearTimeout(timer);
      if (playing) {
        if (index >= run.frames.length - 1) show(0);
        step();
      }
    }
    play.addEventListener('click', toggle);
    slider.addEventListener('input', function () { show(Number(slider.value)); });
    select.addEventListener('change', function () { load(Number(select.value)); });

    this.panel = el('div', {}, [
      el('p', { class: 'muted', text: 'Both arms replayed from the simulation trace. The pair of spheres with the smallest sensitivity index beta is highlighted and joined; small balls mark the targets.' }),
      el('h2', { text: 'Run' }), select,
      el('h2', { text: 'Time' }), slider, el('div', { class: 'row' }, [play]), readout,
      el('h2', { text: 'Arms' }),
      el('div', {}, data.runs.length ? data.runs[0].arms.map(function (arm) {
        return el('div', {}, [el('span', { class: 'swatch', style: 'background:' + arm.color }), document.createTextNode(arm.name)]);
      }) : [])]);
    this.show = function (runIndex) {
      if (data.runs.length === 0) { hud.textContent = 'no runs'; return; }
      const i = Math.max(0, Math.min(runIndex || 0, data.runs.length - 1));
      select.value = String(i);
      load(i);
    };
    this.hide = function () { if (playing) toggle(); };
  }

  // ---- modes ---------------------------------------------------------------------------
  const views = {};
  if (SG_FIT) views.fit = new FitView(SG_FIT);
  if (SG_SIM) views.sim = new SimView(SG_SIM);
  const names = { fit: 'Sphere model', sim: 'Simulation' };
  const tabs = el('div', { class: 'tabs' });
  const panelHost = el('div');
  side.appendChild(el('h1', { text: SG_TITLE }));
  side.appendChild(el('p', { class: 'muted' }, [el('a', { href: 'index.html', text: '← report' })]));
  side.appendChild(tabs);
  side.appendChild(panelHost);
  let current = null;
  function setMode(mode, runIndex) {
    if (current) { current.hide(); scene.remove(current.root); }
    current = views[mode];
    status.mode = mode;
    Array.prototype.forEach.call(tabs.children, function (b) { b.className = b.dataset.mode === mode ? 'on' : ''; });
    panelHost.innerHTML = '';
    panelHost.appendChild(current.panel);
    scene.add(current.root);
    current.show(runIndex);
    frame(current.root);
    requestRender();
  }
  Object.keys(views).forEach(function (mode) {
    const button = el('button', { text: names[mode], on: { click: function () { setMode(mode); } } });
    button.dataset.mode = mode;
    tabs.appendChild(button);
  });

  // #sim or #sim=N opens the replay (of run N); #fit, or nothing, the sphere model.
  const hash = window.location.hash.replace('#', '').split('=');
  const start = views[hash[0]] ? hash[0] : (views.fit ? 'fit' : 'sim');
  resize();
  if (views[start]) setMode(start, hash.length > 1 ? Number(hash[1]) : 0);

  // The first frame, drawn now without the grid and axes, counted for the status: what the
  // data put on screen, not the helpers.
  grid.visible = false;
  axes.visible = false;
  renderer.render(scene, camera);
  const gl = renderer.getContext();
  const w = gl.drawingBufferWidth, h = gl.drawingBufferHeight;
  const pixels = new Uint8Array(w * h * 4);
  gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
  const bg = new THREE.Color(BACKGROUND);
  const br = Math.round(bg.r * 255), bgg = Math.round(bg.g * 255), bb = Math.round(bg.b * 255);
  let drawn = 0;
  for (let i = 0; i < pixels.length; i += 4)
    if (Math.abs(pixels[i] - br) + Math.abs(pixels[i + 1] - bgg) + Math.abs(pixels[i + 2] - bb) > 24) drawn += 1;
  status.drawn = drawn;
  status.pixels = w * h;
  grid.visible = true;
  axes.visible = true;
  renderer.render(scene, camera);
  publish();
})();
