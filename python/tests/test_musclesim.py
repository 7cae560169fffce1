"""The Python module against the app: the same model, settings and run give the same numbers to
the bit; every call; the app's messages as Python exceptions; the GIL released while it runs."""

import csv
import os
import subprocess
import threading
import time

import numpy as np
import pytest

import musclesim

MODELS = os.environ["MUSCLESIM_MODELS_DIR"]
APP = os.environ["MUSCLESIM_APP"]
STUDY_ARM = os.path.join(MODELS, "study_arm.osim")


def app_csv(tmp_path, *arguments):
    """Runs `musclesim run` and reads its .csv: (header, rows as float64)."""
    out = tmp_path / "app.csv"
    subprocess.run([APP, "run", STUDY_ARM, "--out", str(out), *arguments], check=True,
                   capture_output=True)
    header = out.read_text().splitlines()[0].split(",")
    return header, np.loadtxt(out, delimiter=",", skiprows=1)


def test_a_run_is_the_apps_run_bit_for_bit(tmp_path):
    model = musclesim.Model(STUDY_ARM)
    model.set("biceps.max_isometric_force", 150)
    result = model.simulate(t_end=2, excitation="step:0.5,1,0.2,0.8")
    header, rows = app_csv(tmp_path, "--t-end", "2", "--excitation", "step:0.5,1,0.2,0.8",
                           "--set", "biceps.max_isometric_force=150")
    assert result.columns == header
    for k, name in enumerate(header):
        np.testing.assert_array_equal(result[name], rows[:, k], err_msg=name)


def test_accuracy_is_calibrated_per_integrator_as_in_the_app(tmp_path):
    # Merson's tolerance is the setting; the default (auto at 1e-5) is bs23-rosw at its
    # calibrated tolerance, and a run with calibrate_accuracy=False at that tolerance is the same.
    assert musclesim.integrator_tolerance("rk-merson", 1e-5) == 1e-5
    tolerance = musclesim.integrator_tolerance("auto", 1e-5)
    assert tolerance == musclesim.integrator_tolerance("bs23-rosw", 1e-5) < 1e-6
    model = musclesim.Model(STUDY_ARM)
    default = model.simulate(t_end=2)
    raw = model.simulate(t_end=2, integrator="bs23-rosw", accuracy=tolerance,
                         calibrate_accuracy=False)
    np.testing.assert_array_equal(default["elbow_angle"], raw["elbow_angle"])
    header, rows = app_csv(tmp_path, "--t-end", "2", "--integrator", "rk-merson",
                           "--accuracy", "1e-7")
    merson = model.simulate(t_end=2, integrator="rk-merson", accuracy=1e-7)
    np.testing.assert_array_equal(merson["elbow_angle"], rows[:, header.index("elbow_angle")])


@pytest.mark.parametrize("integrator, accuracy, message", [
    ("auto", 2.0, "accuracy = 2 is out of range; allowed: 1e-10 to 0.001 \\(the settings the "
                  "accuracy study calibrates\\)"),
    ("auto", 0.0, "accuracy = 0 is out of range"),
    ("auto", 0.1, "accuracy = 0.1 is out of range"),  # ended the arm on the far side, no warning
    ("rk-merson", 1e-20, "accuracy = 1e-20 is out of range"),
    ("euler", 1e-5, "--integrator euler: allowed: auto, bs23-rosw"),
])
def test_integrator_tolerance_refuses_what_the_app_refuses(integrator, accuracy, message):
    with pytest.raises(musclesim.InputError, match=message):
        musclesim.integrator_tolerance(integrator, accuracy)


def test_excitation_as_arrays_is_a_piecewise_linear_control(tmp_path):
    model = musclesim.Model(STUDY_ARM)
    result = model.simulate(t_end=1, excitation=([0.0, 0.5, 1.0], [0.1, 0.6, 0.3]))
    header, rows = app_csv(tmp_path, "--t-end", "1", "--excitation", "linear:0,0.1;0.5,0.6;1,0.3")
    np.testing.assert_array_equal(result["excitation"], rows[:, header.index("excitation")])
    assert result["excitation"][50] == pytest.approx(0.6, abs=1e-15)  # t = 0.5 s


