"""What --accuracy means for each integrator the app offers: on a family of arms (light and heavy
forearms, slow and fast steps, damped and undamped fibers, a rigid tendon, pennated fibers) and at
accuracies 1e-3 ... 1e-10, each run's largest error over its 10 ms samples against the exact
solution, taken as Runge-Kutta-Merson at 1e-12 (100x tighter than the tightest setting studied).

Writes a CSV of every run (arm, integrator, accuracy, fiber-force error normalized by F_o, angle
error [rad], CPU time [s], the message of a run that failed) and prints,
per accuracy, the worst ratio over the family of each integrator's force error to
Runge-Kutta-Merson's: what issue 17's calibration must bring to <= 1 for the default.

    PYTHONPATH=build/python python3 benchmarks/accuracy_study.py OUT.csv > OUT.md
"""

import csv
import os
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
INTEGRATORS = ["bs23-rosw", "bs23", "rk-merson", "rk-feldberg", "rk3", "cpodes"]
ACCURACIES = [10.0 ** -k for k in range(3, 11)]


def run(model, excitation, integrator, accuracy):
    start = time.process_time()
    try:
        result = model.simulate(t_end=T_END, excitation=excitation, integrator=integrator,
                                accuracy=accuracy)
    except musclesim.SimulationError as error:
        return None, time.process_time() - start, str(error)
    return result, time.process_time() - start, ""


def main(out_csv):
    rows = []
    for arm, (settings, excitation) in ARMS.items():
        model = musclesim.Model(MODEL)
        for name, value in settings.items():
            model.set(name, value)
        f_o = model.get("biceps.max_isometric_force")
        exact, _, message = run(model, excitation, "rk-merson", 1e-12)
        if exact is None:
            print(f"{arm}: the exact run failed: {message}", file=sys.stderr)
            continue
        for integrator in INTEGRATORS:
            for accuracy in ACCURACIES:
                result, cpu_s, message = run(model, excitation, integrator, accuracy)
                if result is None:
                    rows.append([arm, integrator, accuracy, "", "", f"{cpu_s:.4f}", message])
                    continue
                force = np.max(np.abs(result["fiber_force"] - exact["fiber_force"])) / f_o
                angle = np.max(np.abs(result["elbow_angle"] - exact["elbow_angle"]))
                rows.append([arm, integrator, accuracy, f"{force:.3e}", f"{angle:.3e}",
                             f"{cpu_s:.4f}", ""])
            print(f"done: {arm}, {integrator}", file=sys.stderr)
    with open(out_csv, "w", newline="") as file:
        writer = csv.writer(file)
        writer.writerow(["arm", "integrator", "accuracy", "force_error_per_Fo",
                         "angle_error_rad", "cpu_s", "failure"])
        writer.writerows(rows)

    error = {(r[0], r[1], r[2]): float(r[3]) if r[3] else float("inf") for r in rows}
    print(f"Worst over the {len(ARMS)} arms of (force error / Runge-Kutta-Merson's force error) at "
          f"each accuracy: `PYTHONPATH=build/python python3 benchmarks/accuracy_study.py "
          f"{os.path.relpath(out_csv)}` (every run there)")
    print()
    print("| accuracy | " + " | ".join(INTEGRATORS) + " |")
    print("|---" * (len(INTEGRATORS) + 1) + "|")
    for accuracy in ACCURACIES:
        cells = []
        for integrator in INTEGRATORS:
            ratios = [error[(arm, integrator, accuracy)] / max(error[(arm, "rk-merson", accuracy)],
                                                                1e-300)
                      for arm in ARMS if (arm, "rk-merson", accuracy) in error]
            cells.append(f"{max(ratios):.3g}" if ratios else "-")
        print(f"| {accuracy:.0e} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "accuracy_study.csv")
