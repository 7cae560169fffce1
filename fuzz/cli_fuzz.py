#!/usr/bin/env python3
"""The command-line fuzzer: every command and option that `musclesim --help` lists, given hostile
values one at a time on an otherwise valid command line, each run under a time and memory limit.

A case fails when the app
  - ends by a signal (a crash),
  - outlives the time limit (a hang) or the memory limit (it then dies by a signal or std::bad_alloc
    reaches the user as exit 1 with no message of ours: both counted),
  - exits with a code other than 0 (success), 1 (bad input) or 3 (a simulation stopped early),
  - exits 1 or 3 without a message on stderr, or with an internal one (std::bad_alloc),
  - exits 0 with a non-finite number (nan, inf) in any table it wrote,
  - leaves a temporary `.partial-` file behind, or changes the model file it read.

The options come from the app's own --help, so a new option is fuzzed without a change here; a new
command needs its valid base command line below (the fuzzer stops and says so).

    python3 fuzz/cli_fuzz.py --app build/bin/musclesim --repo .            # every case
    python3 fuzz/cli_fuzz.py --app build/bin/musclesim --repo . --cases 200 --seed 1

Exit status 0 when no case failed, 1 otherwise (each failure printed with its command line).
"""

import argparse
import concurrent.futures
import hashlib
import os
import random
import re
import resource
import shutil
import signal
import stat
import subprocess
import sys
import tempfile
import time

TIME_LIMIT_S = 60  # per case: the slowest valid case (study) takes about 2 s
MEMORY_LIMIT_BYTES = 4 << 30  # address space: a run here uses about 0.2 GB
FILE_SIZE_LIMIT_BYTES = 256 << 20  # a larger output fails the write (EFBIG), as a full disk does

# Numbers at and beyond every boundary: zero, signs, the subnormal and overflowing ends of a
# double, non-finite and malformed spellings, integers that overflow 32 and 64 bits.
HOSTILE_NUMBERS = [
    "0", "-0", "-1", "1", "0.5", "1e-9", "1e-20", "1e-300", "5e-324", "1e9", "1e20", "1e300",
    "1e308", "-1e308", "1e400", "-1e400", "nan", "NaN", "-nan", "inf", "-inf", "Infinity",
    "0x10", "1e", "--1", "1.2.3", "", " ", "abc", "1,5", "2147483648", "-2147483649",
    "18446744073709551616", "99999999999999999999999999", "\uff11", "\u0663", "\u221e",
]
# Texts: empty, separators the formats use, control characters, unicode, very long.
HOSTILE_TEXTS = [
    "", " ", "abc", "=", ":", ",", ";", "a,b", "a=b", "a:b:c", "--", "-", "\u00e9", "\u202e",
    "\U0001f4aa", "a\nb", "a\tb", "%s%n", "x" * 5000,
]
# Paths, all inside the case's own folder: nothing, folders, a pipe (standing for every file
# that is not a regular one: a device, a socket), a missing folder, a name too long, the model
# itself, names with characters a table format uses, every suffix.
HOSTILE_PATHS = [
    "", ".", "folder", "folder/", "pipe", "missing/folder/out.csv", "model.osim",
    "x" * 300 + ".csv", "a\nb.csv", "a,b.csv", "\u00e9.csv", "out.txt", "out.sto", "out.csv",
    "out.png", "out.gif", "out.mot", "out.osim", "-", "--help",
]
# What is only read may also be a device or the root folder.
HOSTILE_INPUT_PATHS = HOSTILE_PATHS + ["/dev/null", "/dev/zero", "/"]
INPUT_PATH_OPTIONS = {"--runs", "--model", "MODEL", "DIR", "SETUP"}
OUTPUT_PATH_OPTIONS = {"--out", "--plot", "--motion", "--animate", "--stills", "--out-dir",
                       "--results-dir"}
# Device nodes an output that replaced what is not a regular file would have destroyed.
DEVICES = ["/dev/null", "/dev/zero", "/dev/full"]

