# Steady compaction wave in classical P-alpha porous sugar (no strength): a piston entering from
# low x at up = 0.02 cm/us (override boundaries[0].u for other speeds). Sugar solid: rho0 1.5805,
# c0 0.304 cm/us, Gamma0 1.04 (paper Table I), s 2.0 (not published; 1.5-2.5 changes the input
# velocity < 0.3%); linear crush curve alpha0 1/0.65, P_e 1e-6, P_sat 3e-3 Mbar.
# The test compares the wave speed and the state behind it with a Rankine-Hugoniot solution of
# the same EOS found by root-finding.
title: palpha_piston
mesh:
  blocks:
    height: 0.002
    ny: 1
    stack:
      - {name: sugar, region: sugar, length: 1.0, nx: 1000}
materials:
  sugar:
    eos: {mie_gruneisen: {rho0: 1.5805, c0: 0.304, s: 2.0, gamma0: 1.04}}
    porous:
      p_alpha: {alpha0: 1.5384615384615385, P_e: 1.0e-6, P_sat: 3.0e-3}
regions:
  sugar: {material: sugar, rho: 1.027325, p: 0.0}
boundaries:
  - {nodes: xmin, type: velocity, u: 0.02}
  - {nodes: xmax, type: symmetry}
  - {nodes: ymin, type: symmetry}
  - {nodes: ymax, type: symmetry}
gauges:
  - {name: x02, x: 0.2, y: 0.0}
time: {end: 8.0}
analysis: {plateau_delay: 0.3, plateau_window: 1.0}
