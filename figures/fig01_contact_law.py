"""Figure 1: the contact law of the solver, from its own single-contact driver
(`triax contact-law`): (a) tangential force against tangential displacement
through the Coulomb cap and back, (b) normal force against overlap with
elastic unloading and no tension, (c) contact moment against relative
rotation through the rolling cap (set SM: Ec = 0.3 GPa, nu_c = 0.3, mu = 18 deg,
beta = 0.7, eta = 0.4, two spheres of R = 2.5 mm)."""

import argparse

import h5py
import numpy as np

import style
from style import plt


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("curves", help="HDF5 from `triax contact-law`")
    p.add_argument("-o", "--output", required=True, help="PNG path (a PDF is written beside it)")
    a = p.parse_args(argv)
    with h5py.File(a.curves, "r") as f:
        t = {k: np.asarray(f["tangential"][k]) for k in ("displacement", "force")}
        n = {k: np.asarray(f["normal"][k]) for k in ("overlap", "force")}
        r = {k: np.asarray(f["rolling"][k]) for k in ("rotation", "moment")}
        tan_mu = float(f.attrs["tan_friction"])
        fn = float(f.attrs["normal_stiffness_N_m"]) * float(f.attrs["overlap_of_shear_paths_m"])
        lever = float(f.attrs["rolling_lever_m"])
    fig, ax = plt.subplots(1, 3)
    ax[0].plot(1e6 * t["displacement"], t["force"], "k-")
    for s in (1, -1):
        ax[0].axhline(s * tan_mu * fn, color="r", ls=":", lw=0.8, label=r"$\pm F_n \tan\mu$" if s > 0 else None)
    ax[0].set(xlabel=r"$u_s$ [$\mu$m]", ylabel=r"$F_s$ [N]", title="(a) tangential")
    ax[1].plot(1e6 * n["overlap"], n["force"], "k-")
    ax[1].set(xlabel=r"$U$ [$\mu$m]", ylabel=r"$F_n$ [N]", title="(b) normal")
    ax[2].plot(1e3 * r["rotation"], 1e3 * r["moment"], "k-")
    for s in (1, -1):
        ax[2].axhline(
            s * 1e3 * lever * fn, color="r", ls=":", lw=0.8, label=r"$\pm \eta \bar R F_n$" if s > 0 else None
        )
    ax[2].set(xlabel=r"$\theta$ [mrad]", ylabel=r"$M$ [N mm]", title="(c) rolling")
    ax[0].legend(loc="lower right")
    ax[2].legend(loc="lower right")
    fig.tight_layout()
    style.save(fig, a.output)


if __name__ == "__main__":
    main()
