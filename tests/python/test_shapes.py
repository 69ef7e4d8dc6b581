"""Tests of triaxdem.shapes: the index computations against closed forms, and Table I.

Tolerances are stated next to the asserts. The quadrature error of the union
integrals is < 1e-4 relative, the convex-hull volume is bracketed to < 0.1 %,
the enclosing sphere is exact to ~1e-9, so the closed-form checks use 1e-4 /
2e-3 and the Table I checks the 3 % the reproduction asks for.

How a = 1 arises for clusters that are not spheres ('c' = C6 and 'h', both
octahedral): their inertia tensor is isotropic, so every frame is principal;
shapes.principal_frame then lays the axes along the longest diameters (the
widest direction, then the widest orthogonal to it), which for these
clusters are the three arm axes, whose extents are equal -> a = 1 exactly.
The rule does not depend on the stored orientation (see the rotation test).
"""

import itertools

import numpy as np
import pytest

from triaxdem import shapes as S

V1 = 4 / 3 * np.pi  # volume of the unit sphere


def rotation(seed):
    """A fixed random rotation matrix (QR of a Gaussian matrix, seeded)."""
    q, rr = np.linalg.qr(np.random.default_rng(seed).normal(size=(3, 3)))
    q = q * np.sign(np.diag(rr))
    return q if np.linalg.det(q) > 0 else -q


# ------------------------------------------------------------------ closed forms


def test_single_sphere_gives_ones():
    ix = S.shape_indexes([[0.3, -0.2, 0.1]], [0.7])
    assert ix.a == pytest.approx(1.0, abs=1e-12)
    assert ix.c1 == pytest.approx(1.0, rel=1e-4)  # quadrature error of V only
    assert ix.c2 == pytest.approx(1.0, rel=1e-3)  # hull bracket half-width 0.09 %
    assert ix.volume == pytest.approx(V1 * 0.7**3, rel=1e-5)
    # inertia of a ball about its centre: (2/5) m r^2 on each axis
    assert np.allclose(ix.inertia, np.eye(3) * 0.4 * V1 * 0.7**5, rtol=1e-4, atol=1e-9)
    assert np.allclose(ix.centre, [0.3, -0.2, 0.1], atol=1e-9)


def test_two_touching_equal_spheres():
    r = 0.8
    ix = S.shape_indexes([[0, 0, 0], [2 * r, 0, 0]], [r, r])
    union = 2 * V1 * r**3
    # enclosing sphere: radius 2r about the contact point
    c1 = V1 * (2 * r) ** 3 / union  # = 8 / 2 = 4
    # hull: a spherocylinder = one sphere + a cylinder of radius r and length 2r
    hull = V1 * r**3 + np.pi * r**2 * (2 * r)  # = (10/3) pi r^3
    c2 = hull / union  # = (10/3) / (8/3) = 1.25
    assert c1 == pytest.approx(4.0)
    assert c2 == pytest.approx(1.25)
    assert ix.volume == pytest.approx(union, rel=1e-4)
    assert ix.enclosing_radius == pytest.approx(2 * r, rel=1e-9)
    assert np.allclose(ix.enclosing_centre, [r, 0, 0], atol=1e-8)
    assert ix.c1 == pytest.approx(c1, rel=1e-4)
    assert ix.c2 == pytest.approx(c2, rel=2e-3)
    assert ix.hull.lower <= hull <= ix.hull.upper  # the bracket is strict
    assert ix.a == pytest.approx(2.0, rel=1e-12)  # length 4r over width 2r


def _truncated_ball_moments(r, t):
    """Ball of radius r at 0 cut by the plane x = t (|t| < r), the part x <= t.

    Returns volume, int x dV, int x^2 dV, int (y^2 + z^2) dV, from the slice
    area pi (r^2 - x^2) integrated over x in [-r, t] (polynomials, exact).
    """

    def prim(x):
        v = np.pi * (r**2 * x - x**3 / 3)
        m1 = np.pi * (r**2 * x**2 / 2 - x**4 / 4)
        m2 = np.pi * (r**2 * x**3 / 3 - x**5 / 5)
        # a disc of radius rho has int (y^2 + z^2) dA = pi rho^4 / 2
        p = np.pi / 2 * (r**4 * x - 2 * r**2 * x**3 / 3 + x**5 / 5)
        return np.array([v, m1, m2, p])

    return prim(t) - prim(-r)


