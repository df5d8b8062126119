# expect: malformed text: byte 0xE9 is not UTF-8
title: "café au lait"
mesh:
  blocks:
    height: 0.1
    ny: 1
    stack:
      - {name: a, region: gas, length: 1.0, nx: 10}
      - {name: b, region: solid, length: 1.0, nx: 10}
materials:
  air:
    eos: {ideal_gas: {gamma: 1.4}}
  steel:
    eos: {mie_gruneisen: {rho0: 7.9, c0: 0.457, s: 1.49, gamma0: 1.93}}
    strength: {shear_modulus: 0.8, yield: {constant: {Y0: 0.004}}}
regions:
  gas: {material: air, rho: 1.0, p: 1.0}
  solid: {material: steel, rho: 7.9, p: 0.0}
boundaries:
  - {nodes: xmin, type: symmetry}
gauges:
  - {name: g1, x: 0.5, y: 0.0}
time:
  end: 0.1
output:
  snapshot_times: [0.05]
