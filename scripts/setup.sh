#!/usr/bin/env bash
# Install everything lammps-mca needs on Debian 12 and fetch the LAMMPS source headers that
# match the installed liblammps0 (the -dev package ships only a subset of them), through a
# private apt configuration (scripts/lib/debian-source.sh) that leaves the system's untouched.
# Idempotent: packages already installed and a cached header tree are not fetched again.
#
#   scripts/setup.sh            # packages + headers
#   LAMMPS_MCA_CACHE=DIR ...    # where the source tree is cached (default ~/.cache/lammps-mca)
set -euo pipefail

cache="${LAMMPS_MCA_CACHE:-$HOME/.cache/lammps-mca}"
packages=(lammps liblammps-dev libopenmpi-dev openmpi-bin libeigen3-dev libgtest-dev googletest
  cmake g++ make dpkg-dev xz-utils python3-numpy python3-matplotlib python3-lammps python3-sphinx
  liggghts)


"$(dirname "$0")/apt-install-missing.sh" setup "${packages[@]}"

version=$(dpkg-query -W -f='${source:Version}' liblammps0)
upstream=${version%%+*}
tree="$cache/lammps-$version"
if [ -f "$tree/.complete" ]; then
  echo "setup: LAMMPS $version headers cached in $tree"
  exit 0
fi

# the source package through a private apt configuration under the cache: the system's apt
# sources and lists stay as they are
if ! ls "$cache"/download/lammps_"${upstream}"*.orig.tar.* >/dev/null 2>&1; then
  . "$(dirname "$0")/lib/debian-source.sh"
  codename=$(. /etc/os-release && echo "${VERSION_CODENAME:-}")
  debian_source_fetch setup "$codename" lammps "$version" "$cache/apt-$codename-src" \
    "$cache/download" >/dev/null
fi
orig=$(ls "$cache"/download/lammps_"${upstream}"*.orig.tar.* | head -n 1)
[ -f "$orig" ] || { echo "setup: no orig tarball for lammps=$version in $cache/download" >&2; exit 1; }

rm -rf "$tree" && mkdir -p "$tree"
# The whole tree (~340 MB, 5 s): headers for our build, cmake/ and lib/ to build a LAMMPS from
# exactly the same source (PKG_PLUGIN test).
tar -xf "$orig" -C "$tree" --strip-components=1
touch "$tree/.complete"
echo "setup: LAMMPS $version source (headers) in $tree"
