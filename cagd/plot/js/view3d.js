// The 3-D view (cagd/plot/view3d.py): the camera, the painter's order, two-sided Lambert shading
// and hidden lines, applied to world data from cagd; and the reader's moves (camera sliders,
// dragging in the view to rotate, dragging a net point's height). Python holds the reference of
// every formula here, written operation for operation in the same order: keep the two alike.
// One callback for every trigger: cb_obj is a slider, a world source, the screen points
// (a dragged point) or a pan event.
// args: centre, scale, triangles (flat, 3 per triangle), net_lines (flat index paths),
//       net_line_lengths, curve_colours, epsilon, fronts (r, g, b per triangle, or empty: the
//       front colour of every triangle), constants {front, back, light, ambient, net,
//       hidden, subdivisions, degrees_per_pixel, lift_min_cos}, world {name: source}, surface,
//       net (or null), curves [names], screen {name: source}, azimuth, elevation
const get = (m, k) => (m instanceof Map ? m.get(k) : m[k]);
const C = (k) => get(constants, k);
const state = azimuth.__cagd_view3d || (azimuth.__cagd_view3d = {pending: false, pan: null});  // kept on a model of the view
const points_screen = get(screen, "points");

function rotation(azimuth_deg, elevation_deg) {
  const a = azimuth_deg * Math.PI / 180, e = elevation_deg * Math.PI / 180;
  const ca = Math.cos(a), sa = Math.sin(a), ce = Math.cos(e), se = Math.sin(e);
  return [[-sa, ca, 0.0], [-se * ca, -se * sa, ce], [ce * ca, ce * sa, se]];
}

function project(data, R) {  // screen x, y, depth of a source's x, y, z columns (after the box)
  const px = data.x, py = data.y, pz = data.z, n = px.length;
  const X = new Float64Array(n), Y = new Float64Array(n), D = new Float64Array(n);
  for (let i = 0; i < n; i++) {
    const x = (px[i] - centre[0]) * scale[0], y = (py[i] - centre[1]) * scale[1], z = (pz[i] - centre[2]) * scale[2];
    X[i] = R[0][0] * x + R[0][1] * y + R[0][2] * z;
    Y[i] = R[1][0] * x + R[1][1] * y + R[1][2] * z;
    D[i] = R[2][0] * x + R[2][1] * y + R[2][2] * z;
  }
  return {X, Y, D};
}

function unit(x, y, z) {
  const length = Math.sqrt(x * x + y * y + z * z);
  const l = length > 0 ? length : 1.0;
  return [x / l, y / l, z / l];
}

function rgba(base, k) {  // a shaded colour as the number 0xRRGGBBAA (no colour string to parse)
  const [r, g, b] = base.map((c) => Math.min(255, Math.floor(c * k + 0.5)));
  return ((r << 24) | (g << 16) | (b << 8) | 255) >>> 0;
}

// Which screen points the surface covers; a grid of cells over the screen finds the triangles
// to test (Python tests them all: the answer is the same).
function cover_test(T, X, Y, D) {
  const m = T.length / 3;
  let x0 = Infinity, x1 = -Infinity, y0 = Infinity, y1 = -Infinity;
  for (let i = 0; i < X.length; i++) {
    x0 = Math.min(x0, X[i]); x1 = Math.max(x1, X[i]); y0 = Math.min(y0, Y[i]); y1 = Math.max(y1, Y[i]);
  }
  const G = Math.max(1, Math.min(64, Math.ceil(Math.sqrt(m / 2))));
  const w = (x1 - x0) / G || 1, h = (y1 - y0) / G || 1, pad = 1e-7;
  const cell = (v, v0, s) => Math.max(0, Math.min(G - 1, Math.floor((v - v0) / s)));
  const cells = Array.from({length: G * G}, () => []);
  for (let t = 0; t < m; t++) {
    const a = T[3 * t], b = T[3 * t + 1], c = T[3 * t + 2];
    const i0 = cell(Math.min(X[a], X[b], X[c]) - pad, x0, w), i1 = cell(Math.max(X[a], X[b], X[c]) + pad, x0, w);
    const j0 = cell(Math.min(Y[a], Y[b], Y[c]) - pad, y0, h), j1 = cell(Math.max(Y[a], Y[b], Y[c]) + pad, y0, h);
    for (let i = i0; i <= i1; i++) for (let j = j0; j <= j1; j++) cells[i * G + j].push(t);
  }
  return (x, y, d) => {
    if (m === 0) return false;
    for (const t of cells[cell(x, x0, w) * G + cell(y, y0, h)]) {
      const a = T[3 * t], b = T[3 * t + 1], c = T[3 * t + 2];
      const xa = X[a], ya = Y[a], xb = X[b], yb = Y[b], xc = X[c], yc = Y[c];
      const den = (yb - yc) * (xa - xc) + (xc - xb) * (ya - yc);
      if (!(Math.abs(den) > 1e-14)) continue;
      const l1 = ((yb - yc) * (x - xc) + (xc - xb) * (y - yc)) / den;
      const l2 = ((yc - ya) * (x - xc) + (xa - xc) * (y - yc)) / den;
      const l3 = 1 - l1 - l2;
      if (l1 >= -1e-9 && l2 >= -1e-9 && l3 >= -1e-9 && l1 * D[a] + l2 * D[b] + l3 * D[c] > d + epsilon) return true;
    }
    return false;
  };
}

