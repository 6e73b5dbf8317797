// Accessible names for the figures' Bokeh sliders. BokehJS draws a slider's handle (the
// element with role="slider" that takes the keyboard) inside the widget's shadow DOM with no
// name, so a screen reader announced "slider, 3" instead of "degree n, 3". Once the page's
// figures are drawn, every handle gets its slider's title as aria-label. BokehJS renders the
// figures asynchronously, so this looks again a few times until no new handle appears.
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
  let last = -1, steady = 0, tries = 0;
  function again() {
    const named = nameHandles();
    steady = named === last ? steady + 1 : 0;
    last = named;
    if (steady < 4 && ++tries < 60) setTimeout(again, 250);
  }
  if (document.readyState === "loading") document.addEventListener("DOMContentLoaded", again);
  else again();
  document.addEventListener("focusin", nameHandles);  // a widget redrawn later is named on focus
})();
