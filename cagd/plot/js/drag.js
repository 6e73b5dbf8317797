// The dragged points (or a control) changed: snap pinned columns back, then for every map
//   target[column] = M v + offset, or (M (w v)) / (M w) with weights (a rational map),
// where M is the cagd matrix of the current frame of the controls and v, w are columns of
// the points. The same code runs in the static page and in JupyterLab (where Python sends
// the matrices of the current control values as a single frame).
// With products ("real", "imag", "real_conj", "abs"), input is a pair of columns read as complex
// points z_j = x_j + i y_j, and v is Re(z_j z_k), Im(z_j z_k), Re(z_j conj z_k) or |z_j||z_k|
// for j <= k in the order (0,0), (0,1), ..., (0,n), (1,1), ... (LinearMap.vector in Python).
// With part ("real", "imag") the matrix is complex (real parts, then imaginary parts) and
// multiplies the complex points; the column is that part of M z + offset.
// A map with a source reads its input from that source, the target of an earlier map (with
// the values just computed), instead of the points: control points placed by one map, a curve
// drawn from them by the next.
// A target the reader holds (target.cagd_held, set by js/stop_handles.js while a handle is
// dragged) is left where the pointer puts it: the drag tool moves it by pointer differences.
// args: points, pinned {column: values},
//       maps [[target, column, set, input, weights, products, part, source]],
//       matrix_sets [[matrices, offsets, shapes, parts, shared]] (Figure.matrix_sets: the flat
//       matrices and offsets of every frame one after the other, or one matrix for all frames
//       when shared; [rows, cols] of each frame in shapes, parts 2 for complex), or in JupyterLab
//       a source holding them (column "sets", one row), which the kernel replaces when a
//       control moves; controls, grids
const data = points.data;
const held = Array.isArray(matrix_sets) ? null : matrix_sets.data;
const sets = held === null ? matrix_sets : (held instanceof Map ? held.get("sets") : held.sets)[0];
// a view of a float64 array, no copy (not subarray: BokehJS's own Float64Array subclass
// drops the offset and length of a view and returns the whole array); a list is sliced
const part_of = (a, start, end) => (ArrayBuffer.isView(a)
  ? new Float64Array(a.buffer, a.byteOffset + 8 * start, end - start) : a.slice(start, end));
function frame_of(set, k) {  // [flat matrix, rows, cols, offset] of frame k (Figure.set_frame)
  if (set.cagd_frames === undefined) {  // cut once, then a frame is a view: no copy
    const [matrices, offsets, shapes, parts, shared] = set, frames = [];
    let at = 0, off = 0;
    for (let f = 0; f < shapes.length; f += 2) {
      const rows = shapes[f], cols = shapes[f + 1], n = rows * cols * parts, r = rows * parts;
      frames.push([part_of(matrices, at, at + n), rows, cols, part_of(offsets, off, off + r)]);
      if (!shared) at += n;
      off += r;
    }
    set.cagd_frames = frames;
  }
  return set.cagd_frames[set.cagd_frames.length > 1 ? k : 0];
}
let moved = false;
for (const [col, fixed] of (pinned instanceof Map ? pinned : Object.entries(pinned))) {
  const current = data[col];
  for (let i = 0; i < fixed.length; i++) {
    if (current[i] !== fixed[i]) { current[i] = fixed[i]; moved = true; }
  }
}
const k = frame_index(controls, grids);
// Nothing to redraw when neither the points nor the frame changed: a drag tool with several
// renderers signals "change" on every source while it moves one (a stop handle would be put
// back on its stop before its own callback could hold it). points.cagd_state = null forces it.
const columns = JSON.stringify(Object.keys(data).map(c => Array.from(data[c])));
const state = k + ":" + columns;
if (state === points.cagd_state) return;
points.cagd_state = state;
points.cagd_columns = columns;  // the points the maps were last computed for (js/stop_handles.js)
const updates = new Map();
function products_of(kind, re, im) {
  const v = [];
  for (let j = 0; j < re.length; j++) {
    for (let l = j; l < re.length; l++) {
      if (kind === "real") v.push(re[j] * re[l] - im[j] * im[l]);
      else if (kind === "imag") v.push(re[j] * im[l] + im[j] * re[l]);
      else if (kind === "real_conj") v.push(re[j] * re[l] + im[j] * im[l]);
      else v.push(Math.hypot(re[j], im[j]) * Math.hypot(re[l], im[l]));
    }
  }
  return v;
}
for (const [target, column, set, input, weights, products, part, source] of maps) {
  if (target.cagd_held) continue;
  const [matrix, rows, cols, offset] = frame_of(sets[set], k);
  const from = source ? (updates.has(source) ? updates.get(source) : source.data) : data;
  const out = new Float64Array(rows);
  if (part) {  // complex: column = part of (M z + offset)
    const x = from[input[0]], y = from[input[1]], im = rows * cols;
    for (let r = 0; r < rows; r++) {
      let re_sum = offset[r], im_sum = offset[rows + r];
      for (let c = 0; c < cols; c++) {
        const a = matrix[r * cols + c], b = matrix[im + r * cols + c];
        re_sum += a * x[c] - b * y[c];
        im_sum += a * y[c] + b * x[c];
      }
      out[r] = part === "real" ? re_sum : im_sum;
    }
    if (!updates.has(target)) updates.set(target, Object.assign({}, target.data));
    updates.get(target)[column] = out;
    continue;
  }
  const v = products ? products_of(products, from[input[0]], from[input[1]]) : from[input];
  const w = weights === null ? null : from[weights];
  for (let r = 0; r < rows; r++) {
    let num = 0, den = 0;
    for (let c = 0; c < cols; c++) {
      const m = matrix[r * cols + c];
      if (w === null) { num += m * v[c]; } else { num += m * w[c] * v[c]; den += m * w[c]; }
    }
    out[r] = w === null ? num + offset[r] : num / den;
  }
  if (!updates.has(target)) updates.set(target, Object.assign({}, target.data));
  updates.get(target)[column] = out;
}
for (const [target, newdata] of updates) target.data = newdata;
if (moved) points.change.emit();
