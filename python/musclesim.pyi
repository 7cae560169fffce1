"""musclesim: Millard 2012 equilibrium muscles with first-order activation dynamics on Simbody,
matching OpenSim 4.5.2 (the musclesim app's physics, from Python)."""

from typing import Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

class InputError(ValueError):
    """Bad input: a model file, property, value, excitation or option musclesim refuses; the
    message is the app's."""

class SimulationError(RuntimeError):
    """A run that stopped early; `result` holds the rows computed so far."""
    result: "Result"

class Model:
    """An OpenSim model file (.osim) as musclesim reads it."""
    def __init__(self, path: str) -> None: ...
    def set(self, name: str, value: Union[float, int, bool, str, Sequence[float]]) -> None:
        """Sets a property as `musclesim run --set NAME=VALUE` does."""
    def get(self, name: str) -> Union[float, bool, str, list[float], None]:
        """The property's value as `musclesim model` lists it, typed: a float, a bool, a str, a
        list of floats (a vector such as model.gravity), or None (a curve property the curve
        derives from its others)."""
    @property
    def properties(self) -> str: ...
    @property
    def path(self) -> str: ...
    def simulate(
        self,
        t_end: float = 10.0,
        excitation: Union[None, str, Tuple[Sequence[float], Sequence[float]]] = None,
        reflexes: Sequence[str] = (),
        integrator: str = "auto",
        accuracy: float = 1e-5,
        output_interval: float = 0.01,
        clamp_excitation: str = "none",
        calibrate_accuracy: bool = True,
    ) -> "Result":
        """Simulates as `musclesim run` does, muscles equilibrated at t = 0; the GIL is released
        while it runs. accuracy means what rk-merson reaches at that setting, for every
        integrator (integrator_tolerance); calibrate_accuracy=False passes it unchanged."""

class Result:
    """A run's outputs, every sample; columns are read-only NumPy views (no copy)."""
    @property
    def columns(self) -> list[str]: ...
    @property
    def opensim_labels(self) -> list[str]: ...
    @property
    def time(self) -> npt.NDArray[np.float64]: ...
    def __getitem__(self, column: str) -> npt.NDArray[np.float64]: ...
    def __len__(self) -> int: ...
    @property
    def completed(self) -> bool: ...
    @property
    def failure_message(self) -> str: ...
    def write(self, path: str) -> None: ...
    def to_pandas(self) -> "pandas.DataFrame": ...  # type: ignore[name-defined]

def integrator_tolerance(integrator: str, accuracy: float) -> float:
    """The error tolerance `integrator` is given for the accuracy setting (calibrated so that
    its errors are no larger than rk-merson's at the same setting)."""
    ...

def sweep(
    model: Model,
    grid: Optional[dict[str, Union[Tuple[float, float, float], Sequence[float]]]] = None,
    runs: Optional[Sequence[dict[str, Union[float, str]]]] = None,
    t_end: float = 10.0,
    excitation: Optional[str] = None,
    threads: int = 1,
    integrator: str = "auto",
    accuracy: float = 1e-5,
    output_interval: float = 0.01,
    out_dir: Optional[str] = None,
    save: Optional[str] = None,
    columns: Sequence[str] = (),
    shard: Optional[str] = None,
    resume: bool = False,
) -> dict[str, Union[npt.NDArray[np.float64], list[str]]]:
    """Runs the model over listed runs ({--set name: value, 'excitation': form, 't_end': s}, a
    runs file's rows) crossed with a grid of --set values (the first name slowest, every run
    slower than the grid) on `threads` threads, the GIL released; the summary as arrays by name:
    run (from 0, as the app numbers them), completed, each varied setting (NaN where a run leaves
    it), t_end and excitation (with runs), min_angle, max_angle, final_angle [rad],
    max_fiber_force [N], message. shard ('K/N') and resume run one slice of the sweep as
    `musclesim sweep --shard --resume` does, writing its record, summary and manifest into
    out_dir (which they need) for `musclesim sweep-merge`; the arrays are then the shard's."""

def stretch_test(
    model: Model,
    speeds: Sequence[float] = (15, 30, 60, 90, 120, 180, 240),
    from_: float = 120.0,
    to: float = 20.0,
    reflexes: Sequence[str] = (),
    hold_before: float = 0.5,
    hold_after: float = 1.0,
    corner: float = 0.05,
    gravity: bool = False,
    onset_threshold: float = 0.01,
    integrator: str = "auto",
    accuracy: float = 1e-5,
    output_interval: float = 0.005,
    clamp_excitation: str = "none",
) -> dict:
    """The virtual clinical stretch test, as `musclesim stretch` runs it, with its options'
    names (speeds [deg/s] for --speeds, from_ [deg] for --from, to [deg], hold_before [s], ...):
    per-speed arrays
    (onset_angle_deg, peak_reflex_torque, plateau_reflex_torque, ...), the regression (tsrt_deg,
    slope_s, r_squared) and each speed's runs under 'trials'."""

def pendulum_test(
    model: Model,
    release: float,
    duration: float = 5.0,
    reflexes: Sequence[str] = (),
    swing_threshold: float = 2.0,
    integrator: str = "auto",
    accuracy: float = 1e-5,
    output_interval: float = 0.005,
    clamp_excitation: str = "none",
) -> dict:
    """The pendulum (drop) test, as `musclesim pendulum` runs it, with its options' names
    (release [deg], duration [s], swing_threshold [deg]): 'passive' and 'reflex', each
    with first_swing_deg, first_reversal_deg, swings, resting_angle_deg and its Result."""

def forward(
    setup: str,
    results_dir: Optional[str] = None,
    write: bool = True,
    integrator: str = "rk-merson",
    allow_missing_states: bool = False,
) -> dict:
    """Runs an OpenSim forward-tool setup file as `musclesim forward` does: 'states' and
    'controls' ({OpenSim label: array}, a row per integrator step), 'initial_time',
    'missing_states', 'completed', 'failure_message', 'steps' and the files 'written'."""
