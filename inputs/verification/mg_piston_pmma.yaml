# Steady shock in a Mie-Grueneisen solid: a piston at up = 0.01 cm/us (100 m/s) drives a
# shock into PMMA (Steinberg: rho0 1.182, c0 0.218, s 2.088, Gamma0 0.85).
# Exact: Us = c0 + s up = 0.23888 cm/us, P = rho0 Us up = 2.8236e-3 Mbar.
title: mg_piston_pmma
mesh:
  blocks:
    height: 0.005
    ny: 1
    stack:
      - {name: bar, region: bar, length: 1.0, nx: 200}
materials:
  pmma:
    eos: {mie_gruneisen: {rho0: 1.182, c0: 0.218, s: 2.088, gamma0: 0.85}}
regions:
  bar: {material: pmma, rho: 1.182, p: 0.0}
boundaries:
  - {nodes: xmin, type: velocity, u: 0.01}
  - {nodes: xmax, type: symmetry}
  - {nodes: ymin, type: symmetry}
  - {nodes: ymax, type: symmetry}
gauges:
  - {name: x03, x: 0.3, y: 0.0}
time: {end: 2.0}
analysis: {plateau_delay: 0.1, plateau_window: 0.5}
