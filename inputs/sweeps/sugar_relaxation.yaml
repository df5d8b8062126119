# Rate-dependent compaction: the MK solid fraction relaxes toward equilibrium with a
# time tau (materials.sugar.porous.menikoff_kober.relaxation_time, us). 0 is the rate-independent
# model (today's calibration); the paper attributes the continuum model's early transmitted peak to
# the missing micro-inertia of rate-independent compaction. Metrics to read: the transmitted rise
# time (10-90% of the plateau), its early peak, onset and plateau. The record is the paper's 12 us.
base: ../sugar_continuum.yaml
sweeps:
  - name: tau
    label: "tau (us)"
    values: [0.0, 0.001, 0.002, 0.005, 0.01, 0.02, 0.05, 0.1]
    set: {materials.sugar.porous.menikoff_kober.relaxation_time: "{v}"}