# A valid, quick command line for each command; `{shards}` stands for the two shard folders
# sweep-merge reads (made by the case's preparation).
BASE_COMMANDS = {
    "run": ["run", "model.osim", "--t-end", "0.05", "--out", "out.csv",
            "--excitation", "step:0.01,0.02,0.1,0.9", "--set", "biceps.max_isometric_force=200",
            "--reflex", "tsrt:threshold_deg=60,stretch=decreasing,delay_ms=20"],
    "model": ["model", "model.osim", "--set", "biceps.max_isometric_force=200", "--out",
              "out.osim"],
    "sweep": ["sweep", "model.osim", "--grid", "biceps.max_isometric_force=100:200:2",
              "--runs", "runs.csv", "--t-end", "0.05", "--threads", "2", "--out-dir", "sw",
              "--excitation", "constant:0.2", "--columns", "elbow_angle"],
    "sweep-merge": ["sweep-merge", "shard1", "shard2", "--out-dir", "merged"],
    "stretch": ["stretch", "model.osim", "--speeds", "90,180", "--from", "100", "--to", "60",
                "--hold-before", "0.05", "--hold-after", "0.05", "--out-dir", "st",
                "--reflex", "tsrt:threshold_deg=90,stretch=decreasing"],
    "pendulum": ["pendulum", "model.osim", "--release", "60", "--duration", "0.2",
                 "--out-dir", "pe"],
    "study": ["study", "--out-dir", "res", "--model", "model.osim"],
    "demo": ["demo", "--out-dir", "de"],
    "forward": ["forward", "setup.xml", "--results-dir", "fw", "--set",
                "biceps.max_isometric_force=200"],
}
# The forward tool's setup (the case's model, 50 ms, OpenSim's forward-tool accuracy), and the
# elements a "setup:" case sets to a hostile value in it.
FORWARD_SETUP_ELEMENTS = {
    "model_file": "model.osim", "results_directory": "Results", "initial_time": "0",
    "final_time": "0.05", "integrator_error_tolerance": "1e-05",
    "minimum_integrator_step_size": "1e-08", "maximum_integrator_step_size": "1",
    "output_precision": "8", "maximum_number_of_integrator_steps": "20000",
    "solve_for_equilibrium_for_auxiliary_states": "false", "states_file": "",
    "use_specified_dt": "false",
}
SETUP_PREFIX = "setup: "


def forward_setup(element=None, value=None):
    """The setup file's text, with `element` set to `value` if given."""
    elements = dict(FORWARD_SETUP_ELEMENTS)
    if element is not None:
        elements[element] = value
    body = "".join(f"<{k}>{v}</{k}>\n" for k, v in elements.items())
    return ('<?xml version="1.0" encoding="UTF-8" ?>\n<OpenSimDocument Version="40600">\n'
            f'<ForwardTool name="fuzz">\n{body}</ForwardTool>\n</OpenSimDocument>\n')
RUNS_FILE = "biceps.max_isometric_force,excitation,t_end\n150,\"step:0.01,0.02,0.1,0.9\",0.04\n"
NON_FINITE = re.compile(r"(?<![A-Za-z_])(-?nan|[-+]?inf(inity)?)(?![A-Za-z_])", re.IGNORECASE)
TABLE_SUFFIXES = (".csv", ".sto", ".mot", ".txt")


def run_app(app, args, cwd):
    """Runs the app under the limits; returns (exit code or -signal, stdout, stderr, seconds)."""

    def limit():
        resource.setrlimit(resource.RLIMIT_AS, (MEMORY_LIMIT_BYTES, MEMORY_LIMIT_BYTES))
        resource.setrlimit(resource.RLIMIT_FSIZE, (FILE_SIZE_LIMIT_BYTES, FILE_SIZE_LIMIT_BYTES))
        resource.setrlimit(resource.RLIMIT_CORE, (0, 0))
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)  # a too-large write fails, as on a full disk

    start = time.monotonic()
    try:
        done = subprocess.run([app] + args, cwd=cwd, capture_output=True, timeout=TIME_LIMIT_S,
                              preexec_fn=limit)
    except subprocess.TimeoutExpired:
        return None, b"", b"", time.monotonic() - start
    return done.returncode, done.stdout, done.stderr, time.monotonic() - start


def help_options(app, command):
    """The options of `musclesim COMMAND --help`: name -> takes a value; and the positionals."""
    rc, out, _, _ = run_app(app, [command, "--help"], None)
    if rc != 0:
        sys.exit(f"cli_fuzz: `{command} --help` exited {rc}")
    options, positionals, section = {}, [], None
    for line in out.decode().splitlines():
        if line in ("Positionals:", "Options:"):
            section = line
            continue
        m = re.match(r"^  (?:-\w,)?(--[\w-]+)(?: (\S+))?", line)
        if section == "Options:" and m and m.group(1) != "--help":
            options[m.group(1)] = m.group(2) is not None
        p = re.match(r"^  ([A-Z]+) ", line)
        if section == "Positionals:" and p:
            positionals.append(p.group(1))
    return options, positionals


def commands(app):
    rc, out, _, _ = run_app(app, ["--help"], None)
    names, listing = [], False
    for line in out.decode().splitlines():
        if line.startswith("Subcommands:"):
            listing = True
        elif listing and re.match(r"^  [\w-]+ ", line):
            names.append(line.split()[0])
    return names


def properties(app, model_path):
    """The model's --set names and values, from the listing of `musclesim model`."""
    rc, out, _, _ = run_app(app, ["model", model_path], None)
    found = []
    for line in out.decode().splitlines():
        name, _, value = line.partition(" = ")
        value = value.split("  #")[0]
        if value and not value.startswith("("):
            found.append((name, value))
    return found