def test_columns_labels_and_views():
    result = musclesim.Model(STUDY_ARM).simulate(t_end=0.5)
    assert result.columns[:4] == ["time", "excitation", "activation", "elbow_angle"]
    assert result.opensim_labels[3] == "/jointset/elbow/elbow_coord_0/value"
    assert len(result) == 51
    angle = result["elbow_angle"]
    assert angle.dtype == np.float64 and angle.shape == (51,)
    assert not angle.flags.writeable  # a view of the run's own record
    assert angle.base is not None  # no copy
    np.testing.assert_array_equal(result.time, np.arange(51) * 0.01)
    assert result.completed and result.failure_message == ""


def test_get_reads_what_set_wrote():
    model = musclesim.Model(STUDY_ARM)
    assert model.get("biceps.max_isometric_force") == 109.0
    model.set("biceps.max_isometric_force", 150)
    assert model.get("biceps.max_isometric_force") == 150.0
    assert "biceps.max_isometric_force = 150" in model.properties


def test_get_is_typed_as_the_listing_is():
    # Every listed property comes back as its type, equal to what the text listing says.
    model = musclesim.Model(STUDY_ARM)
    assert model.get("biceps.ignore_tendon_compliance") is False
    assert model.get("model.gravity") == [0.0, -9.80665, 0.0]
    assert model.get("biceps.FiberForceLengthCurve.curviness") is None  # derived by the curve
    assert isinstance(model.get("biceps.path.origin"), str)
    for line in model.properties.splitlines():
        name, text = line.split(" = ", 1)
        text = text.split("  # ")[0]  # the unit, after a number
        value = model.get(name)
        if isinstance(value, bool):
            assert text == ("true" if value else "false"), line
        elif isinstance(value, float):
            assert float(text) == value, line
        elif isinstance(value, list):
            assert [float(x) for x in text.split()] == value, line
        elif value is None:
            assert text.startswith("(not given"), line
        else:
            assert text == value, line


def test_write_gives_the_apps_files(tmp_path):
    result = musclesim.Model(STUDY_ARM).simulate(t_end=1)
    result.write(str(tmp_path / "py.sto"))
    assert (tmp_path / "py.sto").read_text().count("/jointset/elbow/elbow_coord_0/value") == 1
    with pytest.raises(musclesim.InputError, match="xlsx"):
        result.write(str(tmp_path / "out.xlsx"))


def test_reflexes_and_clamp_as_in_the_app(tmp_path):
    form = "tsrt:threshold_deg=100,stretch=decreasing,mu_s=0.25,delay_ms=30"
    result = musclesim.Model(STUDY_ARM).simulate(t_end=1, reflexes=[form],
                                                 clamp_excitation="unit")
    header, rows = app_csv(tmp_path, "--t-end", "1", "--reflex", form,
                           "--clamp-excitation", "unit")
    np.testing.assert_array_equal(result["reflex_tsrt"], rows[:, header.index("reflex_tsrt")])


