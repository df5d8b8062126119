# Calibrate the sugar continuum case (MK + Y(P)) against what the paper reports for its experiment
# (`crush calibrate inputs/calibrate/sugar_continuum.yaml`, ~2 min on 2 cores). The paper tuned
# these by hand and found that "multiple parameter sets yield similarly good fits"; this says how
# well each is determined by the three numbers it reports.
# Targets (sigma = how well they can be read from the paper):
#  - input-to-transmitted onset interval 4.40 us (7.12 - 2.72; sigma 0.05 us). The absolute
#    transmitted onset (7.12 us) is not a target: with the interval it fixes the input onset at
#    2.72 us, which in crush is set by the impact-face thickness and time zero (the paper gives
#    neither), not by the sugar; a first try with both gave chi2 11.5 from that conflict alone;
#  - input plateau ~240 m/s (Fig. 4a; sigma 5 m/s).
# Two numbers for three parameters: at least one combination is left undetermined, and the
# calibration says which.
# Parameters: the compaction pressure P_c, the grain-bed shear modulus G and the height b of Y(P)
# (the paper's calibrated 1.18e-3, 0.1 and 0.132 Mbar are the starts).
base: ../sugar_continuum.yaml
parameters:
  - {key: materials.sugar.porous.menikoff_kober.P_c, start: 1.18e-3, bounds: [1.0e-4, 1.0e-2], scale: log}
  - {key: materials.sugar.strength.shear_modulus, start: 0.1, bounds: [0.01, 1.0], scale: log}
  - {key: materials.sugar.strength.yield.pressure_sigmoid.b, start: 0.132, bounds: [0.01, 1.0], scale: log}
targets:
  - {interval: [gauge_metrics.input.onset_us, gauge_metrics.transmitted.onset_us], value: 4.40, sigma: 0.05}
  - {metric: gauge_metrics.input.plateau_m_per_s, value: 240.0, sigma: 5.0}
# fd_step (in log10 of each parameter): the nightly's measured round-off spread of the transmitted
# onset is 0.0023 us (tests/reference/sugar_continuum.metrics.json) and the interval moves ~2.8 us
# per decade of P_c with a curvature of ~6 us per decade^2, so the forward difference's noise error
# 0.0023 / (2.8 h) and truncation error 6 h / (2 x 2.8) balance near h = 0.03 (~3% each).
fd_step: 0.03
max_iterations: 30
