"""cagd — the mathematics of the book *From Bernstein to Bézier*, in numpy.

Modules
-------
bernstein   polynomials and curves in Bernstein form: basis, evaluation, de Casteljau,
            derivatives, degree elevation, power-basis conversion, products
operator    the Bernstein operator B^n f, its iterates, Kosmak's difference
positivity  positivity tests and certificates by degree elevation
curves      Bézier curves in R^d: hodograph, curvature, subdivision, restriction, hulls
planar      planar curves: convex polygons and curves, inflections, cusps, loops of cubics
splines     geometric joins (GC0-GC2) and C^r splines of Bézier segments over knots
rational    rational Bézier curves: weights, homogeneous form, Farin points, exact arcs
ph          planar Pythagorean-hodograph curves: complex preimage, exact arc length, rational
            offsets, PH cubic polygons, Hermite interpolation by PH quintics
circle      the quarter-circle study and the shape classification of planar cubics
barycentric area (barycentric) coordinates w.r.t. a triangle, the 7 sign regions, change of
            the coordinate triangle
triangular  Bézier triangular patches and B-nets: basis, evaluation, de Casteljau, tangent
            planes, subdivision, degree elevation; the Bernstein operator on a triangle
patch_positivity
            positivity of triangular patches: Wang–Liu, the complete quadratic decision,
            certificates by subdivision
convexity   convexity of triangular patches: directional derivatives, D1, D2, D3, convex and
            weakly convex B-nets, net lines, C^r joins across an edge, Grandine's obstruction
copositive  copositive matrices: the 2 x 2 and Hadeler's 3 x 3 criteria, the reduction on the
            simplex, an exact decision for any n with a witness
coons       Coons surfaces: parametric patches, Coons' notation (CoonsData), the ruled surface,
            bilinear, cubic and quintic Hermite blending with their matrix forms, the bicubic
            patch of the corner-information matrix, G1 joins
tensor      tensor-product Bézier patches: evaluation, de Casteljau, degree elevation, partial
            derivatives and normals, conversion from and to the bicubic Coons (Hermite) form
plot        Bokeh figures of the book (imports bokeh; the modules above need numpy only)
"""

from . import (
    barycentric,
    bernstein,
    circle,
    convexity,
    coons,
    copositive,
    curves,
    operator,
    patch_positivity,
    ph,
    planar,
    positivity,
    rational,
    splines,
    tensor,
    triangular,
)

__all__ = [
    "barycentric",
    "bernstein",
    "circle",
    "convexity",
    "coons",
    "copositive",
    "curves",
    "operator",
    "patch_positivity",
    "ph",
    "planar",
    "positivity",
    "rational",
    "splines",
    "tensor",
    "triangular",
]
__version__ = "0.1.0"
