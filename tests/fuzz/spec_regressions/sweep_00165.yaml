base: @SRC@/inputs/sugar_mesoscale.yaml
set:
  time.end: '9.5'
  output.snapshot_times: '[9.5]'
ensemble:
  key: {}
  seeds:
  - 1
  - 2
gauges:
- input_line
- transmitted_line
sweeps:
- name: shear_modulus
  label: grain G (Mbar)
  values:
  - 0.05
  - 0.1
  - 0.2
  set:
    materials.sugar_grain.strength.shear_modulus: '{v}'
