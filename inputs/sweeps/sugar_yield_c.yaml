# The paper's two values of the Y(P) transition pressure c: 1.9e-3 Mbar in its text (crush's
# default) and 1.9e-6 Mbar in its supplementary table.
base: ../sugar_continuum.yaml
sweeps:
  - name: c
    label: c (Mbar)
    values: [1.9e-3, 1.9e-6]
    labels: ["c = 1.9e-3 Mbar (text, default)", "c = 1.9e-6 Mbar (supplementary table)"]
    set: {materials.sugar.strength.yield.pressure_sigmoid.c: "{v}"}
