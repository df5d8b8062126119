# Calibrate the mesoscale grains' strength against the paper's mesoscale timings and plateau, over
# an ensemble of packings (`crush calibrate inputs/calibrate/sugar_mesoscale.yaml --out
# runs/calibrate/sugar_mesoscale [--scheduler slurm]`; every evaluation is 3 packings, ~95 s each
# on one thread at the default 5 x 5 zones a grain; docs/validation.md "Mesoscale calibration").
# The grains harden linearly, Y = Y0 + H eps_p: how the paper's Figs. 5e/5f fits are read (flow
# strength -> Y0, yield strength -> H; docs/validation.md, the hardening sweep). Targets (line
# gauges: a magnetic gauge averages over its length) and their sigma:
#  - transmitted onset 6.83 us (Fig. 2e) and input onset 2.4 us (Fig. 2c): sigma 0.25 us each, as
#    in the continuum calibration: crush's absolute times carry the impact face's thickness and
#    time zero, which the paper does not give;
#  - their interval, 4.43 us: sigma 0.12 us = the reading of the two onsets (0.05 us), the
#    round-off spread of the line gauge's transmitted onset in this chaotic case (0.076 us, the
#    nightly's cfl twins, tests/data/reference/sugar_mesoscale.metrics.json) and the distance of
#    5 x 5 from the converged onset (0.05 us, inputs/sweeps/meso_resolution.yaml), in quadrature;
#    the ensemble's standard error is added to it by crush calibrate;
#  - the transmitted plateau ~150 m/s (Fig. 5a): sigma 16 m/s = the reading (5 m/s) and what the
#    plateau still gains past 5 x 5 (163 -> ~178 m/s extrapolated, the resolution study: 15 m/s).
base: ../sugar_mesoscale.yaml
set:
  time.end: "9.5"                      # the transmitted plateau window ends by ~9 us
  output.snapshot_times: "[9.5]"
  materials.sugar_grain.strength.yield: "{linear_hardening: {Y0: 0.004, H: 0.005}}"
parameters:   # from the paper's Fit 1 (A)
  - {key: materials.sugar_grain.strength.yield.linear_hardening.Y0, start: 4.0e-3, bounds: [2.0e-4, 2.0e-2], scale: log}
  - {key: materials.sugar_grain.strength.yield.linear_hardening.H, start: 5.0e-3, bounds: [1.0e-4, 1.0e-1], scale: log}
targets:
  - {metric: gauge_metrics.input_line.onset_us, value: 2.4, sigma: 0.25}
  - {metric: gauge_metrics.transmitted_line.onset_us, value: 6.83, sigma: 0.25}
  - {interval: [gauge_metrics.input_line.onset_us, gauge_metrics.transmitted_line.onset_us], value: 4.43, sigma: 0.12}
  - {metric: gauge_metrics.transmitted_line.plateau_m_per_s, value: 150.0, sigma: 16.0}
ensemble: {key: mesh.layers.stack.sugar.packing.seed, seeds: [1, 2, 3]}
# fd_step (log10 of each parameter): the onset moves ~0.45 us a decade of Y0 (the yield sweep) and
# the ensemble mean's round-off noise is ~0.044 us (0.076 / sqrt 3); the largest step crush
# calibrate takes, 0.2 decades, keeps that noise to about half a difference quotient, and a smaller
# one would read the noise.
fd_step: 0.2
# the stopping rules at the objective's noise: the interval's residual carries ~0.4 sigma of
# round-off (0.076 us x sqrt(2/3) against its 0.15 us sigma), so chi2 itself moves ~25% between
# neighbouring points; the fit stops once a step changes chi2 by under 5%, or moves the parameters
# by under 0.01 decade (an eighth of the sigma of the combination the timings determine)
ftol: 0.05
xtol: 3.0e-3
max_iterations: 12
profiles: false   # each profile point is another ensemble of runs
