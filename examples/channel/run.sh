#!/usr/bin/env bash
# Run the channel-flow example and plot its profile.  Usage: run.sh [lmp_mca] [extra args...]
# (MCA_PLOT_ARGS is passed to plot.py, e.g. "--check 1e-10")
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
. "$here/../common/python.sh"
mca_run_and_plot "$here" in.channel "$@"
