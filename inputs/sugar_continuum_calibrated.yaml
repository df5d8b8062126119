# The sugar continuum case CALIBRATED by `crush calibrate inputs/calibrate/sugar_continuum.yaml`
# to the paper's reported timings and input plateau (interval 4.40 +- 0.075 us, onsets
# 2.72 / 7.12 +- 0.25 us, input plateau 240 +- 5 m/s), starting from the paper's values:
#   P_c 0.00144 Mbar (paper 1.18e-3), Y(P) b 0.1352 (0.132),
#   c 0.001679 (1.9e-3), d 0.000108 (1e-4) Mbar, G 0.1122 Mbar (0.1).
# The data fix two combinations only (mostly log P_c + 0.5 log c, and log c - 0.55 log P_c); b,
# and G with d, are undetermined: these are one point of a family that fits equally well (docs/user-guide.md
# "Calibration with uncertainty"). Otherwise identical to sugar_continuum.yaml:
# The sugar continuum case (Seo, Luscher & Daphalapurkar, ../shared/paper): a Kel-F flyer at
# 295 m/s hits a Kel-F cell whose impact face holds 4 mm of granular sugar at 65% TMD, backed by
# PMMA. Uniaxial strain: a strip along x between symmetry walls. Gauges record the particle
# velocity where the wave enters the sugar (Kel-F/sugar, "input") and where it leaves
# (sugar/PMMA, "transmitted"), as Lagrangian gauge nodes, like the experiment's magnetic gauges.
#
# Choices the paper leaves open (each a deck key; docs/validation.md says why):
#  - flyer 15 mm: its back-face release reaches the input gauge after ~16 us, outside the
#    12 us record;
#  - impact face 5 mm: with time zero at impact the input gauge's plateau onset is 2.48 us
#    (the paper: 2.72 us; it gives neither the face thickness nor its time zero, so the offset
#    is a choice, docs/validation.md); time zero = impact (analysis.time_zero 0);
#  - PMMA backing 10 mm: its back-face echo returns after the record ends;
#  - Hugoniot slopes: Kel-F 1.763 (Sheffield & Alcon 1991), PMMA 2.088 (Steinberg), sugar 2.0
#    (not published; 1.5-2.5 changes the input velocity < 0.3%);
#  - Y(P) transition c = 1.9e-3 Mbar (the paper's text; its supplementary table says 1.9e-6, see
#    inputs/sweeps/sugar_yield_c.yaml and the docs/validation.md);
#  - the flyer/face interface: mesh.blocks.interfaces glued (flyer and cell share their interface
#    nodes) by default; `--set mesh.blocks.interfaces=contact` makes the flyer a body of its own in
#    frictionless contact (the `contact` section below). Contact is not the default because it
#    changes the transmitted plateau by 1.1% (170.6 vs 168.8 m/s, beyond the nightly's 1%) and costs
#    ~5x the run time today; the input gauge is the same to 6e-5 (docs/contact.md).
# Zones: 20 um everywhere (converged to < 0.05 us in arrival and onset times, see docs/contact.md).
title: sugar_continuum_calibrated
mesh:
  blocks:
    height: 0.002
    ny: 1
    interfaces: glued   # or contact: the flyer (body 0) meets the cell (body 1) through `contact`
    stack:
      - {name: flyer, region: flyer, length: 1.5, nx: 750, body: 0}
      - {name: face, region: face, length: 0.5, nx: 250, body: 1}
      - {name: sugar, region: sugar, length: 0.4, nx: 200, body: 1}
      - {name: backing, region: backing, length: 1.0, nx: 500, body: 1}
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
      menikoff_kober: {P_c: 0.0014404521049073353, chi_ref: 0.65, P_ref: 1.0e-6}
    strength:
      shear_modulus: 0.11220911431370244
      yield: {pressure_sigmoid: {a: 0.0, b: 0.13521796470317515, c: 0.0016790498807167412, d: 0.000108009508746858}}
regions:
  flyer: {material: kelf, rho: 2.02, p: 0.0, velocity: [0.0295, 0.0]}
  face: {material: kelf, rho: 2.02, p: 0.0}
  sugar: {material: sugar, p: 0.0}   # rho = chi_ref * rho0 = 0.65 * 1.5805 (65% TMD)
  backing: {material: pmma, rho: 1.182, p: 0.0}
contact: {}   # active with mesh.blocks.interfaces: contact (two bodies); inactive when glued
boundaries:
  - {nodes: ymin, type: symmetry}
  - {nodes: ymax, type: symmetry}
gauges:
  - {name: input, x: 2.0, y: 0.0, reference_onset: 2.72}         # the paper's plateau onsets (Fig. 3)
  - {name: transmitted, x: 2.4, y: 0.0, reference_onset: 7.12}
hydro: {q1: 0.3, q2: 1.0}
time: {end: 12.0}
output:
  snapshot_times: [0.5, 1.0, 1.5, 2.0, 2.5, 2.72, 3.0, 3.5, 4.0, 4.5, 5.0, 5.5, 6.0, 6.5, 7.0, 7.12, 7.5, 8.0, 8.5, 9.0, 9.5, 10.0, 10.5, 11.0, 11.5]
  progress_interval: 2
analysis: {time_zero: 0.0, arrival_fraction: 0.5, onset_fraction: 0.95, plateau_delay: 0.3, plateau_window: 1.0}
