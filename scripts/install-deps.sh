#!/usr/bin/env bash
# Install the Debian packages aug needs, only those missing (idempotent).
# Usage: scripts/install-deps.sh [--plots] [--embedded] [--bench]
#   --plots     also python3-matplotlib (the figure tool)
#   --embedded  also the arm-none-eabi cross toolchain (the microcontroller build test)
#   --bench     also libbenchmark-dev and hyperfine (scripts/bench.sh)
set -euo pipefail

pkgs=(cmake g++ make libeigen3-dev libsundials-dev catch2 libtomlplusplus-dev libcli11-dev
      clang-format python3)
for arg in "$@"; do
  case "$arg" in
    --plots) pkgs+=(python3-matplotlib) ;;
    --embedded) pkgs+=(gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib binutils-arm-none-eabi) ;;
    --bench) pkgs+=(libbenchmark-dev hyperfine) ;;
    -h|--help) sed -n '2,6p' "$0"; exit 0 ;;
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
$sudo apt-get update -qq
if ! $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"; then
  echo "install-deps.sh: apt-get could not install: ${missing[*]}" >&2
  exit 1
fi
