"""Search for the cluster geometries of :mod:`triaxdem.shapes` (Table I of the paper).

Every shape of Table I is a small parametric family of overlapping spheres
(see the module docstring of :mod:`triaxdem.shapes` for the families). The
aspect index is fixed by construction wherever that is possible (the extent
along x over the thickness 2 r_max); the remaining free parameters are fitted
with :func:`scipy.optimize.least_squares` to the logarithms of the target
ratios, ``log(c1 / c1_target)``, ``log(c2 / c2_target)`` (and ``log(a /
a_target)`` where a is not fixed), evaluated at the cheaper *search*
accuracy below. Everything is deterministic (fixed starting points, no
random numbers), so a rerun reproduces the numbers; the result is printed
as the ``SHAPE_PARAMS`` literal that :mod:`triaxdem.shapes` holds, and the
indexes are re-evaluated at full accuracy.

    .venv/bin/python -m triaxdem.shape_search            # fit all, print
    .venv/bin/python -m triaxdem.shape_search --only b i
    .venv/bin/python -m triaxdem.shape_search --report      # stored shapes only
    .venv/bin/python -m triaxdem.shape_search --write-yaml solver/shapes/cluster_shapes.yaml

``--write-yaml`` fits nothing: it writes the data file for the C++ solver
from the geometries already in :mod:`triaxdem.shapes`.

Runtime: about 30 s for all shapes on one core (the union is cheap, the two
convex hulls per evaluation dominate). The paper's mixture fractions "1/3
each" are taken as equal numbers of grains.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np

from triaxdem import shapes as S

#: cells / hull points per sphere used inside the fit (the final check uses the defaults of shapes)
SEARCH_UNION_GRID = 200
SEARCH_HULL_POINTS = 2000


def _inscribed_radius(r, A, B=1.0):
    """Radius of the largest sphere centred at distance r from the axis, in the equatorial
    plane, inside the oblate spheroid with semi-axes A (in the plane) and B (thickness)."""
    r = abs(r)
    if r <= A - B * B / A:
        return B * np.sqrt(max(1e-12, 1 - r * r / (A * A - B * B)))
    return A - r


# Each family: params -> SHAPE_PARAMS entry (explicit numbers), start, bounds, whether a is fitted.
# S.build(name, entry) turns an entry into the cluster.
FAMILIES = {
    # tapered chain of 5 evenly spaced along x: central radius 1, inner pair r1, tips r2
    # reaching x = 2
    "b": dict(
        to_entry=lambda p: dict(x1=(2 - p[1]) / 2, r1=p[0], x2=2 - p[1], r2=p[1]),
        p0=[0.7, 0.4],
        lb=[0.05, 0.05],
        ub=[1.0, 1.0],
        fit_a=False,
    ),
    # planar cross: four arms of radius r at distance r (they all touch the centre), hub r0
    "d": dict(
        to_entry=lambda p: dict(r0=p[1], s=p[0], r=p[0]),
        p0=[1.05, 0.8],
        lb=[0.5, 0.3],
        ub=[1.5, 1.5],
        fit_a=False,
    ),
    # chain of 3 along x reaching x = 2 (end spheres rx) plus a flat quad of 4 spheres of the
    # same radius at (+-sx/2, +-v, 0)
    "e": dict(
        to_entry=lambda p: dict(sx=2 - p[0], rx=p[0], u=(2 - p[0]) / 2, v=p[1], rq=p[0]),
        p0=[0.9, 0.4],
        lb=[0.5, 0.0],
        ub=[1.0, 1.0],
        fit_a=False,
    ),
    # oblate lens: hub 1 and two staggered rings of 6 spheres inscribed in a spheroid (A, 1)
    "f": dict(
        to_entry=lambda p: dict(s1=p[1], r1=_inscribed_radius(p[1], p[0]), s2=p[2], r2=_inscribed_radius(p[2], p[0])),
        p0=[2.35, 0.94, 1.16],
        lb=[2.0, 0.2, 0.5],
        ub=[2.6, 1.5, 2.0],
        fit_a=True,
    ),
    # flat cross with x arms reaching x = 1.75 and shorter y arms, all arms of radius rx
    "g": dict(
        to_entry=lambda p: dict(sx=1.75 - p[0], rx=p[0], sy=p[1], ry=p[0]),
        p0=[0.75, 0.6],
        lb=[0.3, 0.01],
        ub=[1.0, 1.0],
        fit_a=False,
    ),
    # hub r0 with six unit knobs at +-s on the three axes
    "h": dict(
        to_entry=lambda p: dict(s=p[0], r0=p[1]),
        p0=[2.5, 2.5],
        lb=[0.5, 0.05],
        ub=[6.0, 6.0],
        fit_a=False,
    ),
    # tapered chain of 5 evenly spaced along x reaching x = 2.7
    "i": dict(
        to_entry=lambda p: dict(x1=(2.7 - p[1]) / 2, r1=p[0], x2=2.7 - p[1], r2=p[1]),
        p0=[0.6, 0.4],
        lb=[0.05, 0.05],
        ub=[1.0, 1.0],
        fit_a=False,
    ),
}


def _indexes(name, entry, n_union, n_hull):
    x, r = S.build(name, entry)
    ix = S.shape_indexes(x, r, n_union=n_union, n_hull=n_hull)
    return np.array([ix.a, ix.c1, ix.c2])


def fit(name, verbose=True):
    """Fit one family to its Table I row; returns the SHAPE_PARAMS entry (rounded to 1e-5)."""
    from scipy.optimize import least_squares

    fam = FAMILIES[name]
    target = np.array(S.TABLE_I[name])
    sl = slice(0, 3) if fam["fit_a"] else slice(1, 3)

    def residual(p):
        v = _indexes(name, fam["to_entry"](p), SEARCH_UNION_GRID, SEARCH_HULL_POINTS)
        return np.log(v / target)[sl]

    t0 = time.time()
    res = least_squares(
        residual,
        fam["p0"],
        bounds=(fam["lb"], fam["ub"]),
        diff_step=1e-3,
        xtol=1e-7,
        ftol=1e-9,
        max_nfev=80,
    )
    entry = {k: round(float(v), 5) for k, v in fam["to_entry"](res.x).items()}
    if verbose:
        err = 100 * (np.exp(residual(res.x)) - 1)
        print(
            f"{name}: {entry}  search-accuracy error % {np.round(err, 3)}  "
            f"({res.nfev} evaluations, {time.time() - t0:.1f} s)",
            flush=True,
        )
    return entry


def report(names=None):
    """Table of the stored shapes at full accuracy beside Table I."""
    names = names or list(S.SHAPES)
    lines = ["shape  spheres       a (target)          c1 (target)          c2 (target)    hull +-"]
    for n in names:
        ix = S.indexes(n)
        t = S.TABLE_I[n]
        k = len(S.SHAPES[n][1])
        lines.append(
            f"{n:<5} {k:>7}  {ix.a:7.4f} ({t[0]:5.2f})  {ix.c1:8.4f} ({t[1]:6.2f})  "
            f"{ix.c2:8.4f} ({t[2]:5.2f})   {100 * ix.hull.rel_error:.3f} %"
        )
    for m, members in S.MIXTURES.items():
        mean = S.mixture_indexes(m)
        t = S.TABLE_I_MIXTURES[m]
        lines.append(
            f"{m:<5} {'+'.join(members):>7}  {mean[0]:7.4f} ({t[0]:5.2f})  {mean[1]:8.4f} ({t[1]:6.2f})  "
            f"{mean[2]:8.4f} ({t[2]:5.2f})"
        )
    return "\n".join(lines)


# --------------------------------------------------------------------------- YAML for the solver


def _f(v, nd=6):
    return f"{float(v):.{nd}f}"


def yaml_text():
    """The data file ``solver/shapes/cluster_shapes.yaml`` as text (geometries of triaxdem.shapes)."""
    out = [
        '# Rigid clusters of overlapping spheres ("model 1" grains): the shapes a-i and mixtures',
        "# A-C of Kozicki, Tejchman & Muehlhaus (2014), Table I / Figure 14, and the six-sphere",
        "# cluster C6 of their section 3.1 (identical to shape c).",
        "# GENERATED from python/triaxdem/shapes.py (geometries, rules and accuracy are documented",
        "# there) by",
        "#   PYTHONPATH=python .venv/bin/python -m triaxdem.shape_search"
        " --write-yaml solver/shapes/cluster_shapes.yaml",
        "# Do not edit by hand.",
        "#",
        "# Units and frame: lengths in units of the GRAIN DIAMETER d, defined as the diameter of the",
        "#   smallest sphere enclosing the cluster; every cluster fits in a sphere of diameter 1",
        "#   centred at the origin, and for every shape here d is also its longest extent (along x).",
        "#   A grain of diameter d (from the grading) is obtained by multiplying all lengths by d,",
        "#   volume by d^3, inertia_per_volume by d^2.  d_equivalent = (6 volume / pi)^(1/3) is the",
        "#   volume-equivalent sphere diameter, for conversions.",
        "#   The origin is the centre of mass of the union; x, y, z are principal axes of inertia",
        "#   and the axes along which a is measured; x is the longest extent, z the shortest.",
        "# spheres: one [x, y, z, r] per member sphere.",
        "# volume: volume of the UNION of the member spheres (overlaps counted once).",
        "# inertia_per_volume: principal moments of inertia of the union about x, y, z at uniform",
        "#   density, divided by the volume (times density * volume = kg m^2 for the grain).",
        "# extents: caliper widths of the union along x, y, z.",
        "# a: largest / smallest extent along the principal axes of inertia.  Where principal",
        "#   moments coincide (symmetric clusters) the axes are laid along the longest diameters:",
        "#   the widest direction in the degenerate eigenspace first, then the widest orthogonal",
        "#   to it.  (Gives a = 1 for the octahedral clusters c = C6 and h.)",
        "# c1: volume of the smallest enclosing sphere / volume (= (pi/6) / volume here).",
        "# c2: volume of the convex hull of the union / volume.",
        "# Accuracy: volume and inertia < 1e-4 relative (exact line integrals along z, midpoint",
        "#   rule on a 480 x 480 grid of lines); enclosing sphere exact to ~1e-9; hull volume",
        "#   bracketed by inscribed and circumscribed polytopes (6000 points per sphere), c2 is the",
        "#   midpoint and its relative error is below hull_error; a is exact.",
        "# target: (a, c1, c2) from the paper's Table I (given there to two decimals).",
        "",
        "grain_diameter: enclosing_sphere",
        "shapes:",
    ]
    for name, (x, r) in S.SHAPES.items():
        ix = S.indexes(name)
        mom = np.diag(ix.inertia) / ix.volume  # the body axes are principal (tested)
        ext = S.extents(x, r, np.eye(3))
        out.append(f"  {name}:")
        out.append(f'    description: "{S.DESCRIPTIONS[name]}"')
        out.append(f"    n_spheres: {len(r)}")
        out.append("    spheres:")
        for xi, ri in zip(x, r):
            out.append(f"      - [{_f(xi[0])}, {_f(xi[1])}, {_f(xi[2])}, {_f(ri)}]")
        out.append(f"    volume: {_f(ix.volume, 7)}")
        out.append(f"    d_equivalent: {_f((6 * ix.volume / np.pi) ** (1 / 3))}")
        out.append(f"    inertia_per_volume: [{_f(mom[0], 7)}, {_f(mom[1], 7)}, {_f(mom[2], 7)}]")
        out.append(f"    extents: [{_f(ext[0])}, {_f(ext[1])}, {_f(ext[2])}]")
        out.append(f"    a: {_f(ix.a, 4)}")
        out.append(f"    c1: {_f(ix.c1, 4)}")
        out.append(f"    c2: {_f(ix.c2, 4)}")
        out.append(f"    hull_error: {ix.hull.rel_error:.1e}")
        if name in S.TABLE_I:
            t = S.TABLE_I[name]
            out.append(f"    target: {{a: {t[0]}, c1: {t[1]}, c2: {t[2]}}}")
    out.append("")
    out.append("# Each mixture: three shapes in equal numbers of grains (1/3 each); mean = arithmetic mean")
    out.append("# of the members' computed indexes (as in Table I), target = the table's mixture row.")
    out.append("mixtures:")
    for m, members in S.MIXTURES.items():
        mean = S.mixture_indexes(m)
        t = S.TABLE_I_MIXTURES[m]
        out.append(f"  {m}:")
        out.append(f"    shapes: [{', '.join(members)}]")
        out.append("    fractions: [0.333333, 0.333333, 0.333333]  # by number of grains (assumed)")
        out.append(f"    mean: {{a: {_f(mean[0], 4)}, c1: {_f(mean[1], 4)}, c2: {_f(mean[2], 4)}}}")
        out.append(f"    target: {{a: {t[0]}, c1: {t[1]}, c2: {t[2]}}}")
    return "\n".join(out) + "\n"


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--only", nargs="*", help="shapes to fit (default: all fitted families)")
    ap.add_argument("--write-yaml", type=Path, help="write the solver's data file and exit")
    ap.add_argument("--report", action="store_true", help="only print the stored shapes' indexes")
    args = ap.parse_args(argv)
    if args.write_yaml:
        args.write_yaml.write_text(yaml_text())
        print(f"wrote {args.write_yaml}")
        return
    if not args.report:
        entries = {n: fit(n) for n in (args.only or FAMILIES)}
        print("\nSHAPE_PARAMS entries (paste into triaxdem/shapes.py):")
        for n, e in entries.items():
            print(f"    {n!r}: {e},")
    print()
    print(report())


if __name__ == "__main__":
    main()
