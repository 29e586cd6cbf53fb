#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Install the Debian packages aug needs, only those missing (idempotent).
# Usage: scripts/install-deps.sh [--plots] [--embedded] [--bench] [--fuzz]
#   --plots     also python3-matplotlib (the figure tool)
#   --embedded  also the arm-none-eabi cross toolchain and qemu-system-arm (the microcontroller
#               build test, the emulated firmware)
#   --bench     also libbenchmark-dev and hyperfine (scripts/bench.sh)
#   --fuzz      also clang and libclang-rt-14-dev (libFuzzer: the `fuzz` ctest, tests/fuzz/)
set -euo pipefail

pkgs=(cmake g++ make ninja-build libeigen3-dev libsundials-dev catch2 libtomlplusplus-dev libcli11-dev
      libnlopt-cxx-dev clang-format python3)
for arg in "$@"; do
  case "$arg" in
    --plots) pkgs+=(python3-matplotlib) ;;
    --embedded) pkgs+=(gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib binutils-arm-none-eabi
                       qemu-system-arm) ;;
    --bench) pkgs+=(libbenchmark-dev hyperfine) ;;
    --fuzz) pkgs+=(clang libclang-rt-14-dev) ;;
    -h|--help) sed -n '2,8p' "$0"; exit 0 ;;
    *) echo "install-deps.sh: unknown option '$arg' (see --help)" >&2; exit 2 ;;
  esac
done

missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "install-deps.sh: installing missing Debian packages: ${missing[*]}"
if ! command -v apt-get >/dev/null 2>&1; then
  echo "install-deps.sh: apt-get not found; install these packages by hand: ${missing[*]}" >&2
  exit 1
fi
sudo=""
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1; then sudo="sudo"; else
    echo "install-deps.sh: not root and no sudo; as root run: apt-get install ${missing[*]}" >&2
    exit 1
  fi
fi
export DEBIAN_FRONTEND=noninteractive
# Another apt/dpkg (unattended-upgrades, a second install) may hold the locks: wait for it, up to
# 10 minutes, instead of failing at once. apt-get install waits by itself (DPkg::Lock::Timeout);
# apt-get update does not wait for the lists lock, so it is retried while the lock is held.
lock_wait=(-o DPkg::Lock::Timeout=600)
deadline=$(( $(date +%s) + 600 ))
said=""
while :; do
  if err=$($sudo apt-get "${lock_wait[@]}" update -qq 2>&1 >/dev/null); then break; fi
  if ! grep -q "Could not get lock" <<<"$err" || [ "$(date +%s)" -ge "$deadline" ]; then
    echo "$err" >&2
    echo "install-deps.sh: apt-get update failed" >&2
    exit 1
  fi
  [ -n "$said" ] || echo "install-deps.sh: another apt/dpkg process holds the package lock; waiting for it (up to 10 min)"
  said=1
  sleep 5
done
if ! $sudo apt-get "${lock_wait[@]}" install -y -qq --no-install-recommends "${missing[@]}"; then
  echo "install-deps.sh: apt-get could not install: ${missing[*]}" >&2
  exit 1
fi
