# Noh, spherical, in rz on a quarter-disc ("pie") mesh: cold gamma = 5/3 gas converging radially
# at unit speed onto the origin. x = z along the axis, y = r; the pie's theta_min edge is the axis,
# its theta_max edge the plane z = 0 (symmetry). Exact: shock at r = t/3, post-shock rho = 64,
# pre-shock rho = (1 + t/r)^2; at t = 0.6 the shock is at r = 0.2.
# The mesh and coefficients of LANL PENNANT's test/noh deck (30 x 100 pie, q1 0.1, q2 1.0).
# PENNANT's profile there: 22 at the origin, 54 at half the shock radius, 55-58 behind the shock.
# crush runs it as it runs convergent problems: the edge viscosity with its limiter and, in rz on a
# polar mesh, every node by its area mass (hydro.rz_mass: area, PENNANT's scheme; the default radius
# masses tangle the axis row with the edge form): 11.4 at the origin, 55.1 at half the shock radius,
# 56.5-57.2 behind it (RzVerification.SphericalNohEdgeViscosityWithAreaMasses). With the tensor form
# and the default masses (--set hydro.viscosity=tensor --set hydro.rz_mass=radius): 22.8, 53.3,
# 55.5-56.2 (RzVerification.SphericalNohLikePennant). Within 10% of 64 from 0.3 of the shock radius
# is beyond a shock viscosity on these 100 radial zones (docs/models.md, rz: an independent 1D code).
title: noh_spherical
geometry: rz
mesh:
  polar: {radius: 1.0, nr: 100, ntheta: 30, angle: 90, region: gas}
materials:
  gas:
    eos: {ideal_gas: {gamma: 1.6666666666666667}}
regions:
  gas: {material: gas, rho: 1.0, e: 0.0, radial_velocity: -1.0}
boundaries:
  - {nodes: theta_max, type: symmetry}
hydro: {cfl: 0.5, q1: 0.1, q2: 1.0, hourglass_cs_min: 0.1, viscosity: edge, rz_mass: area}
gauges:
  - {name: r03, x: 0.3, y: 0.0}
time: {end: 0.6, dt_init: 1.0e-4}
analysis: {plateau_delay: 0.02, plateau_window: 0.1}