@pytest.mark.parametrize("call, message", [
    (lambda m: m.set("biceps.max_isometric_forse", 1), "max_isometric_forse"),
    (lambda m: m.set("biceps.max_isometric_force", "lots"), "lots"),
    (lambda m: m.simulate(excitation="stepp:1,2,0,1"), "stepp"),
    (lambda m: m.simulate(integrator="euler"), "euler"),
    (lambda m: m.simulate(reflexes=["toy:gain=-1"]), "gain = -1 is out of range"),
    (lambda m: m.get("biceps.colour"), "has no property 'biceps.colour'"),
    # The physical ranges, as the app and a model file meet them.
    (lambda m: m.set("biceps.optimal_fiber_length", 1e-300),
     "optimal_fiber_length = 1e-300 is out of range; allowed: 0.0001 m to 10 m"),
    (lambda m: m.set("biceps.max_isometric_force", 1e30), "allowed: 0.001 N to 1e\\+06 N"),
    (lambda m: m.set("/jointset/elbow/elbow_coord_0.default_value", 1e300),
     "default_value = 1e\\+300 rad is out of range"),
])
def test_bad_input_raises_the_apps_message(call, message):
    model = musclesim.Model(STUDY_ARM)
    with pytest.raises(musclesim.InputError, match=message):
        call(model)
    assert model.get("biceps.max_isometric_force") == 109.0  # a refused setting changes nothing


def test_a_missing_file_is_an_input_error():
    with pytest.raises(musclesim.InputError, match="no_such.osim"):
        musclesim.Model("no_such.osim")
    assert issubclass(musclesim.InputError, ValueError)


def simulate_five_times(model):
    for _ in range(5):
        model.simulate(t_end=10, accuracy=1e-9)  # ~0.1 s each


def sweep_twenty_runs(model):
    musclesim.sweep(model, {"biceps.max_isometric_force": (100, 200, 20)}, t_end=10, threads=2)


@pytest.mark.parametrize("work", [simulate_five_times, sweep_twenty_runs])
def test_the_gil_is_released_while_a_run_goes_on(work):
    model = musclesim.Model(STUDY_ARM)
    ticks = []
    stop = threading.Event()

    def ticker():
        while not stop.is_set():
            ticks.append(time.perf_counter())
            time.sleep(0.001)

    thread = threading.Thread(target=ticker)
    thread.start()
    time.sleep(0.01)
    before = len(ticks)
    start = time.perf_counter()
    work(model)
    elapsed = time.perf_counter() - start
    stop.set()
    thread.join()
    during = len(ticks) - before
    # A thread that ticks every ~1 ms ticks about elapsed/1 ms times if it can run; with the GIL
    # held by the call it would tick ~0 times. A tenth of the ideal count leaves room for a busy
    # machine.
    assert during > 0.1 * elapsed / 0.001, (during, elapsed)


def test_a_run_that_stops_raises_with_its_rows_so_far(tmp_path):
    # An absurd excitation from 0.5 s on overflows the activation state: the run cannot go on.
    model = musclesim.Model(STUDY_ARM)
    with pytest.raises(musclesim.SimulationError, match="integration stopped at t = 0.5 s") as e:
        model.simulate(t_end=2, excitation="step:0.5,0.6,0.3,1e300")
    partial = e.value.result
    assert not partial.completed
    assert len(partial) == 51  # 0, 0.01, ..., 0.5 s, as the app writes them
    assert partial.time[-1] == pytest.approx(0.5)


def test_a_sweep_summarizes_each_run_as_simulate_does():
    model = musclesim.Model(STUDY_ARM)
    model.set("biceps.max_isometric_force", 150)  # every run of the sweep starts from this
    grid = {"biceps.activation_time_constant": (0.01, 0.03, 2),
            "biceps.deactivation_time_constant": [0.04, 0.08]}
    summary = musclesim.sweep(model, grid, t_end=1, excitation="step:0.2,0.4,0.1,0.9", threads=2)
    assert list(summary["run"]) == [0, 1, 2, 3]  # numbered as the app's summary.csv numbers them
    assert list(summary["biceps.activation_time_constant"]) == [0.01, 0.01, 0.03, 0.03]
    assert list(summary["biceps.deactivation_time_constant"]) == [0.04, 0.08, 0.04, 0.08]
    assert all(summary["completed"] == 1)
    # Run 3, alone: the same extremes, to the bit (one Simbody system per run, whatever thread).
    model.set("biceps.activation_time_constant", 0.03)
    model.set("biceps.deactivation_time_constant", 0.04)
    alone = model.simulate(t_end=1, excitation="step:0.2,0.4,0.1,0.9")
    assert summary["min_angle"][2] == alone["elbow_angle"].min()
    assert summary["final_angle"][2] == alone["elbow_angle"][-1]
    assert summary["max_fiber_force"][2] == alone["fiber_force"].max()


