// Redraw speed (book/assets/cagd.css): once the page is laid out in full, with every formula
// typeset, let the browser skip drawing the blocks of text that are off the screen. Each block
// then keeps the size it was drawn at, so nothing on the page moves.
(function () {
  "use strict";
  const frames = () => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
  async function skipOffscreen() {
    const mathjax = window.MathJax && window.MathJax.startup && window.MathJax.startup.promise;
    if (mathjax) await mathjax;
    await frames();  // the typeset page drawn once: its blocks' sizes are remembered
    document.documentElement.classList.add("cagd-skip-offscreen");
  }
  // MathJax's loader is deferred: look for it once the document is parsed and loaded
  if (document.readyState === "complete") skipOffscreen();
  else window.addEventListener("load", skipOffscreen);
})();
