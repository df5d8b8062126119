# Fig. 4c: continuum shear modulus of the sugar (the paper's calibrated value is 0.1 Mbar).
base: ../sugar_continuum.yaml
sweeps:
  - name: shear_modulus
    label: G (Mbar)
    values: [0.025, 0.05, 0.1, 0.2]
    set: {materials.sugar.strength.shear_modulus: "{v}"}
