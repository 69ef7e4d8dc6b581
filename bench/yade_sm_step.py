"""The SM step in YADE, for bench/yade_vs_triax.py (run by YADE's own Python:
    yade -j1 -n -x bench/yade_sm_step.py PACKING.npz STEPS
).  Builds the packing that triax's bench uses (same spheres, positions,
velocities, walls, time step) with YADE's engines for the paper's law: the
linear contact with Coulomb friction and the rolling resistance of
Law2_ScGeom6D_CohFrictPhys_CohesionMoment (Kr = alphaKr Ks Ra Rb, moment cap
etaRoll (Ra+Rb)/2 Fn), Cundall local damping 0.08 in NewtonIntegrator, and six
fixed box walls.  Prints one JSON line with the throughput."""

import json
import math
import sys
import time

import numpy as np
from yade import O, utils
from yade.wrapper import (
    Bo1_Box_Aabb,
    Bo1_Sphere_Aabb,
    CohFrictMat,
    ForceResetter,
    Ig2_Box_Sphere_ScGeom6D,
    Ig2_Sphere_Sphere_ScGeom6D,
    InsertionSortCollider,
    InteractionLoop,
    Ip2_CohFrictMat_CohFrictMat_CohFrictPhys,
    Law2_ScGeom6D_CohFrictPhys_CohesionMoment,
    NewtonIntegrator,
)

packing_file, steps = sys.argv[1], int(sys.argv[2])
p = np.load(packing_file)
m = p["material"]  # contact modulus, Ks/Kn, friction deg, beta, eta, density, damping
grains = CohFrictMat(
    young=m[0],
    poisson=m[1],
    frictionAngle=math.radians(m[2]),
    alphaKr=m[3],
    etaRoll=m[4],
    density=m[5],
    momentRotationLaw=True,
    isCohesive=False,
    label="grains",
)
walls = CohFrictMat(
    young=m[0],
    poisson=m[1],
    frictionAngle=0.0,
    alphaKr=0.0,
    etaRoll=0.0,
    density=m[5],
    momentRotationLaw=False,
    isCohesive=False,
    label="walls",
)
O.materials.append(grains)
O.materials.append(walls)
thickness = float(p["radius"].max())
lo, hi = p["wall_min"], p["wall_max"]
for box in utils.aabbWalls([tuple(lo), tuple(hi)], thickness=thickness, oversizeFactor=1.5, material=walls):
    O.bodies.append(box)
for x, r, v, w in zip(p["position"], p["radius"], p["velocity"], p["angular_velocity"]):
    b = utils.sphere(tuple(x), float(r), material=grains)
    b.state.vel = tuple(v)
    b.state.angVel = tuple(w)
    O.bodies.append(b)
O.engines = [
    ForceResetter(),
    InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Box_Aabb()], verletDist=0.5 * float(p["radius"].min())),
    InteractionLoop(
        [Ig2_Sphere_Sphere_ScGeom6D(), Ig2_Box_Sphere_ScGeom6D()],
        [Ip2_CohFrictMat_CohFrictMat_CohFrictPhys()],
        [Law2_ScGeom6D_CohFrictPhys_CohesionMoment(always_use_moment_law=True, useIncrementalForm=True)],
    ),
    NewtonIntegrator(damping=float(m[6])),
]
O.dt = float(p["time_step"])
O.run(200, True)  # contacts formed, collider settled
t0 = time.perf_counter()
O.run(steps, True)
seconds = time.perf_counter() - t0
spheres = len(p["radius"])
contacts = sum(1 for i in O.interactions if i.isReal and i.id1 >= 6 and i.id2 >= 6)
print(
    json.dumps(
        {
            "code": "yade",
            "spheres": spheres,
            "steps": steps,
            "seconds": seconds,
            "contacts": contacts,
            "particle_steps_per_s": spheres * steps / seconds,
        }
    )
)