def test_listed_runs_crossed_with_a_grid_are_the_apps_sweep(tmp_path):
    runs = [{"biceps.max_isometric_force": 120, "excitation": "step:0.2,0.4,0.1,0.9"},
            {"biceps.max_isometric_force": 180, "t_end": 0.5}]
    grid = {"biceps.activation_time_constant": [0.01, 0.03]}
    summary = musclesim.sweep(musclesim.Model(STUDY_ARM), grid, runs=runs, t_end=1)
    runs_file = tmp_path / "runs.csv"
    runs_file.write_text('biceps.max_isometric_force,excitation,t_end\n'
                         '120,"step:0.2,0.4,0.1,0.9",1\n180,,0.5\n')
    subprocess.run([APP, "sweep", STUDY_ARM, "--runs", str(runs_file), "--grid",
                    "biceps.activation_time_constant=0.01:0.03:2", "--out-dir",
                    str(tmp_path / "app")], check=True, capture_output=True)
    with open(tmp_path / "app" / "summary.csv", newline="") as file:
        rows = list(csv.DictReader(file))
    app = {name: np.array([float(row[name]) for row in rows])
           for name in ("run", "min_angle_rad", "final_angle_rad", "max_fiber_force_N")}
    assert list(summary["run"]) == list(app["run"])
    assert list(summary["biceps.max_isometric_force"]) == [120, 120, 180, 180]
    assert list(summary["biceps.activation_time_constant"]) == [0.01, 0.03, 0.01, 0.03]
    assert list(summary["t_end"]) == [1, 1, 0.5, 0.5]
    assert summary["excitation"][0] == "step:0.2,0.4,0.1,0.9" and summary["excitation"][3] == ""
    np.testing.assert_array_equal(summary["min_angle"], app["min_angle_rad"])
    np.testing.assert_array_equal(summary["final_angle"], app["final_angle_rad"])
    np.testing.assert_array_equal(summary["max_fiber_force"], app["max_fiber_force_N"])


def test_a_listed_flag_runs_and_shows_as_nan_in_the_summary():
    summary = musclesim.sweep(musclesim.Model(STUDY_ARM), t_end=0.2,
                              runs=[{"biceps.ignore_tendon_compliance": "true"}])
    assert summary["completed"][0] == 1
    assert np.isnan(summary["biceps.ignore_tendon_compliance"][0])


def test_listed_runs_refuse_what_a_runs_file_refuses():
    model = musclesim.Model(STUDY_ARM)
    with pytest.raises(musclesim.InputError, match=r"runs\[1\]: 'force' is neither excitation"):
        musclesim.sweep(model, runs=[{"t_end": 1}, {"force": 100}])
    with pytest.raises(musclesim.InputError, match=r"runs\[0\]: excitation"):
        musclesim.sweep(model, runs=[{"excitation": "stpe:0,1,0,1"}])
    with pytest.raises(musclesim.InputError, match=r"runs\[0\]: t_end 'soon' is not a finite"):
        musclesim.sweep(model, runs=[{"t_end": "soon"}])
    with pytest.raises(musclesim.InputError, match="empty list"):
        musclesim.sweep(model, runs=[])


