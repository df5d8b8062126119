# Sedov blast, spherical, in rz on a quarter plane (x = z along the axis, y = r): gamma = 1.4 gas at
# rho 1 and (nearly) zero energy; the quarter plane is the half space z >= 0 of the sphere (the
# plane z = 0 a symmetry plane, y = 0 the axis), so E = 1 for the whole sphere is 1 / (4 pi) per
# radian of this mesh, put in the zone at the origin. Similarity solution:
# R(t) = (E t^2 / (alpha rho))^(1/5), alpha (spherical, gamma 1.4) computed by the test.
title: sedov_spherical
geometry: rz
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
    - {x: 0.0, y: 0.0, energy: 0.07957747154594767}
boundaries:
  - {nodes: xmin, type: symmetry}
  - {nodes: xmax, type: symmetry}
  - {nodes: ymax, type: symmetry}
# cfl 0.4 (planar Sedov: 0.5): at 0.5 the point source's first zones, where the area-weighted
# scheme's work weights are least consistent (r ~ h), tangle the origin zone's neighbour
hydro: {cfl: 0.4, q1: 0.1, q2: 1.0}
gauges:
  - {name: axis05, x: 0.5, y: 0.0}
  - {name: diag05, x: 0.36, y: 0.36}
time: {end: 1.0, dt_init: 1.0e-6}
output: {snapshot_times: [0.25, 0.5]}
analysis: {plateau_delay: 0.02, plateau_window: 0.1}
