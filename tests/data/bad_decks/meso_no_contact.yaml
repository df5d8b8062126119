# expect: need the deck's `contact` section
title: grains without contact
mesh:
  layers:
    width: 0.03
    stack:
      - {name: face, region: face, length: 0.05, zone: 0.005}
      - {name: sugar, region: grains, zones_per_side: 2, packing_file: meso_grains.csv, packing_length: 0.03}
      - {name: backing, region: face, length: 0.05, zone: 0.005}
materials:
  kelf:
    eos: {mie_gruneisen: {rho0: 2.02, c0: 0.1772, s: 1.763, gamma0: 0.4}}
  sugar_grain:
    eos: {mie_gruneisen: {rho0: 1.58, c0: 0.304, s: 2.0, gamma0: 1.04}}
    strength: {shear_modulus: 0.1, yield: {constant: {Y0: 1.1e-3}}}
regions:
  face: {material: kelf, rho: 2.02, p: 0.0}
  grains: {material: sugar_grain, rho: 1.58, p: 0.0}
time: {end: 0.1}
