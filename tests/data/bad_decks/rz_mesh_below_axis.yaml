# expect: rz needs every node at y = r >= 0
title: an rz deck whose mesh crosses the axis
geometry: rz
mesh:
  blocks:
    height: 0.1
    y0: -0.05
    ny: 2
    stack:
      - {name: gas, region: gas, length: 1.0, nx: 4}
materials:
  gas:
    eos: {ideal_gas: {gamma: 1.4}}
regions:
  gas: {material: gas, rho: 1.0, e: 1.0}
time: {end: 0.1}
