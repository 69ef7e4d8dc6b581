"""Figure 14: the cluster shapes a-i of the solver's library (each a rigid
cluster of overlapping spheres, drawn at unit grain diameter in its principal
frame), grouped as the mixtures A, B and C, with their computed (a, c1, c2).
Reads the HDF5 of `triax shapes -o`."""

import argparse

import h5py
import numpy as np

import style
from style import plt


def draw_cluster(ax, centres, radii, n=16):
    u, v = np.meshgrid(np.linspace(0, 2 * np.pi, n), np.linspace(0, np.pi, n // 2 + 1))
    unit = np.stack([np.cos(u) * np.sin(v), np.sin(u) * np.sin(v), np.cos(v)])
    for c, r in zip(centres, radii):
        x, y, z = c[:, None, None] + r * unit
        ax.plot_surface(x, y, z, color="tab:orange", linewidth=0, antialiased=True, shade=True, alpha=0.9)
    ax.set(xlim=(-0.5, 0.5), ylim=(-0.5, 0.5), zlim=(-0.5, 0.5))
    ax.set_box_aspect((1, 1, 1))
    ax.set_axis_off()
    ax.view_init(elev=25, azim=35)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("library", help="HDF5 from `triax shapes -o`")
    p.add_argument("-o", "--output", required=True, help="PNG path (a PDF is written beside it)")
    a = p.parse_args(argv)
    with h5py.File(a.library, "r") as f:
        mixtures = {m: f["mixtures"][m].attrs["shapes"] for m in f["mixtures"]}
        mixtures = {m: (s.decode() if isinstance(s, bytes) else str(s)).split(",") for m, s in mixtures.items()}
        shapes = {
            n: (np.asarray(g["centre"]), np.asarray(g["radius"]), np.asarray(g.attrs["indexes_a_c1_c2"]))
            for n, g in f["shapes"].items()
        }
    rows = sorted(mixtures)
    fig = plt.figure(figsize=(6.0, 2.0 * len(rows)))
    for i, mix in enumerate(rows):
        for j, name in enumerate(mixtures[mix]):
            ax = fig.add_subplot(len(rows), 3, 3 * i + j + 1, projection="3d")
            c, r, idx = shapes[name]
            draw_cluster(ax, c, r)
            ax.set_title(f"mixture {mix}: shape {name}\na={idx[0]:.2f} c1={idx[1]:.2f} c2={idx[2]:.2f}", fontsize=7)
    style.save(fig, a.output)


if __name__ == "__main__":
    main()