def mutate_numbers(text, rng, count):
    """`text` with one of its numbers replaced by a hostile one, `count` variants."""
    spans = [m.span() for m in re.finditer(r"-?\d+(\.\d+)?(e-?\d+)?", text)]
    variants = []
    for _ in range(count if spans else 0):
        start, end = rng.choice(spans)
        variants.append(text[:start] + rng.choice(HOSTILE_NUMBERS) + text[end:])
    return variants


def with_option(base, option, value):
    """`base` with `option`'s value replaced by `value` (or the option added)."""
    args = list(base)
    if option in args:
        index = args.index(option)
        if value is None:
            return args
        args[index + 1] = value
        return args
    return args + ([option] if value is None else [option, value])


def with_positional(base, value):
    args = list(base)
    args[1] = value
    return args


def make_cases(app, rng, model_path):
    """Every case: (command, argument list, what is fuzzed)."""
    cases = []
    for command in commands(app):
        if command not in BASE_COMMANDS:
            sys.exit(f"cli_fuzz: the app has a command '{command}' with no base command line "
                     "here: add one to BASE_COMMANDS")
        base = BASE_COMMANDS[command]
        cases.append((command, base, "the base command line"))
        options, positionals = help_options(app, command)
        for option, takes_value in sorted(options.items()):
            if not takes_value:
                cases.append((command, with_option(base, option, None), option))
                continue
            if option in INPUT_PATH_OPTIONS:
                values = HOSTILE_INPUT_PATHS
            elif option in OUTPUT_PATH_OPTIONS:
                values = HOSTILE_PATHS
            else:
                values = HOSTILE_NUMBERS + HOSTILE_TEXTS
            for value in values:
                cases.append((command, with_option(base, option, value), option))
            if option in base:
                given = base[base.index(option) + 1]
                for value in mutate_numbers(given, rng, 12):
                    cases.append((command, with_option(base, option, value), option))
        for positional in positionals:
            for value in HOSTILE_INPUT_PATHS:
                cases.append((command, with_positional(base, value), positional))
        if "--set" in options:
            for name, _ in properties(app, model_path):
                for number in rng.sample(HOSTILE_NUMBERS, 6):
                    cases.append((command, with_option(base, "--set", f"{name}={number}"),
                                  f"--set {name}"))
    return cases


# Models a case may run on, by the name its "what" starts with: the study arm (one Millard
# muscle), and OpenSim's arm26 (six Thelen muscles, two CustomJoints), whose every listed property
# is set to hostile numbers in short runs.
MODELS = {"study_arm": "study_arm.osim", "arm26": "arm26_nowrap_steps.osim"}
ARM26_PREFIX = "arm26: "


def model_of(what):
    return MODELS["arm26" if what.startswith(ARM26_PREFIX) else "study_arm"]


def arm26_cases(app, rng, repo):
    """`run` of arm26 with each listed property set to three hostile numbers."""
    base = ["run", "model.osim", "--t-end", "0.02", "--out", "out.csv"]
    cases = []
    for name, _ in properties(app, os.path.join(repo, "models", MODELS["arm26"])):
        for number in rng.sample(HOSTILE_NUMBERS, 3):
            cases.append(("run", with_option(base, "--set", f"{name}={number}"),
                          f"{ARM26_PREFIX}--set {name}"))
    return cases


def setup_cases():
    """`forward` with each element of its setup file set to hostile numbers and paths."""
    base = BASE_COMMANDS["forward"]
    return [("forward", base, f"{SETUP_PREFIX}{element}={value}")
            for element in FORWARD_SETUP_ELEMENTS
            for value in HOSTILE_NUMBERS + HOSTILE_INPUT_PATHS[:8]
            if "\n" not in value]


def prepare(app, case_dir, repo, command, model_file="study_arm.osim", what=""):
    shutil.copy(os.path.join(repo, "models", model_file), os.path.join(case_dir, "model.osim"))
    with open(os.path.join(case_dir, "runs.csv"), "w") as f:
        f.write(RUNS_FILE)
    setting = what[len(SETUP_PREFIX):].split("=", 1) if what.startswith(SETUP_PREFIX) else []
    with open(os.path.join(case_dir, "setup.xml"), "w", errors="replace") as f:
        f.write(forward_setup(*setting) if setting else forward_setup())
    os.mkfifo(os.path.join(case_dir, "pipe"))
    os.mkdir(os.path.join(case_dir, "folder"))
    if command == "sweep-merge":
        for k in (1, 2):
            run_app(app, ["sweep", "model.osim", "--grid", "biceps.max_isometric_force=100:200:2",
                          "--t-end", "0.02", "--shard", f"{k}/2", "--out-dir", f"shard{k}"],
                    case_dir)


def digest(path):
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


