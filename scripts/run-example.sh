#!/usr/bin/env bash
# Quick start #1: set up, build, and run the main example (examples/uniaxial) with lmp_mca.
# Output (log, stress-strain data and plot, dump-image PNGs) goes to build/examples/uniaxial/.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/setup.sh"
"$root/scripts/build.sh"
run="$root/build/examples/uniaxial"
mkdir -p "$run" && cd "$run"
"$root/examples/uniaxial/run.sh" "$root/build/lmp_mca" "$@"
echo "example: results in $run (stress_strain.png, uniaxial_*.png)"
