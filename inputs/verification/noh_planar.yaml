# Noh, planar: cold gamma = 5/3 gas (rho 1, e 0) moving at u = -1 onto a wall at x = 0.
# Exact: shock at x = t/3, post-shock rho = 4, p = 4/3; t = 0.6 puts the shock at 0.2.
title: noh_planar
mesh:
  blocks:
    height: 0.01
    ny: 1
    stack:
      - {name: gas, region: gas, length: 1.0, nx: 100}
materials:
  gas:
    eos: {ideal_gas: {gamma: 1.6666666666666667}}
regions:
  gas: {material: gas, rho: 1.0, e: 0.0, velocity: [-1.0, 0.0]}
boundaries:
  - {nodes: xmin, type: symmetry}
  - {nodes: ymin, type: symmetry}
  - {nodes: ymax, type: symmetry}
hydro: {cfl: 0.5, q1: 0.0, q2: 1.0, hourglass_cs_min: 0.1}
gauges:
  - {name: g03, x: 0.3, y: 0.0}
time: {end: 0.6, dt_init: 1.0e-4}
analysis: {plateau_delay: 0.02, plateau_window: 0.1}
