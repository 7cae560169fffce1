#!/usr/bin/env bash
# What page faults cost a musclesim process on this machine: the time of one fault (anonymous
# memory and a file mapping, each first touched page by page, against the same memory populated
# in one call), and how many faults the app's default run of study simulation 1 takes.
#
#   bash benchmarks/page_faults.sh [BUILD_DIR] > benchmarks/page_faults.txt
#
# A small C program (compiled here with cc) does both: the fault count is the child's
# ru_minflt + ru_majflt from wait4, so no profiler is needed. Medians of 5.
set -euo pipefail
repo_dir="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "${repo_dir}/benchmarks/machine_stamp.sh"
build_dir="${1:-${repo_dir}/build}"
app="${build_dir}/bin/musclesim"
work="$(mktemp -d)"
trap 'rm -rf "${work}"' EXIT
cat > "${work}/faults.c" <<'EOF'
#define _GNU_SOURCE
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

static double now_us(void) {
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec * 1e6 + t.tv_nsec / 1e3;
}
static int by_value(const void* a, const void* b) {
    const double x = *(const double*)a, y = *(const double*)b;
    return (x > y) - (x < y);
}
static double median5(double* v) {
    qsort(v, 5, sizeof *v, by_value);
    return v[2];
}

int main(int argc, char** argv) {
    const size_t pages = 4096, page = (size_t)sysconf(_SC_PAGESIZE);
    double anon[5], populated[5], file[5];
    for (int r = 0; r < 5; ++r) {
        char* p = mmap(0, pages * page, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
        double t0 = now_us();
        for (size_t i = 0; i < pages; ++i) p[i * page] = 1;
        anon[r] = (now_us() - t0) / pages;
        munmap(p, pages * page);
        t0 = now_us();
        p = mmap(0, pages * page, PROT_READ | PROT_WRITE,
                 MAP_PRIVATE | MAP_ANONYMOUS | MAP_POPULATE, -1, 0);
        populated[r] = (now_us() - t0) / pages;
        munmap(p, pages * page);
        /* The app's own file, in the page cache: one read per 64 KiB (the kernel maps a
           fault's neighbours too). */
        int fd = open(argv[1], O_RDONLY);
        struct stat st;
        fstat(fd, &st);
        const volatile char* f = mmap(0, st.st_size, PROT_READ, MAP_PRIVATE, fd, 0);
        size_t touched = 0;
        char sum = 0;
        t0 = now_us();
        for (size_t off = 0; off < (size_t)st.st_size; off += 16 * page, ++touched) sum += f[off];
        file[r] = (now_us() - t0) / touched;
        munmap((void*)f, st.st_size);
        close(fd);
        (void)sum;
    }
    printf("| one fault on anonymous memory (first write) | %.1f us |\n", median5(anon));
    printf("| the same memory populated by mmap(MAP_POPULATE), per page | %.1f us |\n",
           median5(populated));
    printf("| one fault on the app's file mapping (first read) | %.1f us |\n", median5(file));
    fflush(stdout); /* or each child's freopen writes the lines above again */
    double faults[5];
    for (int r = 0; r < 5; ++r) {
        pid_t child = fork();
        if (child == 0) {
            freopen("/dev/null", "w", stdout);
            freopen("/dev/null", "w", stderr);
            execv(argv[1], argv + 1);
            _exit(127);
        }
        int status;
        struct rusage usage;
        wait4(child, &status, 0, &usage);
        if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
            fprintf(stderr, "the app's run failed\n");
            return 1;
        }
        faults[r] = (double)(usage.ru_minflt + usage.ru_majflt);
    }
    printf("| page faults of `musclesim run study_arm.osim` (the default run) | %.0f |\n",
           median5(faults));
    return 0;
}
EOF
cc -O2 -o "${work}/faults" "${work}/faults.c"
echo "Page faults, $(machine_stamp "${repo_dir}")"
echo "(\`bash benchmarks/page_faults.sh\`: medians of 5; the fault count from wait4's rusage)"
echo
echo "| what | median |"
echo "|---|---|"
"${work}/faults" "${app}" run "${repo_dir}/models/study_arm.osim"
