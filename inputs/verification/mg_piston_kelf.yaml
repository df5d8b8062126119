# Steady shock in a Mie-Grueneisen solid: a piston at up = 0.01 cm/us (100 m/s) drives a
# shock into Kel-F (paper Table I: rho0 2.02, c0 0.1772, Gamma0 0.4; s 1.763 from Sheffield & Alcon 1991).
# Exact: Us = c0 + s up = 0.19483 cm/us, P = rho0 Us up = 3.9356e-3 Mbar.
title: mg_piston_kelf
mesh:
  blocks:
    height: 0.005
    ny: 1
    stack:
      - {name: bar, region: bar, length: 1.0, nx: 200}
materials:
  kelf:
    eos: {mie_gruneisen: {rho0: 2.02, c0: 0.1772, s: 1.763, gamma0: 0.4}}
regions:
  bar: {material: kelf, rho: 2.02, p: 0.0}
boundaries:
  - {nodes: xmin, type: velocity, u: 0.01}
  - {nodes: xmax, type: symmetry}
  - {nodes: ymin, type: symmetry}
  - {nodes: ymax, type: symmetry}
gauges:
  - {name: x03, x: 0.3, y: 0.0}
time: {end: 2.0}
analysis: {plateau_delay: 0.1, plateau_window: 0.5}
