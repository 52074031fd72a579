#!/usr/bin/env bash
# Quick start #2: set up (apt packages, LAMMPS source headers), build, run the test suite.
#   scripts/run-tests.sh               # the default tier: unit, style, MPI, restart, bad-input,
#                                      # plugin and fluid tests, collision cross-checks
#                                      # (about 12 minutes from a fresh 2-core machine)
#   scripts/run-tests.sh --full        # also the long validations: the examples against their
#                                      # references, the calibration tool, the settling bed
#                                      # against LIGGGHTS (20 minutes of tests in all on a
#                                      # 2-core AMD EPYC VM, 2-3 x that on slower VMs)
#   scripts/run-tests.sh --long        # the long validations only (after a default run)
#   scripts/run-tests.sh --sanitize    # AddressSanitizer + UndefinedBehaviorSanitizer build
#   scripts/run-tests.sh --lammps2025  # against LAMMPS 4 Feb 2025 (Debian 13's source, built
#                                      # once and cached: about 5 minutes on 2 cores)
#   scripts/run-tests.sh --quick ...   # without the 4-rank runs and the 2-rank bad-input table
#                                      # (their code paths run on 1 and 2 ranks; what CI runs
#                                      # with the sanitized and the LAMMPS 2025 builds)
# --full and --long combine with either build.  The plugin tests need a LAMMPS with PKG_PLUGIN; it is
# built once from the same Debian source and cached (about 3 minutes on 2 cores the first time;
# MCA_SKIP_PLUGIN_HOST=1 skips).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
tier=(-LE full); build_opts=(); quick=()
for arg in "$@"; do
  case "$arg" in
    --full) tier=() ;;
    --long) tier=(-L full) ;;
    --sanitize | --lammps2025) build_opts=("$arg") ;;
    --quick) quick=(-E '[.]np4$|^badinput[.]np2$') ;;
    *) echo "run-tests.sh: unknown option '$arg' (allowed: --full --long --sanitize --lammps2025 --quick)" >&2
       exit 2 ;;
  esac
done
"$root/scripts/setup.sh"
if [ "${MCA_SKIP_PLUGIN_HOST:-0}" != 1 ] && [ ${#build_opts[@]} = 0 ]; then
  "$root/scripts/build-lammps-plugin-host.sh" >/dev/null
fi
case "${build_opts[0]:-}" in
  --sanitize) dir="$root/build-asan" ;;
  --lammps2025) dir="$root/build-2025" ;;
  *) dir="$root/build" ;;
esac
"$root/scripts/build.sh" "${build_opts[@]}"
cd "$dir"
ctest --output-on-failure -j "$(nproc)" "${tier[@]}" "${quick[@]}"
