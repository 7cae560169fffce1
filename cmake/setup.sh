#!/usr/bin/env bash
# musclesim set-up: installs the Debian packages the build needs (only those missing), builds
# Simbody 3.7 in Release mode from Debian's own source package (once per machine), then configures
# and builds musclesim in Release mode under ./build.
#
# Idempotent: a second run installs nothing, reuses the cached Simbody and rebuilds only what changed.
#
#   bash cmake/setup.sh                           # install what is missing, configure, build
#   MUSCLESIM_BUILD_DIR=out bash cmake/setup.sh   # build somewhere else
#   MUSCLESIM_SIMBODY=debian bash cmake/setup.sh  # against Debian's binary libsimbody-dev instead
#
# Why build Simbody: Debian's binary package keeps Simbody's internal checks on, which makes each
# derivative evaluation about 2x slower (benchmarks/RESULTS*.md). The Release build is made from
# Debian's own simbody source package (apt-get source, same version and patches) with
# musclesim's patches on top (cmake/simbody-patches: each removes allocation or copying from the
# per-evaluation path, with the same results), as static libraries (linking them statically halves
# the app's start-up time), into
# ${MUSCLESIM_CACHE_DIR:-/var/cache/musclesim}. The first time it takes about 8-10 minutes on 2
# cores and ~60 MB of disk; later runs reuse it. Beside it goes a static tinyxml2, built from
# Debian's tinyxml2 source package in seconds, so the app can be one static executable with the
# static LAPACK/BLAS of liblapack-dev/libblas-dev (start-up 7 ms instead of 13: cmake/StaticApp.cmake).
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
    libgmock-dev     # GoogleMock: the tests' matchers (HasSubstr, ElementsAre)
    libbenchmark-dev # Google Benchmark: the benchmarks
    libcli11-dev     # CLI11: command-line parsing of the musclesim app (header-only)
    libtinyxml2-dev  # tinyxml2: reading OpenSim .osim model files (keeps line numbers)
    gnuplot-nox      # gnuplot: the study's figures (PNG through its cairo terminal)
    locales          # locale sources: the test that numbers are locale-independent builds one
    pybind11-dev     # pybind11: the Python module (python/)
    python3-dev      # Python's headers, for the module
    python3-numpy    # NumPy: the module's arrays
    python3-pytest   # pytest: the module's tests
    python3-matplotlib # matplotlib: the Python examples' figures (python/examples/)
    python3-pandas   # pandas: Result.to_pandas, and its test
    python3-hypothesis # hypothesis: the module's fuzz tests (python/tests/test_fuzz.py)
)

# Non-interactive sudo (-n): a set-up in CI or a script fails with a message rather than waiting
# for a password nobody types.
sudo_cmd=()
if [[ "$(id -u)" -ne 0 ]] && command -v sudo >/dev/null 2>&1; then
    sudo_cmd=(sudo -n)
fi

