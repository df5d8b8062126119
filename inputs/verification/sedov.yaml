# Sedov blast, cylindrical, on a quarter plane: gamma = 1.4 gas at rho 1 and (nearly) zero
# energy; energy 0.25 per unit depth in the corner zone = 1.0 for the full cylinder.
# Similarity solution: R(t) = (E t^2 / (alpha rho))^(1/4), alpha computed by the test.
title: sedov
mesh:
  blocks:
    height: 1.2
    ny: 60
    stack:
      - {name: gas, region: gas, length: 1.2, nx: 60}
materials:
  gas:
    eos: {ideal_gas: {gamma: 1.4}}
regions:
  gas: {material: gas, rho: 1.0, e: 1.0e-10}
initial:
  energy_deposits:
    - {x: 0.0, y: 0.0, energy: 0.25}
boundaries:
  - {nodes: xmin, type: symmetry}
  - {nodes: ymin, type: symmetry}
  - {nodes: xmax, type: symmetry}
  - {nodes: ymax, type: symmetry}
hydro: {cfl: 0.5, q1: 0.1, q2: 1.0}
gauges:
  - {name: r05, x: 0.5, y: 0.0}
  - {name: diag05, x: 0.36, y: 0.36}
time: {end: 1.0, dt_init: 1.0e-6}
output: {snapshot_times: [0.25, 0.5]}
analysis: {plateau_delay: 0.02, plateau_window: 0.1}
