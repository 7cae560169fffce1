"""Fits what each integrator's error tolerance must be for an accuracy setting to mean what it
means for Runge-Kutta-Merson (plugin/src/simulation/AccuracyCalibration.cpp).

    python3 benchmarks/accuracy_calibration.py benchmarks/accuracy_study_raw.csv

Input: benchmarks/accuracy_study.py --raw, every integrator run with its tolerance equal to the
setting (1e-3 ... 1e-12) on the family of arms, errors against the exact solution. For each
integrator, arm, error (fiber force, elbow angle) and setting a = 1e-3 ... 1e-10, the largest
tolerance at which the integrator's error is no larger than Merson's at a (log-log interpolation
between the measured tolerances, on the error made monotone in the tolerance); the smallest over
the arms and both errors is what the setting a requires. Then the law
tolerance = min(a, scale * a^exponent) that meets every requirement with the least tightening
(the largest sum of log tolerances): exponents 1.00 ... 2.00 in steps of 0.01, each with the
largest scale that meets them. Prints the laws as the C++ table and the tolerance each gives.
"""

import collections
import csv
import math
import sys

SETTINGS = [10.0 ** -k for k in range(3, 11)]


def read(path):
    errors = collections.defaultdict(dict)  # (arm, integrator, metric) -> {tolerance: error}
    with open(path) as file:
        for row in csv.DictReader(file):
            if not row["force_error_per_Fo"]:
                continue  # a failed run: its tolerance is not used
            tolerance = float(row["accuracy"])
            errors[(row["arm"], row["integrator"], "force")][tolerance] = float(
                row["force_error_per_Fo"])
            errors[(row["arm"], row["integrator"], "angle")][tolerance] = float(
                row["angle_error_rad"])
    return errors


def required_tolerance(curve, target):
    """The largest tolerance whose (monotone) error is <= target; None if none measured is."""
    tolerances = sorted(curve, reverse=True)  # loose to tight
    envelope = [curve[t] for t in tolerances]
    for i in range(len(envelope) - 2, -1, -1):  # a looser tolerance is never more accurate
        envelope[i] = max(envelope[i], envelope[i + 1])
    if envelope[0] <= target:
        return tolerances[0]
    for i in range(1, len(tolerances)):
        if envelope[i] <= target:
            x0, x1 = math.log10(tolerances[i - 1]), math.log10(tolerances[i])
            y0, y1 = math.log10(envelope[i - 1]), math.log10(envelope[i])
            return 10.0 ** (x0 + (math.log10(target) - y0) * (x1 - x0) / (y1 - y0))
    return None


def fit(requirements):
    best = None
    for step in range(0, 101):
        exponent = 1.0 + step / 100.0
        binding = [t / a ** exponent for a, t in requirements.items() if t < a]
        scale = min(binding) if binding else 1.0 / min(SETTINGS) ** (exponent - 1.0)
        tightening = sum(math.log10(a / min(a, scale * a ** exponent)) for a in SETTINGS)
        if best is None or tightening < best[0] - 1e-12:
            best = (tightening, scale, exponent)
    return best[1], best[2]


def main(path):
    errors = read(path)
    arms = sorted({key[0] for key in errors})
    integrators = sorted({key[1] for key in errors} - {"rk-merson"})
    print("integrator: scale, exponent; tolerance at each setting 1e-3 ... 1e-10")
    for integrator in integrators:
        requirements = {}
        for a in SETTINGS:
            needed = []
            for arm in arms:
                for metric in ("force", "angle"):
                    target = errors[(arm, "rk-merson", metric)].get(a)
                    curve = errors.get((arm, integrator, metric))
                    if target is None or not curve:
                        continue
                    t = required_tolerance(curve, target)
                    if t is None:
                        print(f"  {integrator} at {a:.0e}: {arm} {metric} not reached at the "
                              f"tightest tolerance measured; the fit is bounded by it",
                              file=sys.stderr)
                        t = min(curve)
                    needed.append(t)
            requirements[a] = min(needed)
        scale, exponent = fit(requirements)
        tolerances = " ".join(f"{min(a, scale * a ** exponent):.2e}" for a in SETTINGS)
        print(f"{integrator}: {{{scale:.4g}, {exponent:.2f}}}; {tolerances}")
        print("  required: " + " ".join(f"{requirements[a]:.2e}" for a in SETTINGS))


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "benchmarks/accuracy_study_raw.csv")
