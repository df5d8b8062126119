# Fig. 5b: the mesoscale case at 2D porosity 0.24 / 0.27 / 0.30 / 0.35, each over an ensemble of
# three packings (seeds 1-3: one packing is one sample). `crush sweep inputs/sweeps/meso_porosity.yaml`
base: ../sugar_mesoscale.yaml
set: {output.snapshot_times: "[12.0]"}   # the whole record: the loosest packing arrives late
ensemble: {key: mesh.layers.stack.sugar.packing.seed, seeds: [1, 2, 3]}
accept_failed_after: 9.5   # a run failing later (a crushed grain zone past its EOS range) keeps its metrics
gauges: [input_line, transmitted_line]
sweeps:
  - name: porosity
    label: 2D porosity
    values: [0.24, 0.27, 0.30, 0.35]
    set: {mesh.layers.stack.sugar.packing.porosity: "{v}"}
