"""Figure 20: coordination number (grain-grain contacts per grain, twice the
contacts over the grains) against epsilon_1 for the three grain size ranges
at d50 = 5 mm (SM; study grain_range): curves a 3.75-6.25 mm, b 2.5-7.5 mm,
c 1.5-8.5 mm."""

import sm_panels
import style

STUDY = "grain_range"
CASES = [("narrow", "a", "3.75–6.25 mm"), ("base", "b", "2.5–7.5 mm"), ("wide", "c", "1.5–8.5 mm")]


def make_figure(paths):
    return sm_panels.coordination_figure(paths, STUDY, CASES)


main = style.command(__doc__, make_figure)


if __name__ == "__main__":
    main()
