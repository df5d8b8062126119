# The sugar mesoscale case CALIBRATED by `crush calibrate inputs/calibrate/sugar_mesoscale.yaml
# --scheduler slurm`: the grains harden linearly, Y = Y0 + H eps_p (how the paper's Figs. 5e/5f fits
# are read), fitted against the paper's mesoscale timings and plateau (input onset 2.4 +- 0.25 us,
# transmitted onset 6.83 +- 0.25 us, their interval 4.43 +- 0.12 us, transmitted plateau 150 +- 16
# m/s; line gauges), every evaluation the mean over 3 packings (seeds 1-3), from the paper's Fit 1
# (Y0 4e-3, H 5e-3 Mbar). Result (2026-12-24, crush 5797577, 12 evaluations = 36 runs in 9 job arrays):
#   Y0 = 4.35e-3 Mbar (one sigma: 0.20 decade), H = 5.08e-3 Mbar (undetermined: 1.04 decades),
#   correlation -0.92; what the data fix is log10 Y0 + 0.18 log10 H, to 0.076 decade.
# So these timings fix the grains' initial yield, not their hardening: this is one point of a
# family along H that fits equally well (docs/validation.md "Mesoscale calibration").
# The fit at these values, the mean of seeds 1-3 to 9.5 us: input onset 2.59 us (+0.73 sigma),
# transmitted onset 7.18 us (+1.39), interval 4.59 us (+1.33), plateau 134 m/s (-1.02); chi2 5.30
# for 4 residuals and 2 parameters. The calibration's runs used the contact's Jacobi sweeps (12 + 12,
# the default then); the accelerated default since (with the rebound's stop) moves seed 1's line onsets by <= 0.031 us and its
# transmitted plateau by 0.8 m/s (docs/contact.md), far inside the targets' sigma.
# Otherwise identical to sugar_mesoscale.yaml:
# The sugar mesoscale case (Seo, Luscher & Daphalapurkar, ../shared/paper, Figs. 2c, 2e, 5 and
# supplementary C, Table II): the Kel-F flyer (295 m/s) -> Kel-F impact face -> 4 mm of explicitly
# meshed square sugar grains (0.120 mm equivalent diameter, packed by simulated dry pluviation and
# thinned to the 2D porosity 0.27) -> PMMA backing, between symmetry walls. Each grain is a Lagrangian
# body (Mie-Grueneisen, elastic-perfectly plastic); every body touches every other through
# frictionless node-to-face contact (grain-grain, grain-face, grain-backing, grain-wall, flyer-face).
# Gauges: a point gauge at the face centres (the line of sight) and a line-averaged gauge across the
# specimen width (a magnetic gauge averages over its length), on the Kel-F face and on the PMMA face.
#
# `bash ci/meso.sh` packs (once, cached), runs and draws. Choices the paper leaves open (each a deck
# key; docs/validation.md "The sugar mesoscale case" says why and shows the studies they come from):
#  - specimen width 2.4 mm (mesh.layers.width: 20 grains across; the width study 1.2 / 2.4 / 4.8 mm,
#    inputs/sweeps/meso_width.yaml);
#  - 5 x 5 zones per grain (zones_per_side): the coarsest resolution whose transmitted onset is
#    within 0.05 us of the next finer one (the resolution study 2 to 8, meso_resolution.yaml; 3 x 3,
#    the default until 2026-12-24, is 0.47 us late, its plateau 17% below the extrapolated; its grains also
#    interpenetrate at their corners, 7% of their area by 12 us, 2% at 5 x 5: docs/validation.md);
#  - flyer, face, backing as in the continuum deck (15 / 5 / 10 mm), the face in 35 um zones
#    (coarser than the grains' 24 um: the contact is node-to-face either way; against a face that
#    follows the grains, 21 um, the input onset moves 0.02 us, the transmitted gauge no more than
#    round-off moves it, and the run takes 9% less), flyer and backing in 50 um zones (they carry the wave);
#  - contact: candidates up to 128 per node (crushed pore corners gather many short segments),
#    overlaps left by the Jacobi sweeps taken out at 50 m/s (contact.recovery_speed; without it they
#    ratchet up), and an overlap tolerance of 0.25 x the shortest segment (5.3 um at 5 x 5; measured
#    2026-12-24: the deepest node 0.10 um inside at a snapshot);
#  - layers 1 um apart at t = 0 (mesh.layers.gap; the flyer closes it in 0.003 us: time zero is the
#    impact, analysis.time_zero = gap / 295 m/s);
#  - the side walls: fixed Kel-F strips 1 um outside the specimen, frictionless through contact, so
#    they act on the grains as the symmetry planes act on the plates;
#  - grain Hugoniot slope s = 2.0 (not in Table II; the continuum deck's value).
title: sugar_mesoscale_calibrated
mesh:
  layers:
    width: 0.24
    gap: 1.0e-4
    stack:
      - {name: flyer, region: flyer, length: 1.5, zone: 0.005}
      - {name: face, region: face, length: 0.5, zone: 0.0035}   # 35 um: see above
      - name: sugar
        region: grains
        zones_per_side: 5
        packing: {length: 0.4, grain: 0.012, equivalent: area, porosity: 0.27, seed: 1}
      - {name: backing, region: backing, length: 1.0, zone: 0.005}
    side_walls: {region: wall, thickness: 0.01, zone: 0.005}
