#!/usr/bin/env bash
# musclesim set-up: installs the Debian packages the build needs (only those missing), then
# configures and builds musclesim in Release mode under ./build.
#
# Idempotent: a second run installs nothing and rebuilds only what changed.
#
#   bash cmake/setup.sh              # install what is missing, configure, build
#   MUSCLESIM_BUILD_DIR=out bash cmake/setup.sh   # build somewhere else
#
# On a fresh Debian bookworm machine as root it needs nothing else; as a normal user it uses sudo
# for the package step, and says so first.
set -euo pipefail

repo_dir="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${MUSCLESIM_BUILD_DIR:-${repo_dir}/build}"
jobs="$(nproc 2>/dev/null || echo 2)"

# Each package and why musclesim needs it.
required_packages=(
    cmake            # the build system
    g++              # the C++17 compiler
    make             # CMake's default generator
    libsimbody-dev   # Simbody 3.7: the multibody dynamics the muscle force element plugs into
    libeigen3-dev    # Eigen: dense linear algebra for the plain-code equations
    libgtest-dev     # GoogleTest: the test suites
    libbenchmark-dev # Google Benchmark: the benchmarks
    libcli11-dev     # CLI11: command-line parsing of the musclesim app (header-only)
    libtinyxml2-dev  # tinyxml2: reading OpenSim .osim model files (keeps line numbers)
    gnuplot-nox      # gnuplot: the study's figures (PNG through its cairo terminal)
)

missing_packages=()
for package in "${required_packages[@]}"; do
    status="$(dpkg-query -W -f='${Status}' "${package}" 2>/dev/null || true)"
    if [[ "${status}" != "install ok installed" ]]; then
        missing_packages+=("${package}")
    fi
done

if ((${#missing_packages[@]} > 0)); then
    echo "musclesim set-up: installing missing Debian packages: ${missing_packages[*]}"
    if [[ "$(id -u)" -eq 0 ]]; then
        sudo_cmd=()
    elif command -v sudo >/dev/null 2>&1; then
        echo "musclesim set-up: not root, using sudo for apt-get"
        sudo_cmd=(sudo)
    else
        echo "musclesim set-up: error: packages are missing (${missing_packages[*]}) and this" \
            "user is neither root nor has sudo; install them with apt-get and run again" >&2
        exit 1
    fi
    export DEBIAN_FRONTEND=noninteractive
    "${sudo_cmd[@]}" apt-get update -qq
    "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing_packages[@]}"
else
    echo "musclesim set-up: all required Debian packages are installed"
fi

echo "musclesim set-up: configuring (Release) in ${build_dir}"
cmake -S "${repo_dir}" -B "${build_dir}" -DCMAKE_BUILD_TYPE=Release >/dev/null
echo "musclesim set-up: building with ${jobs} jobs"
cmake --build "${build_dir}" --parallel "${jobs}"
echo "musclesim set-up: done; the app is ${build_dir}/bin/musclesim"
