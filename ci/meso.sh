#!/usr/bin/env bash
# crush: install what is missing, build, and run the sugar mesoscale case
# (inputs/sugar_mesoscale.yaml: ~620 explicit grains in frictionless contact between the Kel-F face
# and the PMMA backing), then draw its pictures: gauges.png, pressure maps at 2.4 and 6.83 us with
# the grains outlined, solid_fraction.png, pressure_xt.png (slab-averaged), porosity_t.png,
# pressure.gif. The packing is made at setup (Box2D, ~6 s) and cached under inputs/.crush_cache/.
# usage: bash ci/meso.sh [--out DIR] [--set key=value ...]   (default DIR: runs/sugar_mesoscale)
exec bash "$(dirname "${BASH_SOURCE[0]}")/run_case.sh" inputs/sugar_mesoscale.yaml plot_meso runs/sugar_mesoscale "$@"
