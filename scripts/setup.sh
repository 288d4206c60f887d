#!/usr/bin/env bash
# Installs everything tribodyn needs on a Debian machine, as root or as a user with sudo:
#   1. Debian packages: Python (with venv and headers), the build tools and the C++ libraries (Eigen,
#      SUNDIALS, toml++, GoogleTest, netCDF, FFTW3) — only when one is missing, so a second run is quick;
#   2. a virtual environment in the checkout (.venv, or $TRIBODYN_VENV) — Debian's Python refuses pip
#      into the system (PEP 668), and a venv touches nothing outside this folder;
#   3. the package built from this checkout into it: .venv/bin/tribodyn and .venv/bin/tribodyn-run.
# pip is the venv's own, with whatever index settings this machine's pip has (pip.conf, PIP_* variables).
set -euo pipefail
cd "$(dirname "$0")/.."
venv="${TRIBODYN_VENV:-.venv}"
say() { echo "setup: $*"; }

packages=(python3 python3-venv python3-dev build-essential cmake ninja-build pkg-config
          libeigen3-dev libsundials-dev libtomlplusplus-dev libgtest-dev libnetcdf-dev libfftw3-dev)
if command -v apt-get >/dev/null; then
  missing=()
  for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}\n' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if [ ${#missing[@]} -gt 0 ]; then
    sudo=""
    if [ "$(id -u)" -ne 0 ]; then
      command -v sudo >/dev/null || { echo "setup: needs root or sudo to install: ${missing[*]}" >&2; exit 1; }
      sudo="sudo"
    fi
    say "installing Debian packages: ${missing[*]}"
    $sudo apt-get update -qq
    $sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
  fi
else
  say "no apt-get: install by hand Python 3.11+ (venv, headers), CMake, Ninja, a C++17 compiler, Eigen, SUNDIALS, toml++, GoogleTest, netCDF, FFTW3"
fi

python="${PYTHON:-python3}"
if [ ! -x "$venv/bin/python" ]; then
  say "creating the virtual environment $venv ($("$python" --version))"
  "$python" -m venv "$venv"
fi
# Build dependencies come from the index into pip's isolated build environment; pybind11 from PyPI
# (>= 2.12, pyproject.toml): Debian's 2.10 corrupts NumPy 2 arrays.
say "building tribodyn into $venv (the C++ extension and tribodyn-run: a few minutes the first time)"
"$venv/bin/python" -m pip install -q ".[test]"
say "done: $venv/bin/tribodyn and $venv/bin/tribodyn-run ('. $venv/bin/activate' puts both on PATH)"
