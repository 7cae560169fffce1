"""The Python module's entry points under hostile input (hypothesis, derandomized so each run
tries the same cases): every call either returns finite numbers or raises the module's own
InputError (bad input) or SimulationError (a run that stopped early, its rows kept). A crash
would end the interpreter, a hang the test's time limit, any other exception fails here."""

import math
import os

import numpy as np
import pytest

import musclesim

hypothesis = pytest.importorskip("hypothesis")
from hypothesis import HealthCheck, given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

MODELS = os.environ["MUSCLESIM_MODELS_DIR"]
STUDY_ARM = os.path.join(MODELS, "study_arm.osim")
ALLOWED = (musclesim.InputError, musclesim.SimulationError)
FUZZ = settings(max_examples=300, deadline=None, derandomize=True, database=None,
                suppress_health_check=[HealthCheck.too_slow])

# Numbers at and beyond every boundary, as the command-line fuzzer's (fuzz/cli_fuzz.py).
HOSTILE = [0.0, -0.0, -1.0, 1e-9, 1e-20, 1e-300, 5e-324, 1e9, 1e20, 1e300, 1.7e308, -1e308,
           math.nan, math.inf, -math.inf, 0.05, 0.5, 2.0]
numbers = st.one_of(st.sampled_from(HOSTILE), st.floats(allow_nan=True, allow_infinity=True))
# Durations and intervals from the hostile list only: an arbitrary valid one (1e4 s) is a long
# run, not a hostile one.
durations = st.sampled_from(HOSTILE)


def numeric_properties():
    model = musclesim.Model(STUDY_ARM)
    names = []
    for line in model.properties.splitlines():
        name, _, value = line.partition(" = ")
        value = value.split("  #")[0].split()
        if value and all(_is_number(v) for v in value):
            names.append((name, len(value)))
    return names


def _is_number(text):
    try:
        float(text)
        return True
    except ValueError:
        return False


PROPERTIES = numeric_properties()


def expect_finite(result):
    """A completed run's every column is finite."""
    assert result.completed
    for column in result.columns:
        assert np.all(np.isfinite(result[column])), column


def outcome(call):
    """Calls `call`; returns its value, or None if it raised what the module may raise."""
    try:
        return call()
    except ALLOWED as error:
        assert str(error), "an error without a message"
        return None


@FUZZ
@given(st.sampled_from(PROPERTIES), numbers)
def test_setting_any_number_then_running_gives_finite_outputs_or_the_modules_error(prop, value):
    name, size = prop
    model = musclesim.Model(STUDY_ARM)
    try:
        model.set(name, value if size == 1 else [value] * size)
    except ALLOWED as error:
        assert str(error), "an error without a message"
        return  # refused up front: nothing to run
    result = outcome(lambda: model.simulate(t_end=0.05))
    if result is not None:
        expect_finite(result)


@FUZZ
@given(durations, durations, numbers,
       st.sampled_from(["auto", "bs23-rosw", "rk-merson", "cpodes", "euler", ""]))
def test_simulate_options_give_finite_outputs_or_the_modules_error(t_end, interval, accuracy,
                                                                   integrator):
    model = musclesim.Model(STUDY_ARM)
    result = outcome(lambda: model.simulate(t_end=min(t_end, 0.2) if t_end > 0 else t_end,
                                            output_interval=interval, accuracy=accuracy,
                                            integrator=integrator))
    if result is not None:
        expect_finite(result)


forms = st.sampled_from(["step:{},{},{},{}", "constant:{}", "sine:{},{},{},{}",
                         "linear:{},{};{},{}", "piecewise-constant:{},{};{},{}",
                         "spline:{},{};{},{};{},{}"])