// A polyline's vertices split into runs of visible and of hidden segments (judged by midpoints).
function pieces(x, y, d, covered, front, back, tag) {
  const n = x.length;
  if (n < 2) return;
  const flags = new Uint8Array(n - 1);
  for (let j = 0; j < n - 1; j++) flags[j] = covered((x[j] + x[j + 1]) / 2, (y[j] + y[j + 1]) / 2, (d[j] + d[j + 1]) / 2) ? 1 : 0;
  let start = 0;
  for (let j = 1; j <= n - 1; j++) {
    if (j === n - 1 || flags[j] !== flags[start]) {
      const out = flags[start] ? back : front;
      out.xs.push(x.slice(start, j + 1)); out.ys.push(y.slice(start, j + 1));
      if (tag !== undefined) out.color.push(tag);
      start = j;
    }
  }
}

function subdivide(values, path, S) {  // a net path's coordinate, each edge cut into S pieces
  const out = new Float64Array((path.length - 1) * S + 1);
  for (let e = 0; e + 1 < path.length; e++) {
    const a = values[path[e]], b = values[path[e + 1]];
    for (let k = 0; k < S; k++) out[e * S + k] = a + (b - a) * (k / S);
  }
  out[out.length - 1] = values[path[path.length - 1]];
  return out;
}

