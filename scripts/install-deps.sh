#!/usr/bin/env bash
# Installs the Debian packages instruct2act needs, and only those that are missing.
# Usage: scripts/install-deps.sh [--check]   (--check lists what is missing and exits 1 if any)
# Then scripts/install-browser-deps.sh installs what the browser tests need.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libmujoco-dev libosmesa6-dev
  libopencv-dev libpng-dev
  nlohmann-json3-dev libcli11-dev
  libcpp-httplib-dev libssl-dev
  libspdlog-dev libfmt-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  clang libclang-rt-14-dev
  libpocketsphinx-dev pocketsphinx-en-us espeak-ng libsoxr-dev
  libicu-dev zlib1g-dev
  libtorch-dev python3-torch python3-pil
  libgif-dev
  pybind11-dev python3-dev python3-numpy python3-pytest
  python3-venv python3-pip python3-setuptools python3-wheel
  slurm-wlm munge
  wordnet-base wordnet-dev
  libgoogle-perftools-dev
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

# the browser tests' chromium and playwright-core, after the packages above
browser_deps() { "$(dirname "$0")/install-browser-deps.sh" "$@"; }

if [ ${#missing[@]} -eq 0 ]; then
  browser_deps "$@"
  exit $?
fi
if [ "${1:-}" = "--check" ]; then
  echo "missing packages: ${missing[*]}"
  exit 1
fi

echo "installing missing packages: ${missing[*]}"
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1; then
    sudo apt-get update
    sudo DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends "${missing[@]}"
    browser_deps
    exit $?
  fi
  echo "error: not root and no sudo; run as root:" >&2
  echo "  apt-get update && apt-get install -y ${missing[*]}" >&2
  exit 2
fi
apt-get update
DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends "${missing[@]}"
browser_deps
