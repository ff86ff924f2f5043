#!/usr/bin/env bash
# Install the Debian 12 packages the project needs (as root). Skips apt entirely when all are
# already installed, so a second run costs nothing.
#   bash scripts/install-deps.sh --benchmarks   also installs the optional benchmark dependencies:
#     lammps (/usr/bin/lmp), the peer of benchmarks/peers/cubes.py (doc/peers.md), and Debian's
#     yade 2023.02a (/usr/bin/yade), which runs benchmarks/peers/levelset.py and potential.py;
#     nothing else needs them, and benchmarks/run.py skips the LAMMPS peer when it is missing.
set -euo pipefail
pkgs=(
  # compilers and build tools
  cmake g++ make pkg-config
  # YADE 2025.2.0's build dependencies for the options we use (OpenMP, logger, CGAL, GUI, MPI)
  libboost-all-dev libeigen3-dev python3-dev libbz2-dev zlib1g-dev libcgal-dev libgmp-dev libmpfr-dev
  python3-numpy python3-mpmath python3-future python3-matplotlib python3-ipython python3-pygraphviz
  python3-xlib python3-sphinx python3-tk python3-pil
  # YADE's Qt GUI (the 3-D view and the controller)
  qtbase5-dev libqt5opengl5-dev libqglviewer-dev-qt5 pyqt5-dev-tools python3-pyqt5 python3-pyqt5.qtsvg
  python3-pyqt5.qtopengl freeglut3-dev libglu1-mesa-dev libglib2.0-dev libxmu-dev libxi-dev
  # YADE's MPI (yade.mpy)
  libopenmpi-dev openmpi-bin python3-mpi4py
  # the project's own tests and benchmarks, and the formatters of scripts/check-format.sh
  libgtest-dev googletest libbenchmark-dev clang-format yapf3
  # ParaView export and pictures (spheropoly.VTKRecorder, scripts/render.py): VTK, and an X server
  # for off-screen rendering on machines without a display
  python3-vtk9 xvfb xauth
)
if [ "${1:-}" = "--benchmarks" ]; then
  pkgs+=(lammps yade)
elif [ -n "${1:-}" ]; then
  echo "install-deps: unknown option $1 (known: --benchmarks)" >&2; exit 2
fi
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#pkgs[@]} packages present"; exit 0
fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update -q
apt-get install -y -q --no-install-recommends "${missing[@]}"
