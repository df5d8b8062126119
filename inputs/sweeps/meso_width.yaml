# Width study: the specimen (and every layer) 1.2 / 2.4 / 4.8 mm across (10 / 20 / 40 grains),
# one packing (seed 1).
base: ../sugar_mesoscale.yaml
set: {time.end: "9.5", output.snapshot_times: "[9.5]"}   # the transmitted plateau window ends by ~9 us
ensemble: {key: mesh.layers.stack.sugar.packing.seed, seeds: [1]}
gauges: [input_line, transmitted_line]
sweeps:
  - name: width
    label: width (cm)
    values: [0.12, 0.24, 0.48]
    set: {mesh.layers.width: "{v}"}
