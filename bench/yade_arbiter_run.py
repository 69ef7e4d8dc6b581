"""The arbiter's YADE side, for bench/yade_arbiter.py (run by YADE's own Python:
    yade -j1 -n -x bench/yade_arbiter_run.py SPECIMEN.npz OUT.csv
).  Builds the exported triax specimen (bench/yade_arbiter.py export) as YADE
clumps between six box walls and loads it with YADE's TriaxialStressController:
lateral walls at the confining stress, the platens at a constant (true) axial
strain rate, Cundall damping in NewtonIntegrator, the paper's linear law with
Coulomb friction (FrictMat, Ip2_FrictMat_FrictMat_FrictPhys: Kn = 2 Ec RaRb /
(Ra+Rb), Ks = nu Kn; Law2_ScGeom_FrictPhys_CundallStrack). C6 clusters carry
no contact moments, so no rolling law enters.

YADE's vertical axis is y (the controller's axis 2): the specimen's triax axes
(x, y, z) are laid on YADE's (z, x, y), a cyclic permutation.

One row per `row_strain` of the axial strain goes to OUT.csv (flushed, so a
run stopped early is read as far as it went), with the triax series' names
and conventions: eps1 = 1 - h/h0, epsv = V/V0 - 1, sigma1 the axial stress
and sigma2, sigma3 the lateral ones (triax's x and y), compression positive.
Progress goes to stdout."""

import math
import sys
import time

import numpy as np
from yade import O, utils
from yade.minieigenHP import Vector3
from yade.wrapper import (
    Bo1_Box_Aabb,
    Bo1_Sphere_Aabb,
    ForceResetter,
    FrictMat,
    Ig2_Box_Sphere_ScGeom,
    Ig2_Sphere_Sphere_ScGeom,
    InsertionSortCollider,
    InteractionLoop,
    Ip2_FrictMat_FrictMat_FrictPhys,
    Law2_ScGeom_FrictPhys_CundallStrack,
    NewtonIntegrator,
    PyRunner,
    TriaxialStressController,
)

specimen_file, out_file = sys.argv[1], sys.argv[2]
p = np.load(specimen_file)
PERM = [1, 2, 0]  # YADE axis k holds triax axis PERM[k]


def to_yade(v):
    v = np.asarray(v, dtype=float)
    return v[..., PERM]


sigma_c = float(p["confining_pressure_Pa"])
rate = float(p["strain_rate_per_s"])
target = float(p["target_strain"])
row_strain = float(p["row_strain"])
hold_steps = int(p["hold_steps"])
Ec, ks_over_kn, mu_deg, density = (float(x) for x in p["material"])
grains = FrictMat(young=Ec, poisson=ks_over_kn, frictionAngle=math.radians(mu_deg), density=density, label="grains")
wall_mat = FrictMat(
    young=Ec, poisson=ks_over_kn, frictionAngle=math.radians(float(p["wall_friction_deg"])), density=density
)
O.materials.append(grains)
O.materials.append(wall_mat)

# six boxes, ids 0..5 = x-, x+, y-, y+, z-, z+ (the controller's default ids);
# the controller's `thickness` is twice the bottom box's half-extent along y,
# so every box has the same half-thickness e along its normal
lo, hi = to_yade(p["wall_min"]), to_yade(p["wall_max"])
size = hi - lo
e = 0.5 * float(p["radius"].max())
centre = 0.5 * (lo + hi)
for axis in range(3):
    for side, face in ((-1, lo[axis]), (1, hi[axis])):
        c = centre.copy()
        c[axis] = face + side * e
        ext = 1.5 * size  # lateral reach: the box widens as it is sheared
        ext[axis] = e
        O.bodies.append(utils.box(tuple(c), tuple(ext), fixed=True, material=wall_mat))

pos, rad, owner = to_yade(p["position"]), p["radius"], p["owner"]
n_clusters = len(p["cluster_mass"])
members = [[] for _ in range(n_clusters)]
for i, c in enumerate(owner):
    members[int(c)].append(i)
scale_v = float(p["velocity_scale"])
clump_ids = []
for c in range(n_clusters):
    spheres = [utils.sphere(tuple(pos[i]), float(rad[i]), material=grains) for i in members[c]]
    cid, _ = O.bodies.appendClumped(spheres)
    b = O.bodies[cid]
    # the union's mass and (isotropic, for C6) inertia from the triax library,
    # not YADE's sum over members, which counts the overlaps twice
    b.state.mass = float(p["cluster_mass"][c])
    inertia = to_yade(p["cluster_inertia"][c])
    b.state.inertia = Vector3(*inertia)
    b.state.vel = Vector3(*(scale_v * to_yade(p["cluster_velocity"][c])))
    b.state.angVel = Vector3(*(scale_v * to_yade(p["cluster_angular_velocity"][c])))
    clump_ids.append(cid)

