#!/usr/bin/env bash
# Quick start #2: set up (apt packages, LAMMPS source headers), build, run the whole test suite.
#   scripts/run-tests.sh              # normal build
#   scripts/run-tests.sh --sanitize   # AddressSanitizer + UndefinedBehaviorSanitizer build
#   scripts/run-tests.sh --lammps2025 # against LAMMPS 4 Feb 2025 (Debian 13's source, built
#                                     # once and cached: about 5 minutes on 2 cores)
# The plugin tests need a LAMMPS with PKG_PLUGIN; it is built once from the same Debian
# source and cached (about 10 minutes on 2 cores the first time; MCA_SKIP_PLUGIN_HOST=1 skips).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/setup.sh"
if [ "${MCA_SKIP_PLUGIN_HOST:-0}" != 1 ] && [ -z "${1:-}" ]; then
  "$root/scripts/build-lammps-plugin-host.sh" >/dev/null
fi
case "${1:-}" in
  --sanitize) dir="$root/build-asan" ;;
  --lammps2025) dir="$root/build-2025" ;;
  *) dir="$root/build" ;;
esac
"$root/scripts/build.sh" "$@"
cd "$dir"
ctest --output-on-failure -j "$(nproc)"
