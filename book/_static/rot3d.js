/* rot3d.js: interactive 3D rotation figures of the book, drawn as plain SVG with an orthographic
   projection of our own, so that they work offline in the static HTML with no kernel and no library.

   A chapter embeds one with a Markdown cell holding exactly
       <div class="rot3d" data-figure="euler"></div>    Euler-angle sliders, R = Rz(γ) Ry(β) Rx(α), gimbal lock
       <div class="rot3d" data-figure="slerp"></div>    axis–angle / quaternion interpolation with a t slider
       <div class="rot3d" data-figure="frames"></div>   a frame s and a frame b rotated by R_sb
   Conventions are the book's: right-handed frames, matrices act on column vectors (p_s = R_sb p_b),
   quaternions scalar first, q = (q_w, q_x, q_y, q_z), matrix indices from 0.
   Drag the drawing sideways or up and down to turn the view; the sliders change the rotation.
   tests/test_book_html.py moves every slider of every figure in the build and checks that the
   drawing changes and that nothing is logged to the console. */
(function () {
  "use strict";

  const DEG = Math.PI / 180;
  const SVGNS = "http://www.w3.org/2000/svg";
  const COLORS = { x: "#c62828", y: "#2e7d32", z: "#1565c0", s: "#757575",
                   ga: "#00897b", gb: "#ef6c00", gg: "#6a1b9a", path: "#ad1457" };
  let uid = 0;

  // ---------------------------------------------------------------------------------------------
  // Linear algebra: 3x3 matrices as arrays of rows, vectors as arrays.
  const mul = (A, B) => A.map((row) => [0, 1, 2].map((j) => row[0] * B[0][j] + row[1] * B[1][j] + row[2] * B[2][j]));
  const apply = (A, v) => A.map((row) => row[0] * v[0] + row[1] * v[1] + row[2] * v[2]);
  const col = (A, j) => [A[0][j], A[1][j], A[2][j]];
  const dot = (a, b) => a.reduce((s, ai, i) => s + ai * b[i], 0);
  const scale = (a, k) => a.map((x) => x * k);
  const add = (a, b) => a.map((x, i) => x + b[i]);
  const norm = (a) => Math.sqrt(dot(a, a));
  const unit = (a) => scale(a, 1 / norm(a));
  const Rx = (a) => { const c = Math.cos(a), s = Math.sin(a); return [[1, 0, 0], [0, c, -s], [0, s, c]]; };
  const Ry = (a) => { const c = Math.cos(a), s = Math.sin(a); return [[c, 0, s], [0, 1, 0], [-s, 0, c]]; };
  const Rz = (a) => { const c = Math.cos(a), s = Math.sin(a); return [[c, -s, 0], [s, c, 0], [0, 0, 1]]; };
  const I3 = [[1, 0, 0], [0, 1, 0], [0, 0, 1]];

  // Rodrigues: rotation by angle th about the unit axis v.
  function axisAngle(v, th) {
    const [x, y, z] = v, c = Math.cos(th), s = Math.sin(th), C = 1 - c;
    return [[c + x * x * C, x * y * C - z * s, x * z * C + y * s],
            [y * x * C + z * s, c + y * y * C, y * z * C - x * s],
            [z * x * C - y * s, z * y * C + x * s, c + z * z * C]];
  }
  // Quaternions (w, x, y, z).
  function quatToMat(q) {
    const [w, x, y, z] = q;
    return [[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]];
  }
  function quatMul(a, b) {
    const [aw, ax, ay, az] = a, [bw, bx, by, bz] = b;
    return [aw * bw - ax * bx - ay * by - az * bz, aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx, aw * bz + ax * by - ay * bx + az * bw];
  }
  const quatAxisAngle = (v, th) => [Math.cos(th / 2), ...scale(v, Math.sin(th / 2))];
  // Spherical linear interpolation along the shorter great arc of S^3 (q1 is flipped to q0's side).
  function slerp(q0, q1, t) {
    let d = dot(q0, q1);
    if (d < 0) { q1 = scale(q1, -1); d = -d; }
    const om = Math.acos(Math.min(1, d));
    if (om < 1e-9) return q0.slice();
    const a = Math.sin((1 - t) * om) / Math.sin(om), b = Math.sin(t * om) / Math.sin(om);
    return add(scale(q0, a), scale(q1, b));
  }

  // ---------------------------------------------------------------------------------------------
  // Formatting
  const fmt = (x, digits = 3) => { const s = x.toFixed(digits); return /^-0\.?0*$/.test(s) ? s.slice(1) : s; };
  const fmtVec = (v, digits = 2) => "(" + v.map((x) => fmt(x, digits)).join(", ") + ")";
  const esc = (s) => String(s).replace(/[&<>"]/g, (c) => ({ "&": "&amp;", "<": "&lt;", ">": "&gt;", '"': "&quot;" })[c]);
  function el(tag, attrs = {}, text) {
    const e = document.createElement(tag);
    for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
    if (text !== undefined) e.textContent = text;
    return e;
  }

  // ---------------------------------------------------------------------------------------------
  // The view: orthographic projection from azimuth az and elevation el (z up), painter's order.
  class View {
    constructor(svg, size, zoom) {
      this.svg = svg;
      this.w = size[0];
      this.h = size[1];
      this.az = 35 * DEG;
      this.el = 22 * DEG;
      this.k = Math.min(this.w, this.h) * zoom;
      this.cx = this.w / 2;
      this.cy = this.h / 2 + 8;
    }
    basis() {
      const ca = Math.cos(this.az), sa = Math.sin(this.az), ce = Math.cos(this.el), se = Math.sin(this.el);
      return { right: [-sa, ca, 0], up: [-se * ca, -se * sa, ce], toward: [ce * ca, ce * sa, se] };
    }
    begin() { this.b = this.basis(); this.items = []; }
    p(v) { return [this.cx + this.k * dot(v, this.b.right), this.cy - this.k * dot(v, this.b.up)]; }
    depth(v) { return dot(v, this.b.toward); }
    push(depth, svg) { this.items.push([depth, svg]); }
    line(a, b, attrs, depth) {
      const [x1, y1] = this.p(a), [x2, y2] = this.p(b);
      this.push(depth ?? this.depth(scale(add(a, b), 0.5)),
        `<line x1="${x1.toFixed(2)}" y1="${y1.toFixed(2)}" x2="${x2.toFixed(2)}" y2="${y2.toFixed(2)}" ${attrs}/>`);
    }
    poly(points, attrs, depth, closed = false) {
      const d = points.map((v, i) => (i ? "L" : "M") + this.p(v).map((x) => x.toFixed(2)).join(" ")).join("") + (closed ? "Z" : "");
      const mid = points.reduce((s, v) => add(s, v), [0, 0, 0]);
      this.push(depth ?? this.depth(scale(mid, 1 / points.length)), `<path d="${d}" ${attrs}/>`);
    }
    label(v, text, sub, color, depth) {
      const [x, y] = this.p(v);
      const s = sub ? `<tspan font-size="10" dy="3">${esc(sub)}</tspan>` : "";
      this.push((depth ?? this.depth(v)) + 0.01,
        `<text x="${x.toFixed(2)}" y="${(y + 4).toFixed(2)}" fill="${color}" text-anchor="middle" class="rot3d-label">${esc(text)}${s}</text>`);
    }
    // An arrow from the origin to v, with a head drawn in the screen plane, and a label past its tip.
    arrow(v, color, text, sub, width = 2.6, dash = "") {
      const o = [0, 0, 0], [x0, y0] = this.p(o), [x1, y1] = this.p(v);
      const dx = x1 - x0, dy = y1 - y0, L = Math.hypot(dx, dy);
      const dz = this.depth(scale(v, 0.5));
      const da = dash ? ` stroke-dasharray="${dash}"` : "";
      this.line(o, v, `stroke="${color}" stroke-width="${width}" stroke-linecap="round"${da}`, dz);
      if (L > 6) {
        const ux = dx / L, uy = dy / L, hl = 9, hw = 4.5;
        const bx = x1 - ux * hl, by = y1 - uy * hl;
        const pts = [[x1, y1], [bx - uy * hw, by + ux * hw], [bx + uy * hw, by - ux * hw]];
        this.push(dz + 0.005, `<polygon points="${pts.map((q) => q.map((c) => c.toFixed(2)).join(",")).join(" ")}" fill="${color}"/>`);
      }
      if (text) this.label(scale(v, 1.16), text, sub, color, dz);
    }
    circle(center, e1, e2, r, attrs, n = 72, from = 0, to = 2 * Math.PI) {
      const pts = [];
      for (let i = 0; i <= n; i++) {
        const a = from + (to - from) * (i / n);
        pts.push(add(center, add(scale(e1, r * Math.cos(a)), scale(e2, r * Math.sin(a)))));
      }
      // A ring is split into arcs so that its near half is drawn over what lies behind it.
      for (let i = 0; i < n; i += 6) this.poly(pts.slice(i, Math.min(n, i + 6) + 1), attrs);
    }
    frame(R, colors, sub, width, dash) {
      ["x", "y", "z"].forEach((name, j) => this.arrow(col(R, j), colors[j], name, sub, width, dash));
    }
    // A box of half sizes h, turned by R, its faces shaded by how much they face the viewer.
    box(R, h, fill) {
      const faces = [];
      for (let j = 0; j < 3; j++) {
        for (const sgn of [1, -1]) {
          const n = scale(col(R, j), sgn);
          const a = col(R, (j + 1) % 3), b = col(R, (j + 2) % 3);
          const ha = h[(j + 1) % 3], hb = h[(j + 2) % 3], c = scale(n, h[j]);
          const corners = [[1, 1], [-1, 1], [-1, -1], [1, -1]].map(([s, t]) => add(c, add(scale(a, s * ha), scale(b, t * hb))));
          faces.push([n, corners, j === 0 && sgn === 1]);
        }
      }
      for (const [n, corners, front] of faces) {
        const facing = dot(n, this.b.toward);
        if (facing <= 0) continue; // the back faces of a convex box are hidden
        const light = 0.55 + 0.45 * facing;
        const color = front ? `rgba(198,40,40,${(0.35 * light).toFixed(3)})` : `rgba(${fill},${(0.3 * light).toFixed(3)})`;
        // Faces go under everything else (depth -5): the translucent box must not hide the axes inside it.
        this.poly(corners, `fill="${color}" stroke="rgba(60,60,60,0.45)" stroke-width="0.8"`, -5, true);
      }
    }
    end(group) {
      this.items.sort((a, b) => a[0] - b[0]);
      group.innerHTML = this.items.map((it) => it[1]).join("");
    }
  }

  // ---------------------------------------------------------------------------------------------
  // Widget scaffolding: an SVG (role="img" with a title and a live description) and labelled sliders.
  class Widget {
    constructor(root, kind, title, zoom = 0.3) {
      this.root = root;
      this.id = `rot3d-${kind}-${++uid}`;
      root.classList.add("rot3d-ready");
      root.setAttribute("role", "group");
      root.setAttribute("aria-label", title);
      const size = [400, 300];
      this.svg = document.createElementNS(SVGNS, "svg");
      this.svg.setAttribute("viewBox", `0 0 ${size[0]} ${size[1]}`);
      this.svg.setAttribute("class", "rot3d-svg");
      this.svg.setAttribute("role", "img");
      this.svg.setAttribute("aria-labelledby", `${this.id}-title ${this.id}-desc`);
      this.svg.innerHTML = `<title id="${this.id}-title">${esc(title)}</title><desc id="${this.id}-desc"></desc><g class="rot3d-scene"></g>`;
      this.desc = this.svg.querySelector("desc");
      this.scene = this.svg.querySelector("g");
      this.view = new View(this.svg, size, zoom);
      const stage = el("div", { class: "rot3d-stage" });
      stage.appendChild(this.svg);
      this.inset = null;
      root.appendChild(stage);
      this.note = el("p", { class: "rot3d-note", role: "status", "aria-live": "polite" });
      this.controls = el("div", { class: "rot3d-controls" });
      this.readout = el("div", { class: "rot3d-readout", "aria-live": "off" });
      root.appendChild(this.controls);
      root.appendChild(this.note);
      root.appendChild(this.readout);
      this.values = {};
      this.buttons = null;
      this.orbit();
    }
    // A slider with a visible label, an aria-label, a value text for screen readers and a readout.
    slider(name, label, aria, min, max, step, value, unit = "°") {
      const id = `${this.id}-${name}`;
      const row = el("div", { class: "rot3d-row" });
      const lab = el("label", { for: id }, label);
      const input = el("input", { type: "range", id, min, max, step, value, "aria-label": aria, "data-name": name });
      const out = el("output", { for: id, class: "rot3d-value" });
      const show = () => {
        const v = Number(input.value);
        const text = unit === "°" ? `${v}°` : v.toFixed(2);
        out.textContent = text;
        input.setAttribute("aria-valuetext", unit === "°" ? `${v} degrees` : text);
        this.values[name] = v;
      };
      input.addEventListener("input", () => { show(); this.draw(); });
      show();
      row.append(lab, input, out);
      this.controls.appendChild(row);
      return input;
    }
    set(name, value) {
      const input = this.controls.querySelector(`input[data-name="${name}"]`);
      input.value = value;
      input.dispatchEvent(new Event("input", { bubbles: true }));
    }
    button(text, aria, onclick) {
      const b = el("button", { type: "button", class: "rot3d-button", "aria-label": aria }, text);
      b.addEventListener("click", onclick);
      if (!this.buttons) this.controls.appendChild((this.buttons = el("div", { class: "rot3d-buttons" })));
      this.buttons.appendChild(b);
      return b;
    }
    // Dragging the drawing turns the view (the rotation itself only changes with the controls).
    orbit() {
      let last = null;
      this.svg.addEventListener("pointerdown", (e) => { last = [e.clientX, e.clientY]; this.svg.setPointerCapture(e.pointerId); });
      this.svg.addEventListener("pointermove", (e) => {
        if (!last) return;
        const v = this.view;
        v.az -= (e.clientX - last[0]) * 0.01;
        v.el = Math.max(-80 * DEG, Math.min(80 * DEG, v.el + (e.clientY - last[1]) * 0.01));
        last = [e.clientX, e.clientY];
        this.draw();
      });
      const stop = () => { last = null; };
      this.svg.addEventListener("pointerup", stop);
      this.svg.addEventListener("pointercancel", stop);
    }
    matrix(R, name) {
      const cells = R.map((row) => row.map((x) => `<span>${fmt(x, 3)}</span>`).join("")).join("");
      return `<div class="rot3d-matrix-block"><span class="rot3d-mname">${name} =</span><div class="rot3d-matrix" role="table" aria-label="${esc(name.replace(/<[^>]+>/g, ""))}, row by row">${cells}</div></div>`;
    }
    worldFrame() {
      this.view.frame(I3, [COLORS.s, COLORS.s, COLORS.s], "s", 1.4, "4 3");
    }
  }

  // ---------------------------------------------------------------------------------------------
  // Euler angles: R = Rz(γ) Ry(β) Rx(α). The three gimbals are drawn as rings around the axes they
  // turn about (read right to left as rotations about the fixed axes, or left to right as rotations
  // about the moving ones): γ about z_s, β about the once-turned y, α about the body's x = R e_x.
  // At β = ±90° the α axis R e_x = ∓Rz(γ) e_z lies on the γ axis: the α and γ rings coincide.
  class Euler extends Widget {
    constructor(root) {
      // The gimbal axes reach 1.8 units with their labels: a smaller scale keeps them in the picture.
      super(root, "euler", "Euler angles: a body turned by R = Rz(γ) Ry(β) Rx(α)", 0.25);
      this.slider("alpha", "α (about x)", "alpha, first rotation, about the x axis, in degrees", -180, 180, 1, 30);
      this.slider("beta", "β (about y)", "beta, second rotation, about the y axis, in degrees", -90, 90, 1, 25);
      this.slider("gamma", "γ (about z)", "gamma, third rotation, about the z axis, in degrees", -180, 180, 1, 40);
      this.button("β = 90° (gimbal lock)", "set beta to 90 degrees to show gimbal lock", () => this.set("beta", 90));
      this.button("Reset", "reset the angles", () => { this.set("alpha", 30); this.set("beta", 25); this.set("gamma", 40); });
      this.draw();
    }
    draw() {
      const { alpha, beta, gamma } = this.values;
      const a = alpha * DEG, b = beta * DEG, g = gamma * DEG;
      const Zg = Rz(g), ZgYb = mul(Zg, Ry(b)), R = mul(ZgYb, Rx(a));
      const v = this.view;
      v.begin();
      this.worldFrame();
      v.box(R, [0.62, 0.34, 0.1], "120,144,156");
      const axG = [0, 0, 1], axB = col(Zg, 1), axA = col(R, 0);
      // Each ring lies in the plane normal to its axis.
      v.circle([0, 0, 0], [1, 0, 0], [0, 1, 0], 1.32, `fill="none" stroke="${COLORS.gg}" stroke-width="2.4" stroke-opacity="0.8"`);
      v.circle([0, 0, 0], col(Zg, 2), col(Zg, 0), 1.2, `fill="none" stroke="${COLORS.gb}" stroke-width="2.4" stroke-opacity="0.8"`);
      v.circle([0, 0, 0], col(R, 1), col(R, 2), 1.08, `fill="none" stroke="${COLORS.ga}" stroke-width="2.4" stroke-opacity="0.8"`);
      v.arrow(scale(axG, 1.55), COLORS.gg, "γ", "", 1.6, "2 3");
      v.arrow(scale(axB, 1.5), COLORS.gb, "β", "", 1.6, "2 3");
      v.arrow(scale(axA, 1.45), COLORS.ga, "α", "", 1.6, "2 3");
      v.frame(R, [COLORS.x, COLORS.y, COLORS.z], "b", 2.6);
      v.end(this.scene);
      const lockDot = Math.abs(dot(axA, axG)); // |cos| of the angle between the α and γ axes = |sin β|
      const locked = Math.abs(Math.abs(beta) - 90) < 1e-9;
      const near = !locked && Math.abs(Math.abs(beta) - 90) <= 5;
      this.root.classList.toggle("rot3d-locked", locked);
      if (locked) {
        const combo = beta > 0 ? "α − γ" : "α + γ";
        this.note.textContent = `Gimbal lock at β = ${beta}°: the α axis (body x) lies on the γ axis (z of s) and their rings coincide. ` +
          `R depends only on ${combo}, so α and γ turn the body about the same axis and one degree of freedom is lost.`;
      } else if (near) {
        this.note.textContent = `Near gimbal lock (β = ${beta}°): the α and γ axes are ${(Math.acos(Math.min(1, lockDot)) / DEG).toFixed(1)}° apart; ` +
          "a small turn of the body about its own y axis needs large changes of α and γ.";
      } else {
        this.note.textContent = `The α and γ axes are ${(Math.acos(Math.min(1, lockDot)) / DEG).toFixed(0)}° apart (90° − |β|); they meet at β = ±90°.`;
      }
      this.readout.innerHTML = this.matrix(R, "R<sub>sb</sub>");
      this.desc.textContent = `A box with its body frame b (x red, y green, z blue) turned from the space frame s (grey, dashed) ` +
        `by alpha ${alpha}°, beta ${beta}°, gamma ${gamma}°. Three rings show the gimbals: gamma about z_s (purple), beta about the ` +
        `once-turned y axis (orange), alpha about the body x axis (teal).` + (locked ? " The alpha and gamma rings coincide: gimbal lock." : "");
    }
  }

  // ---------------------------------------------------------------------------------------------
  // Interpolation between R0 and R1 = R0 exp(θ [v]×): the quaternion slerp q(t) of q0 and q1, drawn
  // as the frame R(q(t)), the paths of its axis tips on the unit sphere (circles about R0 v), and in
  // an inset, the great circle of S^3 through q0 and q1 on which q(t) moves at a constant rate.
  class Slerp extends Widget {
    constructor(root) {
      super(root, "slerp", "Interpolating two orientations: axis–angle and quaternion slerp");
      this.v = unit([1, 2, 2]);
      this.R0 = mul(Rz(-20 * DEG), Rx(10 * DEG));
      this.slider("t", "t", "interpolation parameter t from 0 to 1", 0, 1, 0.01, 0.35, "");
      this.slider("theta", "θ (R₀ to R₁)", "angle theta from the first to the second orientation, in degrees", 0, 180, 1, 120);
      this.insetSvg = document.createElementNS(SVGNS, "svg");
      this.insetSvg.setAttribute("viewBox", "0 0 160 160");
      this.insetSvg.setAttribute("class", "rot3d-inset");
      this.insetSvg.setAttribute("role", "img");
      this.insetSvg.setAttribute("aria-labelledby", `${this.id}-qt ${this.id}-qd`);
      this.insetSvg.innerHTML = `<title id="${this.id}-qt">The great circle of unit quaternions through q0 and q1</title><desc id="${this.id}-qd"></desc><g></g>`;
      this.root.querySelector(".rot3d-stage").appendChild(this.insetSvg);
      this.draw();
    }
    draw() {
      const { t, theta } = this.values;
      const th = theta * DEG, v = this.v, R0 = this.R0;
      const m = R0, tr = m[0][0] + m[1][1] + m[2][2];
      // q0 from R0 (its trace is large here, so the w-first formula is accurate)
      const w = Math.sqrt(1 + tr) / 2;
      const q0 = [w, (m[2][1] - m[1][2]) / (4 * w), (m[0][2] - m[2][0]) / (4 * w), (m[1][0] - m[0][1]) / (4 * w)];
      const q1 = quatMul(q0, quatAxisAngle(v, th));
      const q = slerp(q0, q1, t);
      const R = quatToMat(q), R1 = quatToMat(q1);
      const axisS = apply(R0, v); // the axis of R1 R0^T, in s coordinates
      const view = this.view;
      view.begin();
      view.circle([0, 0, 0], view.b.right, view.b.up, 1, `fill="rgba(21,101,192,0.04)" stroke="#b0bec5" stroke-width="1"`, 96);
      view.line(scale(axisS, -1.3), scale(axisS, 1.3), `stroke="${COLORS.path}" stroke-width="1.4" stroke-dasharray="5 4"`);
      view.label(scale(axisS, 1.42), "v", "", COLORS.path);
      const cols = [COLORS.x, COLORS.y, COLORS.z];
      for (let j = 0; j < 3; j++) {
        const all = [], done = [];
        for (let i = 0; i <= 48; i++) {
          const p = col(quatToMat(slerp(q0, q1, i / 48)), j);
          all.push(p);
          if (i / 48 <= t + 1e-12) done.push(p);
        }
        done.push(col(R, j));
        view.poly(all, `fill="none" stroke="${cols[j]}" stroke-width="1.2" stroke-opacity="0.45" stroke-dasharray="3 3"`);
        if (done.length > 1) view.poly(done, `fill="none" stroke="${cols[j]}" stroke-width="2.2" stroke-opacity="0.8"`);
      }
      view.frame(R0, cols, "0", 1.3, "1 3");
      view.frame(R1, cols, "1", 1.3, "6 3");
      view.frame(R, cols, "", 2.8);
      view.end(this.scene);

      // Inset: the plane of S^3 spanned by q0 and q1 (e1 = q0, e2 ⟂ e1). q(t)'s coordinates in it are
      // measured from the quaternion itself, so the point shows where slerp really is.
      const g = this.insetSvg.querySelector("g");
      const d = dot(q0, q1), e2raw = add(q1, scale(q0, -d));
      const om = Math.acos(Math.min(1, Math.abs(d)));
      const e2 = norm(e2raw) > 1e-12 ? unit(e2raw) : [0, 0, 0, 0];
      const P = (qq) => [80 + 58 * dot(qq, q0), 84 - 58 * dot(qq, e2)];
      const arc = [];
      for (let i = 0; i <= 40; i++) arc.push(P(slerp(q0, q1, i / 40)));
      const path = arc.map((p, i) => (i ? "L" : "M") + p[0].toFixed(2) + " " + p[1].toFixed(2)).join("");
      const [ax, ay] = P(q0), [bx, by] = P(q1), [px, py] = P(q);
      g.innerHTML =
        `<circle cx="80" cy="84" r="58" fill="none" stroke="#b0bec5"/>` +
        `<line x1="${ax.toFixed(2)}" y1="${ay.toFixed(2)}" x2="${bx.toFixed(2)}" y2="${by.toFixed(2)}" stroke="#90a4ae" stroke-dasharray="3 3"/>` +
        `<path d="${path}" fill="none" stroke="${COLORS.path}" stroke-width="2.6"/>` +
        `<circle cx="${ax.toFixed(2)}" cy="${ay.toFixed(2)}" r="3.5" fill="#455a64"/>` +
        `<circle cx="${bx.toFixed(2)}" cy="${by.toFixed(2)}" r="3.5" fill="#455a64"/>` +
        `<circle cx="${px.toFixed(2)}" cy="${py.toFixed(2)}" r="5" fill="${COLORS.path}" class="rot3d-qt"/>` +
        `<text x="${(ax + 6).toFixed(2)}" y="${(ay + 14).toFixed(2)}" class="rot3d-label" font-size="11">q₀</text>` +
        `<text x="${(bx + 6).toFixed(2)}" y="${(by - 4).toFixed(2)}" class="rot3d-label" font-size="11">q₁</text>` +
        `<text x="80" y="13" text-anchor="middle" class="rot3d-label" font-size="11">great arc in S³</text>` +
        `<text x="80" y="155" text-anchor="middle" class="rot3d-label" font-size="11">Ω = θ/2 = ${fmt(om / DEG, 1)}°</text>`;
      this.insetSvg.querySelector("desc").textContent =
        `q(t) on the great circle through q0 and q1, a fraction ${t.toFixed(2)} of the way along the arc of ${fmt(om / DEG, 1)} degrees; ` +
        "the dashed chord is the straight line that normalised linear interpolation follows.";
      this.note.textContent = `R(t) = R₀ exp(t θ [v]×): the frame has turned ${fmt(t * theta, 1)}° of ${theta}° about v; ` +
        "slerp moves q(t) along the great arc at a constant rate.";
      this.readout.innerHTML =
        `<div class="rot3d-kv" data-readout="q"><span>q(t) = (q<sub>w</sub>, q<sub>x</sub>, q<sub>y</sub>, q<sub>z</sub>) =</span> <span class="rot3d-num">${fmtVec(q, 3)}</span></div>` +
        `<div class="rot3d-kv" data-readout="v"><span>axis v (body) =</span> <span class="rot3d-num">${fmtVec(v, 3)}</span>, <span>angle t θ =</span> <span class="rot3d-num">${fmt(t * theta, 1)}°</span></div>`;
      this.desc.textContent = `Start frame R0 (dotted), end frame R1 (dashed) and the interpolated frame at t = ${t.toFixed(2)} ` +
        `(solid; x red, y green, z blue) inside the unit sphere. Each axis tip moves on a circle about the rotation axis v ` +
        `(dashed magenta); the part already travelled is drawn solid. The angle from R0 to R1 is ${theta} degrees.`;
    }
  }

  // ---------------------------------------------------------------------------------------------
  // Frames: the space frame s and a body frame b with R_sb = exp(θ [v]×); a point fixed in b has the
  // same coordinates p_b in b whatever θ is, and coordinates p_s = R_sb p_b in s.
  class Frames extends Widget {
    constructor(root) {
      super(root, "frames", "A space frame s and a body frame b turned by R_sb");
      this.axes = { z: [0, 0, 1], y: [0, 1, 0], x: [1, 0, 0], d: unit([1, 1, 1]) };
      this.slider("theta", "θ (angle)", "rotation angle theta of frame b about the axis, in degrees", -180, 180, 1, 50);
      const id = `${this.id}-axis`;
      const row = el("div", { class: "rot3d-row" });
      const lab = el("label", { for: id }, "axis v");
      const sel = el("select", { id, "aria-label": "rotation axis v, in s coordinates" });
      for (const [k, text] of [["z", "z_s"], ["y", "y_s"], ["x", "x_s"], ["d", "(1, 1, 1)/√3"]]) sel.appendChild(el("option", { value: k }, text));
      sel.addEventListener("change", () => { this.values.axis = sel.value; this.draw(); });
      this.values.axis = "z";
      row.append(lab, sel, el("span"));
      this.controls.appendChild(row);
      this.pb = [0.9, 0.35, 0.45];
      this.draw();
    }
    draw() {
      const { theta, axis } = this.values;
      const v = this.axes[axis];
      const R = axisAngle(v, theta * DEG);
      const ps = apply(R, this.pb);
      const view = this.view;
      view.begin();
      this.worldFrame();
      view.line(scale(v, -1.35), scale(v, 1.35), `stroke="${COLORS.path}" stroke-width="1.3" stroke-dasharray="5 4"`);
      view.label(scale(v, -1.5), "v", "", COLORS.path);
      view.frame(R, [COLORS.x, COLORS.y, COLORS.z], "b", 2.6);
      // The point and its coordinate box in b: the box turns with b, its edge lengths stay p_b.
      const bx = col(R, 0), by = col(R, 1), bz = col(R, 2);
      const foot = add(scale(bx, this.pb[0]), scale(by, this.pb[1]));
      view.poly([[0, 0, 0], scale(bx, this.pb[0]), foot, scale(by, this.pb[1])], `fill="rgba(46,125,50,0.06)" stroke="#9e9e9e" stroke-width="0.9" stroke-dasharray="2 2"`, undefined, true);
      view.line(foot, ps, `stroke="#9e9e9e" stroke-width="0.9" stroke-dasharray="2 2"`);
      view.line([0, 0, 0], ps, `stroke="#37474f" stroke-width="1.4"`);
      const [px, py] = view.p(ps);
      view.push(view.depth(ps) + 0.02, `<circle cx="${px.toFixed(2)}" cy="${py.toFixed(2)}" r="5" fill="#ffb300" stroke="#37474f" class="rot3d-point"/>`);
      view.label(add(ps, scale(bz, 0.14)), "p", "", "#37474f");
      view.end(this.scene);
      this.note.innerHTML = `Frame b is frame s turned by ${theta}° about v. The point p is fixed in b: its coordinates ` +
        "p<sub>b</sub> never change, its coordinates in s are p<sub>s</sub> = R<sub>sb</sub> p<sub>b</sub>, and the columns of " +
        "R<sub>sb</sub> are b's axes written in s.";
      this.readout.innerHTML = this.matrix(R, "R<sub>sb</sub>") +
        `<div class="rot3d-kv" data-readout="p_b"><span>p<sub>b</sub> =</span> <span class="rot3d-num">${fmtVec(this.pb)}</span></div>` +
        `<div class="rot3d-kv" data-readout="p_s"><span>p<sub>s</sub> = R<sub>sb</sub> p<sub>b</sub> =</span> <span class="rot3d-num">${fmtVec(ps)}</span></div>`;
      this.desc.textContent = `The space frame s (grey, dashed) and the body frame b (x red, y green, z blue) turned by ${theta} degrees ` +
        `about the axis v (dashed magenta). A point p fixed in b (yellow) has b coordinates ${fmtVec(this.pb)} and s coordinates ${fmtVec(ps)}.`;
    }
  }

  const KINDS = { euler: Euler, slerp: Slerp, frames: Frames };

  function init() {
    document.querySelectorAll("div.rot3d[data-figure]:not(.rot3d-ready)").forEach((root) => {
      const kind = root.dataset.figure;
      const Kind = KINDS[kind];
      if (!Kind) {
        // A misspelt figure name is an authoring error: say so on the page and in the console.
        root.textContent = `(unknown interactive figure "${kind}": use one of ${Object.keys(KINDS).join(", ")})`;
        console.error(`rot3d: unknown data-figure "${kind}"`);
        return;
      }
      new Kind(root);
    });
  }

  window.rot3d = { init, slerp, quatToMat, axisAngle, Rx, Ry, Rz, mul };
  if (document.readyState === "loading") document.addEventListener("DOMContentLoaded", init);
  else init();
})();
