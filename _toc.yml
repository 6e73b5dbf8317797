# Table of contents (Jupyter Book 1.x): https://jupyterbook.org/en/stable/structure/toc.html
format: jb-book
root: book/intro
parts:
  - caption: Curves
    numbered: true
    chapters:
      - file: book/history
      - file: book/bernstein
      - file: book/bezier-curves
      - file: book/rational-curves
      - file: book/ph-curves
  - caption: Surfaces
    numbered: true
    chapters:
      - file: book/triangular-patches
      - file: book/triangle-bernstein
      - file: book/triangle-positivity
      - file: book/triangle-convexity
      - file: book/coons-surfaces
  - caption: Back matter
    chapters:
      - file: book/bibliography
