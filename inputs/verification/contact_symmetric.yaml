# Contact verification 1: two identical linear-acoustic blocks (2 mm, Kel-F density and sound speed,
# Mie-Grueneisen with s = 0 so that the impact is elastic; no
# strength) meet at +-5 m/s... +-50 m/s in a 1D strip between symmetry walls. Separate bodies,
# joined only by frictionless contact. Exact: while in contact (2L/Us ~ 2.1 us) the interface is at
# rest at pressure rho0 Us up (up = 0.005 cm/us, Us = c0 + s up); then the blocks separate with
# their velocities reversed (tests/verification/test_contact.cpp).
title: contact_symmetric
mesh:
  blocks:
    height: 0.005
    ny: 1
    x0: -0.2
    stack:
      - {name: left, region: left, length: 0.2, nx: 40, body: 0}
      - {name: right, region: right, length: 0.2, nx: 40, body: 1}
materials:
  kelf:
    eos: {mie_gruneisen: {rho0: 2.02, c0: 0.1772, s: 0.0, gamma0: 0.4}}   # s = 0: a linear (acoustic) solid, elastic
regions:
  left: {material: kelf, rho: 2.02, p: 0.0, velocity: [0.005, 0.0]}
  right: {material: kelf, rho: 2.02, p: 0.0, velocity: [-0.005, 0.0]}
boundaries:
  - {nodes: ymin, type: symmetry}
  - {nodes: ymax, type: symmetry}
contact: {}
gauges:
  - {name: left_back, x: -0.2, y: 0.0}
  - {name: right_back, x: 0.2, y: 0.0}
hydro: {q1: 0.0, q2: 1.0}   # no linear viscosity: a linear problem, where it would only dissipate
time: {end: 4.0}
