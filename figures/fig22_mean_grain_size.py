"""Figure 22: effect of the mean grain size (SM spheres with contact moments,
10 cm cube; study mean_grain_size) on (A) sigma_1 and (B) epsilon_v against
epsilon_1: curves a d50 = 2.5 mm (1.25-3.75 mm), b d50 = 5 mm (2.5-7.5 mm),
c d50 = 10 mm (5-15 mm). The paper's experimental curve d is not drawn (the
paper gives no table of it)."""

import sm_panels
import style

STUDY = "mean_grain_size"
CASES = [
    ("d50_2p5mm", "a", "d50 = 2.5 mm (1.25–3.75 mm)"),
    ("d50_5mm", "b", "d50 = 5 mm (2.5–7.5 mm)"),
    ("d50_10mm", "c", "d50 = 10 mm (5–15 mm)"),
]


def make_figure(paths):
    return sm_panels.stress_and_volume_figure(paths, STUDY, CASES)


main = style.command(__doc__, make_figure)


if __name__ == "__main__":
    main()
