"""The study's three simulations from Python, and its Fig. 2 (excitation, elbow angle, fiber force
of all three) drawn with matplotlib.

    PYTHONPATH=build/python python3 python/examples/study.py docs/figures/python_study.png
"""

import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import musclesim  # noqa: E402

here = os.path.dirname(os.path.abspath(__file__))
model = musclesim.Model(os.path.join(here, "..", "..", "models", "study_arm.osim"))
# The study's Table 2: the excitation steps from u0 to u1 between t0 and t1.
steps = {1: "step:0.5,3,0.3,1", 2: "step:3,7,0.3,1", 3: "step:1,10,0.5,1"}
figure, axes = plt.subplots(3, 1, figsize=(8, 8), sharex=True)
for number, step in steps.items():
    result = model.simulate(t_end=10, excitation=step)
    label = f"simulation {number} ({step[5:]})"
    axes[0].plot(result.time, result["excitation"], label=label)
    axes[1].plot(result.time, np.degrees(result["elbow_angle"]), label=label)
    axes[2].plot(result.time, result["fiber_force"], label=label)
    print(f"simulation {number}: elbow {np.degrees(result['elbow_angle'][-1]):.2f} deg at 10 s, "
          f"max fiber force {result['fiber_force'].max():.2f} N")
axes[0].set_ylabel("excitation")
axes[1].set_ylabel("elbow angle [deg]")
axes[2].set_ylabel("fiber force [N]")
axes[2].set_xlabel("time [s]")
axes[0].legend(loc="lower right")
for axis in axes:
    axis.grid(True, alpha=0.3)
figure.suptitle("The study's three simulations, from Python (cf. its Fig. 2)")
figure.tight_layout()
figure.savefig(sys.argv[1] if len(sys.argv) > 1 else "python_study.png", dpi=100)
