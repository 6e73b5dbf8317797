// A stop handle moved (StopHandles in figure.py): handle i chooses a stop of slider i. Its stops
// in the page are complex combinations of the dragged points z_j = x_j + i y_j with cagd's
// coefficients, stop_k = sum_j c_kj z_j (for a tangent handle of the chord p0 -> p1,
// p0 + (p1 - p0) s_k): a multiplication. The nearest stop is selected and the slider moved
// there; the slider chooses the frame and the drag callback (js/drag.js) redraws.
// While the pointer moves (no snap) the handles are held: the drag callback leaves them where
// the pointer puts them. Released (snap), they are let go, and a redraw puts them on their stops.
// A keyboard move (cagd-a11y.js) sets the data: a release.
// args: handles, points, sliders, grids (the sliders' values), re, im (per handle: the K x n
//       coefficients, row-major), snap
// Only the reader moves a handle to another stop. A drag of the points signals "change" (and,
// released, "data") on the handles too, before js/drag.js has put them where the new points
// place them: then nothing is chosen here. Nor when new data arrive from elsewhere (drag.js
// redrawing, or in JupyterLab the kernel's answer): a release counts only after the reader held
// a handle (cagd_moved, set while the drag tool holds one, or by the keyboard panel's move).
// Otherwise an answer for an earlier stop, arriving after the reader moved on, would choose
// that stop again, and the kernel and the page would chase each other's stops.
const columns = JSON.stringify(Object.keys(points.data).map(c => Array.from(points.data[c])));
if (points.cagd_columns !== undefined && points.cagd_columns !== columns) return;  // drag.js is yet to run
const held = handles.selected.indices;
const hx = handles.data.x, hy = handles.data.y;
if (snap && held.length > 0) {
  // new data while the reader holds a handle (the kernel's answer for a stop passed on the way):
  // the held handle stays under the pointer (the "change" that follows chooses from there)
  for (const i of held) {
    const at = handles.cagd_pointer && handles.cagd_pointer[i];
    if (at) { hx[i] = at[0]; hy[i] = at[1]; }
  }
  return;
}
if (!snap) {
  if (held.length === 0) return;  // not held by the drag tool
  handles.cagd_moved = true;
  handles.cagd_pointer = Object.fromEntries(held.map(i => [i, [hx[i], hy[i]]]));
} else {
  if (!handles.cagd_moved) return;
  handles.cagd_moved = false;
}
const px = points.data.x, py = points.data.y, n = px.length;
const chosen = [];
let off = false;
for (let i = 0; i < sliders.length; i++) {
  let best = Infinity, k = 0;
  for (let s = 0; s < grids[i].length; s++) {
    let x = 0, y = 0;
    for (let j = 0; j < n; j++) {
      const a = re[i][s * n + j], b = im[i][s * n + j];
      x += a * px[j] - b * py[j];
      y += a * py[j] + b * px[j];
    }
    const d = (x - hx[i]) ** 2 + (y - hy[i]) ** 2;
    if (d < best) { best = d; k = s; }
  }
  chosen.push(k);
  // on its stop up to rounding (the drag callback computes the stop with other matrices)
  off = off || best > 1e-18 * (1 + hx[i] * hx[i] + hy[i] * hy[i]);
}
// Held while the pointer drags a handle off its stop (the drag tool selects what it drags, and
// clears the selection before it signals the release).
handles.cagd_held = !snap && off;
for (let i = 0; i < sliders.length; i++) {
  if (sliders[i].value !== grids[i][chosen[i]]) sliders[i].value = grids[i][chosen[i]];
}
if (snap && off) {  // the slider may not have moved: redraw onto the stops
  points.cagd_state = null;
  points.change.emit();
}
