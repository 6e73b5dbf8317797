// A control moved: select the precomputed frame for the current control values. A column of
// equal-length numbers holds every frame as 16-bit codes (static.pack_frames): on a grid of
// levels between the column's least and greatest value, each frame as the difference from the
// frame before. They are added up once, the first time the column is shown (the same
// arithmetic as static.unpack_column); then a frame is a view of row k, no copy. Columns whose
// frames differ in length (an array, or a list of arrays, per frame) are the levels of all
// their values in order, cut into the frames' pieces (static.unpack_ragged). Other columns
// (text) are a list with one entry per frame.
// args: controls, grids, packed [[source, column, codes, length, lo, step]],
//       ragged [[source, column, codes, lo, step, lengths, counts]], listed [[source, column, values]],
//       sources
const get = (m, k) => (m instanceof Map ? m.get(k) : m[k]);
function unpacked(codes, length, lo, step) {
  if (codes.cagd_values === undefined) {
    const out = new Float64Array(codes.length), level = new Int32Array(length);
    for (let i = 0; i < codes.length; i++) {
      const j = i % length;
      level[j] = ((level[j] + codes[i] + 32768) & 0xFFFF) - 32768;  // the sum modulo 2^16
      out[i] = level[j] === -32768 ? NaN : lo + (level[j] + 32767) * step;
    }
    codes.cagd_values = out;
  }
  return codes.cagd_values;
}
function pieces(codes, lo, step, lengths, counts) {  // per frame: an array, or a list of arrays
  if (codes.cagd_frames === undefined) {
    const values = new Float64Array(codes.length);
    for (let i = 0; i < codes.length; i++)
      values[i] = codes[i] === -32768 ? NaN : lo + (codes[i] + 32767) * step;
    const frames = [];
    let at = 0, piece = 0;
    const next = () => { const a = values.subarray(at, at + lengths[piece]); at += lengths[piece++]; return a; };
    for (const c of counts) {
      if (c < 0) frames.push(next());
      else { const list = []; for (let j = 0; j < c; j++) list.push(next()); frames.push(list); }
    }
    codes.cagd_frames = frames;
  }
  return codes.cagd_frames;
}
const k = frame_index(controls, grids);
const updates = new Map();
const put = (name, column, values) => {
  if (!updates.has(name)) updates.set(name, {});
  updates.get(name)[column] = values;
};
for (const [name, column, codes, length, lo, step] of packed)
  put(name, column, unpacked(codes, length, lo, step).subarray(k * length, (k + 1) * length));
for (const [name, column, codes, lo, step, lengths, counts] of ragged)
  put(name, column, pieces(codes, lo, step, lengths, counts)[k]);
for (const [name, column, values] of listed) put(name, column, values[k]);
for (const [name, data] of updates) {
  const source = get(sources, name);
  source.data = Object.assign({}, source.data, data);
}
