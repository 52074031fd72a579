#!/usr/bin/env bash
# Install everything lammps-mca needs on Debian 12 and fetch the LAMMPS source headers that
# match the installed liblammps0 (the -dev package ships only a subset of them).
# Idempotent: packages already installed and a cached header tree are not fetched again.
#
#   scripts/setup.sh            # packages + headers
#   LAMMPS_MCA_CACHE=DIR ...    # where the source tree is cached (default ~/.cache/lammps-mca)
set -euo pipefail

cache="${LAMMPS_MCA_CACHE:-$HOME/.cache/lammps-mca}"
packages=(lammps liblammps-dev libopenmpi-dev openmpi-bin libeigen3-dev libgtest-dev googletest
  cmake g++ make dpkg-dev xz-utils python3-numpy python3-matplotlib liggghts)

sudo_cmd=()
if [ "$(id -u)" != 0 ]; then sudo_cmd=(sudo); fi

"$(dirname "$0")/apt-install-missing.sh" setup "${packages[@]}"

version=$(dpkg-query -W -f='${source:Version}' liblammps0)
upstream=${version%%+*}
tree="$cache/lammps-$version"
if [ -f "$tree/.complete" ]; then
  echo "setup: LAMMPS $version headers cached in $tree"
  exit 0
fi

# A deb-src entry for every deb entry this machine already uses (deb822 or one-line format),
# written to a file of our own; no host name is written into the project.
srcfile=/etc/apt/sources.list.d/lammps-mca-src.sources
if ! apt-get source --download-only --print-uris "lammps=$version" >/dev/null 2>&1; then
  tmp=$(mktemp)
  for f in /etc/apt/sources.list.d/*.sources; do
    [ -f "$f" ] && [ "$f" != "$srcfile" ] || continue
    awk 'BEGIN{RS=""; ORS="\n\n"} /Types:[^\n]*deb([ \n]|$)/ && !/deb-src/ {sub(/Types:[^\n]*/, "Types: deb-src"); print}' "$f" >>"$tmp"
  done
  if [ -f /etc/apt/sources.list ]; then
    grep -E '^deb ' /etc/apt/sources.list | while read -r _ rest; do
      uri=$(echo "$rest" | sed -E 's/\[[^]]*\] //' | awk '{print $1}')
      suite=$(echo "$rest" | sed -E 's/\[[^]]*\] //' | awk '{print $2}')
      comps=$(echo "$rest" | sed -E 's/\[[^]]*\] //' | cut -d' ' -f3-)
      printf 'Types: deb-src\nURIs: %s\nSuites: %s\nComponents: %s\n\n' "$uri" "$suite" "$comps"
    done >>"$tmp"
  fi
  "${sudo_cmd[@]}" install -m 644 "$tmp" "$srcfile"
  rm -f "$tmp"
  "${sudo_cmd[@]}" apt-get update -qq
fi

mkdir -p "$cache/download"
(cd "$cache/download" && apt-get source --download-only "lammps=$version" >/dev/null)
orig=$(ls "$cache"/download/lammps_"${upstream}"*.orig.tar.* | head -n 1)
[ -f "$orig" ] || { echo "setup: no orig tarball for lammps=$version in $cache/download" >&2; exit 1; }

rm -rf "$tree" && mkdir -p "$tree"
# The whole tree (~340 MB, 5 s): headers for our build, cmake/ and lib/ to build a LAMMPS from
# exactly the same source (PKG_PLUGIN test).
tar -xf "$orig" -C "$tree" --strip-components=1
touch "$tree/.complete"
echo "setup: LAMMPS $version source (headers) in $tree"
