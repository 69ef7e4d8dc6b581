"""Quantities of the triaxial study computed from result arrays.

Conventions: SI units; strains are fractions (0.01 = 1 %); ``eps1`` and the
stresses are compression positive; ``epsv`` is dilation positive (as plotted
in the study); angles are returned in degrees. Pass the shearing stage only
(``eps1`` measured from the start of the triaxial loading).

Curve functions that look for a peak or a slope (friction, dilatancy,
loading modulus) use the *virgin loading path*: the samples at which ``eps1``
is at its running maximum. An unload-reload loop therefore does not disturb
them; :func:`youngs_modulus_unload_reload` uses the loop itself.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

#: Moving-average window of the friction curve before its peak is taken (strain).
PEAK_SMOOTHING_WINDOW = 0.005
#: Width of the sliding least-squares window for dεv/dε1 (strain).
DILATANCY_WINDOW = 0.01
#: Range of the initial loading branch used for Young's modulus and ν (strain).
INITIAL_RANGE = (0.0, 0.007)


# --------------------------------------------------------------------------- helpers


def _virgin(eps1, *arrays):
    """The samples on the virgin loading path (eps1 at its running maximum)."""
    eps1 = np.asarray(eps1, dtype=float)
    keep = eps1 >= np.maximum.accumulate(eps1)
    return (eps1[keep],) + tuple(np.asarray(a, dtype=float)[keep] for a in arrays)


def _lsq_slope(x, y) -> float:
    x = np.asarray(x, dtype=float)
    y = np.asarray(y, dtype=float)
    if x.size < 2 or np.ptp(x) == 0:
        raise ValueError("need at least two distinct abscissae for a slope")
    dx = x - x.mean()
    return float(np.dot(dx, y - y.mean()) / np.dot(dx, dx))


def _window_bounds(x, half):
    """Index ranges [lo, hi) of the samples within ±half of each sample (x sorted).

    A sample exactly half away is inside: the bounds carry a tolerance of
    1e-9 half, so evenly spaced strains (sums of one increment, off by the
    last bit) give every interior window the same number of samples.
    """
    tol = 1e-9 * half
    return np.searchsorted(x, x - half - tol, side="left"), np.searchsorted(x, x + half + tol, side="right")


def _cum(a):
    return np.concatenate(([0.0], np.cumsum(a)))


def moving_average(x, y, window):
    """Mean of y over the samples with |x_j − x_i| ≤ window/2, for each i.

    x must be non-decreasing; near the ends the window is truncated.
    """
    x = np.asarray(x, dtype=float)
    lo, hi = _window_bounds(x, 0.5 * window)
    cy = _cum(np.asarray(y, dtype=float))
    return (cy[hi] - cy[lo]) / (hi - lo)


# --------------------------------------------------------------------------- strength


def mobilised_friction_angle(sigma1, sigma3):
    """Mobilised friction angle φ = arcsin((σ1 − σ3)/(σ1 + σ3)) in degrees.

    σ1 is the major (vertical) and σ3 the minor (lateral) principal stress,
    both compression positive. The ratio is clipped to [−1, 1].
    """
    s1 = np.asarray(sigma1, dtype=float)
    s3 = np.asarray(sigma3, dtype=float)
    return np.degrees(np.arcsin(np.clip((s1 - s3) / (s1 + s3), -1.0, 1.0)))


def peak_friction(eps1, phi, window=PEAK_SMOOTHING_WINDOW):
    """Peak friction angle: ``(phi_max, eps1_at_peak)``.

    φ(ε1) along the virgin loading path is first smoothed by a centred moving
    average over a strain window of ``window`` (default 0.005 = 0.5 % strain;
    truncated at the ends of the curve); the maximum of the smoothed curve and
    its strain are returned. The smoothing removes the upward bias that noise
    gives a raw maximum; for a smooth peak of curvature φ'' it lowers the peak
    by about |φ''|·window²/24 (e.g. 0.02° for a 13° rise over 3 % strain).
    """
    e, p = _virgin(eps1, phi)
    smooth = moving_average(e, p, window)
    i = int(np.nanargmax(smooth))
    return float(smooth[i]), float(e[i])


def residual_friction(eps1, phi, window=(0.25, 0.30)):
    """Residual (critical-state) friction angle: mean of φ over a large-strain window.

    The mean is taken over the samples of the virgin loading path with
    window[0] ≤ ε1 ≤ window[1] (default 25–30 % strain). If the run stops
    short (its largest ε1 is below window[1]), the window is instead the last
    15 % of the strain range reached: [0.85·ε1_max, ε1_max].
    """
    e, p = _virgin(eps1, phi)
    lo, hi = window
    e_max = float(e.max())
    if e_max < hi:
        lo, hi = 0.85 * e_max, e_max
    sel = (e >= lo) & (e <= hi)
    if not np.any(sel):
        raise ValueError("no samples in the residual window")
    return float(np.mean(p[sel]))


# --------------------------------------------------------------------------- strain measures


def logarithmic_strains(eps1, epsv):
    """YADE's strains from the solver's: ``(ln(h0/h), ln(V/V0))``.

    The solver records engineering strains, ε1 = 1 − h/h0 (compression
    positive) and εv = V/V0 − 1 (dilation positive). YADE's
    TriaxialStressController, the triaxial engine of the paper's years
    (2010–2014), computes each axis as log(L0/L) and the volumetric strain as
    their sum, i.e. ln(V0/V); with the study's signs that is
    ε1 = −ln(1 − ε1_eng) and εv = ln(1 + εv_eng). The two agree to first
    order; at ε1 = 30 % the logarithmic strain is 35.7 %.
    """
    e1 = np.asarray(eps1, dtype=float)
    ev = np.asarray(epsv, dtype=float)
    if np.any(e1 >= 1.0) or np.any(ev <= -1.0):
        raise ValueError("a strain at or beyond a vanishing length or volume has no logarithm")
    return -np.log1p(-e1), np.log1p(ev)


def with_logarithmic_strains(rows):
    """A copy of loading rows with ``eps1``/``epsv`` as YADE's logarithmic
    strains (:func:`logarithmic_strains`, the scorecard's measure), the
    solver's engineering ones kept as ``eps1_engineering``/``epsv_engineering``
    (snapshots are taken and named at those)."""
    out = dict(rows)
    out["eps1_engineering"], out["epsv_engineering"] = rows["eps1"], rows["epsv"]
    out["eps1"], out["epsv"] = logarithmic_strains(rows["eps1"], rows["epsv"])
    return out


# --------------------------------------------------------------------------- dilatancy


def dilatancy_curve(eps1, epsv, window=DILATANCY_WINDOW):
    """Dilatancy angle along the curve: ``(eps1_centres, psi_deg)``.

    ψ(ε1) = arctan(dεv/dε1) with εv dilation positive. The derivative at each
    sample of the virgin loading path is the least-squares slope of εv
    against ε1 over the samples within ±window/2 (default window 0.01 = 1 %
    strain). Only centres whose full window lies inside the curve are kept.
    """
    x, y = _virgin(eps1, epsv)
    half = 0.5 * window
    x0, y0 = x.mean(), y.mean()
    lo, hi = _window_bounds(x, half)
    n = hi - lo
    sx, sy = _cum(x - x0), _cum(y - y0)
    sxx, sxy = _cum((x - x0) ** 2), _cum((x - x0) * (y - y0))
    Sx, Sy = sx[hi] - sx[lo], sy[hi] - sy[lo]
    Sxx, Sxy = sxx[hi] - sxx[lo], sxy[hi] - sxy[lo]
    with np.errstate(invalid="ignore", divide="ignore"):
        slope = (n * Sxy - Sx * Sy) / (n * Sxx - Sx * Sx)
    tol = 1e-12 * max(1.0, abs(x[-1]))
    full = (x - half >= x[0] - tol) & (x + half <= x[-1] + tol) & (n >= 3)
    if not np.any(full):
        raise ValueError("the curve is shorter than one dilatancy window")
    return x[full], np.degrees(np.arctan(slope[full]))


def dilatancy_angle(eps1, epsv, window=DILATANCY_WINDOW):
    """Maximum dilatancy angle ``(psi_max_deg, eps1_at_max)`` of ψ = arctan(dεv/dε1).

    See :func:`dilatancy_curve` for the sliding least-squares derivative.
    """
    x, psi = dilatancy_curve(eps1, epsv, window)
    i = int(np.nanargmax(psi))
    return float(psi[i]), float(x[i])


def contractancy_secant(eps1, epsv):
    """Mean contractancy of the contractant phase ``(psi_c_deg, eps1_at_min)``.

    ψc = arctan(εv,min/ε1 at εv,min): the secant of the volume curve from the
    start of loading to its point of largest contraction (εv dilation
    positive, so ψc < 0). Raises ValueError if εv never falls below its
    start.
    """
    x, y = _virgin(eps1, epsv)
    y = y - y[0]
    i = int(np.argmin(y))
    if y[i] >= 0 or x[i] <= x[0]:
        raise ValueError("no contractant phase: the volume never falls below its start")
    return float(np.degrees(np.arctan(y[i] / (x[i] - x[0])))), float(x[i])


def contractancy_angle(eps1, epsv, window=DILATANCY_WINDOW):
    """Contractancy angle ``(psi_min_deg, eps1_at_min)``: the minimum of ψ(ε1).

    Same derivative as :func:`dilatancy_curve`; negative while the specimen
    contracts (loose sand).
    """
    x, psi = dilatancy_curve(eps1, epsv, window)
    i = int(np.nanargmin(psi))
    return float(psi[i]), float(x[i])


# --------------------------------------------------------------------------- stiffness


def youngs_modulus_loading(eps1, sigma1, sigma3, eps_range=INITIAL_RANGE):
    """Young's modulus of the initial loading branch (Pa).

    E = least-squares slope of the deviator q = σ1 − σ3 against ε1 over the
    samples of the virgin loading path with eps_range[0] ≤ ε1 ≤ eps_range[1]
    (default 0–0.7 % strain). With σ3 held constant, as in this test,
    Δq = Δσ1 and the axisymmetric elastic response gives Δσ1 = E·Δε1.
    """
    e, q = _virgin(eps1, np.asarray(sigma1, dtype=float) - np.asarray(sigma3, dtype=float))
    sel = (e >= eps_range[0]) & (e <= eps_range[1])
    return _lsq_slope(e[sel], q[sel])


def unload_reload_loop(eps1, tol=1e-6):
    """Indices ``(i_unload, i_reverse, i_end)`` of the first unload-reload loop.

    Unloading starts at the sample i_unload where ε1 has its running maximum
    just before it first drops more than ``tol`` below that maximum;
    i_reverse is the smallest ε1 after it (start of reloading); i_end is the
    first later sample back at ε1 ≥ ε1[i_unload] (or the last sample if the
    reload does not get there). Raises ValueError if ε1 never decreases.
    """
    e = np.asarray(eps1, dtype=float)
    drop = np.nonzero(np.maximum.accumulate(e) - e > tol)[0]
    if drop.size == 0:
        raise ValueError("no unload branch: eps1 never decreases")
    j = int(drop[0])
    i_a = int(np.argmax(e[: j + 1]))
    back = np.nonzero(e[j:] >= e[i_a])[0]
    i_c = j + int(back[0]) if back.size else e.size - 1
    i_b = i_a + int(np.argmin(e[i_a : i_c + 1]))
    return i_a, i_b, i_c


def youngs_modulus_unload_reload(eps1, sigma1, sigma3, method="lsq", tol=1e-6):
    """Young's modulus of the first unload-reload loop (Pa).

    The loop (unload branch where ε1 decreases, then the reload branch back to
    the strain where unloading began) is found by :func:`unload_reload_loop`.
    ``method="lsq"`` (default): least-squares slope of q = σ1 − σ3 against ε1
    over all loop samples, i.e. the mean secant slope of the hysteresis loop,
    robust to noise. ``method="secant"``: slope of the line through the loop
    end points, (q_unload − q_reverse)/(ε1_unload − ε1_reverse).
    """
    e = np.asarray(eps1, dtype=float)
    q = np.asarray(sigma1, dtype=float) - np.asarray(sigma3, dtype=float)
    i_a, i_b, i_c = unload_reload_loop(e, tol)
    if method == "secant":
        return float((q[i_a] - q[i_b]) / (e[i_a] - e[i_b]))
    if method == "lsq":
        return _lsq_slope(e[i_a : i_c + 1], q[i_a : i_c + 1])
    raise ValueError(f"unknown method {method!r}")


def poisson_ratio(eps1, epsv, eps_range=INITIAL_RANGE):
    """Poisson's ratio of the initial loading branch.

    With compression-positive strains the volumetric strain is
    εv_c = ε1 + ε2 + ε3 = ε1 + 2·ε3 (the lateral strains are equal). The
    series εv is dilation positive, εv = −εv_c, so the lateral strain is
    ε3 = (−εv − ε1)/2 (negative when the specimen bulges). Then
    ν = −dε3/dε1 = (1 + dεv/dε1)/2, with the slope dε3/dε1 by least squares
    over the virgin loading samples in eps_range (default 0–0.7 %).
    Check: elastic εv = −(1 − 2ν)·ε1 gives back ν.
    """
    e, ev = _virgin(eps1, epsv)
    sel = (e >= eps_range[0]) & (e <= eps_range[1])
    eps3 = 0.5 * (-ev[sel] - e[sel])
    return -_lsq_slope(e[sel], eps3)


# --------------------------------------------------------------------------- fabric


def _plane_axes(axis_normal):
    """In-plane axes (u, v): the two axes other than axis_normal, in increasing order."""
    if axis_normal not in (0, 1, 2):
        raise ValueError("axis_normal must be 0, 1 or 2")
    u, v = (a for a in range(3) if a != axis_normal)
    return u, v


def _solid_columns(pos, rad, axis_normal, n_lo, thickness, first_u, first_v, h, nu, nv):
    """Solid length of each sample column (nu × nv) of a slab n_lo .. n_lo + thickness.

    A column is the line through the midpoint of an h × h square of the plane,
    normal to the slab; each sphere meeting it adds the chord interval,
    clipped to the slab; overlapping intervals count once (union).
    """
    au, av = _plane_axes(axis_normal)
    pu = first_u + (np.arange(nu) + 0.5) * h
    pv = first_v + (np.arange(nv) + 0.5) * h
    cut = np.abs(pos[:, axis_normal] - (n_lo + 0.5 * thickness)) < rad + 0.5 * thickness

    def span(centre, r, first, count):  # sample indices whose midpoints may lie within centre ± r
        return slice(
            max(0, int(np.floor((centre - r - first) / h))), min(count, int(np.ceil((centre + r - first) / h)) + 1)
        )

    cols, starts, ends = [], [], []
    for c, r in zip(pos[cut], rad[cut]):
        iu, iv = span(c[au], r, first_u, nu), span(c[av], r, first_v, nv)
        if iu.start >= iu.stop or iv.start >= iv.stop:
            continue
        half2 = r * r - (pu[iu, None] - c[au]) ** 2 - (pv[None, iv] - c[av]) ** 2
        i, j = np.nonzero(half2 > 0)
        half = np.sqrt(half2[i, j])
        cn = c[axis_normal] - n_lo
        a = np.maximum(cn - half, 0.0)
        b = np.minimum(cn + half, thickness)
        keep = b > a
        cols.append((i[keep] + iu.start) * nv + j[keep] + iv.start)
        starts.append(a[keep])
        ends.append(b[keep])
    if not cols:
        return np.zeros((nu, nv))
    col, a, b = np.concatenate(cols), np.concatenate(starts), np.concatenate(ends)
    order = np.lexsort((a, col))
    col, a, b = col[order], a[order], b[order]
    # Union length per column: shift each column's intervals by col·(2·thickness)
    # so that one running maximum of the interval ends serves all columns.
    shift = col * (2.0 * thickness)
    a, b = a + shift, b + shift
    covered = np.concatenate(([-np.inf], np.maximum.accumulate(b)[:-1]))
    length = np.clip(b - np.maximum(a, covered), 0.0, None)
    return np.bincount(col, weights=length, minlength=nu * nv).reshape(nu, nv)


def void_ratio_map(positions, radii, box_min, box_max, d50, axis_normal=1, cell=5, stride=1, samples_per_d50=24):
    """Void-ratio map of the mid-section: ``(centres_u, centres_v, e_map)``.

    The section is a slab of thickness d50 through the specimen centre,
    normal to ``axis_normal`` (default 1 = y, so u = x, v = z). It is covered
    by overlapping cells of cell·d50 × cell·d50 (default 5·d50) whose corners
    move by stride·d50 (default d50) from box_min; each cell is a box of
    thickness d50. In each cell e = V_cell/V_solid − 1, V_solid being the
    volume of the spheres inside the cell box. ``e_map[i, j]`` belongs to
    ``centres_u[i]``, ``centres_v[j]``; a cell without solid gives inf.

    V_solid is a deterministic quadrature: exact along the slab normal
    (sphere chords clipped to the slab) and the midpoint rule in the plane on
    squares of side h = d50/samples_per_d50 aligned with the cell edges.
    Overlapping chords count once, so the spheres of one clump (or contact
    overlaps) are not counted twice. Accuracy of V_solid per cell with the
    default 24 samples per d50: within 0.5 % for simple cubic lattices in
    register with the grid (the worst case of a regular rule) and about 0.1 %
    for randomly placed spheres; 32 samples give about 0.2 % in the worst case.
    """
    pos = np.asarray(positions, dtype=float).reshape(-1, 3)
    rad = np.asarray(radii, dtype=float).reshape(-1)
    lo = np.asarray(box_min, dtype=float)
    hi = np.asarray(box_max, dtype=float)
    au, av = _plane_axes(axis_normal)
    n = int(samples_per_d50)
    h = d50 / n
    mid = 0.5 * (lo[axis_normal] + hi[axis_normal])
    nu = int(np.floor((hi[au] - lo[au]) / h + 1e-9))
    nv = int(np.floor((hi[av] - lo[av]) / h + 1e-9))
    column = _solid_columns(pos, rad, axis_normal, mid - 0.5 * d50, d50, lo[au], lo[av], h, nu, nv)
    table = np.zeros((nu + 1, nv + 1))
    table[1:, 1:] = column.cumsum(axis=0).cumsum(axis=1)
    m, step = cell * n, stride * n
    su = np.arange(0, nu - m + 1, step)
    sv = np.arange(0, nv - m + 1, step)
    if su.size == 0 or sv.size == 0:
        raise ValueError("the specimen is smaller than one cell")
    U, V = np.meshgrid(su, sv, indexing="ij")
    solid_length = table[U + m, V + m] - table[U, V + m] - table[U + m, V] + table[U, V]
    with np.errstate(divide="ignore"):
        e_map = (m * m * d50) / solid_length - 1.0  # V_cell/V_solid − 1, both divided by h²
    centres_u = lo[au] + (su + 0.5 * m) * h
    centres_v = lo[av] + (sv + 0.5 * m) * h
    return centres_u, centres_v, e_map


def without_wall_cells(centres_u, centres_v, e_map, box_min, box_max, d50, margin, axis_normal=1, cell=5):
    """A copy of a :func:`void_ratio_map` with every cell that comes within
    ``margin`` of a wall set to NaN (the layering of the grains against a
    flat wall makes those cells looser than the specimen's interior)."""
    lo = np.asarray(box_min, dtype=float)
    hi = np.asarray(box_max, dtype=float)
    au, av = _plane_axes(axis_normal)
    half = 0.5 * cell * d50
    tol = 1e-9 * d50
    cu = np.asarray(centres_u, dtype=float)
    cv = np.asarray(centres_v, dtype=float)
    keep_u = (cu - half >= lo[au] + margin - tol) & (cu + half <= hi[au] - margin + tol)
    keep_v = (cv - half >= lo[av] + margin - tol) & (cv + half <= hi[av] - margin + tol)
    out = np.array(e_map, dtype=float, copy=True)
    out[~np.outer(keep_u, keep_v)] = np.nan
    return out


def void_ratio_map_stats(e_map):
    """Mean and (population, ddof = 0) standard deviation of the finite cells of a map."""
    e = np.asarray(e_map, dtype=float)
    e = e[np.isfinite(e)]
    return float(e.mean()), float(e.std())


class ForceNetwork(NamedTuple):
    """Contacts of a section: ``segments[k] = [[u_a, v_a], [u_b, v_b]]`` (m),
    the two body centres projected on the section plane; ``force_normal`` and
    ``force_total`` are |Fn| and |Fn + Fs| (N); ``index`` the contact rows."""

    segments: np.ndarray
    force_normal: np.ndarray
    force_total: np.ndarray
    index: np.ndarray


def force_network(snapshot, slice_thickness=0.02, axis_normal=1):
    """Contact force network of the mid-section of a snapshot.

    Keeps the body-body contacts (wall contacts, ids < 0, are excluded) whose
    contact point lies within ±slice_thickness/2 (default 2 cm) of the
    specimen centre along ``axis_normal`` (default y); the centre is the
    middle of box_min..box_max. ``snapshot`` is a dict as returned by
    :func:`triaxdem.results.load_snapshot`. Returns a :class:`ForceNetwork`.
    """
    au, av = _plane_axes(axis_normal)
    lo = np.asarray(snapshot["box_min"], dtype=float)
    hi = np.asarray(snapshot["box_max"], dtype=float)
    mid = 0.5 * (lo[axis_normal] + hi[axis_normal])
    bodies = np.asarray(snapshot["contact_bodies"], dtype=np.int64).reshape(-1, 2)
    point = np.asarray(snapshot["contact_point"], dtype=float).reshape(-1, 3)
    fn = np.asarray(snapshot["contact_normal_force"], dtype=float).reshape(-1, 3)
    fs = np.asarray(snapshot["contact_shear_force"], dtype=float).reshape(-1, 3)
    pos = np.asarray(snapshot["position"], dtype=float).reshape(-1, 3)
    keep = np.all(bodies >= 0, axis=1) & (np.abs(point[:, axis_normal] - mid) <= 0.5 * slice_thickness)
    index = np.nonzero(keep)[0]
    ends = pos[bodies[index]]  # (K, 2, 3)
    segments = ends[:, :, [au, av]]
    return ForceNetwork(
        segments, np.linalg.norm(fn[index], axis=1), np.linalg.norm(fn[index] + fs[index], axis=1), index
    )


def coordination_number(n_contacts, n_bodies):
    """Coordination number Z = 2·contacts/bodies.

    Only body-body contacts should be passed: the caller decides, and wall
    contacts are not counted here.
    """
    return 2.0 * np.asarray(n_contacts, dtype=float) / np.asarray(n_bodies, dtype=float)


def inertial_number(strain_rate, d50, density, pressure):
    """Inertial number I = γ̇·d50·sqrt(ρ/p) (γ̇ in 1/s, d50 in m, ρ in kg/m³, p in Pa).

    Quasi-static flow needs I well below 1e-3.
    """
    return np.asarray(strain_rate, dtype=float) * d50 * np.sqrt(density / np.asarray(pressure, dtype=float))


# --------------------------------------------------------------------------- energy


def energy_total(series):
    """E = Ee + Ek + Dp + Dn from a series dict: elastic (normal + shear +
    rolling), kinetic (translational + rotational), plastic, damping (J)."""
    s = {
        k: np.asarray(series[k], dtype=float)
        for k in ("E_el_normal", "E_el_shear", "E_el_roll", "E_kin_trans", "E_kin_rot", "D_plastic", "D_damping")
    }
    return (
        s["E_el_normal"]
        + s["E_el_shear"]
        + s["E_el_roll"]
        + s["E_kin_trans"]
        + s["E_kin_rot"]
        + s["D_plastic"]
        + s["D_damping"]
    )


_TINY = np.finfo(float).tiny


def energy_closure(series, tiny=_TINY):
    """Relative energy balance error over time: |W − E| / max(|W|, tiny).

    W is the boundary work ``W_boundary``; E = Ee + Ek + Dp + Dn as in
    :func:`energy_total`. Zero means the balance closes exactly; where W is
    still zero (the first sample) the ratio is 0 if E is zero too.
    """
    w = np.asarray(series["W_boundary"], dtype=float)
    return np.abs(w - energy_total(series)) / np.maximum(np.abs(w), tiny)
