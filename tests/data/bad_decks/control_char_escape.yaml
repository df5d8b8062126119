# expect: holds the control character 0x07
title: "a deck whose title holds an escaped BEL \a"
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
time: {end: 0.1}
