#!/usr/bin/env bash
# Builds the .osim reader's fuzzer with clang (libFuzzer + AddressSanitizer + UBSan) in
# build-fuzz/ and fuzzes for FUZZ_SECONDS (default 60), starting from the seed corpus. New
# interesting inputs go to build-fuzz/corpus; a crash leaves its input in build-fuzz/.
#
#   bash cmake/fuzz.sh            # ~1 minute
#   FUZZ_SECONDS=600 bash cmake/fuzz.sh
set -euo pipefail
repo_dir="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

# clang and its runtime (libFuzzer, sanitizers) from Debian, if missing: the distribution's
# default clang (unversioned packages), whatever version that is.
missing=()
for package in clang libclang-rt-dev; do
    if [[ "$(dpkg-query -W -f='${Status}' "${package}" 2>/dev/null || true)" != "install ok installed" ]]; then
        missing+=("${package}")
    fi
done
if ((${#missing[@]} > 0)); then
    echo "musclesim fuzz: installing ${missing[*]}"
    sudo_cmd=()
    [[ "$(id -u)" -ne 0 ]] && sudo_cmd=(sudo -n)
    DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get update -qq
    DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
build_dir="${repo_dir}/build-fuzz"
seconds="${FUZZ_SECONDS:-60}"
flags="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
cmake -S "${repo_dir}" -B "${build_dir}" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_CXX_FLAGS="${flags}" \
    -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
    -DMUSCLESIM_BUILD_FUZZERS=ON -DMUSCLESIM_BUILD_TESTS=OFF -DMUSCLESIM_BUILD_BENCHMARKS=OFF \
    -DMUSCLESIM_BUILD_APPS=OFF >/dev/null
cmake --build "${build_dir}" --target musclesim_osim_fuzzer --parallel "$(nproc)"
mkdir -p "${build_dir}/corpus"
cd "${build_dir}"
"${build_dir}/bin/musclesim_osim_fuzzer" -max_total_time="${seconds}" -timeout=10 -rss_limit_mb=2048 \
    -print_final_stats=1 corpus "${repo_dir}/models" "${repo_dir}/data/osim" "${repo_dir}/fuzz/corpus"
