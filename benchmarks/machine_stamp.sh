#!/usr/bin/env bash
# Prints the line every benchmark output starts with: the date, the commit measured (with "+ local
# changes" when the code differs from it: outputs being written and the docs do not count), the
# CPU model and the number of cores, so a figure read later says where and on what it was made.
#
#   source benchmarks/machine_stamp.sh; machine_stamp REPO_DIR
machine_stamp() { # repo_dir
    local repo_dir="$1" commit cpu
    commit="$(git -C "${repo_dir}" rev-parse --short HEAD 2>/dev/null || echo "unknown commit")"
    if ! git -C "${repo_dir}" diff --quiet HEAD -- . ':!benchmarks/*.md' ':!benchmarks/*.txt' \
        ':!benchmarks/*.csv' ':!docs' ':!*.md' 2>/dev/null; then
        commit+=" + local changes"
    fi
    cpu="$(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo 2>/dev/null | head -n 1)"
    echo "$(date -u +%Y-%m-%d), commit ${commit}, ${cpu:-$(uname -m)}, $(nproc) cores"
}
