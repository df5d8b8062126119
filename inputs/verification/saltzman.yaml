# Saltzman piston: a piston at u = 1 drives a shock into cold gamma = 5/3 gas (rho 1) on a
# deliberately skewed 100 x 10 mesh. Exact: shock speed 4/3, post-shock rho = 4; at t = 0.6
# the shock is at x = 0.8.
title: saltzman
mesh:
  blocks:
    height: 0.1
    ny: 10
    saltzman_skew: 1.0
    stack:
      - {name: gas, region: gas, length: 1.0, nx: 100}
materials:
  gas:
    eos: {ideal_gas: {gamma: 1.6666666666666667}}
regions:
  gas: {material: gas, rho: 1.0, e: 0.0}
boundaries:
  - {nodes: xmin, type: velocity, u: 1.0, v: 0.0}
  - {nodes: xmax, type: symmetry}
  - {nodes: ymin, type: symmetry}
  - {nodes: ymax, type: symmetry}
hydro: {cfl: 0.5, q1: 0.0, q2: 1.0, hourglass_cs_min: 0.1}
gauges:
  - {name: x05, x: 0.5, y: 0.0}
time: {end: 0.6, dt_init: 1.0e-4}
analysis: {plateau_delay: 0.02, plateau_window: 0.1}
