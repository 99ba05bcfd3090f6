#!/usr/bin/env bash
# Installs, as root on Debian 12, every Debian package that slosh needs to
# build, test, benchmark and plot. Idempotent: packages already present are
# left alone. Only Debian's archive is used.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libsundials-dev       # CVODE/ARKODE (Debian 12: SUNDIALS 6.4)
  libgsl-dev            # interpolation, root finding, rk8pd reference integrator
  libeigen3-dev         # small dense systems
  libyaml-cpp-dev       # scenes
  libhdf5-dev hdf5-tools   # results (h5ls, h5dump to inspect them); WEC-Sim BEMIO files
  libnetcdf-dev netcdf-bin # Capytaine's NetCDF-3/4 hydrodynamic files (ncdump to inspect them)
  catch2                # tests (v2)
  libopenmpi-dev openmpi-bin   # the MPI task farm (mpirun -n N slosh sweep ...); optional at build time
  python3 python3-matplotlib python3-numpy   # plots of sweep results
  python3-yaml          # the long-run scripts of benchmarks/ edit scenes with it
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -gt 0 ]; then
  if [ "$(id -u)" -ne 0 ]; then
    echo "install-deps.sh: missing packages (${missing[*]}); run as root" >&2
    exit 1
  fi
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -q
  apt-get install -y -q --no-install-recommends "${missing[@]}"
fi
