// The row-major index of the current control values in the grid of frames (shared by
// frames.js and drag.js): a menu by its option, a slider by its nearest grid value.
function frame_index(controls, grids) {
  let index = 0;
  for (let c = 0; c < controls.length; c++) {
    const w = controls[c], grid = grids[c];
    let k = 0;
    if (w.options !== undefined) {
      k = grid.indexOf(w.value);
    } else {
      let best = Infinity;
      for (let j = 0; j < grid.length; j++) {
        const d = Math.abs(grid[j] - w.value);
        if (d < best) { best = d; k = j; }
      }
    }
    index = index * grid.length + k;
  }
  return index;
}
