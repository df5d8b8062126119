base: @SRC@/inputs/sugar_mesoscale.yaml
set:
  output.snapshot_times: '[12.0]'
ensemble:
  key:
    a: 1
  seeds:
  - 1
  - 2
  - 3
accept_failed_after: 9.5
gauges:
- input_line
- transmitted_line
sweeps:
- name: porosity
  label: 2D porosity
  values:
  - 0.24
  - 0.27
  - 0.3
  - 0.35
  set:
    mesh.layers.stack.sugar.packing.porosity: '{v}'