reflexes = st.sampled_from(["toy:gain={}", "toy:gain=1,delay_ms={}", "toy:gain=1,lag_ms={}",
                            "tsrt:threshold_deg={},stretch=decreasing",
                            "tsrt:threshold_deg=60,stretch=decreasing,mu_s={}",
                            "muscle:KL={},KV=1", "spindle:velocity_gain={}",
                            "falisse:force_gain={},rate_gain=1"])


@FUZZ
@given(forms, st.lists(numbers, min_size=6, max_size=6), reflexes, numbers,
       st.sampled_from([5, 7, "five", ("a", "b"), None]))
def test_excitations_and_reflexes_give_finite_outputs_or_the_modules_error(form, values, reflex,
                                                                          gain, other):
    model = musclesim.Model(STUDY_ARM)
    excitation = form.format(*values[: form.count("{}")])
    result = outcome(lambda: model.simulate(t_end=0.05, excitation=excitation,
                                            reflexes=[reflex.format(gain)]))
    if result is not None:
        expect_finite(result)
    # An excitation of another type is the module's error, not pybind11's cast error.
    with pytest.raises(ALLOWED):
        model.simulate(t_end=0.05, excitation=other if other is not None else 5)


@FUZZ
@given(numbers, numbers, durations, st.sampled_from([0, -1, 1, 2, 10**6, 2**63 - 1]))
def test_sweep_gives_finite_summaries_or_the_modules_error(low, high, t_end, threads):
    model = musclesim.Model(STUDY_ARM)
    summary = outcome(lambda: musclesim.sweep(
        model, {"biceps.max_isometric_force": [low, high]},
        t_end=min(t_end, 0.1) if t_end > 0 else t_end, threads=threads))
    if summary is not None:
        for key in ("min_angle", "max_angle", "final_angle", "max_fiber_force"):
            done = np.asarray(summary["completed"], dtype=bool)
            assert np.all(np.isfinite(np.asarray(summary[key])[done])), key


@FUZZ
@given(st.lists(numbers, min_size=1, max_size=3), numbers, numbers, durations, durations)
def test_clinical_tests_give_finite_measures_or_the_modules_error(speeds, from_, to, hold_before,
                                                                  hold_after):
    model = musclesim.Model(STUDY_ARM)
    stretch = outcome(lambda: musclesim.stretch_test(
        model, speeds=speeds, from_=from_, to=to, hold_before=min(hold_before, 0.1),
        hold_after=min(hold_after, 0.1)))
    if stretch is not None:
        for trial in stretch["trials"]:
            for run in (trial["passive"], trial["reflex"]):
                if run.completed:
                    expect_finite(run)
    pendulum = outcome(lambda: musclesim.pendulum_test(model, release=from_,
                                                       duration=min(hold_after, 0.3)))
    if pendulum is not None:
        for part in ("passive", "reflex"):
            run = pendulum[part]["result"]
            if run.completed:
                expect_finite(run)


# Fewer examples: a hostile tolerance makes a run take its whole step budget.
@settings(FUZZ, max_examples=60)
@given(initial=numbers, final=durations, tolerance=numbers, max_step=numbers)
def test_forward_setups_give_finite_states_or_the_modules_error(tmp_path_factory, initial, final,
                                                                tolerance, max_step):
    folder = tmp_path_factory.mktemp("forward")
    setup = folder / "setup.xml"
    setup.write_text(
        '<OpenSimDocument Version="40600"><ForwardTool name="f">'
        f"<model_file>{STUDY_ARM}</model_file><initial_time>{initial!r}</initial_time>"
        f"<final_time>{min(final, 0.1)!r}</final_time>"
        f"<integrator_error_tolerance>{tolerance!r}</integrator_error_tolerance>"
        f"<maximum_integrator_step_size>{max_step!r}</maximum_integrator_step_size>"
        "</ForwardTool></OpenSimDocument>")
    run = outcome(lambda: musclesim.forward(str(setup), write=False))
    if run is not None and run["completed"]:
        for label, values in run["states"].items():
            assert np.all(np.isfinite(values)), label
