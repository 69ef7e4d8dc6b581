"""Figure 27: coordination number (grain-grain contacts per grain) against
epsilon_1 with flexible membranes (curve a) and rigid lateral walls (curve b)
(SM spheres with contact moments; study membranes), from the start of the
loading (for the membranes: once seated)."""

import sm_panels
import style

STUDY = "membranes"
CASES = [("membranes", "a", "membranes"), ("rigid", "b", "rigid walls")]


def make_figure(paths):
    return sm_panels.coordination_figure(paths, STUDY, CASES)


main = style.command(__doc__, make_figure)


if __name__ == "__main__":
    main()