materials:
  kelf:
    eos: {mie_gruneisen: {rho0: 2.02, c0: 0.1772, s: 1.763, gamma0: 0.4}}
    strength: {shear_modulus: 0.0126, yield: {constant: {Y0: 1.67e-4}}}
  pmma:
    eos: {mie_gruneisen: {rho0: 1.182, c0: 0.218, s: 2.088, gamma0: 0.85}}
    strength: {shear_modulus: 0.0232, yield: {constant: {Y0: 4.2e-4}}}
  sugar_grain:   # Table II, with the calibrated linear hardening
    eos: {mie_gruneisen: {rho0: 1.58, c0: 0.304, s: 2.0, gamma0: 1.04}}
    strength: {shear_modulus: 0.1, yield: {linear_hardening: {Y0: 4.35e-3, H: 5.08e-3}}}   # calibrated (above)
regions:
  flyer: {material: kelf, rho: 2.02, p: 0.0, velocity: [0.0295, 0.0]}
  face: {material: kelf, rho: 2.02, p: 0.0}
  grains: {material: sugar_grain, rho: 1.58, p: 0.0}
  backing: {material: pmma, rho: 1.182, p: 0.0}
  wall: {material: kelf, rho: 2.02, p: 0.0}
contact:       # frictionless; the walls touch only the grains (a plate sliding past a wall's end would catch on it)
  pairs:
    - {a: sugar, b: sugar}      # grain-grain (the copies of one layer among themselves)
    - {a: sugar, b: face}
    - {a: sugar, b: backing}
    - {a: sugar, b: wall_low}
    - {a: sugar, b: wall_high}
    - {a: flyer, b: face}
  max_candidates: 128
  recovery_speed: 0.005
  overlap_tolerance: 0.25
boundaries:
  - {nodes: ymin, type: symmetry}
  - {nodes: ymax, type: symmetry}
  - {nodes: walls, type: fixed}
gauges:   # reference_onset: the paper's mesoscale onsets (Figs. 2c, 2e)
  - {name: input, nodes: face.xmax, reference_onset: 2.4}           # the node at the centre (the line of sight)
  - {name: transmitted, nodes: backing.xmin, reference_onset: 6.83}
  - {name: input_line, nodes: face.xmax, average: line, reference_onset: 2.4}
  - {name: transmitted_line, nodes: backing.xmin, average: line, reference_onset: 6.83}
histories:   # pressure tracers along a line 0.6 mm above the lower wall (inside every width of
             # inputs/sweeps/meso_width.yaml; points in pores are left out), for the x-t diagram
  - {name: p_line, field: p, line: {from: [1.9, 0.06], to: [2.5, 0.06], points: 601}, every: 5}
hydro: {q1: 0.3, q2: 1.0}
time: {end: 12.0}
output:
  snapshot_times: [0.5, 1.0, 1.5, 2.0, 2.4, 3.0, 3.5, 4.0, 4.5, 5.0, 5.5, 6.0, 6.5, 6.83, 7.5, 8.0, 9.0, 10.0, 11.0, 12.0]
  progress_interval: 5
analysis: {time_zero: 0.0034, arrival_fraction: 0.5, onset_fraction: 0.95, plateau_delay: 0.3, plateau_window: 1.0}