def test_a_sweep_saves_as_the_apps_save_and_columns(tmp_path):
    model = musclesim.Model(STUDY_ARM)
    grid = {"biceps.max_isometric_force": (100, 120, 2)}
    musclesim.sweep(model, grid=grid, t_end=0.2, out_dir=str(tmp_path / "full"),
                    columns=["elbow_angle", "fiber_force"])
    with open(tmp_path / "full" / "runs" / "00000" / "run_1.csv") as f:
        assert f.readline().strip() == "time,elbow_angle,fiber_force"
    musclesim.sweep(model, grid=grid, t_end=0.2, out_dir=str(tmp_path / "summary"),
                    save="summary")
    assert not (tmp_path / "summary" / "runs").exists()
    with pytest.raises(musclesim.InputError, match="needs out_dir"):
        musclesim.sweep(model, grid=grid, t_end=0.2, save="full")
    with pytest.raises(musclesim.InputError, match="summary"):  # names the allowed values
        musclesim.sweep(model, grid=grid, t_end=0.2, out_dir=str(tmp_path / "y"), save="all")
    assert not (tmp_path / "y").exists()  # refused before anything is written
    with pytest.raises(musclesim.InputError, match="no run table is written"):
        musclesim.sweep(model, grid=grid, t_end=0.2, out_dir=str(tmp_path / "x"),
                        save="summary", columns=["elbow_angle"])


def test_a_sweep_refuses_what_a_run_would_before_its_first_run(tmp_path):
    model = musclesim.Model(STUDY_ARM)
    grid = {"biceps.max_isometric_force": [100, -5]}
    with pytest.raises(musclesim.InputError, match="run 1's biceps.max_isometric_force=-5"):
        musclesim.sweep(model, grid, t_end=0.1, out_dir=str(tmp_path / "a"))
    assert not (tmp_path / "a").exists()
    with pytest.raises(musclesim.InputError, match="t_end = -1 is out of range"):
        musclesim.sweep(model, {"biceps.max_isometric_force": [100]}, t_end=-1)
    with pytest.raises(musclesim.InputError, match="accuracy = 2 is out of range"):
        musclesim.sweep(model, {"biceps.max_isometric_force": [100]}, t_end=0.1, accuracy=2)


def test_an_excitation_of_another_type_is_an_input_error():
    model = musclesim.Model(STUDY_ARM)
    for excitation in (5, [1, 2, 3], ("a", "b"), {"t": 1}):
        with pytest.raises(musclesim.InputError, match="is neither a form"):
            model.simulate(t_end=0.1, excitation=excitation)


def test_sweep_shards_are_the_apps_and_merge_into_the_whole(tmp_path):
    model = musclesim.Model(STUDY_ARM)
    grid = {"biceps.max_isometric_force": (80, 200, 5)}
    whole = musclesim.sweep(model, grid, t_end=0.2)
    out = tmp_path / "shards"
    parts = [musclesim.sweep(model, grid, t_end=0.2, out_dir=str(out), save="summary",
                             shard=f"{k}/2") for k in (1, 2)]
    # Each shard's arrays are its slice of the whole sweep's, bit for bit.
    assert list(parts[0]["run"]) + list(parts[1]["run"]) == list(whole["run"])
    np.testing.assert_array_equal(np.concatenate([p["max_angle"] for p in parts]),
                                  whole["max_angle"])
    np.testing.assert_array_equal(
        np.concatenate([p["biceps.max_isometric_force"] for p in parts]),
        whole["biceps.max_isometric_force"])
    # The app merges what Python's shards wrote (record, summary, manifest as --shard writes).
    subprocess.run([APP, "sweep-merge", str(out), "--out-dir", str(tmp_path / "merged")],
                   check=True, capture_output=True)
    with open(tmp_path / "merged" / "summary.csv", newline="") as file:
        rows = list(csv.DictReader(file))
    np.testing.assert_array_equal([float(row["max_angle_rad"]) for row in rows],
                                  whole["max_angle"])


