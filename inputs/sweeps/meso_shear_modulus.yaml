# Fig. 5c: the grains' shear modulus (Table II 0.1 Mbar), each over two packings.
base: ../sugar_mesoscale.yaml
set: {time.end: "9.5", output.snapshot_times: "[9.5]"}   # the transmitted plateau window ends by ~9 us
ensemble: {key: mesh.layers.stack.sugar.packing.seed, seeds: [1, 2]}
gauges: [input_line, transmitted_line]
sweeps:
  - name: shear_modulus
    label: grain G (Mbar)
    values: [0.05, 0.1, 0.2]
    set: {materials.sugar_grain.strength.shear_modulus: "{v}"}
