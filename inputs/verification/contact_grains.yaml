# Contact verification 6: 10 x 10 square sugar grains (0.1 mm, 4 x 4 zones, turned by up to 8 deg,
# 2D porosity 0.36) in a box of four Kel-F plates, compacted by the left plate driven at 100 m/s
# (a piston sliding between the floor and the lid). Every body against every other through frictionless contact. Checks
# (tests/verification/test_contact.cpp): no overlap anywhere, the energy budget closed with the piston's and the
# contact's work, and the compaction front faster than the snowplow bound U_s >= u_p / n; 1 vs 2
# threads and restart bit-identical (Determinism, Restart tests).
title: contact_grains
mesh:
  assembly:
    pieces:
      - name: grain
        region: grains
        rectangle: {length: 0.01, height: 0.01, nx: 4, ny: 4}
        placements_file: contact_grains.csv
      - name: piston
        region: piston
        rectangle: {length: 0.02, height: 0.1248, nx: 4, ny: 25}
        placements: [{x: -0.0101, y: 0.0625}]
      - name: wall
        region: wall
        rectangle: {length: 0.02, height: 0.1248, nx: 4, ny: 25}
        placements: [{x: 0.1351, y: 0.0625}]
      - name: floor
        region: wall
        rectangle: {length: 0.165, height: 0.02, nx: 33, ny: 4}
        placements: [{x: 0.0425, y: -0.0101}]
      - name: lid
        region: wall
        rectangle: {length: 0.165, height: 0.02, nx: 33, ny: 4}
        placements: [{x: 0.0425, y: 0.1351}]
materials:
  sugar:
    eos: {mie_gruneisen: {rho0: 1.5805, c0: 0.304, s: 2.0, gamma0: 1.04}}
    strength: {shear_modulus: 0.1, yield: {constant: {Y0: 1.1e-3}}}
  kelf:
    eos: {mie_gruneisen: {rho0: 2.02, c0: 0.1772, s: 1.763, gamma0: 0.4}}
regions:
  grains: {material: sugar, rho: 1.5805, p: 0.0}
  piston: {material: kelf, rho: 2.02, p: 0.0}
  wall: {material: kelf, rho: 2.02, p: 0.0}
boundaries:
  - {nodes: piston.xmin, type: velocity, u: 0.01, v: 0.0}
  - {nodes: wall.xmax, type: fixed}
  - {nodes: floor.ymin, type: fixed}
  - {nodes: lid.ymax, type: fixed}
contact: {}
gauges:
  - {name: piston_face, x: -0.0002, y: 0.06}
hydro: {q1: 0.3, q2: 1.0}
time: {end: 3.0}
output:
  snapshot_times: [1.0, 2.0]
