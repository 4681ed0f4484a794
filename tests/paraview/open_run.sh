#!/usr/bin/env bash
# Runs a short heated-cylinder case with field output every 100 steps, then has ParaView
# (pvbatch) open its .pvd and check the arrays a user would colour by.
# Usage: open_run.sh THERMOSED SOURCE_DIR WORK_DIR. Exit 77: skipped (no ParaView Python).
set -u
thermosed=$1 source_dir=$2 work_dir=$3
pvbatch=$(command -v pvbatch) || { echo "pvbatch not found: Debian packages paraview and python3-paraview"; exit 77; }
rm -rf "$work_dir"
"$thermosed" run "$source_dir/cases/heated-cylinder-dirichlet.toml" --steps 300 --set output.every=100 \
  --out "$work_dir" --quiet || { echo "thermosed run failed"; exit 1; }
# A clean environment: pvbatch embeds Debian's Python, which a pyenv on PATH would shadow.
env -i PATH=/usr/bin:/bin HOME="${HOME:-/root}" "$pvbatch" "$source_dir/tests/paraview/open_pvd.py" \
  "$work_dir/heated-cylinder-dirichlet.pvd" temperature velocity radius angular_velocity heat_rate id