def test_a_resumed_sweep_runs_only_what_its_record_lacks(tmp_path):
    model = musclesim.Model(STUDY_ARM)
    grid = {"biceps.max_isometric_force": (80, 200, 4)}
    out = tmp_path / "s"
    first = musclesim.sweep(model, grid, t_end=0.2, out_dir=str(out), save="summary",
                            shard="1/1")
    # As a kill leaves it: the record's last run gone, no manifest.
    record = out / "progress_shard_1_of_1.csv"
    record.write_text("".join(record.read_text().splitlines(keepends=True)[:-1]))
    (out / "sweep.txt").unlink()
    again = musclesim.sweep(model, grid, t_end=0.2, out_dir=str(out), save="summary",
                            resume=True)
    np.testing.assert_array_equal(again["max_angle"], first["max_angle"])
    assert (out / "sweep.txt").exists()
    with pytest.raises(musclesim.InputError, match="need out_dir"):
        musclesim.sweep(model, grid, t_end=0.2, shard="1/2")
    with pytest.raises(musclesim.InputError):
        musclesim.sweep(model, grid, t_end=0.2, out_dir=str(out), shard="3/2")


def keyword_names(function):
    """The keyword arguments of a pybind11 function, from the signature its docstring starts with."""
    signature = function.__doc__.splitlines()[0]
    inside = signature[signature.index("(") + 1:signature.rindex(") ->")]
    return [part.split(":")[0].strip() for part in inside.split(", ") if ":" in part
            and part.split(":")[0].strip().isidentifier()]


def option_names(command):
    """The long options `musclesim COMMAND --help` lists."""
    text = subprocess.run([APP, command, "--help"], check=True, capture_output=True,
                          text=True).stdout
    return {word.split("=")[0] for word in text.split() if word.startswith("--")}


@pytest.mark.parametrize("function, command, python_only", [
    (musclesim.stretch_test, "stretch", {"model"}),
    (musclesim.pendulum_test, "pendulum", {"model"}),
    (musclesim.sweep, "sweep", {"model"}),
])
def test_keywords_are_the_commands_options(function, command, python_only):
    # A keyword is its option's name: --hold-before is hold_before, --from is from_ (from is a
    # Python keyword), --reflex (repeatable) is reflexes, --grid and --runs are grid and runs.
    plural = {"reflexes": "reflex"}
    options = option_names(command)
    for name in keyword_names(function):
        if name in python_only:
            continue
        option = "--" + plural.get(name, name).rstrip("_").replace("_", "-")
        assert option in options, f"{function.__name__}({name}=...) has no {command} {option}"


def test_a_sweep_refuses_a_bad_grid():
    model = musclesim.Model(STUDY_ARM)
    with pytest.raises(musclesim.InputError, match="COUNT"):
        musclesim.sweep(model, {"biceps.max_isometric_force": (100, 200, 0.5)}, t_end=1)


TSRT = "tsrt:threshold_deg=40,stretch=decreasing,mu_s=0.25,delay_ms=30"


def test_the_stretch_test_is_the_apps(tmp_path):
    model = musclesim.Model(STUDY_ARM)
    test = musclesim.stretch_test(model, speeds=[60, 240], hold_after=0.2, reflexes=[TSRT])
    subprocess.run([APP, "stretch", STUDY_ARM, "--speeds", "60,240", "--hold-after", "0.2",
                    "--reflex", TSRT, "--out-dir", str(tmp_path)], check=True,
                   capture_output=True)
    app = np.genfromtxt(tmp_path / "stretch_summary.csv", delimiter=",", names=True)
    np.testing.assert_array_equal(test["onset_angle_deg"], app["onset_angle_deg"])
    np.testing.assert_array_equal(test["peak_reflex_torque"], app["peak_reflex_torque_Nm"])
    # λ − thr/g and μ − d, as the law implies (ClinicalStretch.h).
    assert test["tsrt_deg"] == pytest.approx(40 - np.degrees(0.01), abs=1e-12)
    assert test["slope_s"] == pytest.approx(0.22, abs=1e-14)
    trial = test["trials"][1]
    np.testing.assert_allclose(trial["reflex_torque"],
                               trial["resistance"] - trial["passive_resistance"], atol=1e-12)
    assert trial["reflex"].completed