triax = TriaxialStressController(
    internalCompaction=False,
    stressMask=7,
    goal1=-sigma_c,
    goal2=-sigma_c,
    goal3=-sigma_c,
    max_vel=float(p["max_wall_speed_m_s"]),
    label="triax",
)
O.engines = [
    ForceResetter(),
    InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Box_Aabb()]),
    InteractionLoop(
        [Ig2_Sphere_Sphere_ScGeom(), Ig2_Box_Sphere_ScGeom()],
        [Ip2_FrictMat_FrictMat_FrictPhys()],
        [Law2_ScGeom_FrictPhys_CundallStrack()],
    ),
    triax,
    NewtonIntegrator(damping=float(p["local_damping"])),
]
O.dt = float(p["time_step"])

AXIAL = 1  # YADE's y
LATERAL = (2, 0)  # YADE's z and x: triax's x and y (sigma2, sigma3)


def box():
    """Platen gaps (L per YADE axis) from the inner faces."""
    x = [O.bodies[k].state.pos for k in range(6)]
    return np.array([x[2 * a + 1][a] - x[2 * a][a] - 2 * e for a in range(3)])


def wall_stress(L):
    """Mean compressive stress on each pair of walls (Pa)."""
    s = np.zeros(3)
    for a in range(3):
        area = np.prod([L[b] for b in range(3) if b != a])
        f = 0.5 * (-O.forces.f(2 * a)[a] + O.forces.f(2 * a + 1)[a])  # a wall pushed outwards: compression
        s[a] = f / area
    return s


def contacts_between_grains():
    n = 0
    for i in O.interactions:
        if i.isReal and i.id1 >= 6 and i.id2 >= 6:
            n += 1
    return n


# 1. the specimen at rest under sigma_c, all six walls stress-controlled: YADE
# starts without triax's contact history (shear forces), so it settles first
t_wall = time.time()
O.run(hold_steps, True)
L = box()
s = wall_stress(L)
print(f"hold: {hold_steps} steps, wall stresses {s / 1e3} kPa (target {sigma_c / 1e3}), box {L} m", flush=True)

# 2. the loading: the platens at a constant strain rate, the lateral walls at sigma_c
triax.stressMask = 5  # axes 1 and 3 (x, z) stress-controlled; axis 2 (y) at goal2 strain rate
triax.goal2 = -rate
triax.height0 = triax.width0 = triax.depth0 = 0  # strains from here (set on the next computeStressStrain)
L0 = box()
V0 = float(np.prod(L0))
out = open(out_file, "w")
out.write("step,time,eps1,epsv,sigma1,sigma2,sigma3,n_contacts,coordination,wall_s\n")
n_grains = n_clusters
start_step, start_time = O.iter, O.time
state = {"next": 0.0, "next_z": 0.0}


def record():
    L = box()
    eps1 = 1.0 - L[AXIAL] / L0[AXIAL]
    if eps1 < state["next"] - 1e-12:
        return
    s = wall_stress(L)
    epsv = float(np.prod(L)) / V0 - 1.0
    # the coordination number every 1 %: a Python loop over every interaction
    nc = ""
    if eps1 >= state["next_z"] - 1e-12:
        n = contacts_between_grains()
        nc = f"{n},{2.0 * n / n_grains}"
        state["next_z"] += 0.01
        el = time.time() - t_wall
        print(
            f"eps1 {100 * eps1:.2f} % | q/p {((s[AXIAL] - 0.5 * (s[LATERAL[0]] + s[LATERAL[1]])) / sigma_c):.3f}"
            f" | epsv {100 * epsv:.3f} % | {O.iter - start_step} steps | {el:.0f} s",
            flush=True,
        )
    else:
        nc = ","
    out.write(
        f"{O.iter - start_step},{O.time - start_time},{eps1!r},{epsv!r},{s[AXIAL]!r},{s[LATERAL[0]]!r},"
        f"{s[LATERAL[1]]!r},{nc},{time.time() - t_wall:.1f}\n"
    )
    out.flush()
    state["next"] += row_strain
    if eps1 >= target:
        O.pause()


O.engines = O.engines + [PyRunner(command="record()", iterPeriod=int(p["record_every_steps"]), initRun=True)]
O.run()
O.wait()
out.close()
print("done", flush=True)
