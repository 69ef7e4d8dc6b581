# Rigid clusters of overlapping spheres ("model 1" grains): the shapes a-i and mixtures
# A-C of Kozicki, Tejchman & Muehlhaus (2014), Table I / Figure 14, and the six-sphere
# cluster C6 of their section 3.1 (identical to shape c).
# GENERATED from python/triaxdem/shapes.py (geometries, rules and accuracy are documented
# there) by
#   PYTHONPATH=python .venv/bin/python -m triaxdem.shape_search --write-yaml solver/shapes/cluster_shapes.yaml
# Do not edit by hand.
#
# Units and frame: lengths in units of the GRAIN DIAMETER d, defined as the diameter of the
#   smallest sphere enclosing the cluster; every cluster fits in a sphere of diameter 1
#   centred at the origin, and for every shape here d is also its longest extent (along x).
#   A grain of diameter d (from the grading) is obtained by multiplying all lengths by d,
#   volume by d^3, inertia_per_volume by d^2.  d_equivalent = (6 volume / pi)^(1/3) is the
#   volume-equivalent sphere diameter, for conversions.
#   The origin is the centre of mass of the union; x, y, z are principal axes of inertia
#   and the axes along which a is measured; x is the longest extent, z the shortest.
# spheres: one [x, y, z, r] per member sphere.
# volume: volume of the UNION of the member spheres (overlaps counted once).
# inertia_per_volume: principal moments of inertia of the union about x, y, z at uniform
#   density, divided by the volume (times density * volume = kg m^2 for the grain).
# extents: caliper widths of the union along x, y, z.
# a: largest / smallest extent along the principal axes of inertia.  Where principal
#   moments coincide (symmetric clusters) the axes are laid along the longest diameters:
#   the widest direction in the degenerate eigenspace first, then the widest orthogonal
#   to it.  (Gives a = 1 for the octahedral clusters c = C6 and h.)
# c1: volume of the smallest enclosing sphere / volume (= (pi/6) / volume here).
# c2: volume of the convex hull of the union / volume.
# Accuracy: volume and inertia < 1e-4 relative (exact line integrals along z, midpoint
#   rule on a 480 x 480 grid of lines); enclosing sphere exact to ~1e-9; hull volume
#   bracketed by inscribed and circumscribed polytopes (6000 points per sphere), c2 is the
#   midpoint and its relative error is below hull_error; a is exact.
# target: (a, c1, c2) from the paper's Table I (given there to two decimals).

