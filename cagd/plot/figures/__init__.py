"""The figures of the book, one module per page, named after the page (``book/<page>.md``).

A page imports its module, ``from cagd.plot.figures import bezier_curves as figures``, and
shows ``figures.<builder>()``. Importing a module registers its builders under their figure
ids (:data:`cagd.plot.REGISTRY`) without building any figure.
"""

from . import bernstein, bezier_curves, coons_surfaces, ph_curves, rational_curves, triangle_bernstein, triangle_convexity, triangle_positivity, triangular_patches

#: page of the book (book/<page>.md) -> its module of figures
PAGES = {"bernstein": bernstein, "bezier-curves": bezier_curves, "rational-curves": rational_curves, "ph-curves": ph_curves,
         "triangular-patches": triangular_patches, "triangle-bernstein": triangle_bernstein,
         "triangle-positivity": triangle_positivity, "triangle-convexity": triangle_convexity,
         "coons-surfaces": coons_surfaces}

__all__ = ["PAGES", "bernstein", "bezier_curves", "coons_surfaces", "ph_curves", "rational_curves", "triangle_bernstein", "triangle_convexity", "triangle_positivity",
           "triangular_patches"]
