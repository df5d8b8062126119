# Uniaxial-strain elastic-plastic piston: a piston at 0.01 cm/us enters a 2 cm aluminium-like bar
# (Mie-Grueneisen rho0 2.79, c0 0.533, s 1.34, Gamma0 2; G 0.286 Mbar, Y 0.0026 Mbar, elastic-
# perfectly plastic) from x = 0; t = 2 us. Two waves: an elastic precursor at the Hugoniot elastic
# limit and a slower plastic wave. The test compares both with the two-wave Rankine-Hugoniot
# solution it computes.
title: ep_piston
mesh:
  blocks:
    height: 0.0025
    ny: 1
    stack:
      - {name: bar, region: bar, length: 2.0, nx: 800}
materials:
  al:
    eos: {mie_gruneisen: {rho0: 2.79, c0: 0.533, s: 1.34, gamma0: 2.0}}
    strength:
      shear_modulus: 0.286
      yield: {constant: {Y0: 0.0026}}
regions:
  bar: {material: al, rho: 2.79, p: 0.0}
boundaries:
  - {nodes: xmin, type: velocity, u: 0.01}
  - {nodes: xmax, type: symmetry}
  - {nodes: ymin, type: symmetry}
  - {nodes: ymax, type: symmetry}
gauges:
  - {name: x05, x: 0.5, y: 0.0}
  - {name: x10, x: 1.0, y: 0.0}
time: {end: 2.0}
analysis: {plateau_delay: 0.05, plateau_window: 0.2}
