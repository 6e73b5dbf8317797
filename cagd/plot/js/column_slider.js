// A slider that sets one entry of a column of the dragged points (a weight w_i, say);
// the drag callback on the points then redraws what follows from them.
// args: points, slider, column, index
const values = Array.from(points.data[column]);
values[index] = slider.value;
points.data = Object.assign({}, points.data, {[column]: values});
