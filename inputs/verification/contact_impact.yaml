# Contact verification 2: a 2 mm Kel-F flyer at 295 m/s hits a 4 mm PMMA plate. Separate bodies,
# joined only by frictionless contact; the sugar decks' Mie-Grueneisen constants, hydrodynamic only
# (no strength), so the interface state is exactly the impedance match of the two Hugoniots
# (tests/verification/test_contact.cpp computes it). The gauge `interface` is on the PMMA's impact face. When
# the flyer's back-face release returns (~2 us) the interface goes into tension and the flyer
# separates.
title: contact_impact
mesh:
  blocks:
    height: 0.004
    ny: 2
    x0: -0.2
    stack:
      - {name: flyer, region: flyer, length: 0.2, nx: 100, body: 0}
      - {name: plate, region: plate, length: 0.4, nx: 200, body: 1}
materials:
  kelf:
    eos: {mie_gruneisen: {rho0: 2.02, c0: 0.1772, s: 1.763, gamma0: 0.4}}
  pmma:
    eos: {mie_gruneisen: {rho0: 1.182, c0: 0.218, s: 2.088, gamma0: 0.85}}
regions:
  flyer: {material: kelf, rho: 2.02, p: 0.0, velocity: [0.0295, 0.0]}
  plate: {material: pmma, rho: 1.182, p: 0.0}
boundaries:
  - {nodes: ymin, type: symmetry}
  - {nodes: ymax, type: symmetry}
contact: {}
gauges:
  - {name: interface, x: 1.0e-6, y: 0.0}   # inside the PMMA: its impact-face node
  - {name: flyer_back, x: -0.2, y: 0.0}
hydro: {q1: 0.3, q2: 1.0}
time: {end: 5.0}
analysis: {plateau_delay: 0.2, plateau_window: 1.0}
