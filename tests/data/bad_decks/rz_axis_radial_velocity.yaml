# expect: on the axis (rz: nodes on y = 0 move along the axis only)
title: an rz deck that drives the axis nodes off the axis
geometry: rz
mesh:
  blocks:
    height: 0.1
    ny: 2
    stack:
      - {name: gas, region: gas, length: 1.0, nx: 4}
materials:
  gas:
    eos: {ideal_gas: {gamma: 1.4}}
regions:
  gas: {material: gas, rho: 1.0, e: 1.0}
boundaries:
  - {nodes: xmin, type: velocity, u: 0.0, v: 0.1}
time: {end: 0.1}
