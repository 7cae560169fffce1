"""What --accuracy means for each integrator the app offers: on a family of arms (light and heavy
forearms, slow and fast steps, damped and undamped fibers, a rigid tendon, pennated fibers) and at
accuracies 1e-3 ... 1e-10, each run's largest error over its 10 ms samples against the exact
solution, taken as Runge-Kutta-Merson at 1e-12 (100x tighter than the tightest setting studied).

    PYTHONPATH=build/python python3 benchmarks/accuracy_study.py benchmarks/accuracy_study.csv \
        > benchmarks/accuracy_study.md
    PYTHONPATH=build/python python3 benchmarks/accuracy_study.py --raw \
        benchmarks/accuracy_study_raw.csv > benchmarks/accuracy_study_raw.md

Writes a CSV of every run (arm, integrator, accuracy, fiber-force error normalized by F_o, angle
error [rad], CPU time [s], the message of a run that failed) and prints, per accuracy, the worst
ratio over the family of each integrator's force and angle errors to Runge-Kutta-Merson's at the
same setting, and the family's total CPU time. --raw gives every integrator the setting as its
own tolerance (calibrate_accuracy=False) and goes on to 1e-12: what
benchmarks/accuracy_calibration.py fits the calibration from.
"""

import csv
import os
import subprocess
import sys
import time

import numpy as np

import musclesim

here = os.path.dirname(os.path.abspath(__file__))
MODEL = os.path.join(here, "..", "models", "study_arm.osim")
T_END = 4.0  # s: the step and the settling after it

FAST = "step:0.5,0.6,0.05,1"  # excitation 0.05 -> 1 in 0.1 s
SLOW = "step:0.5,3,0.3,1"  # the study's simulation 1

# name: (settings, excitation)
ARMS = {
    "study arm, slow step": ({}, SLOW),
    "study arm, fast step": ({}, FAST),
    "light forearm (0.2 kg), fast step": ({"radius.mass": 0.2}, FAST),
    "heavy forearm (4 kg), fast step": ({"radius.mass": 4.0}, FAST),
    "heavy forearm, slow step": ({"radius.mass": 4.0}, SLOW),
    "undamped fiber, fast step": ({"biceps.fiber_damping": 0.0}, FAST),
    "rigid tendon, fast step": ({"biceps.ignore_tendon_compliance": True}, FAST),
    "pennated fibers (0.3 rad), fast step": ({"biceps.pennation_angle_at_optimal": 0.3}, FAST),
}
# "auto", the default, is bs23-rosw down to 1e-7 and rk-merson below (not in the raw study: it
# is defined by the calibrated settings).
INTEGRATORS = ["auto", "bs23-rosw", "bs23", "rk-merson", "rk-feldberg", "rk3", "cpodes"]
EXACT_ACCURACY = 1e-12


def run(model, excitation, integrator, accuracy, calibrate):
    start = time.process_time()
    try:
        result = model.simulate(t_end=T_END, excitation=excitation, integrator=integrator,
                                accuracy=accuracy, calibrate_accuracy=calibrate)
    except musclesim.SimulationError as error:
        return None, time.process_time() - start, str(error)
    return result, time.process_time() - start, ""


def study(accuracies, calibrate):
    integrators = INTEGRATORS if calibrate else [i for i in INTEGRATORS if i != "auto"]
    rows = []
    for arm, (settings, excitation) in ARMS.items():
        model = musclesim.Model(MODEL)
        for name, value in settings.items():
            model.set(name, value)
        f_o = model.get("biceps.max_isometric_force")
        # Tighter than any calibrated setting: raw, which for Merson is the same tolerance.
        exact, _, message = run(model, excitation, "rk-merson", EXACT_ACCURACY, False)
        if exact is None:
            print(f"{arm}: the exact run failed: {message}", file=sys.stderr)
            continue
        for integrator in integrators:
            for accuracy in accuracies:
                if integrator == "rk-merson" and accuracy <= EXACT_ACCURACY:
                    continue  # the exact solution itself
                result, cpu_s, message = run(model, excitation, integrator, accuracy, calibrate)
                if result is None:
                    rows.append([arm, integrator, accuracy, "", "", f"{cpu_s:.4f}", message])
                    continue
                force = np.max(np.abs(result["fiber_force"] - exact["fiber_force"])) / f_o
                angle = np.max(np.abs(result["elbow_angle"] - exact["elbow_angle"]))
                rows.append([arm, integrator, accuracy, f"{force:.3e}", f"{angle:.3e}",
                             f"{cpu_s:.4f}", ""])
            print(f"done: {arm}, {integrator}", file=sys.stderr)
    return rows


def machine_stamp():
    """Date, commit, CPU model and cores, as every benchmark output states them."""
    script = os.path.join(here, "machine_stamp.sh")
    return subprocess.run(["bash", "-c", f'source "{script}"; machine_stamp "{here}/.."'],
                          check=True, capture_output=True, text=True).stdout.strip()


def print_table(rows, accuracies, command):
    integrators = [i for i in INTEGRATORS if any(row[1] == i for row in rows)]
    error = {}
    cpu = {}
    for arm, integrator, accuracy, force, angle, cpu_s, _ in rows:
        infinite = float("inf")
        error[(arm, integrator, accuracy)] = (float(force) if force else infinite,
                                              float(angle) if angle else infinite)
        cpu[(arm, integrator, accuracy)] = float(cpu_s)
    print(f"Measured {machine_stamp()}.")
    print()
    print(f"Worst over the {len(ARMS)} arms of each integrator's error divided by "
          f"Runge-Kutta-Merson's at the same setting, fiber force / elbow angle, and the family's "
          f"total CPU time [s]: `{command}` (every run in the CSV beside this file)")
    print()
    print("| accuracy | " + " | ".join(integrators) + " |")
    print("|---" * (len(integrators) + 1) + "|")
    for accuracy in accuracies:
        if accuracy <= EXACT_ACCURACY:
            continue
        cells = []
        for integrator in integrators:
            worst = [0.0, 0.0]
            total_cpu_s = 0.0
            for arm in ARMS:
                if (arm, "rk-merson", accuracy) not in error:
                    continue
                reference = error[(arm, "rk-merson", accuracy)]
                own = error[(arm, integrator, accuracy)]
                for k in range(2):
                    worst[k] = max(worst[k], own[k] / max(reference[k], 1e-300))
                total_cpu_s += cpu[(arm, integrator, accuracy)]
            cells.append(f"{worst[0]:.2g} / {worst[1]:.2g}, {total_cpu_s:.2f} s")
        print(f"| {accuracy:.0e} | " + " | ".join(cells) + " |")


def main(argv):
    raw = "--raw" in argv
    paths = [a for a in argv if a != "--raw"]
    out_csv = paths[0] if paths else "accuracy_study.csv"
    last = 12 if raw else 10
    accuracies = [10.0 ** -k for k in range(3, last + 1)]
    rows = study(accuracies, calibrate=not raw)
    with open(out_csv, "w", newline="") as file:
        writer = csv.writer(file)
        writer.writerow(["arm", "integrator", "accuracy", "force_error_per_Fo",
                         "angle_error_rad", "cpu_s", "failure"])
        writer.writerows(rows)
    command = ("PYTHONPATH=build/python python3 benchmarks/accuracy_study.py "
               + ("--raw " if raw else "") + os.path.relpath(out_csv))
    print_table(rows, accuracies, command)


if __name__ == "__main__":
    main(sys.argv[1:])
