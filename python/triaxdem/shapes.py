"""Grain shapes of "model 1": rigid clusters of overlapping spheres (paper's Table I, Fig. 14).

Definitions (the paper's three indexes, made precise here)
-----------------------------------------------------------
A cluster is k spheres (centres ``x`` k x 3, radii ``r``); it is one rigid
grain, and its volume V is the volume of the UNION of its spheres (overlaps
counted once), its mass distribution the union's at uniform density.

* aspect index ``a`` = largest / smallest extent of the union along its
  principal axes of inertia. The extent along a unit vector u is the exact
  caliper width max_i(x_i.u + r_i) - min_i(x_i.u - r_i). Where principal
  moments coincide (to 1e-3 relative; symmetric clusters), the axes are not
  unique and are laid along the longest diameters: the first axis of a
  degenerate eigenspace is the direction within it in which the union is
  widest, the next the widest direction orthogonal to that, ... (exact, from
  the sphere pairs; :func:`principal_frame`). The rule is intrinsic (it does
  not depend on how the cluster is stored or rotated). It gives a = 1 for
  the octahedral clusters 'c' (= C6) and 'h' -- cubic symmetry, isotropic
  inertia, the widest directions are the three arm axes with equal extents --
  while the maximum / minimum Feret width would give 1.27 for C6 instead of
  the paper's 1.0, which is why the principal-axes rule is used.
* ``c1`` = volume of the smallest sphere enclosing the cluster / V. The
  smallest ball enclosing a set of balls, solved as a convex programme
  (:func:`enclosing_sphere`).
* ``c2`` = volume of the convex hull of the union / V (:func:`hull_volume`).

Grain diameter and normalisation
--------------------------------
``SHAPES`` are scaled so that the GRAIN DIAMETER d = diameter of the smallest
enclosing sphere is 1, centre of mass at the origin, body axes = principal
axes = the axes of ``a`` with x the longest extent. Reasons: the grading's d
then bounds the grain (a cluster of size d fits in a sphere of diameter d,
as needed when grains are first put on the paper's regular 10 mm grid with
d <= 7.5 mm without overlaps); it is the cluster's overall size (the
caption of Fig. 14 calls d the grain diameter; the drawing itself is not
in our copy of the paper); and for every shape here it equals the longest
extent (the length along x). The volume-equivalent diameter (6V/pi)^(1/3)
is reported beside it (``solver/shapes/cluster_shapes.yaml``) for
conversions.

Accuracy (all checked in tests/python/test_shapes.py)
-----------------------------------------------------
* V, centre of mass, inertia: lines parallel to z on a 480 x 480 x-y grid,
  the union of each line's intervals formed exactly and integrated in closed
  form; midpoint rule across the lines. Relative error < 1e-4 (single sphere
  4e-6; halving the grid changes no shape's V by more than 1e-4).
* enclosing sphere: exact to ~1e-9 (optimality verified: the centre lies in
  the convex hull of the touching spheres' centres).
* hull: inscribed and circumscribed polytopes from 6000 Fibonacci points per
  sphere (covering angle 0.035 rad) bracket the true hull; c2 is the
  midpoint, error < 0.1 % (half the bracket) for every shape.
* a: caliper widths in closed form; for the stored shapes the axes are the
  coordinate axes (exact by symmetry), so a is exact; for a cluster in an
  arbitrary orientation the principal axes come from the quadrature and a
  is good to ~1e-5.
So c1 is good to ~1e-4 and c2 to ~1e-3: far inside the 3 % asked.

The shapes (k spheres; sizes are the SHAPE_PARAMS, before normalisation)
------------------------------------------------------------------------
Fitted by :mod:`triaxdem.shape_search` (deterministic least squares on a few
parameters per family); computed (a, c1, c2) vs Table I:

====  ==  ===========================================  ==========================  ================
name  k   arrangement                                  computed a / c1 / c2        Table I
====  ==  ===========================================  ==========================  ================
a     1   one sphere                                   1 / 1 / 1                   1 / 1 / 1
b     5   evenly spaced tapered chain on x (spindle):  2.000 / 4.150 / 1.040       2 / 4.15 / 1.04
          radii 1, 0.940, 0.472 at 0, +-0.764, +-1.528
c     6   C6: six equal spheres at +-r on the x, y, z  1.000 / 1.669 / 1.141       1 / 1.67 / 1.14
          axes (each touches the centre)
d     5   flat cross: 4 arms of radius r at +-r on x   2.000 / 2.258 / 1.151       2 / 2.26 / 1.15
          and y, hub 0.588 r (r = 1.1575)
e     7   chain of 3 on x (1 at 0, 0.914 at +-1.086)   2.000 / 2.950 / 1.050       2 / 2.95 / 1.05
          plus 4 of radius 0.914 at (+-0.543, +-0.383, 0)
f     13  flat lens: hub 1, ring of 6 (0.844 at        1.9996 / 2.074 / 1.045      2 / 2.08 / 1.03
          1.156, on x) and ring of 6 (0.899 at 0.942,
          turned 30 deg), radii inscribed in an oblate
          spheroid of semi-axes 2.37 x 2.37 x 1
g     5   flat cross: hub 1, x arms 0.779 at +-0.971,  1.750 / 2.810 / 1.110       1.75 / 2.81 / 1.11
          y arms 0.779 at +-0.660
h     7   hub 2.863 with six unit knobs at +-3.012 on  1.000 / 2.350 / 1.200       1 / 2.35 / 1.2
          the x, y, z axes
i     5   evenly spaced tapered chain on x (needle):   2.700 / 11.931 / 1.300      2.7 / 11.93 / 1.3
          radii 1, 0.655, 0.497 at 0, +-1.101, +-2.203
C6    6   = c                                          1.000 / 1.669 / 1.141       1.0 / 1.67 / 1.14
====  ==  ===========================================  ==========================  ================

Why these families. Two equal touching spheres give (2, 4, 1.25); a convex
body with a = 2 needs V_enc / V_hull = c1 / c2: 3.99 for 'b' (a 2:1:1
prolate spheroid has exactly 4 -> a tapered, nearly convex chain), 2.81 for
'e' (triaxial ~2:1.4:1 -> chain plus side spheres), ~2.0 for 'd' and 'f'
(2:2:1 oblate -> flat clusters). A straight chain can never go below
c1 = 3.2 at a = 2 (its union lies inside the spherocylinder), so 'd', 'e',
'f' must be flat or branched. C6 with the spheres at distance equal to their
radius reproduces the paper's (1.0, 1.67, 1.14) exactly with no fitting.
'f' is the one shape off by more than 0.3 %: c2 = 1.045 vs 1.03 (+1.4 %):
a 2:2:1 lens made of spheres with centres in one plane keeps dimples
between the spheres; two staggered rings of six were the best of the
families tried (single rings of 6-16, staggered / zig-zag double rings),
all of which stay at c2 >= 1.045 for c1 ~ 2.07.

The mixtures (three shapes, 1/3 each; Table I gives their mean indexes)
----------------------------------------------------------------------
From the Table I values, mean = (sum of the three rows) / 3:

* A = a, b, c: a (1 + 2 + 1)/3 = 1.333, c1 (1 + 4.15 + 1.67)/3 = 2.273,
  c2 (1 + 1.04 + 1.14)/3 = 1.060  vs table 1.33 / 2.27 / 1.06;
* B = d, e, f: a (2 + 2 + 2)/3 = 2, c1 (2.26 + 2.95 + 2.08)/3 = 2.430,
  c2 (1.15 + 1.05 + 1.03)/3 = 1.077  vs 2 / 2.43 / 1.08;
* C = g, h, i: a (1.75 + 1 + 2.7)/3 = 1.817, c1 (2.81 + 2.35 + 11.93)/3 =
  5.697, c2 (1.11 + 1.2 + 1.3)/3 = 1.203  vs 1.81 / 5.69 / 1.2.

Of the 84 triples of a-i these are the only ones whose means are within
3 % of a mixture row on all three indexes (checked in the tests), and they
are the table's rows taken in order (each mixture of Fig. 14 has three
shapes). With the computed indexes the means are A 1.333 / 2.273 / 1.060,
B 2.000 / 2.428 / 1.082, C 1.817 / 5.697 / 1.203.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

# --------------------------------------------------------------------------- numerics

#: x-y quadrature cells per axis for the union integrals (see :func:`union_moments`).
UNION_GRID = 480
#: points sampled on every member sphere for the convex hull (see :func:`hull_volume`).
HULL_POINTS = 6000
#: relative tolerance under which principal moments count as equal (degenerate axes).
DEGENERACY_RTOL = 1e-3


def _as_cluster(centres, radii):
    x = np.atleast_2d(np.asarray(centres, dtype=float))
    r = np.atleast_1d(np.asarray(radii, dtype=float))
    if x.shape != (r.size, 3):
        raise ValueError(f"centres must be k x 3 and radii k; got {x.shape} and {r.shape}")
    if np.any(r <= 0):
        raise ValueError("radii must be positive")
    return x, r


class UnionMoments(NamedTuple):
    volume: float
    centre: np.ndarray  # centre of mass (3,)
    inertia: np.ndarray  # inertia tensor about the centre of mass, per unit density (3, 3)


def union_moments(centres, radii, n=UNION_GRID, chunk=20000) -> UnionMoments:
    """Volume, centre of mass and inertia tensor of the union of spheres (density 1).

    Every line parallel to z through the midpoint of an ``n`` x ``n`` grid of
    cells covering the cluster's x-y bounding box meets the spheres in
    intervals; their union is formed exactly (sort by entry, sweep with the
    running maximum of the exits) and 1, z and z**2 are integrated over it
    in closed form. Only the x-y quadrature is approximate (midpoint rule);
    the integrand is continuous with square-root edges, so the error falls
    like n**-1.5 or faster: at the default n the volume of a single sphere
    is within 2e-6 and the union of any cluster here within 1e-4 (relative,
    checked by halving the cells, see the tests).
    """
    x, r = _as_cluster(centres, radii)
    lo = (x[:, :2] - r[:, None]).min(axis=0)
    hi = (x[:, :2] + r[:, None]).max(axis=0)
    h = (hi - lo) / n
    gx = lo[0] + h[0] * (np.arange(n) + 0.5)
    gy = lo[1] + h[1] * (np.arange(n) + 0.5)
    X, Y = np.meshgrid(gx, gy, indexing="ij")
    X = X.ravel()
    Y = Y.ravel()
    acc = np.zeros(10)  # m, Sx, Sy, Sz, Sxx, Syy, Szz, Sxy, Sxz, Syz
    far = -1e30
    for s in range(0, X.size, chunk):
        px = X[s : s + chunk, None]
        py = Y[s : s + chunk, None]
        rho2 = (px - x[None, :, 0]) ** 2 + (py - x[None, :, 1]) ** 2
        half = np.sqrt(np.clip(r[None, :] ** 2 - rho2, 0.0, None))
        hit = rho2 < r[None, :] ** 2
        a = np.where(hit, x[None, :, 2] - half, far)
        b = np.where(hit, x[None, :, 2] + half, far)
        order = np.argsort(a, axis=1)
        a = np.take_along_axis(a, order, axis=1)
        b = np.take_along_axis(b, order, axis=1)
        run = np.maximum.accumulate(b, axis=1)
        prev = np.concatenate([np.full((a.shape[0], 1), far), run[:, :-1]], axis=1)
        start = np.maximum(a, prev)
        keep = b > start
        z0 = np.where(keep, start, 0.0)
        z1 = np.where(keep, b, 0.0)
        L = (z1 - z0).sum(axis=1)
        Z1 = ((z1**2 - z0**2) / 2).sum(axis=1)
        Z2 = ((z1**3 - z0**3) / 3).sum(axis=1)
        px = px[:, 0]
        py = py[:, 0]
        acc += np.array(
            [
                L.sum(),
                (px * L).sum(),
                (py * L).sum(),
                Z1.sum(),
                (px * px * L).sum(),
                (py * py * L).sum(),
                Z2.sum(),
                (px * py * L).sum(),
                (px * Z1).sum(),
                (py * Z1).sum(),
            ]
        )
    acc *= h[0] * h[1]
    m = acc[0]
    c = acc[1:4] / m
    # second moments about the centre of mass
    S = np.array(
        [
            [acc[4], acc[7], acc[8]],
            [acc[7], acc[5], acc[9]],
            [acc[8], acc[9], acc[6]],
        ]
    ) - m * np.outer(c, c)
    inertia = np.trace(S) * np.eye(3) - S
    return UnionMoments(m, c, inertia)


def union_volume(centres, radii, n=UNION_GRID) -> float:
    """Volume of the union of the spheres (overlaps counted once); see :func:`union_moments`."""
    return union_moments(centres, radii, n=n).volume


# --------------------------------------------------------------------------- enclosing sphere


def _hull_distance(p, pts):
    """Distance from ``p`` to the convex hull of the rows of ``pts`` (non-negative least squares)."""
    from scipy.optimize import nnls

    w = 1e3 * (1.0 + np.abs(pts).max())  # weight of the row that enforces sum(lambda) = 1
    A = np.vstack([pts.T, np.full((1, pts.shape[0]), w)])
    lam, _ = nnls(A, np.r_[p, w])
    return float(np.linalg.norm(pts.T @ lam - p))


def enclosing_sphere(centres, radii, tol=1e-12):
    """Smallest sphere that contains every member sphere: (centre, radius).

    Solves the convex problem  min_c max_i |c - x_i| + r_i  as
    ``min R  s.t.  R - r_i - |c - x_i| >= 0`` with SLSQP (start: the centre of
    the axis-aligned bounding box), then checks the optimality condition: the
    centre must lie in the convex hull of the centres of the active (touching)
    spheres, which is what makes the minimum unique (it is the minimal ball
    enclosing a set of balls). The radius is exact to ~1e-10 relative.
    """
    from scipy.optimize import minimize

    x, r = _as_cluster(centres, radii)
    if x.shape[0] == 1:
        return x[0].copy(), float(r[0])
    c0 = 0.5 * ((x - r[:, None]).min(axis=0) + (x + r[:, None]).max(axis=0))

    def far(c):
        return np.sqrt(((c[None, :] - x) ** 2).sum(axis=1) + 1e-300) + r

    R0 = far(c0).max()
    scale = R0  # work in units of the first guess so that SLSQP's tolerances are relative

    def gap(v):  # >= 0 when every sphere is inside the ball (v = centre, radius; scaled)
        return v[3] - far(v[:3] * scale) / scale

    def gap_jac(v):
        c = v[:3] * scale
        unit = (c[None, :] - x) / np.clip(far(c) - r, 1e-300, None)[:, None]
        return np.hstack([-unit, np.ones((x.shape[0], 1))])

    res = minimize(
        lambda v: v[3],
        np.r_[c0 / scale, R0 / scale],
        jac=lambda v: np.array([0.0, 0.0, 0.0, 1.0]),
        constraints=[{"type": "ineq", "fun": gap, "jac": gap_jac}],
        method="SLSQP",
        options={"ftol": tol, "maxiter": 500},
    )
    c = res.x[:3] * scale
    R = far(c).max()
    if _hull_distance(c, x[far(c) > R * (1 - 1e-7)]) > 1e-6 * R:
        # not optimal to the check's tolerance: polish with Nelder-Mead from there
        nm = minimize(
            lambda cc: far(cc).max(),
            c,
            method="Nelder-Mead",
            options={"xatol": 1e-12 * scale, "fatol": 1e-14 * scale, "maxiter": 20000},
        )
        if nm.fun < R:
            c, R = nm.x, float(nm.fun)
    return c, float(R)


# --------------------------------------------------------------------------- convex hull


def fibonacci_sphere(n):
    """``n`` nearly uniform unit vectors (golden-angle spiral), deterministic."""
    i = np.arange(n) + 0.5
    z = 1 - 2 * i / n
    phi = np.pi * (1 + 5**0.5) * i
    s = np.sqrt(1 - z * z)
    return np.column_stack([s * np.cos(phi), s * np.sin(phi), z])


def covering_cosine(directions):
    """cos θ, θ = covering radius of unit vectors: every unit vector is within θ of one of them.

    The covering radius is the largest angular circumradius of the spherical
    Delaunay triangles, whose planes are the facets of the directions' convex
    hull; a facet at distance d from the origin has circumradius arccos d.
    """
    from scipy.spatial import ConvexHull

    return float((-ConvexHull(directions).equations[:, 3]).min())


class HullVolume(NamedTuple):
    volume: float  # best estimate, the midpoint of the bracket
    lower: float
    upper: float

    @property
    def rel_error(self):
        """Half-width of the bracket relative to the estimate (a strict bound)."""
        return 0.5 * (self.upper - self.lower) / self.volume


def hull_volume(centres, radii, n=HULL_POINTS) -> HullVolume:
    """Volume of the convex hull of the union of spheres, bracketed.

    The hull of a union of spheres is not a polytope. ``n`` directions
    (:func:`fibonacci_sphere`) with covering radius θ are put on every sphere:

    * lower bound: the polytope spanned by the points x_i + r_i d_j lies
      inside the true hull;
    * upper bound: every facet of the hull of the directions is at distance
      >= cos θ from the origin, so the polytope spanned by
      x_i + (r_i / cos θ) d_j contains sphere i, hence the whole true hull.

    Points that lie inside another member sphere (shrunk by cos θ for the
    lower polytope, unshrunk for the upper one) are inside that sphere's own
    polytope, so dropping them changes neither polytope. The estimate is the
    midpoint, its error at most half the bracket: with the default n,
    θ ≈ 0.035 rad and the half-width is < 0.1 % for every shape here.
    """
    from scipy.spatial import ConvexHull

    x, r = _as_cluster(centres, radii)
    d = fibonacci_sphere(n)
    cos_t = covering_cosine(d)

    def polytope(scale, keep_depth):
        pts = (x[:, None, :] + (r * scale)[:, None, None] * d[None, :, :]).reshape(-1, 3)
        owner = np.repeat(np.arange(x.shape[0]), n)
        dist = np.sqrt(((pts[:, None, :] - x[None, :, :]) ** 2).sum(axis=2))
        inside = dist < (r * keep_depth)[None, :]
        inside[np.arange(pts.shape[0]), owner] = False
        return ConvexHull(pts[~inside.any(axis=1)]).volume

    lower = polytope(1.0, cos_t)
    upper = polytope(1.0 / cos_t, 1.0)
    return HullVolume(0.5 * (lower + upper), lower, upper)


# --------------------------------------------------------------------------- axes and aspect


def _widest_pair_direction(x, r, basis):
    """Unit vector in span(basis) along which the union is widest, and that width (exact).

    The caliper width along u is max_ij (x_i - x_j).u + r_i + r_j, so over the
    unit vectors u of a subspace with projector P its maximum is
    max_ij |P (x_i - x_j)| + r_i + r_j, attained at u = P (x_i - x_j) / |...|.
    Ties (symmetric clusters) go to the first pair in index order; symmetric
    ties give the same aspect index.
    """
    P = basis @ basis.T
    d = (x[:, None, :] - x[None, :, :]) @ P  # projected differences, k x k x 3
    n = np.linalg.norm(d, axis=2)
    w = n + r[:, None] + r[None, :]
    best = np.flatnonzero(w.ravel() >= w.max() - 1e-12 * w.max())
    for idx in best:  # first tie with a usable direction
        i, j = divmod(int(idx), len(r))
        if n[i, j] > 1e-9 * w.max():
            return d[i, j] / n[i, j], float(w[i, j])
    return basis[:, 0], float(w.max())  # the widest pair is one sphere: any direction


def principal_frame(inertia, centres=None, radii=None, rtol=DEGENERACY_RTOL):
    """Principal axes of inertia (columns of a rotation matrix) and the principal moments.

    Where moments coincide to ``rtol`` (relative to the largest), the axes in
    that eigenspace are not unique; the rule (needs the cluster) is then:
    the first axis is the direction of the largest caliper width of the
    union within the eigenspace, the next one the largest width within the
    eigenspace orthogonal to it, and so on. That is, a degenerate frame is
    laid along the cluster's longest diameters (for the octahedral clusters
    the arm axes, for the flat 4-fold cross its arms). Without a cluster the
    eigenvectors of ``numpy.linalg.eigh`` are returned as they come.
    """
    w, v = np.linalg.eigh(inertia)
    groups = []
    for i in range(3):
        if groups and abs(w[i] - w[groups[-1][-1]]) <= rtol * abs(w).max():
            groups[-1].append(i)
        else:
            groups.append([i])
    axes = []
    for g in groups:
        basis = v[:, g]
        if len(g) == 1 or centres is None:
            axes.extend(basis.T)
            continue
        x, r = _as_cluster(centres, radii)
        for _ in range(len(g) - 1):
            u, _w = _widest_pair_direction(x, r, basis)
            axes.append(u)
            # the rest of the eigenspace: orthogonal complement of u within span(basis)
            rest = basis - np.outer(u, u @ basis)
            q, sv, _ = np.linalg.svd(rest, full_matrices=False)
            basis = q[:, : basis.shape[1] - 1]
        axes.append(basis[:, 0])
    R = np.column_stack(axes)
    if np.linalg.det(R) < 0:
        R[:, -1] *= -1
    moments = np.array([R[:, j] @ inertia @ R[:, j] for j in range(3)])
    return R, moments


def extents(centres, radii, axes):
    """Extent (caliper width) of the union along each column of ``axes`` (exact)."""
    x, r = _as_cluster(centres, radii)
    p = x @ axes
    return (p + r[:, None]).max(axis=0) - (p - r[:, None]).min(axis=0)


def aspect_index(centres, radii, inertia=None):
    """Aspect index a: largest / smallest extent of the union along its principal axes of inertia.

    The extents are the exact caliper widths of the union of spheres along
    the three principal axes of the union's inertia tensor (uniform density);
    for degenerate moments the axes are laid along the longest diameters
    as in :func:`principal_frame`.
    """
    if inertia is None:
        inertia = union_moments(centres, radii).inertia
    R, _ = principal_frame(inertia, centres, radii)
    e = extents(centres, radii, R)
    return float(e.max() / e.min())


class Indexes(NamedTuple):
    a: float
    c1: float
    c2: float
    volume: float  # union volume
    centre: np.ndarray  # centre of mass
    inertia: np.ndarray  # inertia tensor about the centre of mass, density 1
    enclosing_centre: np.ndarray
    enclosing_radius: float
    hull: HullVolume
    extents: np.ndarray  # along the principal axes used for a
    axes: np.ndarray  # principal axes (columns)


def shape_indexes(centres, radii, n_union=UNION_GRID, n_hull=HULL_POINTS) -> Indexes:
    """Aspect index a and convexity indexes c1, c2 of a cluster, with the quantities behind them.

    c1 = (4/3) π R_enc**3 / V_union, c2 = V_hull / V_union.
    """
    x, r = _as_cluster(centres, radii)
    um = union_moments(x, r, n=n_union)
    R, _ = principal_frame(um.inertia, x, r)
    e = extents(x, r, R)
    ce, Re = enclosing_sphere(x, r)
    hv = hull_volume(x, r, n=n_hull)
    return Indexes(
        a=float(e.max() / e.min()),
        c1=float(4 / 3 * np.pi * Re**3 / um.volume),
        c2=float(hv.volume / um.volume),
        volume=um.volume,
        centre=um.centre,
        inertia=um.inertia,
        enclosing_centre=ce,
        enclosing_radius=Re,
        hull=hv,
        extents=e,
        axes=R,
    )


# --------------------------------------------------------------------------- building blocks
# Each returns (centres k x 3, radii k); :func:`cluster` joins them.


def central(r):
    """One sphere of radius ``r`` at the origin."""
    return np.zeros((1, 3)), np.array([float(r)])


def axial_pair(axis, s, r):
    """Two spheres of radius ``r`` at +-s on coordinate axis ``axis`` (0 = x, 1 = y, 2 = z)."""
    x = np.zeros((2, 3))
    x[0, axis], x[1, axis] = s, -s
    return x, np.full(2, float(r))


def planar_quad(u, v, r):
    """Four spheres of radius ``r`` at (+-u, +-v, 0)."""
    x = np.array([[su * u, sv * v, 0.0] for su in (1, -1) for sv in (1, -1)])
    return x, np.full(4, float(r))


def ring(m, s, r, phase_deg=0.0):
    """``m`` spheres of radius ``r`` evenly on a circle of radius ``s`` in the x-y plane."""
    t = np.radians(phase_deg) + 2 * np.pi * np.arange(m) / m
    return np.column_stack([s * np.cos(t), s * np.sin(t), np.zeros(m)]), np.full(m, float(r))


def cluster(*parts):
    """Join building blocks into one cluster (centres, radii)."""
    return (np.vstack([p[0] for p in parts]), np.concatenate([p[1] for p in parts]))


# --------------------------------------------------------------------------- the shapes

#: Table I of the paper: (a, c1, c2) per grain shape; C6 is the cluster of section 3.1 (= 'c').
TABLE_I = {
    "a": (1.0, 1.0, 1.0),
    "b": (2.0, 4.15, 1.04),
    "c": (1.0, 1.67, 1.14),
    "d": (2.0, 2.26, 1.15),
    "e": (2.0, 2.95, 1.05),
    "f": (2.0, 2.08, 1.03),
    "g": (1.75, 2.81, 1.11),
    "h": (1.0, 2.35, 1.2),
    "i": (2.7, 11.93, 1.3),
    "C6": (1.0, 1.67, 1.14),
}
#: Table I, mixture rows: mean (a, c1, c2) of the three shapes of each mixture.
TABLE_I_MIXTURES = {
    "A": (1.33, 2.27, 1.06),
    "B": (2.0, 2.43, 1.08),
    "C": (1.81, 5.69, 1.2),
}

#: Geometry parameters (before normalisation; the hub / largest sphere has radius ~1).
#: Fitted by :mod:`triaxdem.shape_search`; a, c and C6 are exact constructions.
SHAPE_PARAMS = {
    "a": {},
    "b": {"x1": 0.76415, "r1": 0.93989, "x2": 1.5283, "r2": 0.4717},
    "c": {"s": 1.0, "r": 1.0},
    "d": {"r0": 0.68055, "s": 1.1575, "r": 1.1575},
    "e": {"sx": 1.08586, "rx": 0.91414, "u": 0.54293, "v": 0.38254, "rq": 0.91414},
    "f": {"s1": 0.94153, "r1": 0.89941, "s2": 1.15574, "r2": 0.84387},
    "g": {"sx": 0.97079, "rx": 0.77921, "sy": 0.66046, "ry": 0.77921},
    "h": {"s": 3.0122, "r0": 2.86259},
    "i": {"x1": 1.10139, "r1": 0.65472, "x2": 2.20279, "r2": 0.49721},
    "C6": {"s": 1.0, "r": 1.0},
}

#: One line per shape (number of spheres and arrangement).
DESCRIPTIONS = {
    "a": "1 sphere",
    "b": "5 spheres in a straight tapered chain along x (spindle)",
    "c": "6 equal spheres at +-r on the three axes (octahedral, touching at the centre) = C6",
    "d": "5 spheres: flat cross of 4 arm spheres at distance r (radius r) around a smaller hub",
    "e": "7 spheres: straight chain of 3 along x plus a flat quad of 4 around the middle",
    "f": "13 spheres: flat lens, hub plus two staggered rings of 6 in the x-y plane",
    "g": "5 spheres: flat cross with long x arms and short y arms",
    "h": "7 spheres: large hub with 6 smaller knobs on the three axes (octahedral)",
    "i": "5 spheres in a straight, strongly tapered chain along x (needle)",
    "C6": "6 equal spheres at +-r on the three axes (octahedral, touching at the centre)",
}


def build(name, p):
    """The cluster of shape ``name`` with parameters ``p`` (a SHAPE_PARAMS entry), not normalised."""
    if name == "a":
        return central(1.0)
    if name in ("b", "i"):
        return cluster(central(1.0), axial_pair(0, p["x1"], p["r1"]), axial_pair(0, p["x2"], p["r2"]))
    if name in ("c", "C6"):
        return cluster(*(axial_pair(k, p["s"], p["r"]) for k in range(3)))
    if name == "d":
        return cluster(central(p["r0"]), axial_pair(0, p["s"], p["r"]), axial_pair(1, p["s"], p["r"]))
    if name == "e":
        return cluster(central(1.0), axial_pair(0, p["sx"], p["rx"]), planar_quad(p["u"], p["v"], p["rq"]))
    if name == "f":
        # ring 2 (the outer one) on the x axis, so that x is the longest extent
        return cluster(central(1.0), ring(6, p["s1"], p["r1"], 30.0), ring(6, p["s2"], p["r2"]))
    if name == "g":
        return cluster(central(1.0), axial_pair(0, p["sx"], p["rx"]), axial_pair(1, p["sy"], p["ry"]))
    if name == "h":
        return cluster(central(p["r0"]), *(axial_pair(k, p["s"], 1.0) for k in range(3)))
    raise KeyError(name)


def normalise(centres, radii):
    """Scale a cluster so that its grain diameter (enclosing-sphere diameter) is 1.

    Every cluster built here is point-symmetric about the origin (the
    origin is the only point its symmetry group fixes), so the unique
    smallest enclosing sphere and the centre of mass are both at the origin
    and the enclosing radius is max |x_i| + r_i (both facts are checked
    against :func:`enclosing_sphere` and :func:`union_moments` in the tests).
    """
    x, r = _as_cluster(centres, radii)
    scale = 1.0 / (2.0 * (np.linalg.norm(x, axis=1) + r).max())
    return x * scale, r * scale


#: name -> (centres k x 3, radii k), grain diameter 1, body frame = principal frame.
SHAPES = {name: normalise(*build(name, p)) for name, p in SHAPE_PARAMS.items()}

#: the three mixtures of Figure 14, three shapes each in equal numbers.
MIXTURES = {"A": ["a", "b", "c"], "B": ["d", "e", "f"], "C": ["g", "h", "i"]}

_INDEX_CACHE: dict = {}


def indexes(name) -> Indexes:
    """:func:`shape_indexes` of ``SHAPES[name]`` at full accuracy (cached)."""
    if name not in _INDEX_CACHE:
        _INDEX_CACHE[name] = shape_indexes(*SHAPES[name])
    return _INDEX_CACHE[name]


def mixture_indexes(mixture):
    """Mean (a, c1, c2) of a mixture's shapes (equal numbers of each, as in Table I)."""
    v = np.array([[indexes(s).a, indexes(s).c1, indexes(s).c2] for s in MIXTURES[mixture]])
    return v.mean(axis=0)
