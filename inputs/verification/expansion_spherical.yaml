# A uniform spherical expansion in rz: a gas ball (gamma 5/3, rho 1, p 0.1, radius 1 cm) given the
# homologous velocity u = alpha (z, r), alpha = 1/us, on a quarter-disc ("pie") mesh; the plane z = 0
# is a symmetry plane, the outer surface free. Exact in the core (until the rarefaction from the
# surface reaches it): the flow stays homologous, rho = 1 / (1 + alpha t)^3 and p = 0.1 rho^(5/3);
# everywhere: spherical symmetry. RzVerification.UniformExpansionKeepsSphericalSymmetry compares the
# rarefaction with an independent 1D spherical Lagrangian code (tests/verification/exact/lagrange1d.hpp).
title: expansion_spherical
geometry: rz
mesh:
  polar: {radius: 1.0, nr: 50, ntheta: 30, angle: 90, region: gas}
materials:
  gas:
    eos: {ideal_gas: {gamma: 1.6666666666666667}}
regions:
  gas: {material: gas, rho: 1.0, p: 0.1, expansion_rate: 1.0}
boundaries:
  - {nodes: theta_max, type: symmetry}
hydro: {cfl: 0.5, q1: 0.1, q2: 1.0}
gauges:
  - {name: r05, x: 0.5, y: 0.0}
time: {end: 1.0, dt_init: 1.0e-4}
