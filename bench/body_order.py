"""How far apart in memory the two bodies of a contact are: the mean |i - j|
over the sphere-sphere contacts of each snapshot of a result file, in the
file's body order and in two spatial orders of the same positions (what a
renumbering at that snapshot would give).

    .venv/bin/python bench/body_order.py RESULT.h5 [--snapshots 0 -1]
    .venv/bin/python bench/body_order.py STATE.h5    (a specimen, checkpoint or bench packing: its /state)

Printed per snapshot: eps1, spheres, contacts; mean and median |i - j|; the
share of contacts whose partner lies within 64 bodies (a few cache lines of
a per-body array, so likely still in L1 from the neighbour before); the same
for the bodies sorted by a Morton key of cells one mean diameter wide, and
for cluster members kept after their cluster (ties by id). The step's cost
grows with the partners that are far: each costs a miss per per-body array
it reads."""

import argparse

import h5py
import numpy as np


def morton_order(position, cell):
    """Body ids sorted by the Morton (z-order) key of their cell, ties by id."""
    lo = position.min(axis=0)
    c = np.floor((position - lo) / cell).astype(np.uint64)
    key = np.zeros(len(position), dtype=np.uint64)
    for bit in range(21):
        for k in range(3):
            key |= ((c[:, k] >> np.uint64(bit)) & np.uint64(1)) << np.uint64(3 * bit + k)
    return np.lexsort((np.arange(len(position)), key))


def gaps(a, b, rank):
    d = np.abs(rank[a].astype(np.int64) - rank[b].astype(np.int64))
    return d.mean(), np.median(d), (d <= 64).mean()


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("result")
    p.add_argument("--snapshots", type=int, nargs="*", default=None, help="indices (default: all; -1 the last)")
    a = p.parse_args(argv)
    with h5py.File(a.result, "r") as f:
        if "snapshots" not in f or not len(f["snapshots"]):
            st = f["state"]
            report("state", np.nan, st["position"][:], st["radius"][:], st["pair_bodies"][:], None)
            return
        snaps = f["snapshots"]
        keys = sorted(snaps.keys(), key=int)
        chosen = keys if a.snapshots is None else [keys[k] for k in a.snapshots]
        first_rank = None
        for k in chosen:
            s = snaps[k]
            first_rank = report(
                f"snapshot {k}",
                float(s.attrs.get("eps1", np.nan)),
                s["position"][:],
                s["radius"][:],
                s["contact_bodies"][:],
                first_rank,
            )


def report(label, eps1, x, r, cb, first_rank):
    """Print one line for these contacts; returns the Morton ranks (the first's if given)."""
    cb = cb[(cb[:, 0] >= 0) & (cb[:, 1] >= 0)]  # sphere-sphere only
    ia, ib = cb[:, 0], cb[:, 1]
    n = len(x)
    identity = np.arange(n)
    order = morton_order(x, 2 * r.mean())
    rank = np.empty(n, dtype=np.int64)
    rank[order] = identity
    if first_rank is None:
        first_rank = rank
    m0, med0, near0 = gaps(ia, ib, identity)
    m1, med1, near1 = gaps(ia, ib, rank)
    m2, med2, near2 = gaps(ia, ib, first_rank)
    print(
        f"{label}: eps1 {eps1:.4f}  spheres {n}  contacts {len(ia)}  "
        f"file order: mean |i-j| {m0:.0f} median {med0:.0f} within 64 {near0:.2f}  "
        f"Morton: mean {m1:.0f} median {med1:.0f} within 64 {near1:.2f}  "
        f"first snapshot's Morton: mean {m2:.0f} median {med2:.0f} within 64 {near2:.2f}"
    )
    return first_rank


if __name__ == "__main__":
    main()
