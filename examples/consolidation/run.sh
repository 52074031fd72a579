#!/usr/bin/env bash
# Run the consolidation example and compare it with Terzaghi.  Usage: run.sh [lmp_mca] [extra
# args...] (MCA_PLOT_ARGS is passed to plot.py, e.g. "--check 0.1 0.05")
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
. "$here/../common/python.sh"
mca_run_and_plot "$here" in.consolidation "$@"
