# expect: applies to geometry: rz only
title: a planar deck that sets the rz-only node-mass choice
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
hydro: {rz_mass: area}
time: {end: 0.1}
