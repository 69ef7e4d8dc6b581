"""Figure 23: effect of the specimen size (SM spheres with contact moments,
d50 = 5 mm; study specimen_size) on (A) sigma_1 and (B) epsilon_v against
epsilon_1: curve a 10 x 10 x 10 cm3, curve b 5 x 5 x 5 cm3."""

import sm_panels
import style

STUDY = "specimen_size"
CASES = [("cube_10cm", "a", "10×10×10 cm³"), ("cube_5cm", "b", "5×5×5 cm³")]


def make_figure(paths):
    return sm_panels.stress_and_volume_figure(paths, STUDY, CASES)


main = style.command(__doc__, make_figure)


if __name__ == "__main__":
    main()
