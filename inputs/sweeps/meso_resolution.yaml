# Resolution study: zones along each grain's side 2 to 8 (4 to 64 zones per grain; the face
# zone follows the grains' so the contact pairs stay alike), one packing (seed 1).
base: ../sugar_mesoscale.yaml
set: {time.end: "9.5", output.snapshot_times: "[9.5]"}   # the transmitted plateau window ends by ~9 us
ensemble: {key: mesh.layers.stack.sugar.packing.seed, seeds: [1]}
gauges: [input_line, transmitted_line]
sweeps:
  - name: zones_per_side
    label: zones per grain side
    values: [2, 3, 4, 5, 6, 8]
    set: {mesh.layers.stack.sugar.zones_per_side: "int({v})", mesh.layers.stack.face.zone: "0.0106347 / {v}"}
