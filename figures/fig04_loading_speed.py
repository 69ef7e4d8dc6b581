"""Figure 4: effect of the loading speed of the platens on sigma_1 against
epsilon_1 for the dense six-sphere-cluster specimen (set C6, e0 = 0.53):
(a) v = 100 mm/s, (b) v = 10 mm/s, (c) v = 1 mm/s (study loading_speed).
The legend gives each run's inertial number I (root attribute
inertial_number), the measure of how quasi-static the loading is."""

import c6_panels as P
import style
from style import LABEL, plt, results

STUDY = "loading_speed"
ORDER = [
    ("v100mm_s", "a", "v = 100 mm/s", "tab:red"),
    ("v10mm_s", "b", "v = 10 mm/s", "k"),
    ("v1mm_s", "c", "v = 1 mm/s", "tab:blue"),
]


def make_figure(paths):
    fig, ax = plt.subplots(figsize=(3.6, 2.8))
    missing = []
    for (case, path), (_, letter, text, colour) in zip(P.select(paths, STUDY, [o[0] for o in ORDER]), ORDER):
        label = f"({letter}) {text}"
        if path is None:
            missing.append(label)
            continue
        inertial = results.load_attrs(path).get("inertial_number")
        if inertial is not None:
            label += f" (I = {float(inertial):.1e})"
        c = style.loading_curves(path)
        ax.plot(c["eps1"], c["sigma1"], color=colour, lw=1.0, label=label, gid=f"sigma1:{case}")
    ax.set(xlabel=LABEL["eps1"], ylabel=LABEL["sigma1"])
    ax.set_title("loading speed", fontsize=8)
    return P.finish(fig, ax, missing, loc="lower right")


main = style.command(__doc__, make_figure)


if __name__ == "__main__":
    main()
