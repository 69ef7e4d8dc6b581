"""Where the coordination numbers of a membrane run and a rigid-wall run differ
(figure 27, issue #36): grain-grain contacts per grain in each snapshot of a
result file, for the grains whose centre lies within 1 d50 of the lateral
boundary (the snapshot's box_min/box_max: the walls, or the membrane's contact
surface; a centre beyond that mean surface counts here too), 1-2 d50 from
it, and further in (d50 the mean grain diameter).
Contacts with walls or membrane spheres are not counted, as in the /series
column `coordination`.

    python bench/coordination_zones.py RESULT.h5 [RESULT.h5 ...]

One line per snapshot: eps1, the mean over all grains, then each zone's mean
with its grain count in brackets, and the lateral widths."""

import argparse

import h5py
import numpy as np

ZONES = (("<1 d50", -np.inf, 1.0), ("1-2 d50", 1.0, 2.0), (">=2 d50", 2.0, np.inf))


def zone_coordination(snapshot) -> tuple[float, list[tuple[str, float, int]], np.ndarray]:
    x = snapshot["position"][:]
    radius = snapshot["radius"][:]
    n = len(radius)
    bodies = snapshot["contact_bodies"][:]
    grain_pair = np.all((bodies >= 0) & (bodies < n), axis=1)
    contacts = np.bincount(bodies[grain_pair].ravel(), minlength=n)
    lo, hi = snapshot.attrs["box_min"], snapshot.attrs["box_max"]
    d50 = 2 * radius.mean()
    depth = np.minimum.reduce([x[:, 0] - lo[0], hi[0] - x[:, 0], x[:, 1] - lo[1], hi[1] - x[:, 1]]) / d50
    zones = []
    for name, a, b in ZONES:
        inside = (depth >= a) & (depth < b)
        zones.append((name, float(contacts[inside].mean()) if inside.any() else float("nan"), int(inside.sum())))
    return float(contacts.mean()), zones, hi - lo


def main(argv=None) -> None:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("results", nargs="+")
    args = p.parse_args(argv)
    for path in args.results:
        with h5py.File(path, "r") as f:
            for key in sorted(f["snapshots"], key=int):
                g = f["snapshots"][key]
                whole, zones, size = zone_coordination(g)
                parts = " ".join(f"{name} {mean:.2f} ({count})" for name, mean, count in zones)
                print(
                    f"{path} eps1 {g.attrs['eps1']:.3f}: all {whole:.2f} | {parts} | "
                    f"width {size[0] * 1e3:.1f} x {size[1] * 1e3:.1f} mm"
                )


if __name__ == "__main__":
    main()
