// Column sliders moved: select the readout's line for their stops from the table cagd computed
// in Python for every combination (Figure.readout_table); the readout's link then shows it.
// No arithmetic but the row-major index of the stops.
// args: controls (the sliders, in the table's order), grids, codes (one per combination), texts, source
const text = texts[codes[frame_index(controls, grids)]];
if (source.data.text[0] !== text) source.data = Object.assign({}, source.data, {text: [text]});
