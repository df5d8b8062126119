# Convergence of the calibration's target metrics ("calibrate only what is converged"):
# the input-to-transmitted onset interval, the onsets and the input plateau of the sugar continuum
# case, in time step (CFL 0.6 default .. 0.15) and in zone size (20 um default, 10 um, 5 um).
base: ../sugar_continuum.yaml
sweeps:
  - name: cfl
    label: CFL
    values: [0.6, 0.4, 0.3, 0.2, 0.15]
    set: {hydro.cfl: "{v}"}
  - name: zone
    label: zones per 20 um
    values: [1.0, 2.0, 4.0]
    labels: ["20 um (default)", "10 um", "5 um"]
    set:
      mesh.blocks.stack.flyer.nx: "int(750 * {v})"
      mesh.blocks.stack.face.nx: "int(250 * {v})"
      mesh.blocks.stack.sugar.nx: "int(200 * {v})"
      mesh.blocks.stack.backing.nx: "int(500 * {v})"
