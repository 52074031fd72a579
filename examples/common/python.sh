# Sourced by the examples' run.sh.  mca_python prints the Python that runs the analysis
# scripts: $MCA_PYTHON if set (the test suite sets it to the one CMake found), else the first
# python3 on PATH that has numpy and matplotlib (a pyenv or virtual-environment python3 without
# them is skipped); mca_run_and_plot (below) is one run of an input, then plot.py.
mca_python() {
  if [ -n "${MCA_PYTHON:-}" ]; then
    echo "$MCA_PYTHON"
    return
  fi
  local candidate
  for candidate in $(type -ap python3); do
    if "$candidate" -c "import numpy, matplotlib" 2>/dev/null; then
      echo "$candidate"
      return
    fi
  done
  echo "run.sh: no python3 with numpy and matplotlib on PATH (Debian: apt-get install" \
    "python3-numpy python3-matplotlib; or set MCA_PYTHON)" >&2
  return 1
}

# mca_run_and_plot DIR INPUT [lmp_mca [lammps args...]]: one LAMMPS run of DIR/INPUT (lmp_mca
# defaults to the build tree's), then DIR/plot.py with $MCA_PLOT_ARGS
mca_run_and_plot() {
  local dir=$1 input=$2 python
  shift 2
  python=$(mca_python)
  "${1:-$dir/../../build/lmp_mca}" -in "$dir/$input" "${@:2}"
  "$python" "$dir/plot.py" ${MCA_PLOT_ARGS:-}
}
