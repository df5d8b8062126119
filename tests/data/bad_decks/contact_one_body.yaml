# expect: the mesh has one body: nothing to contact
title: contact with no second body
mesh:
  assembly:
    pieces:
      - {name: plate, region: plate, rectangle: {length: 0.1, height: 0.1, nx: 2, ny: 2}, placements: [{x: 0, y: 0}]}
materials:
  kelf:
    eos: {mie_gruneisen: {rho0: 2.02, c0: 0.1772, s: 1.763, gamma0: 0.4}}
regions:
  plate: {material: kelf, rho: 2.02, p: 0.0}
contact: {}
time: {end: 0.1}
