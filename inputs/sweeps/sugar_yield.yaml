# Fig. 4e-f: the pressure-dependent yield Y(P) = a + b/(1 + exp(-(P - c)/d)): its height b
# (calibrated 0.132 Mbar) and its slope d (calibrated 1e-4 Mbar).
base: ../sugar_continuum.yaml
sweeps:
  - name: b
    label: b (Mbar)
    values: [0.033, 0.066, 0.132, 0.264]
    set: {materials.sugar.strength.yield.pressure_sigmoid.b: "{v}"}
  - name: d
    label: d (Mbar)
    values: [2.5e-5, 5.0e-5, 1.0e-4, 2.0e-4, 4.0e-4]
    set: {materials.sugar.strength.yield.pressure_sigmoid.d: "{v}"}
