# The mesoscale specimen of the paper (supplementary C): square sugar grains of 0.120 mm
# equivalent diameter, rained along the shock axis into a 4 mm x 2.4 mm box, lightly pressed, then
# thinned (the most-coordinated grains first) to the paper's 2D porosity 0.27 (its Table II): the
# experiment's 3D 0.35 at equal relative density by Eq. 3, which gives 0.265 exactly (its ranges 0-0.66
# in 3D, 0-0.5 in 2D; replace `porosity` by `porosity_3d: 0.35` with `range_3d`, `range_2d` for that).
# `crush pack inputs/packing/sugar_mesoscale.yaml --out runs/packing`
length: 0.4          # cm, along the shock (the specimen's 4 mm)
width: 0.24          # cm: 20 grains across, wide enough that the line-averaged gauges average ~20 grains
grain: 0.012         # cm, equivalent diameter
equivalent: area     # side = d sqrt(pi)/2 = 0.106 mm: a square with the area of the 0.120 mm circle
porosity: 0.27       # 2D; or porosity_3d: 0.35, range_3d: [0.0, 0.66], range_2d: [0.0, 0.5] -> 0.265
friction: 0.3
restitution: 0.0
press: 0.05
contact_gap: 0.05
seed: 1
