# Fig. 4d: MK compaction pressure scale P_c over a wide range (the paper notes the range is for
# sensitivity, not realism); calibrated value 1.18e-3 Mbar.
base: ../sugar_continuum.yaml
sweeps:
  - name: P_c
    label: P_c (Mbar)
    values: [1.18e-4, 5.9e-4, 1.18e-3, 2.36e-3, 5.9e-3]
    set: {materials.sugar.porous.menikoff_kober.P_c: "{v}"}