@pytest.mark.parametrize("dist", [0.4, 1.0, 1.7])
def test_two_overlapping_equal_spheres_volume_and_inertia(dist):
    """Union of two unit spheres at distance dist, against the spherical-cap closed forms."""
    r = 1.0
    # the union is two mirror copies of a ball cut at the mid-plane x = dist/2
    v, m1, m2, p = _truncated_ball_moments(r, dist / 2)
    h = r - dist / 2  # cap height: the lens is two caps
    cap = np.pi * h * h * (3 * r - h) / 3
    assert 2 * v == pytest.approx(2 * V1 - 2 * cap, rel=1e-12)  # the two closed forms agree
    volume = 2 * v
    # about the centre of mass (the contact plane, x = dist/2): x' = x - dist/2
    sxx = 2 * (m2 - dist * m1 + dist**2 / 4 * v)  # int x'^2 dV over both halves
    Ixx = 2 * p
    Iyy = sxx + p  # int (x'^2 + z^2) = sxx + half of int (y^2 + z^2)
    um = S.union_moments([[0, 0, 0], [dist, 0, 0]], [r, r])
    assert um.volume == pytest.approx(volume, rel=1e-4)
    assert np.allclose(um.centre, [dist / 2, 0, 0], atol=1e-9)
    assert um.inertia[0, 0] == pytest.approx(Ixx, rel=1e-4)
    assert um.inertia[1, 1] == pytest.approx(Iyy, rel=1e-4)
    assert um.inertia[2, 2] == pytest.approx(Iyy, rel=1e-4)
    assert np.abs(um.inertia - np.diag(np.diag(um.inertia))).max() < 1e-6 * Ixx


def test_enclosing_sphere_of_balls_is_minimal():
    # three balls: the answer must beat a fine Nelder-Mead search and satisfy optimality
    x = np.array([[0.0, 0, 0], [2, 0, 0], [0, 1.5, 0.2]])
    r = np.array([1.0, 1.0, 0.5])
    c, R = S.enclosing_sphere(x, r)
    assert (np.linalg.norm(x - c, axis=1) + r).max() == pytest.approx(R, rel=1e-12)
    from scipy.optimize import minimize

    nm = minimize(
        lambda cc: (np.linalg.norm(x - cc, axis=1) + r).max(),
        x.mean(0),
        method="Nelder-Mead",
        options={"xatol": 1e-12, "fatol": 1e-14, "maxiter": 40000},
    )
    assert R <= nm.fun + 1e-9
    # a small ball inside a big one does not matter
    c, R = S.enclosing_sphere([[0, 0, 0], [0.2, 0.1, 0]], [1.0, 0.3])
    assert R == pytest.approx(1.0, rel=1e-9) and np.allclose(c, 0, atol=1e-8)


def test_hull_bracket_of_a_single_sphere_is_tight_and_strict():
    hv = S.hull_volume([[0, 0, 0]], [1.0])
    assert hv.lower < V1 < hv.upper
    assert hv.rel_error < 1e-3  # the accuracy claimed in shapes.py
    assert hv.volume == pytest.approx(V1, rel=1e-3)


