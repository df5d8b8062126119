# Noh, cylindrical, on a polar ("pie") mesh in planar geometry: cold gamma = 5/3 gas converging
# radially at unit speed onto the origin. Exact: shock at r = t/3, post-shock rho = 16;
# at t = 0.6 the shock is at r = 0.2. Wall heating spoils the few zones next to the origin.
title: noh_cylindrical
mesh:
  polar: {radius: 1.0, nr: 100, ntheta: 20, angle: 90, region: gas}
materials:
  gas:
    eos: {ideal_gas: {gamma: 1.6666666666666667}}
regions:
  gas: {material: gas, rho: 1.0, e: 0.0, radial_velocity: -1.0}
boundaries:
  - {nodes: theta_min, type: symmetry}
  - {nodes: theta_max, type: symmetry}
# the edge viscosity with its limiter: crush's choice for convergent problems (the limiter keeps it
# off in the smooth converging flow ahead of the shock, where the tensor form pre-heats the gas:
# 15.56 mean on 0.05 < r < 0.17 against the tensor's 15.21)
hydro: {cfl: 0.5, viscosity: edge, q1: 0.0, q2: 1.0, hourglass_cs_min: 0.1}
gauges:
  - {name: r03, x: 0.3, y: 0.0}
time: {end: 0.6, dt_init: 1.0e-4}
analysis: {plateau_delay: 0.02, plateau_window: 0.1}
