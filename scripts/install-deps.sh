#!/usr/bin/env bash
# Installs the Debian packages railvbi builds with, only those that are missing (idempotent).
# `install-deps.sh slurm` also installs Slurm and munge, for scripts/test-slurm.sh.
# Run as root on Debian 12 (bookworm) or newer.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libceres-dev libeigen3-dev libgflags-dev libgoogle-glog-dev libyaml-cpp-dev
  libgtest-dev libgmock-dev libplplot-dev libbenchmark-dev
)
for group in "$@"; do
  case $group in
    slurm) packages+=(slurm-wlm munge) ;;
    *) echo "install-deps.sh: unknown group '$group' (known: slurm)" >&2; exit 2 ;;
  esac
done

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "[deps] all ${#packages[@]} packages present"
  exit 0
fi
echo "[deps] installing: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}"
