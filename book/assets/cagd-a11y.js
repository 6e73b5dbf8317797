// Keyboard access to the figures (loaded on every page with a figure).
//
// 1. Accessible names for the figures' Bokeh sliders. BokehJS draws a slider's handle (the
// element with role="slider" that takes the keyboard) inside the widget's shadow DOM with no
// name, so a screen reader announced "slider, 3" instead of "degree n, 3". Once the page's
// figures are drawn, every handle gets its slider's title as aria-label. BokehJS renders the
// figures asynchronously, so this looks again a few times until no new handle appears.
//
// 2. Draggable points from the keyboard. For every point-drag tool of a figure, a small panel
// under the plot chooses a point and moves it with four buttons (Tab to them, Enter or Space
// to press). A move sets the points' data as a mouse drag does, so the figure's own drag code
// (js/drag.js, js/handles.js, the 3-D lift) recomputes the figure from cagd's matrices. A point
// on a track of stops (a Farin point) goes on to the next stop in that direction.
(function () {
  "use strict";
  function views() {
    const out = [];
    const index = window.Bokeh && window.Bokeh.index;
    if (!index) return out;
    const stack = [...(index.roots || Object.values(index))];
    while (stack.length) {
      const view = stack.pop();
      out.push(view);
      if (view.child_views) stack.push(...view.child_views);
    }
    return out;
  }
  function nameHandles() {
    let named = 0;
    for (const view of views()) {
      const title = view.model && typeof view.model.title === "string" ? view.model.title : "";
      if (!view.slider_el || !title) continue;
      for (const handle of view.slider_el.querySelectorAll('[role="slider"]')) {
        if (handle.getAttribute("aria-label") !== title) handle.setAttribute("aria-label", title);
        named += 1;
      }
    }
    return named;
  }
  const STEPS = 40;  // a move is 1/40 of the plot's width or height
  const ARROWS = [["left", "\u2190", -1, 0], ["up", "\u2191", 0, 1], ["down", "\u2193", 0, -1],
                  ["right", "\u2192", 1, 0]];
  const done = new WeakSet();

  function enclosingFigure(el) {  // up through the shadow roots BokehJS draws its views in
    while (el) {
      const figure = el.closest("figure.cagd-figure");
      if (figure) return figure;
      el = el.getRootNode().host || null;
    }
    return null;
  }

  function dragTools() {  // [tool, renderer, plot, figure element]
    const out = [];
    for (const view of views()) {
      const plot = view.model;
      if (!plot || !plot.toolbar || !view.el) continue;
      for (const tool of plot.toolbar.tools) {
        const type = tool.type || (tool.constructor && tool.constructor.__qualified__);
        if (type !== "PointDrawTool" || done.has(tool)) continue;
        const figure = enclosingFigure(view.el);
        for (const renderer of tool.renderers) if (figure) out.push([tool, renderer, plot, figure]);
      }
    }
    return out;
  }

  const settled = () => new Promise((resolve) => setTimeout(resolve, 40));  // the figure's callbacks run

  async function move(renderer, plot, index, dx, dy) {
    const source = renderer.data_source;
    const xs = renderer.glyph.x.field, ys = renderer.glyph.y.field;
    const width = (plot.x_range.end - plot.x_range.start) / STEPS;
    const height = (plot.y_range.end - plot.y_range.start) / STEPS;
    const x0 = source.data[xs][index], y0 = source.data[ys][index];
    for (let k = 1; k <= 24; k++) {  // a point on stops snaps back until the step reaches the next stop
      const data = Object.assign({}, source.data);
      data[xs] = Array.from(data[xs]); data[ys] = Array.from(data[ys]);
      data[xs][index] = x0 + k * dx * width;
      data[ys][index] = y0 + k * dy * height;
      source.cagd_moved = true;  // moved by the reader (js/stop_handles.js acts only then)
      source.data = data;  // "change" and "data": what a drag and its release signal
      await settled();  // (the callbacks that snap a point run after this one returns)
      if (source.data[xs][index] !== x0 || source.data[ys][index] !== y0) return true;
    }
    return false;
  }

  function addPanel([tool, renderer, plot, figure]) {
    done.add(tool);
    const title = (plot.title && plot.title.text) || "the plot";
    const n = renderer.data_source.get_length() || 0;
    // a plot with two kinds of draggable points (end points and tangent handles) gets a panel
    // for each, named after its source ("figure id/tangent handles")
    const what = tool.renderers.length > 1 ? (renderer.data_source.name || "").split("/").pop() : "";
    const panel = document.createElement("div");
    panel.className = "cagd-keys";
    panel.dataset.source = renderer.data_source.name || "";
    panel.setAttribute("role", "group");
    panel.setAttribute("aria-label", `move the ${what || "points"} of ${title} from the keyboard`);
    const label = document.createElement("label");
    label.textContent = what ? `Keyboard, ${what}: point ` : "Keyboard: point ";
    const select = document.createElement("select");
    for (let i = 0; i < n; i++) select.add(new Option(String(i), String(i)));  // b_0, b_1, ...: numbered from 0
    label.appendChild(select);
    panel.appendChild(label);
    for (const [name, arrow, dx, dy] of ARROWS) {
      const button = document.createElement("button");
      button.type = "button";
      button.textContent = arrow;
      button.dataset.direction = name;
      button.setAttribute("aria-label", `move the point ${name}`);
      button.addEventListener("click", async () => {
        panel.dataset.busy = "true";  // (the browser tests wait for the move to settle)
        try { await move(renderer, plot, Number(select.value), dx, dy); } finally { delete panel.dataset.busy; }
      });
      panel.appendChild(button);
    }
    const caption = figure.querySelector("figcaption");
    figure.insertBefore(panel, caption);
  }

  let last = -1, steady = 0, tries = 0;
  function again() {
    dragTools().forEach(addPanel);
    const named = nameHandles();
    steady = named === last ? steady + 1 : 0;
    last = named;
    if (steady < 4 && ++tries < 60) setTimeout(again, 250);
  }
  if (document.readyState === "loading") document.addEventListener("DOMContentLoaded", again);
  else again();
  // a widget redrawn later is named on focus; not when a keyboard panel's button takes focus
  // (a panel is no slider, and looking over every slider there slowed each move by ~8 ms)
  document.addEventListener("focusin", (event) => {
    if (!(event.target.closest && event.target.closest(".cagd-keys"))) nameHandles();
  });
})();
