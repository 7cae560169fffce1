"""A sweep drawn as a heat map: the study's simulation 1 over a grid of the biceps' strength
(max_isometric_force) and its tendon's slack length, on two threads; the final elbow angle and the
peak fiber force of each run. Where is the arm able to lift, and how hard does the muscle pull?

    PYTHONPATH=build/python python3 python/examples/sweep_heatmap.py docs/figures/python_sweep_heatmap.png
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
forces_N, slack_m = (110, 210, 11), (0.10, 0.16, 13)
summary = musclesim.sweep(model, {"biceps.max_isometric_force": forces_N,
                                  "biceps.tendon_slack_length": slack_m},
                          t_end=10, excitation="step:0.5,3,0.3,1", threads=2)
shape = (forces_N[2], slack_m[2])  # the first grid name varies slowest
final_deg = np.degrees(summary["final_angle"]).reshape(shape)
peak_N = summary["max_fiber_force"].reshape(shape)
extent = [slack_m[0], slack_m[1], forces_N[0], forces_N[1]]
figure, axes = plt.subplots(1, 2, figsize=(11, 4.5))
for axis, values, title, unit in ((axes[0], final_deg, "final elbow angle (10 s)", "deg"),
                                  (axes[1], peak_N, "peak fiber force", "N")):
    image = axis.imshow(values, origin="lower", aspect="auto", extent=extent, cmap="viridis")
    figure.colorbar(image, ax=axis, label=unit)
    axis.set_title(title)
    axis.set_xlabel("tendon slack length [m]")
    axis.set_ylabel("max isometric force [N]")
figure.suptitle(f"Study simulation 1 over {len(summary['run'])} runs "
                f"({int(summary['completed'].sum())} completed)")
figure.tight_layout()
figure.savefig(sys.argv[1] if len(sys.argv) > 1 else "python_sweep_heatmap.png", dpi=100)
print(f"{len(summary['run'])} runs, {int(summary['completed'].sum())} completed")
