# Mesh convergence of the sugar continuum case: zone size 40 / 20 (default) / 10 um everywhere.
base: ../sugar_continuum.yaml
sweeps:
  - name: resolution
    label: zones per 20 um
    values: [0.5, 1.0, 2.0]
    labels: ["40 um", "20 um (default)", "10 um"]
    set:
      mesh.blocks.stack.flyer.nx: "int(750 * {v})"
      mesh.blocks.stack.face.nx: "int(250 * {v})"
      mesh.blocks.stack.sugar.nx: "int(200 * {v})"
      mesh.blocks.stack.backing.nx: "int(500 * {v})"
