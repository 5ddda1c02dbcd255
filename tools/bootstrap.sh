#!/usr/bin/env bash
# Installs what mixsph needs on Debian 12 (run as root). Idempotent: installs only
# what is missing, so it is cheap to run before every build. With --tests it also
# installs a SLURM (munge, slurmctld, slurmd, slurm-client) for the queue's SLURM test, and strace
# for the restart tests; the SLURM daemons are not started here: the test starts and stops its own.
# ParaView is not installed (about 440 MB): system.paraview skips without it, and
# `apt-get install paraview python3-paraview` installs it (docs/outputs.md, "In ParaView").
set -euo pipefail
packages=(build-essential cmake git pkg-config
          libeigen3-dev libhdf5-dev hdf5-tools libspdlog-dev libyaml-cpp-dev
          libcli11-dev nlohmann-json3-dev libssl-dev zlib1g-dev
          libgtest-dev libgmock-dev libbenchmark-dev
          python3 python3-numpy python3-h5py python3-matplotlib python3-yaml)
if [ "${1:-}" = "--tests" ]; then
    packages+=(munge slurmctld slurmd slurm-client strace)
    # keep the packages from starting daemons (no systemd here); only if none exists
    if [ ! -e /usr/sbin/policy-rc.d ] && [ "$(id -u)" -eq 0 ]; then
        printf '#!/bin/sh\nexit 101\n' > /usr/sbin/policy-rc.d
        chmod +x /usr/sbin/policy-rc.d
    fi
fi
missing=()
for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
    echo "bootstrap: installing ${missing[*]}"
    SUDO=""
    [ "$(id -u)" -eq 0 ] || SUDO="sudo"
    $SUDO apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
    echo "bootstrap: all dependencies present"
fi
