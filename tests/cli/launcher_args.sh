# sourced by the scripted cases: launcher_args MPIEXEC... -- LMP sets the array `launcher` (the
# command line that starts LMP on the case's ranks; empty for one rank) and `lmp`
launcher_args() {
  launcher=()
  while [ "$1" != "--" ]; do launcher+=("$1"); shift; done
  lmp=$2
}