grain_diameter: enclosing_sphere
shapes:
  a:
    description: "1 sphere"
    n_spheres: 1
    spheres:
      - [0.000000, 0.000000, 0.000000, 0.500000]
    volume: 0.5236006
    d_equivalent: 1.000001
    inertia_per_volume: [0.1000001, 0.1000001, 0.1000005]
    extents: [1.000000, 1.000000, 1.000000]
    a: 1.0000
    c1: 1.0000
    c2: 1.0000
    hull_error: 9.3e-04
    target: {a: 1.0, c1: 1.0, c2: 1.0}
  b:
    description: "5 spheres in a straight tapered chain along x (spindle)"
    n_spheres: 5
    spheres:
      - [0.000000, 0.000000, 0.000000, 0.250000]
      - [0.191037, 0.000000, 0.000000, 0.234973]
      - [-0.191037, 0.000000, 0.000000, 0.234973]
      - [0.382075, 0.000000, 0.000000, 0.117925]
      - [-0.382075, 0.000000, 0.000000, 0.117925]
    volume: 0.1261621
    d_equivalent: 0.622267
    inertia_per_volume: [0.0247944, 0.0604403, 0.0604402]
    extents: [1.000000, 0.500000, 0.500000]
    a: 2.0000
    c1: 4.1502
    c2: 1.0399
    hull_error: 7.1e-04
    target: {a: 2.0, c1: 4.15, c2: 1.04}
  c:
    description: "6 equal spheres at +-r on the three axes (octahedral, touching at the centre) = C6"
    n_spheres: 6
    spheres:
      - [0.250000, 0.000000, 0.000000, 0.250000]
      - [-0.250000, 0.000000, 0.000000, 0.250000]
      - [0.000000, 0.250000, 0.000000, 0.250000]
      - [0.000000, -0.250000, 0.000000, 0.250000]
      - [0.000000, 0.000000, 0.250000, 0.250000]
      - [0.000000, 0.000000, -0.250000, 0.250000]
    volume: 0.3136778
    d_equivalent: 0.843002
    inertia_per_volume: [0.0757997, 0.0757997, 0.0758004]
    extents: [1.000000, 1.000000, 1.000000]
    a: 1.0000
    c1: 1.6692
    c2: 1.1406
    hull_error: 5.5e-04
    target: {a: 1.0, c1: 1.67, c2: 1.14}
  d:
    description: "5 spheres: flat cross of 4 arm spheres at distance r (radius r) around a smaller hub"
    n_spheres: 5
    spheres:
      - [0.000000, 0.000000, 0.000000, 0.146987]
      - [0.250000, 0.000000, 0.000000, 0.250000]
      - [-0.250000, 0.000000, 0.000000, 0.250000]
      - [0.000000, 0.250000, 0.000000, 0.250000]
      - [0.000000, -0.250000, 0.000000, 0.250000]
    volume: 0.2318510
    d_equivalent: 0.762202
    inertia_per_volume: [0.0603816, 0.0603816, 0.0938834]
    extents: [1.000000, 1.000000, 0.500000]
    a: 2.0000
    c1: 2.2583
    c2: 1.1508
    hull_error: 6.2e-04
    target: {a: 2.0, c1: 2.26, c2: 1.15}
  e:
    description: "7 spheres: straight chain of 3 along x plus a flat quad of 4 around the middle"
    n_spheres: 7
    spheres:
      - [0.000000, 0.000000, 0.000000, 0.250000]
      - [0.271465, 0.000000, 0.000000, 0.228535]
      - [-0.271465, 0.000000, 0.000000, 0.228535]
      - [0.135733, 0.095635, 0.000000, 0.228535]
      - [0.135733, -0.095635, 0.000000, 0.228535]
      - [-0.135733, 0.095635, 0.000000, 0.228535]
      - [-0.135733, -0.095635, 0.000000, 0.228535]
    volume: 0.1774829
    d_equivalent: 0.697246
    inertia_per_volume: [0.0340178, 0.0672140, 0.0755684]
    extents: [1.000000, 0.648340, 0.500000]
    a: 2.0000
    c1: 2.9501
    c2: 1.0499
    hull_error: 6.4e-04
    target: {a: 2.0, c1: 2.95, c2: 1.05}
  f:
    description: "13 spheres: flat lens, hub plus two staggered rings of 6 in the x-y plane"
    n_spheres: 13
    spheres:
      - [0.000000, 0.000000, 0.000000, 0.250049]
      - [0.203887, 0.117714, 0.000000, 0.224896]
      - [0.000000, 0.235428, 0.000000, 0.224896]
      - [-0.203887, 0.117714, 0.000000, 0.224896]
      - [-0.203887, -0.117714, 0.000000, 0.224896]
      - [-0.000000, -0.235428, 0.000000, 0.224896]
      - [0.203887, -0.117714, 0.000000, 0.224896]
      - [0.288991, 0.000000, 0.000000, 0.211009]
      - [0.144496, 0.250274, 0.000000, 0.211009]
      - [-0.144496, 0.250274, 0.000000, 0.211009]
      - [-0.288991, 0.000000, 0.000000, 0.211009]
      - [-0.144496, -0.250274, 0.000000, 0.211009]
      - [0.144496, -0.250274, 0.000000, 0.211009]
    volume: 0.2524118
    d_equivalent: 0.784098
    inertia_per_volume: [0.0614687, 0.0614693, 0.0977671]
    extents: [1.000000, 0.922565, 0.500098]
    a: 1.9996
    c1: 2.0744
    c2: 1.0446
    hull_error: 5.6e-04
    target: {a: 2.0, c1: 2.08, c2: 1.03}
  g:
    description: "5 spheres: flat cross with long x arms and short y arms"
    n_spheres: 5
    spheres:
      - [0.000000, 0.000000, 0.000000, 0.285714]
      - [0.277369, 0.000000, 0.000000, 0.222631]
      - [-0.277369, 0.000000, 0.000000, 0.222631]
      - [0.000000, 0.188703, 0.000000, 0.222631]
      - [0.000000, -0.188703, 0.000000, 0.222631]
    volume: 0.1863295
    d_equivalent: 0.708643
    inertia_per_volume: [0.0409961, 0.0610596, 0.0743035]
    extents: [1.000000, 0.822669, 0.571429]
    a: 1.7500
    c1: 2.8101
    c2: 1.1099
    hull_error: 6.2e-04
    target: {a: 1.75, c1: 2.81, c2: 1.11}
  h:
    description: "7 spheres: large hub with 6 smaller knobs on the three axes (octahedral)"
    n_spheres: 7
    spheres:
      - [0.000000, 0.000000, 0.000000, 0.356736]
      - [0.375380, 0.000000, 0.000000, 0.124620]
      - [-0.375380, 0.000000, 0.000000, 0.124620]
      - [0.000000, 0.375380, 0.000000, 0.124620]
      - [0.000000, -0.375380, 0.000000, 0.124620]
      - [0.000000, 0.000000, 0.375380, 0.124620]
      - [0.000000, 0.000000, -0.375380, 0.124620]
    volume: 0.2227950
    d_equivalent: 0.752146
    inertia_per_volume: [0.0603787, 0.0603787, 0.0603784]
    extents: [1.000000, 1.000000, 1.000000]
    a: 1.0000
    c1: 2.3501
    c2: 1.1998
    hull_error: 4.4e-04
    target: {a: 1.0, c1: 2.35, c2: 1.2}
  i:
    description: "5 spheres in a straight, strongly tapered chain along x (needle)"
    n_spheres: 5
    spheres:
      - [0.000000, 0.000000, 0.000000, 0.185185]
      - [0.203961, 0.000000, 0.000000, 0.121244]
      - [-0.203961, 0.000000, 0.000000, 0.121244]
      - [0.407924, 0.000000, 0.000000, 0.092076]
      - [-0.407924, 0.000000, 0.000000, 0.092076]
    volume: 0.0438854
    d_equivalent: 0.437630
    inertia_per_volume: [0.0104286, 0.0476642, 0.0476642]
    extents: [1.000000, 0.370370, 0.370370]
    a: 2.7000
    c1: 11.9310
    c2: 1.2999
    hull_error: 6.7e-04
    target: {a: 2.7, c1: 11.93, c2: 1.3}
  C6:
    description: "6 equal spheres at +-r on the three axes (octahedral, touching at the centre)"
    n_spheres: 6
    spheres:
      - [0.250000, 0.000000, 0.000000, 0.250000]
      - [-0.250000, 0.000000, 0.000000, 0.250000]
      - [0.000000, 0.250000, 0.000000, 0.250000]
      - [0.000000, -0.250000, 0.000000, 0.250000]
      - [0.000000, 0.000000, 0.250000, 0.250000]
      - [0.000000, 0.000000, -0.250000, 0.250000]
    volume: 0.3136778
    d_equivalent: 0.843002
    inertia_per_volume: [0.0757997, 0.0757997, 0.0758004]
    extents: [1.000000, 1.000000, 1.000000]
    a: 1.0000
    c1: 1.6692
    c2: 1.1406
    hull_error: 5.5e-04
    target: {a: 1.0, c1: 1.67, c2: 1.14}

# Each mixture: three shapes in equal numbers of grains (1/3 each); mean = arithmetic mean
# of the members' computed indexes (as in Table I), target = the table's mixture row.
mixtures:
  A:
    shapes: [a, b, c]
    fractions: [0.333333, 0.333333, 0.333333]  # by number of grains (assumed)
    mean: {a: 1.3333, c1: 2.2731, c2: 1.0602}
    target: {a: 1.33, c1: 2.27, c2: 1.06}
  B:
    shapes: [d, e, f]
    fractions: [0.333333, 0.333333, 0.333333]  # by number of grains (assumed)
    mean: {a: 1.9999, c1: 2.4276, c2: 1.0818}
    target: {a: 2.0, c1: 2.43, c2: 1.08}
  C:
    shapes: [g, h, i]
    fractions: [0.333333, 0.333333, 0.333333]  # by number of grains (assumed)
    mean: {a: 1.8167, c1: 5.6971, c2: 1.2032}
    target: {a: 1.81, c1: 5.69, c2: 1.2}