def test_union_quadrature_converges():
    """Halving the cells changes no shape's volume by more than 1e-4 (the accuracy claimed)."""
    for name, (x, r) in S.SHAPES.items():
        fine = S.union_volume(x, r)
        coarse = S.union_volume(x, r, n=S.UNION_GRID // 2)
        assert coarse == pytest.approx(fine, rel=1e-4), name


# ------------------------------------------------------------------ the aspect rule


def test_aspect_index_does_not_depend_on_orientation():
    for k, name in enumerate(S.SHAPES):
        x, r = S.SHAPES[name]
        Q = rotation(k)
        # rotated off the coordinate axes the principal axes come from the quadrature (error ~1e-5)
        assert S.aspect_index(x @ Q.T + [0.1, -0.2, 0.3], r) == pytest.approx(S.indexes(name).a, rel=1e-4), name


def test_octahedral_clusters_have_aspect_one_although_feret_widths_differ():
    for name in ("c", "h", "C6"):
        x, r = S.SHAPES[name]
        ix = S.indexes(name)
        assert np.allclose(ix.inertia, ix.inertia[0, 0] * np.eye(3), rtol=1e-4, atol=1e-6 * ix.inertia[0, 0])
        assert ix.a == pytest.approx(1.0, abs=1e-9)
        diag = np.ones(3) / np.sqrt(3)
        assert S.extents(x, r, diag[:, None])[0] < 0.9 * ix.extents.max()  # max/min Feret would not give 1


# ------------------------------------------------------------------ Table I


@pytest.mark.parametrize("name", list(S.TABLE_I))
def test_shape_reproduces_table_I(name):
    ix = S.indexes(name)
    a, c1, c2 = S.TABLE_I[name]
    assert ix.a == pytest.approx(a, rel=0.03)
    assert ix.c1 == pytest.approx(c1, rel=0.03)
    assert ix.c2 == pytest.approx(c2, rel=0.03)
    assert ix.hull.rel_error < 1e-3


def test_C6_is_six_equal_spheres_touching_the_centre():
    x, r = S.SHAPES["C6"]
    assert len(r) == 6 and np.allclose(r, r[0])
    assert np.allclose(np.linalg.norm(x, axis=1), r[0])  # centre distance = radius
    assert np.allclose(S.SHAPES["c"][0], x) and np.allclose(S.SHAPES["c"][1], r)
    ix = S.indexes("C6")
    assert (round(ix.a, 2), round(ix.c1, 2), round(ix.c2, 2)) == (1.0, 1.67, 1.14)


@pytest.mark.parametrize("name", list(S.SHAPES))
def test_shapes_are_normalised_connected_rigid_clusters(name):
    x, r = S.SHAPES[name]
    ix = S.indexes(name)
    # grain diameter = enclosing-sphere diameter = 1, sphere and centre of mass at the origin
    c, R = S.enclosing_sphere(x, r)
    assert R == pytest.approx(0.5, rel=1e-9)
    assert np.allclose(c, 0, atol=1e-7)
    assert np.allclose(ix.centre, 0, atol=1e-7)
    # the body axes are principal axes and the axes of a, with x the longest extent
    off = ix.inertia - np.diag(np.diag(ix.inertia))
    assert np.abs(off).max() < 1e-5 * np.abs(ix.inertia).max()
    e = S.extents(x, r, np.eye(3))
    assert e.max() / e.min() == pytest.approx(ix.a, rel=1e-9)
    assert e[0] == pytest.approx(1.0, rel=1e-9) and e[0] >= e[1] >= e[2]
    # overlapping spheres: the overlap graph is connected, no sphere lies inside another
    k = len(r)
    d = np.linalg.norm(x[:, None] - x[None], axis=2)
    adj = d < (r[:, None] + r[None]) - 1e-9
    seen, todo = {0}, [0]
    while todo:
        i = todo.pop()
        for j in np.flatnonzero(adj[i]):
            if j not in seen:
                seen.add(int(j))
                todo.append(int(j))
    assert len(seen) == k
    for i, j in itertools.permutations(range(k), 2):
        assert d[i, j] + r[i] > r[j] + 1e-9, (i, j)


# ------------------------------------------------------------------ mixtures


@pytest.mark.parametrize("mixture", list(S.MIXTURES))
def test_mixture_mean_reproduces_table_I(mixture):
    assert len(S.MIXTURES[mixture]) == 3
    mean = S.mixture_indexes(mixture)
    assert np.allclose(mean, S.TABLE_I_MIXTURES[mixture], rtol=0.03)


def test_mixture_choice_is_the_only_one_that_fits_the_table():
    shapes = "abcdefghi"
    for mixture, target in S.TABLE_I_MIXTURES.items():
        fits = [
            trio
            for trio in itertools.combinations(shapes, 3)
            if np.allclose(np.mean([S.TABLE_I[s] for s in trio], axis=0), target, rtol=0.03)
        ]
        assert fits == [tuple(S.MIXTURES[mixture])], (mixture, fits)


# ------------------------------------------------------------------ the solver's data file


def test_solver_yaml_is_in_sync_with_shapes():
    """solver/shapes/cluster_shapes.yaml is generated from SHAPES (shape_search --write-yaml)."""
    from pathlib import Path

    yaml = pytest.importorskip("yaml")
    path = Path(__file__).resolve().parents[2] / "solver" / "shapes" / "cluster_shapes.yaml"
    data = yaml.safe_load(path.read_text())
    assert list(data["shapes"]) == list(S.SHAPES)
    for name, (x, r) in S.SHAPES.items():
        entry = data["shapes"][name]
        sph = np.array(entry["spheres"], dtype=float)
        assert entry["n_spheres"] == len(r)
        assert np.allclose(sph[:, :3], x, atol=1e-6) and np.allclose(sph[:, 3], r, atol=1e-6), name
        ix = S.indexes(name)
        assert entry["volume"] == pytest.approx(ix.volume, rel=1e-6)
        assert (entry["a"], entry["c1"], entry["c2"]) == pytest.approx((ix.a, ix.c1, ix.c2), abs=1e-4)
        if name in S.TABLE_I:
            t = entry["target"]
            assert (t["a"], t["c1"], t["c2"]) == S.TABLE_I[name]
    for m, members in S.MIXTURES.items():
        assert data["mixtures"][m]["shapes"] == members
