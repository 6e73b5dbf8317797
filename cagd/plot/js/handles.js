// A handle moved: find the nearest stop of every handle's track (a selection) and set the
// points' column to the running product 1, f_0, f_0 f_1, ... of the factors of those stops (a
// multiplication); the drag callback on the points follows. With `snap` (when the handle is
// released) the handles are also put on their stops; while the pointer moves they are left
// where it puts them, because the drag tool moves them by differences of pointer positions.
// args: handles, points, column, tracks_x, tracks_y, factors, snap
const hx = handles.data.x, hy = handles.data.y;
const x = [], y = [], product = [1];
let snapped = false;
for (let i = 0; i < hx.length; i++) {
  const tx = tracks_x[i], ty = tracks_y[i];
  let best = Infinity, k = 0;
  for (let j = 0; j < tx.length; j++) {
    const d = (tx[j] - hx[i]) ** 2 + (ty[j] - hy[i]) ** 2;
    if (d < best) { best = d; k = j; }
  }
  x.push(tx[k]); y.push(ty[k]);
  snapped = snapped || tx[k] !== hx[i] || ty[k] !== hy[i];
  product.push(product[i] * factors[i][k]);
}
if (snap && snapped) handles.data = Object.assign({}, handles.data, {x, y});
const old = points.data[column];
if (product.some((v, i) => v !== old[i])) points.data = Object.assign({}, points.data, {[column]: product});
