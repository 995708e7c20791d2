#!/usr/bin/env bash
# Set up a fresh machine for Lucent: Mesa's EGL (for headless GPU rendering on the CPU) where
# missing, and a Python 3.11 virtual environment in .venv with the pinned packages.
set -euo pipefail
cd "$(dirname "$0")/.."

# What the bpy wheel and Blender's EGL context need from the system.
PACKAGES="libegl1 libegl-mesa0 libgl1-mesa-dri libxkbcommon0 libsm6 libxi6 libxxf86vm1 libxfixes3 libxrender1 libx11-6"
MISSING=""
for pkg in $PACKAGES; do
  dpkg -s "$pkg" >/dev/null 2>&1 || MISSING="$MISSING $pkg"
done
if [ -n "$MISSING" ]; then
  echo "setup: installing$MISSING"
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  $SUDO apt-get update -qq
  # shellcheck disable=SC2086
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq $MISSING >/dev/null
fi

PYTHON="${PYTHON:-python3.11}"
if ! command -v "$PYTHON" >/dev/null; then
  echo "setup: bpy 5.0.1 needs Python 3.11 ($PYTHON not found; set PYTHON=...)" >&2
  exit 1
fi
[ -x .venv/bin/python ] || "$PYTHON" -m venv .venv
.venv/bin/python -m pip install -q --disable-pip-version-check -r requirements.txt
echo "setup: ready (.venv)"
