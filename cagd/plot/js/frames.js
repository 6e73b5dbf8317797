// A control moved: select the precomputed frame for the current control values (no
// arithmetic). A column of equal-length numbers is one float32 array holding every frame
// (row k = frame k, see static.pack_frames); other columns are a list with one entry per frame.
// args: controls, grids, packed [[source, column, stacked, length]], listed [[source, column, values]], sources
const get = (m, k) => (m instanceof Map ? m.get(k) : m[k]);
const k = frame_index(controls, grids);
const updates = new Map();
const put = (name, column, values) => {
  if (!updates.has(name)) updates.set(name, {});
  updates.get(name)[column] = values;
};
for (const [name, column, stacked, length] of packed)  // a view of row k, no copy
  put(name, column, new Float32Array(stacked.buffer, stacked.byteOffset + 4 * k * length, length));
for (const [name, column, values] of listed) put(name, column, values[k]);
for (const [name, data] of updates) {
  const source = get(sources, name);
  source.data = Object.assign({}, source.data, data);
}
