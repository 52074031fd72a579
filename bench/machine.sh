# sourced by the bench scripts: one line on the machine and the build the numbers come from
# (CPU model, cores, the widest vector ISA the CPU has, the flags the package was compiled with:
# Release is -O3 without -march, i.e. SSE2 code on any x86-64)
#   print_machine BUILD_DIR
print_machine() {
  local model isa cores flags
  model=$(grep -m1 "model name" /proc/cpuinfo | sed 's/.*: //')
  cores=$(nproc)
  isa=sse2
  for f in avx avx2 avx512f; do grep -qw "$f" /proc/cpuinfo && isa=$f; done
  flags=$(sed -n 's/^CMAKE_BUILD_TYPE:[A-Z]*=//p' "$1/CMakeCache.txt" 2>/dev/null)
  flags="${flags:-?} $(sed -n 's/^CMAKE_CXX_FLAGS:[A-Z]*=//p' "$1/CMakeCache.txt" 2>/dev/null)"
  echo "machine: $model, $cores cores, CPU ISA up to $isa; build: $flags"
}
