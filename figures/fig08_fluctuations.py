"""Figure 8: displacement fluctuations of the six-sphere-cluster specimens
(set C6, study void_ratio) at epsilon_1 = 25 % (or the last snapshot, if the
run stops before), (a) loose (e0 = 0.79) and (b) dense (e0 = 0.53). Each
arrow is a sphere of the vertical mid-section (centre within d50/2 of the
plane through the specimen centre normal to y), drawn at its centre with the
x and z components of its displacement_fluctuation: the displacement over
the snapshot's fluctuation_steps time steps minus the affine part of the
homogeneous strain. Both panels share one arrow scale (the key)."""

import h5py
import numpy as np

import c6_panels as P
import style
from style import plt, results

STUDY = "void_ratio"
ORDER = [("loose", "a"), ("dense", "b")]
TARGET = 0.25
ARROW_OF_D50 = 0.8  # the 99th percentile of |fluctuation| is drawn this many d50 long


def fluctuation_section(path, k):
    """(snapshot, mask of the mid-section spheres, d50) of snapshot k."""
    snap = results.load_snapshot(path, k)
    d50 = P.d50(path)
    return snap, P.mid_slab(snap, d50), d50


def fluctuation_steps(path, k):
    with h5py.File(path, "r") as f:
        return int(f["snapshots"][str(k)].attrs.get("fluctuation_steps", 0))


def make_figure(paths):
    fig, ax = plt.subplots(1, 2, figsize=(7.0, 3.8))
    drawn = []
    for axis, (case, letter) in zip(ax, ORDER):
        axis.grid(False)
        path = dict(P.select(paths, STUDY, [case]))[case]
        hit = P.snapshot_or_last(path, TARGET) if path else None
        if hit is None:
            P.panel_title(axis, letter, rf"{P.E0_LABEL[case]}, $\varepsilon_1$ = {100 * TARGET:.0f} %")
            style.no_data(axis, "no run of this case at this scale" if path is None else "no snapshot")
            continue
        k, eps = hit
        snap, sel, d50 = fluctuation_section(path, k)
        if "displacement_fluctuation" not in snap:
            style.no_data(axis, "the result holds no displacement fluctuations")
            continue
        fl = snap["displacement_fluctuation"][sel]
        drawn.append((axis, case, k, snap, sel, fl, d50))
        P.panel_title(axis, letter, f"{P.E0_LABEL[case]}, {P.snapshot_title(TARGET, eps)}")
        n = fluctuation_steps(path, k)
        axis.set(
            xlabel="x [mm]" + (f"\n{int(sel.sum())} spheres, fluctuation over {n} steps" if n else ""), ylabel="z [mm]"
        )
    if drawn:
        mags = np.concatenate([np.hypot(fl[:, 0], fl[:, 2]) for *_, fl, _ in drawn])
        ref = float(np.percentile(mags, 99)) if mags.size else 0.0
        ref = ref if ref > 0 else 1e-9
        d50 = drawn[0][-1]
        scale = 1e6 * ref / (ARROW_OF_D50 * 1e3 * d50)  # µm of fluctuation per mm of arrow
        key = float(f"{1e6 * ref:.1g}")
        for axis, case, k, snap, sel, fl, _ in drawn:
            pos = 1e3 * snap["position"][sel]
            q = axis.quiver(
                pos[:, 0],
                pos[:, 2],
                1e6 * fl[:, 0],
                1e6 * fl[:, 2],
                angles="xy",
                scale_units="xy",
                scale=scale,
                width=0.003,
                headwidth=3,
                color="k",
                gid=f"fluctuation:{case}:{k}",
            )
            P.specimen_outline(axis, snap)
            lo, hi = axis.get_ylim()
            axis.set_ylim(lo, hi + 0.1 * (hi - lo))  # room for the key above the specimen
            axis.quiverkey(
                q,
                0.1,
                0.955,
                key,
                f"{key:g} µm (same scale in both panels)",
                labelpos="E",
                coordinates="axes",
                fontproperties={"size": 6},
            )
    fig.tight_layout()
    return fig


main = style.command(__doc__, make_figure)


if __name__ == "__main__":
    main()
