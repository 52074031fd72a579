#!/usr/bin/env bash
# apt-install-missing.sh TAG PACKAGE... : install with apt-get those of PACKAGE not yet installed
# (sudo unless root); TAG prefixes the message. Shared by setup.sh and build-lammps-2025.sh.
set -euo pipefail
tag=$1; shift
sudo_cmd=()
if [ "$(id -u)" != 0 ]; then sudo_cmd=(sudo); fi
missing=()
for p in "$@"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "$tag: installing ${missing[*]}"
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends \
    "${missing[@]}" >/dev/null
fi
