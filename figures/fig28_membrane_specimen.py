"""Figure 28: the deformed dense specimen with flexible membranes at
epsilon_1 = 30 % (the snapshot nearest to it): (a) the entire specimen,
(b) the specimen without its front membrane (the -y side, facing the
camera). Grains are drawn as shaded markers sized by their radius and
coloured by height; the membrane as its triangles (datasets
/snapshots/<k>/membrane_nodes, membrane_faces and optional membrane_side,
described in figures/sm_panels.py). A result without membrane datasets is
drawn from its grains alone. Study membranes, case membranes (or else the
first run given). The membrane is drawn through its spheres' centres, a
sphere radius outside the surface the grains touch."""

import sm_panels
import style
from style import plt
from triaxdem import results

STUDY = "membranes"
TARGET_STRAIN = 0.30


def pick(paths):
    """The run to draw: membranes/membranes if given, else the first path (or None)."""
    found = style.by_case(paths, STUDY)
    if "membranes" in found:
        return found["membranes"]
    return paths[0] if paths else None


def make_figure(paths):
    path = pick(list(paths))
    fig = plt.figure(figsize=(7.0, 3.6))
    axes = [fig.add_subplot(1, 2, i + 1, projection="3d") for i in range(2)]
    titles = ["(a) entire specimen", "(b) without the front membrane"]
    if path is None or not results.list_snapshots(path):
        for ax, title in zip(axes, titles):
            ax.set_title(title, fontsize=8)
            ax.set_axis_off()
            style.no_data(ax)
        return fig
    snaps = results.list_snapshots(path)
    k, eps = min(snaps, key=lambda s: abs(s[1] - TARGET_STRAIN))
    snap = results.load_snapshot(path, k)
    membrane = sm_panels.load_membrane(path, k)
    for ax, title, drop in zip(axes, titles, [(), (sm_panels.FRONT_SIDE,)]):
        sm_panels.draw_specimen(ax, snap, membrane, drop_sides=drop)
        ax.set_title(title, fontsize=8)
    note = f"snapshot {k}: ε1 = {100 * eps:.1f} %"
    if membrane is None:
        note += " (no membrane data in this result: grains only)"
    fig.text(0.5, 0.02, note, ha="center", fontsize=7, color="0.3")
    return fig


main = style.command(__doc__, make_figure)


if __name__ == "__main__":
    main()
