"""Figure 24: energies during loading without the contact moments' part (SM
spheres with contact moments) for (A) the base specimen (10 cm cube, d50 =
5 mm, 2.5-7.5 mm), (B) the grain size range 1.5-8.5 mm, (C) d50 = 2.5 mm
(1.25-3.75 mm) and (D) the 5 cm cube: curves a total energy E, b plastic
dissipation of the sliding forces Dp, c normal elastic energy En^e,
d tangential elastic energy Es^e, e damping dissipation Dn against epsilon_1,
counted from the start of loading. E and Dp leave out the rolling elastic
energy and the rolling plastic dissipation; Dn is recorded as one number and
includes the damping of the rotations.

Sources: (A) realisations/seed1 (the base scene: seed 1, no change), or else
the identical base cases grain_range/base, mean_grain_size/d50_5mm,
specimen_size/cube_10cm; (B) grain_range/wide; (C) mean_grain_size/d50_2p5mm;
(D) specimen_size/cube_5cm."""

from functools import partial

import sm_panels
import style

#: Panel letter -> (title, candidate (study, case) in order of preference).
PANELS = {
    "A": (
        "10 cm, d50 5 mm, 2.5–7.5 mm",
        [
            ("realisations", "seed1"),
            ("grain_range", "base"),
            ("mean_grain_size", "d50_5mm"),
            ("specimen_size", "cube_10cm"),
        ],
    ),
    "B": ("10 cm, d50 5 mm, 1.5–8.5 mm", [("grain_range", "wide")]),
    "C": ("10 cm, d50 2.5 mm, 1.25–3.75 mm", [("mean_grain_size", "d50_2p5mm")]),
    "D": ("5 cm, d50 5 mm, 2.5–7.5 mm", [("specimen_size", "cube_5cm")]),
}


def sources(paths):
    """{panel letter: (study, case, path)} of the panels that have a run."""
    runs = {style.study_case(p): p for p in paths}
    out = {}
    for letter, (_, candidates) in PANELS.items():
        for study, case in candidates:
            if (study, case) in runs:
                out[letter] = (study, case, runs[(study, case)])
                break
    return out


def make_figure(paths):
    src = sources(paths)
    found = {letter: s[2] for letter, s in src.items()}
    panels = [(letter, letter, title) for letter, (title, _) in PANELS.items()]
    fig = sm_panels.panel_grid(
        found, panels, partial(sm_panels.energy_panel, without_moments=True), ncols=2, figsize=(7.0, 5.2)
    )
    sm_panels.geometry_note(fig, [(letter, s[0], s[1], s[2]) for letter, s in src.items()])
    return fig


main = style.command(__doc__, make_figure)


if __name__ == "__main__":
    main()
