# The MK compaction pressure P_c in the cylindrical cell (rz, inputs/sugar_continuum_rz.yaml), the
# planar sugar_crush_pressure.yaml's three middle points: does the cell's geometry change the
# sensitivity seen on the line of sight? 0.5 mm zones across the radius (set below: ~3 s a run);
# the axis gauges are the planar strip's until ~9.9 us (docs/models.md "RZ geometry").
base: ../sugar_continuum_rz.yaml
set: {mesh.blocks.ny: 69, output.snapshot_times: "[]"}
gauges: [input, transmitted]   # the line of sight (the cell has four more)
sweeps:
  - name: P_c
    label: P_c (Mbar)
    values: [5.9e-4, 1.18e-3, 2.36e-3]
    set: {materials.sugar.porous.menikoff_kober.P_c: "{v}"}