def test_the_pendulum_test_brakes_with_a_spastic_reflex():
    model = musclesim.Model(STUDY_ARM)
    model.set("/jointset/shoulder/shoulder_coord_0.default_value", -np.pi / 2)
    test = musclesim.pendulum_test(
        model, release=120, duration=2,
        reflexes=["tsrt:threshold_deg=100,stretch=decreasing,mu_s=0.25,delay_ms=30"])
    assert test["passive"]["first_swing_deg"] == pytest.approx(52.62, abs=0.01)  # the app's
    assert test["reflex"]["first_swing_deg"] < 0.5 * test["passive"]["first_swing_deg"]
    with pytest.raises(musclesim.InputError, match=r"duration \[s\] = 0 is out of range"):
        musclesim.pendulum_test(model, release=120, duration=0)


def test_to_pandas_holds_every_column():
    pandas = pytest.importorskip("pandas")  # the set-up installs Debian's python3-pandas
    result = musclesim.Model(STUDY_ARM).simulate(t_end=0.5)
    frame = result.to_pandas()
    assert isinstance(frame, pandas.DataFrame)
    assert list(frame.columns) == result.columns
    np.testing.assert_array_equal(frame["fiber_force"].to_numpy(), result["fiber_force"])


def test_arm26_runs_as_the_app_runs_it_and_takes_thelen_properties(tmp_path):
    # OpenSim's arm26 (six Thelen muscles, two CustomJoints): the run equals the app's to the bit,
    # with a Thelen property set by its OpenSim name.
    arm26 = os.path.join(MODELS, "arm26_nowrap_steps.osim")
    model = musclesim.Model(arm26)
    assert model.get("BIClong.KshapeActive") == 0.5
    model.set("BIClong.KshapeActive", 0.45)
    result = model.simulate(t_end=1)
    out = tmp_path / "arm26.csv"
    subprocess.run([APP, "run", arm26, "--t-end", "1", "--set", "BIClong.KshapeActive=0.45",
                    "--out", str(out)], check=True, capture_output=True)
    header = out.read_text().splitlines()[0].split(",")
    rows = np.loadtxt(out, delimiter=",", skiprows=1)
    assert result.columns == header
    assert "r_shoulder_angle" in header and "BRA.tendon_force" in header
    for k, name in enumerate(header):
        np.testing.assert_array_equal(result[name], rows[:, k], err_msg=name)
    with pytest.raises(musclesim.InputError, match="Flen"):
        model.set("BIClong.Flen", 1.0)
        model.simulate(t_end=0.1)


def test_forward_is_the_apps_forward_run(tmp_path):
    setup = os.path.join(MODELS, "arm26_Setup_Forward.xml")
    out = musclesim.forward(setup, results_dir=str(tmp_path / "py"))
    assert out["completed"]
    assert len(out["written"]) == 3
    subprocess.run([APP, "forward", setup, "--results-dir", str(tmp_path / "app")], check=True,
                   capture_output=True)
    for name in ("arm26_states.sto", "arm26_controls.sto", "arm26_states_degrees.mot"):
        assert (tmp_path / "py" / name).read_bytes() == (tmp_path / "app" / name).read_bytes()
    states = out["states"]
    assert states["time"][0] == 0.0 and states["time"][-1] == 1.0
    assert len(states["time"]) == out["steps"] + 1  # the start, then every step
    assert states["/jointset/r_elbow/r_elbow_flex/value"][0] == 0.5  # the states file's
    assert out["controls"]["BRA"][-1] == 0.02  # the ControlSet's last node


def test_forward_refuses_a_setup_it_cannot_run(tmp_path):
    setup = tmp_path / "setup.xml"
    setup.write_text('<OpenSimDocument Version="40600"><CMCTool name="c" /></OpenSimDocument>')
    with pytest.raises(musclesim.InputError, match="not a forward-tool setup"):
        musclesim.forward(str(setup), write=False)