function paint() {
  const R = rotation(azimuth.value, elevation.value);
  const {X, Y, D} = project(surface.data, R);
  const T = triangles, m = T.length / 3;
  // the painter's order: centroid depth, back to front; ties in index order
  const depth = new Float64Array(m);
  for (let t = 0; t < m; t++) depth[t] = (D[T[3 * t]] + D[T[3 * t + 1]] + D[T[3 * t + 2]]) / 3;
  const order = Array.from({length: m}, (_, t) => t).sort((a, b) => depth[a] - depth[b] || a - b);
  // two-sided Lambert shading of the triangles' normals (the box scales normals by 1 / scale)
  const sd = surface.data, nx = sd.nx, ny = sd.ny, nz = sd.nz;
  const light = C("light"), ambient = C("ambient"), front_rgb = C("front"), back_rgb = C("back");
  const vn = (i) => unit(nx[i] / scale[0], ny[i] / scale[1], nz[i] / scale[2]);
  const xs = new Array(m), ys = new Array(m), color = new Uint32Array(m), drawn = new Int32Array(m);
  for (let p = 0; p < m; p++) {
    const t = order[p], a = T[3 * t], b = T[3 * t + 1], c = T[3 * t + 2];
    const na = vn(a), nb = vn(b), nc = vn(c);
    const n = unit(na[0] + nb[0] + nc[0], na[1] + nb[1] + nc[1], na[2] + nb[2] + nc[2]);
    const cam = R.map((r) => r[0] * n[0] + r[1] * n[1] + r[2] * n[2]);
    const front = cam[2] >= 0, sign = front ? 1.0 : -1.0;
    const lit = sign * (cam[0] * light[0] + cam[1] * light[1] + cam[2] * light[2]);
    const own = fronts.length > 0 ? [fronts[3 * t], fronts[3 * t + 1], fronts[3 * t + 2]] : front_rgb;
    color[p] = rgba(front ? own : back_rgb, ambient + (1 - ambient) * Math.max(lit, 0.0));
    xs[p] = [X[a], X[b], X[c]]; ys[p] = [Y[a], Y[b], Y[c]]; drawn[p] = t;
  }
  const updates = [[get(screen, "surface"), {xs, ys, color, order: drawn}]];
  if (net !== null || curves.length > 0) {
    const covered = cover_test(T, X, Y, D);
    if (net !== null) {
      const P = project(net.data, R), S = C("subdivisions");
      const front = {xs: [], ys: []}, back = {xs: [], ys: []};
      let at = 0;
      for (const length of net_line_lengths) {
        const path = net_lines.slice(at, at + length); at += length;
        pieces(subdivide(P.X, path, S), subdivide(P.Y, path, S), subdivide(P.D, path, S), covered, front, back);
      }
      updates.push([get(screen, "net"), front], [get(screen, "net hidden"), back]);
      if (points_screen !== undefined) {
        const k = P.X.length, hidden = new Int8Array(k), colours = new Array(k);
        for (let i = 0; i < k; i++) {
          hidden[i] = covered(P.X[i], P.Y[i], P.D[i]) ? 1 : 0;
          colours[i] = hidden[i] ? C("hidden") : C("net");
        }
        updates.push([points_screen, {x: P.X, y: P.Y, color: colours, hidden}]);
      }
    }
    if (curves.length > 0) {
      const front = {xs: [], ys: [], color: []}, back = {xs: [], ys: [], color: []};
      curves.forEach((name, c) => {
        const P = project(get(world, name).data, R);
        pieces(P.X, P.Y, P.D, covered, front, back, curve_colours[c]);
      });
      updates.push([get(screen, "curves"), front], [get(screen, "curves hidden"), back]);
    }
  }
  // in place, then one change signal per source: the glyphs redraw, and no data-change callback
  // runs (nothing listens to the screen data but the lift, which has nothing to do after a paint)
  for (const [source, data] of updates) {
    Object.assign(source.data, data);
    source.change.emit();
  }
}

function request_paint() {  // one paint for the triggers of one task (both sliders, a drag and its maps)
  if (state.pending) return;
  state.pending = true;
  queueMicrotask(() => { state.pending = false; paint(); });
}

const event = cb_obj.event_name;
if (event === "panstart") {  // a drag in the view turns the camera, unless it grabbed a point
  const grabbed = points_screen !== undefined && points_screen.selected.indices.length > 0;
  state.pan = {azimuth: azimuth.value, elevation: elevation.value, grabbed};
} else if (event === "pan") {
  if (state.pan !== null && !state.pan.grabbed) {
    const k = C("degrees_per_pixel");
    const a = state.pan.azimuth - k * cb_obj.delta_x;
    azimuth.value = ((a + 180) % 360 + 360) % 360 - 180;
    elevation.value = Math.max(-90, Math.min(90, state.pan.elevation + k * cb_obj.delta_y));
  }
} else if (event === "panend") {
  state.pan = null;
  if (points_screen !== undefined) points_screen.selected.indices = [];  // the next drag starts afresh
} else if (points_screen !== undefined && cb_obj === points_screen) {
  // a projected net point was dragged: its screen height moves its world height along the
  // projected z axis; x snaps back (the net's draggable maps then move the surface)
  const R = rotation(azimuth.value, elevation.value);
  const P = project(net.data, R), sx = points_screen.data.x, sy = points_screen.data.y;
  const ce = Math.cos(elevation.value * Math.PI / 180);
  const z = Array.from(net.data.z);
  let lifted = false, moved = false;
  for (let i = 0; i < z.length; i++) {
    if (sy[i] !== P.Y[i] && ce >= C("lift_min_cos")) {
      z[i] = z[i] + (sy[i] - P.Y[i]) / (ce * scale[2]);
      lifted = true;
    }
    moved = moved || sx[i] !== P.X[i] || sy[i] !== P.Y[i];
  }
  if (lifted) net.data = Object.assign({}, net.data, {z});
  else if (moved) request_paint();
} else {
  request_paint();  // the camera moved or a world source changed
}
