# Calibrate the sugar continuum case (MK + Y(P)) against what the paper reports for its continuum
# model's fit to the experiment (`crush calibrate inputs/calibrate/sugar_continuum.yaml
# --out runs/calibrate/sugar_continuum`, ~3 min on 2 cores), starting from the paper's values. The
# paper tuned these by hand and found that "multiple parameter sets yield similarly good fits"; this
# says how well each is determined by the numbers it reports. The result ships as
# inputs/sugar_continuum_calibrated.yaml (the default deck stays on the paper's values).
# Targets and their sigma:
#  - input-to-transmitted onset interval 4.40 us (7.12 - 2.72): sigma 0.075 us = 0.05 us (reading
#    the paper's two onsets) combined with 0.055 us, how far the default mesh and time step are
#    from converged in this metric (inputs/sweeps/sugar_convergence.yaml: 4.872 us at 20 um,
#    4.893 at 10 um, 4.927 at 5 um; 4.846-4.881 over CFL 0.15-0.6);
#  - input plateau onset 2.72 us and transmitted onset 7.12 us: sigma 0.25 us each: crush's
#    absolute times depend on the impact-face thickness and time zero, which the paper does not
#    give (5 mm and impact are crush's choice: input onset 2.48 us, 0.24 us early); so the
#    absolute times carry that ignorance and the interval carries the sugar;
#  - input plateau ~240 m/s (read from Fig. 4a): sigma 5 m/s (converged to 0.2 m/s).
# Parameters: the compaction pressure P_c, Y(P)'s b, c, d and the shear modulus G (a = 0 stays).
base: ../sugar_continuum.yaml
parameters:
  - {key: materials.sugar.porous.menikoff_kober.P_c, start: 1.18e-3, bounds: [1.0e-4, 1.0e-2], scale: log}
  - {key: materials.sugar.strength.yield.pressure_sigmoid.b, start: 0.132, bounds: [0.01, 1.0], scale: log}
  - {key: materials.sugar.strength.yield.pressure_sigmoid.c, start: 1.9e-3, bounds: [2.0e-4, 1.0e-2], scale: log}
  - {key: materials.sugar.strength.yield.pressure_sigmoid.d, start: 1.0e-4, bounds: [1.0e-5, 1.0e-3], scale: log}
  - {key: materials.sugar.strength.shear_modulus, start: 0.1, bounds: [0.01, 1.0], scale: log}
targets:
  - {interval: [gauge_metrics.input.onset_us, gauge_metrics.transmitted.onset_us], value: 4.40, sigma: 0.075}
  - {metric: gauge_metrics.input.onset_us, value: 2.72, sigma: 0.25}
  - {metric: gauge_metrics.transmitted.onset_us, value: 7.12, sigma: 0.25}
  - {metric: gauge_metrics.input.plateau_m_per_s, value: 240.0, sigma: 5.0}
# fd_step (in log10 of each parameter): the nightly's measured round-off spread of the transmitted
# onset is 0.0023 us (tests/data/reference/sugar_continuum.metrics.json) and the interval moves ~2.8 us
# per decade of P_c with a curvature of ~6 us per decade^2, so the forward difference's noise error
# 0.0023 / (2.8 h) and truncation error 6 h / (2 x 2.8) balance near h = 0.03 (~3% each).
fd_step: 0.03
max_iterations: 30
profile_points: 7
