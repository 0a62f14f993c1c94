// truckdyn view: the run of the embedded data, drawn with three.js (docs/view.md).
// World axes are the results' own, ISO 8855: x forward, y left, z up.
(function () {
  "use strict";
  const errors = [];
  window.addEventListener("error", (e) => errors.push(String(e.message)));
  const D = JSON.parse(document.getElementById("truckdyn-data").textContent);
  const G = D.geometry;
  const THREE = window.THREE;
  THREE.Object3D.DEFAULT_UP.set(0, 0, 1);

  function f32(b64) {
    const s = atob(b64);
    const u = new Uint8Array(s.length);
    for (let i = 0; i < s.length; i++) u[i] = s.charCodeAt(i);
    return new Float32Array(u.buffer);
  }
  const T = f32(D.time), NF = D.frames, NB = G.bodies.length, NW = G.wheels.length;
  const POSES = f32(D.poses), FZ = f32(D.fz), SWA = f32(D.steering);
  const BEAMS = G.beams.map((b, i) => Object.assign({}, b, { data: f32(D.beams[i]) }));
  const bodyIndex = {};
  G.bodies.forEach((b, i) => { bodyIndex[b.name] = i; });

  // -- scene ------------------------------------------------------------------------------
  const canvas = document.getElementById("scene");
  const renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0xcfe0ee);
  const camera = new THREE.PerspectiveCamera(40, 1, 0.1, 5000);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x667755, 1.6));
  const sun = new THREE.DirectionalLight(0xffffff, 1.8);
  sun.position.set(-30, 40, 80);
  scene.add(sun);
  const mat = (color, opacity) => new THREE.MeshLambertMaterial(
    opacity ? { color, transparent: true, opacity } : { color });
  const COLOURS = { cab: 0x2f5d9a, frame: 0x333333, payload: 0xd98b2b, equipment: 0x8a8f96,
    axle: 0x444444, fifth_wheel: 0x222222, turntable: 0x222222, drawbar: 0x222222 };

  // the road: ground, lane lines, the heights where it is not flat, the course
  let xmin = Infinity, xmax = -Infinity;
  for (let f = 0; f < NF; f++) {
    const x = POSES[(f * NB) * 7];
    xmin = Math.min(xmin, x); xmax = Math.max(xmax, x);
  }
  const x0 = xmin - 60, x1 = xmax + 40;
  const ground = new THREE.Mesh(new THREE.PlaneGeometry(x1 - x0, 200), mat(0x9aa48c));
  ground.position.set(0.5 * (x0 + x1), 0, -0.06);
  scene.add(ground);
  const road = new THREE.Mesh(new THREE.PlaneGeometry(x1 - x0, 12), mat(0x77787a));
  road.position.set(0.5 * (x0 + x1), 0, -0.02);
  scene.add(road);
  function polyline(points, color, z) {
    const g = new THREE.BufferGeometry().setFromPoints(points.map((p) => new THREE.Vector3(p[0], p[1], z)));
    const line = new THREE.Line(g, new THREE.LineBasicMaterial({ color }));
    scene.add(line);
    return line;
  }
  for (let x = Math.ceil(x0 / 10) * 10; x < x1; x += 10) {  // lane marks every 10 m
    polyline([[x, 1.75], [x + 4, 1.75]], 0xffffff, 0.003);
    polyline([[x, -1.75], [x + 4, -1.75]], 0xffffff, 0.003);
  }
  if (G.road) {
    const r = G.road, ny = r.y.length, pos = [], idx = [];
    for (let i = 0; i < r.nx; i++) {
      for (let j = 0; j < ny; j++) pos.push(r.x0 + i * r.dx, r.y[j], r.z[i * ny + j] + 0.004);
    }
    for (let i = 0; i + 1 < r.nx; i++) {
      for (let j = 0; j + 1 < ny; j++) {
        const a = i * ny + j, b = a + ny;
        idx.push(a, b, a + 1, a + 1, b, b + 1);
      }
    }
    const g = new THREE.BufferGeometry();
    g.setAttribute("position", new THREE.Float32BufferAttribute(pos, 3));
    g.setIndex(idx);
    g.computeVertexNormals();
    scene.add(new THREE.Mesh(g, new THREE.MeshLambertMaterial({ color: 0x8c7f6a, side: THREE.DoubleSide })));
  }
  const course = G.course || { path: [], cones: [] };
  if (course.path.length) polyline(course.path, 0xffee55, 0.01);
  const coneGeometry = new THREE.ConeGeometry(0.15, 0.5, 12).rotateX(Math.PI / 2);
  const coneMaterial = mat(0xff6a00);
  for (const c of course.cones) {
    const cone = new THREE.Mesh(coneGeometry, coneMaterial);
    cone.position.set(c[0], c[1], 0.25);
    scene.add(cone);
  }

  // the bodies: one group per body of the tree, posed in world axes each frame
  const groups = G.bodies.map((b) => {
    const g = new THREE.Group();
    g.name = b.name;
    g.userData.kind = b.kind;
    scene.add(g);
    return g;
  });
  function onBody(name, mesh, centre) {
    mesh.position.set(centre[0], centre[1], centre[2]);
    groups[bodyIndex[name]].add(mesh);
    return mesh;
  }
  const beamSlices = [];  // boxes on a beam frame's body: cut at its stations, deformed
  const beamOf = {};
  BEAMS.forEach((b, i) => { beamOf[b.body] = i; });
  for (const s of G.shapes) {
    const colour = COLOURS[s.role] || 0x999999;
    if (s.shape === "box") {
      const translucent = s.role === "payload" ? 0.85 : 0;
      if (s.body in beamOf && s.role !== "cab") {
        const b = BEAMS[beamOf[s.body]], lo = s.centre[0] - s.size[0] / 2, hi = s.centre[0] + s.size[0] / 2;
        for (let k = 0; k + 1 < b.stations.length; k++) {
          const a = Math.max(lo, b.c - b.stations[k + 1]), z = Math.min(hi, b.c - b.stations[k]);
          if (z <= a) continue;
          const m = new THREE.Mesh(new THREE.BoxGeometry(z - a, s.size[1], s.size[2]), mat(colour, translucent));
          onBody(s.body, m, [0.5 * (a + z), s.centre[1], s.centre[2]]);
          beamSlices.push({ mesh: m, beam: beamOf[s.body], k, rest: m.position.clone() });
        }
      } else {
        onBody(s.body, new THREE.Mesh(new THREE.BoxGeometry(s.size[0], s.size[1], s.size[2]), mat(colour, translucent)), s.centre);
      }
    } else if (s.shape === "axle") {
      onBody(s.body, new THREE.Mesh(new THREE.CylinderGeometry(0.07, 0.07, s.length, 12), mat(colour)), s.centre);
    } else if (s.shape === "disc") {
      const g = new THREE.CylinderGeometry(s.radius, s.radius, s.thickness, 24).rotateX(Math.PI / 2);
      onBody(s.body, new THREE.Mesh(g, mat(colour)), s.centre);
    }
  }
  // a beam frame's rails: one box per span between stations, moved with the deformation
  const rails = BEAMS.map((b) => {
    const out = [];
    for (const side of [1, -1]) {
      for (let k = 0; k + 1 < b.stations.length; k++) {
        const m = new THREE.Mesh(new THREE.BoxGeometry(1, b.rail_section[1], b.rail_section[0]), mat(COLOURS.frame));
        groups[bodyIndex[b.body]].add(m);
        out.push({ mesh: m, side, k });
      }
    }
    return out;
  });
  // wheels: tyres of their size on the wheel body, turned by the steering, red when lifted
  const wheels = G.wheels.map((w) => {
    const steer = new THREE.Group();
    const tyre = new THREE.MeshLambertMaterial({ color: 0x1b1b1b });
    for (const dy of w.offsets) {
      const t = new THREE.Mesh(new THREE.CylinderGeometry(w.radius, w.radius, w.width, 28), tyre);
      t.position.y = dy;
      steer.add(t);
      const mark = new THREE.Mesh(new THREE.BoxGeometry(0.08, w.width * 1.02, 0.12), mat(0xdddddd));
      mark.position.set(0, dy, w.radius - 0.06);  // shows the wheel turning
      steer.add(mark);
    }
    const lift = new THREE.Mesh(new THREE.SphereGeometry(0.12, 12, 8), mat(0xff0000));
    lift.position.z = w.radius + 0.35;
    lift.visible = false;
    steer.add(lift);
    groups[bodyIndex[w.body]].add(steer);
    return { spec: w, steer, tyre, lift, body: bodyIndex[w.body] };
  });

  // -- poses -------------------------------------------------------------------------------
  const P = G.bodies.map(() => ({ p: new THREE.Vector3(), q: new THREE.Quaternion() }));
  const W = G.bodies.map(() => ({ p: new THREE.Vector3(), q: new THREE.Quaternion() }));
  const REF = G.bodies.map(() => ({ p: new THREE.Vector3(), q: new THREE.Quaternion(), e: new THREE.Euler(0, 0, 0, "ZYX") }));
  function read(f, b, out) {
    const o = (f * NB + b) * 7;
    out.p.set(POSES[o], POSES[o + 1], POSES[o + 2]);
    out.q.set(POSES[o + 4], POSES[o + 5], POSES[o + 6], POSES[o + 3]);
  }
  const tmpA = { p: new THREE.Vector3(), q: new THREE.Quaternion() };
  const tmpB = { p: new THREE.Vector3(), q: new THREE.Quaternion() };
  function relative(parent, child, out) {  // child in the parent's axes
    const inv = parent.q.clone().invert();
    out.p.copy(child.p).sub(parent.p).applyQuaternion(inv);
    out.q.copy(inv).multiply(child.q);
  }
  for (let b = 0; b < NB; b++) {  // the reference: the first sample (the static equilibrium)
    read(0, b, tmpA);
    const parent = G.bodies[b].parent;
    if (parent < 0) {
      REF[b].p.copy(tmpA.p); REF[b].q.copy(tmpA.q);
    } else {
      read(0, parent, tmpB);
      relative(tmpB, tmpA, REF[b]);
    }
    REF[b].e.setFromQuaternion(REF[b].q, "ZYX");
  }
  const state = { t: T[0], playing: false, speed: 1, k: 1, camera: "chase", frame: 0, alpha: 0 };
  function frameAt(t) {
    let lo = 0, hi = NF - 1;
    if (t <= T[0]) return [0, 0];
    if (t >= T[hi]) return [hi, 0];
    while (hi - lo > 1) { const m = (lo + hi) >> 1; if (T[m] <= t) lo = m; else hi = m; }
    return [lo, (t - T[lo]) / (T[hi] - T[lo])];
  }
  const e = new THREE.Euler(0, 0, 0, "ZYX"), dq = new THREE.Quaternion();
  function pose() {
    const [f, a] = frameAt(state.t);
    state.frame = f; state.alpha = a;
    const g = Math.min(f + 1, NF - 1);
    for (let b = 0; b < NB; b++) {
      read(f, b, tmpA); read(g, b, tmpB);
      if (tmpA.q.dot(tmpB.q) < 0) tmpB.q.set(-tmpB.q.x, -tmpB.q.y, -tmpB.q.z, -tmpB.q.w);
      P[b].p.lerpVectors(tmpA.p, tmpB.p, a);
      P[b].q.copy(tmpA.q).slerp(tmpB.q, a);
    }
    const k = state.k;
    for (let b = 0; b < NB; b++) {  // parents come first in the tree
      const parent = G.bodies[b].parent, kind = G.bodies[b].kind;
      if (k === 1) { W[b].p.copy(P[b].p); W[b].q.copy(P[b].q); continue; }
      if (parent < 0) {  // roll and pitch from the start exaggerated; path and heading kept
        e.setFromQuaternion(P[b].q, "ZYX");
        e.x = REF[b].e.x + k * (e.x - REF[b].e.x);
        e.y = REF[b].e.y + k * (e.y - REF[b].e.y);
        W[b].q.setFromEuler(e); W[b].p.copy(P[b].p);
        continue;
      }
      relative(P[parent], P[b], tmpA);
      if (kind !== "wheel" && kind !== "crank") {  // a spin is never exaggerated
        dq.copy(tmpA.q).multiply(REF[b].q.clone().invert());
        e.setFromQuaternion(dq, "ZYX");
        e.x *= k; e.y *= k;
        tmpA.q.setFromEuler(e).multiply(REF[b].q);
        tmpA.p.sub(REF[b].p).multiplyScalar(k).add(REF[b].p);
      }
      W[b].p.copy(tmpA.p).applyQuaternion(W[parent].q).add(W[parent].p);
      W[b].q.copy(W[parent].q).multiply(tmpA.q);
    }
    for (let b = 0; b < NB; b++) { groups[b].position.copy(W[b].p); groups[b].quaternion.copy(W[b].q); }
    deform(f, a, k);
    const swa = SWA[f] + a * (SWA[Math.min(f + 1, NF - 1)] - SWA[f]);
    const lifted = [];
    wheels.forEach((w, i) => {
      const parent = G.bodies[w.body].parent;
      relative(P[parent], P[w.body], tmpA);  // the spin about the wheel's y axis
      const spin = 2 * Math.atan2(tmpA.q.y, tmpA.q.w);
      const delta = Math.max(-w.spec.steer_max, Math.min(w.spec.steer_max, swa * w.spec.steer_gain));
      const ry = new THREE.Quaternion().setFromAxisAngle(new THREE.Vector3(0, 1, 0), spin);
      const rz = new THREE.Quaternion().setFromAxisAngle(new THREE.Vector3(0, 0, 1), delta);
      w.steer.quaternion.copy(ry.clone().invert()).multiply(rz).multiply(ry);
      const up = FZ[f * NW + i] <= 0;
      w.tyre.color.setHex(up ? 0xd01010 : 0x1b1b1b);
      w.lift.visible = up;
      if (up) lifted.push(w.spec.body);
    });
    state.lifted = lifted;
  }
  const BEAM_WORK = new THREE.Vector3();
  function station(b, f, a, k, i, k3) {  // deformation at station i (w, v, twist), exaggerated
    const n = b.stations.length, g = Math.min(f + 1, NF - 1);
    const o = (f * n + i) * 3 + k3, p = (g * n + i) * 3 + k3;
    return k * (b.data[o] + a * (b.data[p] - b.data[o]));
  }
  function deform(f, a, k) {
    BEAMS.forEach((b, bi) => {
      const ends = [];
      for (let i = 0; i < b.stations.length; i++) {
        ends.push([b.c - b.stations[i], station(b, f, a, k, i, 0), station(b, f, a, k, i, 1), station(b, f, a, k, i, 2)]);
      }
      for (const r of rails[bi]) {
        const [xa, wa, va, pa] = ends[r.k], [xb, wb, vb, pb] = ends[r.k + 1];
        const y = r.side * b.rail_y;
        const A = new THREE.Vector3(xa, va + y * Math.cos(pa), b.z_na + wa + y * Math.sin(pa));
        const B = new THREE.Vector3(xb, vb + y * Math.cos(pb), b.z_na + wb + y * Math.sin(pb));
        BEAM_WORK.subVectors(A, B);
        r.mesh.scale.x = BEAM_WORK.length();
        r.mesh.position.addVectors(A, B).multiplyScalar(0.5);
        r.mesh.quaternion.setFromUnitVectors(new THREE.Vector3(1, 0, 0), BEAM_WORK.normalize())
          .multiply(new THREE.Quaternion().setFromAxisAngle(new THREE.Vector3(1, 0, 0), 0.5 * (pa + pb)));
      }
      for (const s of beamSlices) {
        if (s.beam !== bi) continue;
        const [, wa, va, pa] = ends[s.k], [, wb, vb, pb] = ends[s.k + 1];
        const phi = 0.5 * (pa + pb), dz = s.rest.z - b.z_na, dy = s.rest.y;
        s.mesh.position.set(s.rest.x, 0.5 * (va + vb) + dy * Math.cos(phi) - dz * Math.sin(phi),
          b.z_na + 0.5 * (wa + wb) + dy * Math.sin(phi) + dz * Math.cos(phi));
        s.mesh.rotation.set(phi, 0, 0);
      }
    });
  }

  // -- cameras -----------------------------------------------------------------------------
  let zoom = 1;
  const chase = { heading: null };
  function aim() {
    const lead = W[0];
    const chassis = G.bodies.map((b, i) => (b.kind === "chassis" ? i : -1)).filter((i) => i >= 0);
    const target = new THREE.Vector3();
    for (const i of chassis) target.add(W[i].p);
    target.divideScalar(chassis.length);
    const ez = new THREE.Euler().setFromQuaternion(lead.q, "ZYX").z;
    const fwd = new THREE.Vector3(Math.cos(ez), Math.sin(ez), 0), left = new THREE.Vector3(-fwd.y, fwd.x, 0);
    const d = zoom;
    camera.up.set(0, 0, 1);
    if (state.camera === "rear") {
      const rearmost = W[chassis[chassis.length - 1]].p;
      camera.position.copy(rearmost).addScaledVector(fwd, -22 * d).setZ(2.2 * d + 0.5);
      camera.lookAt(target.x, target.y, 1.6);
    } else if (state.camera === "side") {
      camera.position.copy(target).addScaledVector(left, 28 * d).setZ(2.5 * d);
      camera.lookAt(target.x, target.y, 1.4);
    } else if (state.camera === "top") {
      camera.position.copy(target).setZ(45 * d);
      camera.up.copy(fwd);
      camera.lookAt(target.x, target.y, 0);
    } else {
      chase.heading = chase.heading === null ? ez : chase.heading + 0.15 * (ez - chase.heading);
      const h = new THREE.Vector3(Math.cos(chase.heading), Math.sin(chase.heading), 0);
      camera.position.copy(lead.p).addScaledVector(h, -28 * d).addScaledVector(new THREE.Vector3(-h.y, h.x, 0), 6 * d).setZ(8 * d);
      camera.lookAt(target.x, target.y, 1.5);
    }
  }

  // -- plot strip --------------------------------------------------------------------------
  const plotCanvas = document.getElementById("plot");
  const PT = f32(D.plot.time), PV = D.plot.values.map(f32);
  function drawPlot() {
    const c = plotCanvas, w = c.clientWidth, h = c.clientHeight, r = window.devicePixelRatio || 1;
    if (c.width !== Math.round(w * r) || c.height !== Math.round(h * r)) { c.width = Math.round(w * r); c.height = Math.round(h * r); }
    const g = c.getContext("2d");
    g.setTransform(r, 0, 0, r, 0, 0);
    g.clearRect(0, 0, w, h);
    const n = PV.length, lane = h / Math.max(1, n), left = 230, right = 10;
    const tx = (t) => left + (w - left - right) * (t - PT[0]) / Math.max(1e-9, PT[PT.length - 1] - PT[0]);
    const colours = ["#1f5fa8", "#c0392b", "#2e8b57", "#8e44ad", "#d35400"];
    PV.forEach((v, i) => {
      let lo = Infinity, hi = -Infinity;
      for (const x of v) { lo = Math.min(lo, x); hi = Math.max(hi, x); }
      if (hi - lo < 1e-12) { hi += 1; lo -= 1; }
      const top = i * lane + 4, bottom = (i + 1) * lane - 4;
      const ty = (x) => bottom - (bottom - top) * (x - lo) / (hi - lo);
      g.strokeStyle = "#ddd"; g.beginPath(); g.moveTo(left, bottom + 2); g.lineTo(w - right, bottom + 2); g.stroke();
      g.fillStyle = "#222"; g.font = "12px system-ui, sans-serif";
      g.fillText(`${D.plot.names[i]} [${D.plot.units[i]}]`, 6, top + 12);
      g.fillStyle = colours[i % colours.length];
      g.fillText(`${v[frameAtPlot(state.t)].toPrecision(4)}  (${lo.toPrecision(3)} … ${hi.toPrecision(3)})`, 6, top + 26);
      g.strokeStyle = colours[i % colours.length]; g.lineWidth = 1.3; g.beginPath();
      const step = Math.max(1, Math.floor(v.length / (2 * (w - left))));
      for (let j = 0; j < v.length; j += step) { const X = tx(PT[j]), Y = ty(v[j]); if (j === 0) g.moveTo(X, Y); else g.lineTo(X, Y); }
      g.stroke();
    });
    g.strokeStyle = "#000"; g.lineWidth = 1; g.beginPath(); g.moveTo(tx(state.t), 0); g.lineTo(tx(state.t), h); g.stroke();
    plotCanvas.onclick = (ev) => {
      const rect = c.getBoundingClientRect();
      seek(PT[0] + (ev.clientX - rect.left - left) / (w - left - right) * (PT[PT.length - 1] - PT[0]));
    };
  }
  function frameAtPlot(t) {
    let lo = 0, hi = PT.length - 1;
    if (t <= PT[0]) return 0;
    if (t >= PT[hi]) return hi;
    while (hi - lo > 1) { const m = (lo + hi) >> 1; if (PT[m] <= t) lo = m; else hi = m; }
    return lo;
  }

  // -- controls and the loop ---------------------------------------------------------------
  const scrub = document.getElementById("scrub"), playButton = document.getElementById("play");
  const clock = document.getElementById("clock");
  document.getElementById("note").textContent = D.status || "";
  function resize() {
    const w = canvas.clientWidth, h = canvas.clientHeight;
    if (canvas.width !== Math.round(w * renderer.getPixelRatio()) || canvas.height !== Math.round(h * renderer.getPixelRatio())) {
      renderer.setSize(w, h, false);
      camera.aspect = w / Math.max(1, h);
      camera.updateProjectionMatrix();
    }
  }
  function draw() {
    resize();
    pose();
    aim();
    renderer.render(scene, camera);
    drawPlot();
    const span = T[NF - 1] - T[0];
    scrub.value = String(Math.round(1000 * (state.t - T[0]) / Math.max(1e-9, span)));
    clock.textContent = `t = ${state.t.toFixed(2)} s of ${T[NF - 1].toFixed(2)} s` +
      (state.k !== 1 ? `, motion ×${state.k}` : "") + (state.lifted.length ? `, lifted: ${state.lifted.join(", ")}` : "");
  }
  function seek(t) {
    state.t = Math.max(T[0], Math.min(T[NF - 1], t));
    draw();
    return state.t;
  }
  let last = null;
  function tick(now) {
    if (!state.playing) { last = null; return; }
    if (last !== null) state.t += state.speed * (now - last) / 1000;
    last = now;
    if (state.t >= T[NF - 1]) { state.t = T[NF - 1]; state.playing = false; playButton.textContent = "play"; }
    draw();
    if (state.playing) requestAnimationFrame(tick);
  }
  function play() {
    if (state.t >= T[NF - 1]) state.t = T[0];
    state.playing = true; playButton.textContent = "pause"; requestAnimationFrame(tick);
  }
  function pause() { state.playing = false; playButton.textContent = "play"; }
  function setCamera(name) {
    if (!["chase", "rear", "side", "top"].includes(name)) throw new Error(`no camera ${name}`);
    state.camera = name; chase.heading = null;
    document.querySelectorAll("[data-camera]").forEach((b) => b.classList.toggle("active", b.dataset.camera === name));
    draw();
  }
  function setExaggeration(k) {
    state.k = Math.max(1, Number(k) || 1);
    document.getElementById("exaggeration").value = String(state.k);
    draw();
  }
  playButton.onclick = () => (state.playing ? pause() : play());
  scrub.oninput = () => { pause(); seek(T[0] + (T[NF - 1] - T[0]) * Number(scrub.value) / 1000); };
  document.getElementById("speed").onchange = (ev) => { state.speed = Number(ev.target.value); };
  document.getElementById("exaggeration").onchange = (ev) => setExaggeration(ev.target.value);
  document.querySelectorAll("[data-camera]").forEach((b) => { b.onclick = () => setCamera(b.dataset.camera); });
  canvas.addEventListener("wheel", (ev) => { ev.preventDefault(); zoom *= ev.deltaY > 0 ? 1.1 : 1 / 1.1; draw(); }, { passive: false });
  window.addEventListener("keydown", (ev) => { if (ev.key === " ") { ev.preventDefault(); state.playing ? pause() : play(); } });
  window.addEventListener("resize", draw);
  setCamera("chase");

  // the hook for scripts and tests: window.truckdynScene
  window.truckdynScene = {
    bodies: groups.length,
    bodyNames: G.bodies.map((b) => b.name),
    frames: NF,
    start: T[0],
    end: T[NF - 1],
    errors,
    seek,
    play,
    pause,
    setCamera,
    setExaggeration,
    setSpeed: (s) => { state.speed = Number(s); },
    worldPosition: (name) => groups[bodyIndex[name]].position.toArray(),
    state: () => ({ t: state.t, playing: state.playing, camera: state.camera, exaggeration: state.k, lifted: state.lifted.slice() }),
    ready: true,
  };
})();