def written_files(case_dir):
    for folder, _, files in os.walk(case_dir):
        for name in files:
            yield os.path.join(folder, name)


def judge(rc, stderr, case_dir, model_digest):
    """What is wrong with a case's outcome, or None."""
    if rc is None:
        return f"hang: still running after {TIME_LIMIT_S} s"
    if rc < 0:
        return f"crash: ended by signal {signal.Signals(-rc).name}"
    if rc not in (0, 1, 3):
        return f"exit code {rc} (allowed: 0, 1, 3)"
    message = stderr.decode(errors="replace")
    if rc != 0 and len(message.strip()) < 10:
        return f"exit {rc} without a message (stderr: {message!r})"
    if "bad_alloc" in message or "terminate called" in message:
        return f"exit {rc} with an internal error: {message[-300:]!r}"
    for path in written_files(case_dir):
        if ".partial-" in os.path.basename(path):
            return f"left a temporary file behind: {os.path.relpath(path, case_dir)}"
    if not stat.S_ISFIFO(os.lstat(os.path.join(case_dir, "pipe")).st_mode):
        return "replaced the pipe given as a path (an output replaces only a regular file)"
    if not os.path.isdir(os.path.join(case_dir, "folder")):
        return "replaced the folder given as a path"
    if not os.path.isfile(os.path.join(case_dir, "model.osim")) or \
            digest(os.path.join(case_dir, "model.osim")) != model_digest:
        return "changed or removed the model file it read"
    if rc == 0:
        for path in written_files(case_dir):
            if path.endswith(TABLE_SUFFIXES) and os.path.getsize(path) < (64 << 20):
                with open(path, errors="replace") as f:
                    for number, line in enumerate(f, 1):
                        if NON_FINITE.search(line) and not line.startswith("#"):
                            return (f"exit 0 with a non-finite number in "
                                    f"{os.path.relpath(path, case_dir)} line {number}")
    return None


def run_case(app, repo, case, model_digests):
    command, args, what = case
    case_dir = tempfile.mkdtemp(prefix="cli_fuzz_")
    try:
        prepare(app, case_dir, repo, command, model_of(what), what)
        rc, _, stderr, seconds = run_app(app, args, case_dir)
        return case, rc, judge(rc, stderr, case_dir, model_digests[model_of(what)]), seconds
    finally:
        shutil.rmtree(case_dir, ignore_errors=True)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--app", required=True, help="the musclesim executable")
    parser.add_argument("--repo", required=True, help="the repository (for models/)")
    parser.add_argument("--cases", type=int, default=0, help="run this many, sampled (0: all)")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--jobs", type=int, default=2)
    args = parser.parse_args()
    app, repo = os.path.abspath(args.app), os.path.abspath(args.repo)
    rng = random.Random(args.seed)
    model = os.path.join(repo, "models", "study_arm.osim")
    cases = make_cases(app, rng, model) + arm26_cases(app, rng, repo) + setup_cases()
    bases = [c for c in cases if c[2] == "the base command line"]
    others = [c for c in cases if c[2] != "the base command line"]
    rng.shuffle(others)
    if args.cases:
        others = others[: max(0, args.cases - len(bases))]
    chosen = bases + others
    print(f"cli_fuzz: {len(chosen)} of {len(cases)} cases, seed {args.seed}", flush=True)
    model_digests = {f: digest(os.path.join(repo, "models", f)) for f in MODELS.values()}
    failures, exits, start = [], {}, time.monotonic()
    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        futures = [pool.submit(run_case, app, repo, case, model_digests) for case in chosen]
        for done, future in enumerate(concurrent.futures.as_completed(futures), 1):
            (command, case_args, what), rc, problem, seconds = future.result()
            exits[rc] = exits.get(rc, 0) + 1
            if what == "the base command line" and rc != 0:
                problem = problem or f"the base command line exits {rc}"
            damaged = [d for d in DEVICES if not stat.S_ISCHR(os.stat(d).st_mode)]
            if damaged:
                problem = f"replaced the device node(s) {damaged} (restore them: mknod)"
            if problem:
                failures.append((problem, case_args))
                print(f"FAIL {problem}\n     musclesim {' '.join(repr(a) for a in case_args)}",
                      flush=True)
            if damaged:
                print("cli_fuzz: stopping: the machine's device nodes were replaced", flush=True)
                pool.shutdown(wait=True, cancel_futures=True)
                break
            if done % 200 == 0:
                print(f"cli_fuzz: {done}/{len(chosen)} cases, {len(failures)} failed, "
                      f"{time.monotonic() - start:.0f} s", flush=True)
    summary = ", ".join(f"exit {k}: {v}" for k, v in sorted(exits.items(), key=str))
    print(f"cli_fuzz: {len(chosen)} cases in {time.monotonic() - start:.0f} s ({summary}); "
          f"{len(failures)} failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
