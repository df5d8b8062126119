# Sod shock tube (gamma 1.4): left 1/0/1, right 0.125/0/0.1, diaphragm at x = 0.5, t = 0.2.
# A 1D strip (ny = 1) between symmetry walls. Exact: plateau pressure p* = 0.30313.
title: sod
mesh:
  blocks:
    height: 0.005
    ny: 1
    stack:
      - {name: left, region: left, length: 0.5, nx: 100}
      - {name: right, region: right, length: 0.5, nx: 100}
materials:
  gas:
    eos: {ideal_gas: {gamma: 1.4}}
regions:
  left: {material: gas, rho: 1.0, p: 1.0}
  right: {material: gas, rho: 0.125, p: 0.1}
boundaries:
  - {nodes: xmin, type: symmetry}
  - {nodes: xmax, type: symmetry}
  - {nodes: ymin, type: symmetry}
  - {nodes: ymax, type: symmetry}
hydro: {cfl: .nan #0.5, q1: 0.1, q2: 1.0}
gauges:
  - {name: contact, x: 0.6, y: 0.0}
  - {name: shock, x: 0.8, y: 0.0}
time: {end: 0.2}
output: {snapshot_times: [0.1]}
analysis: {plateau_delay: 0.005, plateau_window: 0.03}
