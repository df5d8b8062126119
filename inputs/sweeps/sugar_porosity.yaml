# Fig. 4b: porosity 0.24 / 0.27 / 0.30 / 0.35 (chi_ref = 1 - porosity; the sugar's bulk density
# follows, rho = chi_ref rho0).
base: ../sugar_continuum.yaml
sweeps:
  - name: porosity
    label: porosity
    values: [0.24, 0.27, 0.30, 0.35]
    set: {materials.sugar.porous.menikoff_kober.chi_ref: "1 - {v}"}
