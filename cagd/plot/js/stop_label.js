// A slider with extra stops moves over their indices: show the stop's value instead, as
// figure.stop_label() writes it in Python (4 significant digits).
// args: values
const v = values[Math.round(tick)];
return Number(v.toPrecision(4)).toString();
