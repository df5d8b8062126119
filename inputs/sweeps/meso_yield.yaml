# Fig. 5d: the grains' yield stress (Table II 1.1e-3 Mbar = 1.1 kbar), each over two packings.
base: ../sugar_mesoscale.yaml
set: {time.end: "9.5", output.snapshot_times: "[9.5]"}   # the transmitted plateau window ends by ~9 us
ensemble: {key: mesh.layers.stack.sugar.packing.seed, seeds: [1, 2]}
gauges: [input_line, transmitted_line]
sweeps:
  - name: yield
    label: grain Y0 (Mbar)
    values: [0.55e-3, 1.1e-3, 2.2e-3, 4.4e-3]
    set: {materials.sugar_grain.strength.yield.constant.Y0: "{v}"}