# apt-get update, at most once per run of this script, before the first install.
apt_updated=0
apt_update_once() {
    if ((apt_updated == 0)); then
        DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get update -qq || return 1
        apt_updated=1
    fi
}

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
        :
    elif ((${#sudo_cmd[@]} > 0)); then
        echo "musclesim set-up: not root, using sudo for apt-get"
    else
        echo "musclesim set-up: error: packages are missing (${missing_packages[*]}) and this" \
            "user is neither root nor has sudo; install them with apt-get and run again" >&2
        exit 1
    fi
    export DEBIAN_FRONTEND=noninteractive
    apt_update_once
    "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing_packages[@]}"
else
    echo "musclesim set-up: all required Debian packages are installed"
fi

# Installs the named Debian packages that are missing (the Release build's extra needs).
install_if_missing() {
    local package
    for package in "$@"; do
        if [[ "$(dpkg-query -W -f='${Status}' "${package}" 2>/dev/null || true)" != "install ok installed" ]]; then
            apt_update_once || return 1
            DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq \
                --no-install-recommends "${package}" || return 1
        fi
    done
}

# The keyring (Signed-By) the machine's own entries give for repository URI $1: from a deb822
# .sources stanza listing it, or from a one-line entry's [signed-by=...] option; empty if none.
keyring_for_uri() {
    local uri="$1"
    awk -v uri="${uri}" 'BEGIN { RS = ""; FS = "\n" }
        { listed = 0; key = ""
          for (i = 1; i <= NF; i++) {
              if ($i ~ /^URIs:/) { n = split(substr($i, 6), u, " "); for (k = 1; k <= n; k++) if (u[k] == uri) listed = 1 }
              if ($i ~ /^Signed-By:/) { key = substr($i, 11); gsub(/^ +| +$/, "", key) } }
          if (listed && key != "") { print key; exit } }' /etc/apt/sources.list.d/*.sources 2>/dev/null
    grep -hs "^deb .*${uri}" /etc/apt/sources.list /etc/apt/sources.list.d/*.list 2>/dev/null |
        sed -n 's/.*signed-by=\([^] ]*\).*/\1/p' | head -n 1
}

# The deb-src entry for package $1, derived from the binary entries that provide it on this
# machine (apt-cache policy's "500 URI SUITE/COMPONENT ARCH Packages" lines): the same URIs,
# suites, components and keyring. Nothing about any repository is written into this script.
derived_deb_src_entries() {
    local package="$1" uri where suite component keyring
    apt-cache policy "${package}" | awk '$NF == "Packages" && $2 ~ /:\/\// { print $2, $3 }' |
        sort -u | while read -r uri where; do
        suite="${where%/*}"
        component="${where##*/}"
        keyring="$(keyring_for_uri "${uri}" | head -n 1)"
        printf 'Types: deb-src\nURIs: %s\nSuites: %s\nComponents: %s\n' "${uri}" "${suite}" \
            "${component}"
        [[ -n "${keyring}" ]] && printf 'Signed-By: %s\n' "${keyring}"
        printf '\n'
    done
}

# Makes sure apt can fetch the source of package $1 (apt-get source needs a deb-src entry): when
# the machine has none, one is derived from its own binary entries for that package.
ensure_deb_src() {
    local package="$1" entries
    if grep -rqs "^Types:.*deb-src" /etc/apt/sources.list.d/ ||
        grep -qs "^deb-src" /etc/apt/sources.list; then
        return 0
    fi
    apt_update_once || return 1
    entries="$(derived_deb_src_entries "${package}")"
    if [[ -z "${entries}" ]]; then
        echo "musclesim set-up: no configured package repository provides ${package}; cannot" \
            "add a source entry for it" >&2
        return 1
    fi
    echo "musclesim set-up: source packages are not enabled; adding a deb-src entry derived" \
        "from this machine's binary entries for ${package}" \
        "(/etc/apt/sources.list.d/musclesim-deb-src.sources):"
    printf '%s\n' "${entries}" | sed 's/^/    /'
    printf '%s\n' "${entries}" |
        "${sudo_cmd[@]}" tee /etc/apt/sources.list.d/musclesim-deb-src.sources >/dev/null
    DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get update -qq || return 1
}

# Fetches Debian's source package $1 at version $2 into the directory $3 and prints the unpacked
# source directory; on failure prints the end of apt's log and returns non-zero.
fetch_debian_source() {
    local package="$1" version="$2" work_dir="$3"
    if ! (cd "${work_dir}" && apt-get source -qq "${package}=${version}" > "${work_dir}/source.log" 2>&1); then
        tail -n 20 "${work_dir}/source.log" >&2
        return 1
    fi
    find "${work_dir}" -maxdepth 1 -type d -name "${package}-*" | head -n 1
}

# Runs the build "$3..." into the cache directory $1 unless a complete one is there (the
# .musclesim-complete marker, written only after a build succeeded); $2 says what is built.
# Returns non-zero if the build failed.
build_once() {
    local prefix="$1" description="$2"
    shift 2
    if [[ -f "${prefix}/.musclesim-complete" ]]; then
        return 0
    fi
    echo "musclesim set-up: building ${description} into ${prefix} (once per machine)"
    "$@" && "${sudo_cmd[@]}" touch "${prefix}/.musclesim-complete"
}

# Builds Debian's simbody source package (version $1) in Release mode, static, into $2. Prints
# progress every 10%; on failure prints the end of the build log and returns non-zero.
build_release_simbody() {
    local version="$1" prefix="$2" work_dir source_dir
    install_if_missing dpkg-dev liblapack-dev libblas-dev && ensure_deb_src libsimbody-dev || return 1
    work_dir="$(mktemp -d)"
    source_dir="$(fetch_debian_source simbody "${version}" "${work_dir}")" ||
        { rm -rf "${work_dir}"; return 1; }
    local patch_file
    for patch_file in "${simbody_patch_dir}"/*.patch; do
        if ! patch -d "${source_dir}" -p1 --forward --batch --quiet < "${patch_file}" \
                > "${work_dir}/patch.log" 2>&1; then
            echo "musclesim set-up: ${patch_file} does not apply to simbody ${version}:" >&2
            tail -n 20 "${work_dir}/patch.log" >&2
            rm -rf "${work_dir}"
            return 1
        fi
    done
    if ! { cmake -S "${source_dir}" -B "${work_dir}/build" -DCMAKE_BUILD_TYPE=Release \
            -DBUILD_TESTING=OFF -DBUILD_EXAMPLES=OFF -DBUILD_VISUALIZER=OFF \
            -DBUILD_DYNAMIC_LIBRARIES=OFF -DBUILD_STATIC_LIBRARIES=ON \
            -DCMAKE_POSITION_INDEPENDENT_CODE=ON \
            -DSIMBODY_VISUALIZER_INSTALL_DIR="${prefix}/libexec" \
            -DCMAKE_INSTALL_PREFIX="${prefix}" > "${work_dir}/build.log" 2>&1 &&
        cmake --build "${work_dir}/build" --parallel "${jobs}" 2>&1 | tee -a "${work_dir}/build.log" |
            awk 'match($0, /^\[ *[0-9]+%\]/) { p = substr($0, 2, RLENGTH - 3) + 0
                     if (p >= next_p) { printf "musclesim set-up: Simbody build %d%%\n", p; fflush(); next_p = p + 10 } }' &&
        "${sudo_cmd[@]}" cmake --install "${work_dir}/build" >> "${work_dir}/build.log" 2>&1; }; then
        tail -n 30 "${work_dir}/build.log" >&2
        # Nothing half-done stays behind: the build tree and a partial install go.
        rm -rf "${work_dir}"
        "${sudo_cmd[@]}" rm -rf "${prefix}"
        return 1
    fi
    rm -rf "${work_dir}"
}

# Builds Debian's tinyxml2 source package (version $1) as a static library into $2, and installs
# the static Fortran run-time LAPACK needs, so the app can be one static executable
# (cmake/StaticApp.cmake says why). A few seconds.
build_static_tinyxml2() {
    local version="$1" prefix="$2" work_dir source_dir gcc_major
    gcc_major="$(gcc -dumpversion | cut -d. -f1)"
    install_if_missing dpkg-dev "libgfortran-${gcc_major}-dev" && ensure_deb_src libtinyxml2-dev || return 1
    work_dir="$(mktemp -d)"
    source_dir="$(fetch_debian_source tinyxml2 "${version}" "${work_dir}")" ||
        { rm -rf "${work_dir}"; return 1; }
    if ! { cmake -S "${source_dir}" -B "${work_dir}/build" -DCMAKE_BUILD_TYPE=Release \
            -DBUILD_SHARED_LIBS=OFF -DCMAKE_POSITION_INDEPENDENT_CODE=ON \
            -Dtinyxml2_BUILD_TESTING=OFF -DCMAKE_INSTALL_PREFIX="${prefix}" &&
        cmake --build "${work_dir}/build" --parallel "${jobs}" &&
        "${sudo_cmd[@]}" cmake --install "${work_dir}/build"; } > "${work_dir}/build.log" 2>&1; then
        tail -n 30 "${work_dir}/build.log" >&2
        rm -rf "${work_dir}"
        "${sudo_cmd[@]}" rm -rf "${prefix}"
        return 1
    fi
    rm -rf "${work_dir}"
}

# Name the Simbody and tinyxml2 to use explicitly, so switching between them reconfigures cleanly.
debian_simbody_dir="$(dirname "$(dpkg -L libsimbody-dev | grep '/SimbodyConfig.cmake$' | head -n 1)")"
debian_tinyxml2_dir="$(dirname "$(dpkg -L libtinyxml2-dev | grep '/tinyxml2-config.cmake$' | head -n 1)")"
cmake_args=(-DCMAKE_BUILD_TYPE=Release -DSimbody_DIR="${debian_simbody_dir}"
    -Dtinyxml2_DIR="${debian_tinyxml2_dir}")
simbody_choice="${MUSCLESIM_SIMBODY:-release}"
if [[ "${simbody_choice}" != "release" && "${simbody_choice}" != "debian" ]]; then
    echo "musclesim set-up: error: MUSCLESIM_SIMBODY=${simbody_choice}: allowed: release (default)" \
        "or debian" >&2
    exit 1
fi
if [[ "${simbody_choice}" == "release" ]]; then
    cache_dir="${MUSCLESIM_CACHE_DIR:-/var/cache/musclesim}"
    simbody_version="$(dpkg-query -W -f='${Version}' libsimbody-dev)"
    # The patches' digest names the build: changed patches make a new one, never a stale reuse.
    simbody_patch_dir="${repo_dir}/cmake/simbody-patches"
    simbody_patches_id="$(cat "${simbody_patch_dir}"/*.patch | sha256sum | cut -c1-12)"
    simbody_prefix="${cache_dir}/simbody-${simbody_version}-release-static-${simbody_patches_id}"
    # A cache that cannot be written is found now, not after a 9-minute build.
    if ! "${sudo_cmd[@]}" mkdir -p "${cache_dir}" 2>/dev/null ||
        ! "${sudo_cmd[@]}" test -w "${cache_dir}"; then
        echo "musclesim set-up: error: the cache folder ${cache_dir} cannot be written (as" \
            "$(id -un)${sudo_cmd[*]:+, with ${sudo_cmd[*]}}); set MUSCLESIM_CACHE_DIR to a" \
            "writable folder, or MUSCLESIM_SIMBODY=debian to skip the Release build" >&2
        exit 1
    fi
    if ! build_once "${simbody_prefix}" "Simbody ${simbody_version} from Debian's source package in \
Release mode with musclesim's patches (~8-10 min on 2 cores)" build_release_simbody "${simbody_version}" "${simbody_prefix}"; then
        echo "musclesim set-up: warning: the Release build of Simbody failed (above); falling" \
            "back to Debian's libsimbody-dev, which is about 2x slower per evaluation" >&2
        simbody_choice=debian
    fi
fi
if [[ "${simbody_choice}" == "release" ]]; then
    echo "musclesim set-up: using the Release build of Simbody in ${simbody_prefix}"
    prefix_path="${simbody_prefix}"
    tinyxml2_dir="${debian_tinyxml2_dir}"
    tinyxml2_version="$(dpkg-query -W -f='${Version}' libtinyxml2-dev)"
    tinyxml2_prefix="${cache_dir}/tinyxml2-${tinyxml2_version}-static"
    if build_once "${tinyxml2_prefix}" "tinyxml2 ${tinyxml2_version} from Debian's source package \
as a static library (seconds)" build_static_tinyxml2 "${tinyxml2_version}" "${tinyxml2_prefix}"; then
        prefix_path="${tinyxml2_prefix};${prefix_path}"
        tinyxml2_dir="$(dirname "$(find "${tinyxml2_prefix}" -name tinyxml2-config.cmake | head -n 1)")"
    else
        echo "musclesim set-up: warning: the static tinyxml2 build failed (above); the app" \
            "will be linked dynamically, which costs it ~4-6 ms of start-up" >&2
    fi
    cmake_args=(-DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="${prefix_path}"
        -DSimbody_DIR="$(dirname "$(find "${simbody_prefix}" -name SimbodyConfig.cmake | head -n 1)")"
        -Dtinyxml2_DIR="${tinyxml2_dir}")
fi

# The Python module is built for Debian's python3, the interpreter whose NumPy and pytest the
# packages above install (another python3 may come first on PATH, e.g. pyenv's).
debian_python="$(dpkg -L python3-minimal | grep '/bin/python3$' | head -n 1)"
cmake_args+=(-DPython_EXECUTABLE="${debian_python}")

echo "musclesim set-up: configuring (Release) in ${build_dir}"
cmake -S "${repo_dir}" -B "${build_dir}" "${cmake_args[@]}" >/dev/null
echo "musclesim set-up: building with ${jobs} jobs"
cmake --build "${build_dir}" --parallel "${jobs}"
echo "musclesim set-up: done; the app is ${build_dir}/bin/musclesim"
