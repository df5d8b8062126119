#!/usr/bin/env bash
# crush: install what is missing, build, and run the main job -- the sugar continuum case
# (inputs/sugar_continuum.yaml) -- then draw its pictures (gauges.png, pressure maps, x-t diagram).
# usage: bash ci/main.sh [--out DIR] [--set key=value ...]   (default DIR: runs/sugar_continuum)
exec bash "$(dirname "${BASH_SOURCE[0]}")/run_case.sh" inputs/sugar_continuum.yaml plot_run runs/sugar_continuum "$@"
