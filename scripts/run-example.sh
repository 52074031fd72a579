#!/usr/bin/env bash
# Quick start #1: set up, build, and run the main example (examples/settle) with lmp_mca.
# Output (log, dump-image PNGs, data file) goes to build/examples/settle/.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/setup.sh"
"$root/scripts/build.sh"
run="$root/build/examples/settle"
mkdir -p "$run" && cp "$root"/examples/settle/in.settle "$run"/
cd "$run"
"$root/build/lmp_mca" -in in.settle "$@"
echo "example: results in $run (settle.*.png, log.lammps, data.settle)"
