# The sugar continuum case (inputs/sugar_continuum.yaml: MK porous sugar, Y(P), Kel-F and PMMA)
# in the experiment's real geometry: axisymmetric (x = z along the axis, y = r), the Kel-F flyer
# striking the Kel-F containment cell (outer diameter 68.6 mm, inner 40.6 mm; supplementary A)
# that holds the 4 mm sugar compact (radius 20.3 mm) and the PMMA backing plug.
# Assumed (the paper does not give them), each a deck value:
#  - the flyer: Kel-F, 68.6 mm in diameter (the cell's), 15 mm thick (the planar deck's 1.5 cm),
#    glued to the face (the planar deck's default; `mesh.blocks.interfaces: contact` lets it
#    separate through the contact section: since 2026-12-21 its gauges follow the glued run's,
#    transmitted on the axis 168.4 vs 169.8 m/s at 7.8 us; docs/models.md "RZ geometry");
#  - the impact face 5 mm of Kel-F over the whole cell; the cell wall (Kel-F, r 20.3-34.3 mm)
#    runs along the sugar and the 10 mm PMMA plug; the plug's rear and the cell's outer
#    surface are free;
#  - zones 0.1 mm (the planar deck's are 0.02 mm): 340 x 343 = 116,620 zones.
# Gauges on the axis (the experiment's line of sight) and at r = 10 and 18 mm, on the sugar's
# front (input) and rear (transmitted) faces. `bash ci/rz_cell.sh` runs it beside the planar strip
# at the same zone size and draws the comparison (docs/models.md "RZ geometry").
title: sugar_continuum_rz
geometry: rz
mesh:
  blocks:
    height: 3.43
    ny: 343
    interfaces: glued
    stack:
      - {name: flyer, region: flyer, length: 1.5, nx: 150, body: 0}
      - {name: face, region: face, length: 0.5, nx: 50, body: 1}
      - name: sugar
        region: sugar
        length: 0.4
        nx: 40
        body: 1
        bands: [{y_min: 2.03, region: wall}]
      - name: backing
        region: backing
        length: 1.0
        nx: 100
        body: 1
        bands: [{y_min: 2.03, region: wall}]
materials:
  kelf:
    eos: {mie_gruneisen: {rho0: 2.02, c0: 0.1772, s: 1.763, gamma0: 0.4}}
    strength: {shear_modulus: 0.0126, yield: {constant: {Y0: 1.67e-4}}}
  pmma:
    eos: {mie_gruneisen: {rho0: 1.182, c0: 0.218, s: 2.088, gamma0: 0.85}}
    strength: {shear_modulus: 0.0232, yield: {constant: {Y0: 4.2e-4}}}
  sugar:
    eos: {mie_gruneisen: {rho0: 1.5805, c0: 0.304, s: 2.0, gamma0: 1.04}}
    porous:
      menikoff_kober: {P_c: 1.18e-3, chi_ref: 0.65, P_ref: 1.0e-6}
    strength:
      shear_modulus: 0.1
      yield: {pressure_sigmoid: {a: 0.0, b: 0.132, c: 1.9e-3, d: 1.0e-4}}
regions:
  flyer: {material: kelf, rho: 2.02, p: 0.0, velocity: [0.0295, 0.0]}
  face: {material: kelf, rho: 2.02, p: 0.0}
  wall: {material: kelf, rho: 2.02, p: 0.0}
  sugar: {material: sugar, p: 0.0}
  backing: {material: pmma, rho: 1.182, p: 0.0}
# active with mesh.blocks.interfaces: contact (two bodies); inactive when glued. 24 Jacobi sweeps
# (the default 12 leave the interface 5% soft here: the input plateau 229 m/s against the glued
# 240.7; 24, 40 and 60 sweeps all give 240.6, overlap 1e-4 cm; measured with 0.5 mm radial zones)
contact: {iterations: 24}
gauges:
  - {name: input, x: 2.0, y: 0.0}
  - {name: transmitted, x: 2.4, y: 0.0}
  - {name: input_r10, x: 2.0, y: 1.0}
  - {name: transmitted_r10, x: 2.4, y: 1.0}
  - {name: input_r18, x: 2.0, y: 1.8}
  - {name: transmitted_r18, x: 2.4, y: 1.8}
hydro: {q1: 0.3, q2: 1.0}
time: {end: 12.0}
output:
  snapshot_times: [2.0, 4.0, 6.0, 8.0, 10.0]
  progress_interval: 5
analysis: {time_zero: 0.0, arrival_fraction: 0.5, onset_fraction: 0.95, plateau_delay: 0.3, plateau_window: 1.0}
