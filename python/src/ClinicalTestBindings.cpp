// musclesim.stretch_test and musclesim.pendulum_test: the virtual clinical tests as the app's
// `stretch` and `pendulum` run them.

#include "Bindings.h"
#include "Model.h"
#include "Result.h"

#include "musclesim/io/ReflexText.h"
#include "musclesim/simulation/AccuracyCalibration.h"
#include "musclesim/simulation/ClinicalStretch.h"
#include "musclesim/simulation/ClinicalTestDefaults.h"
#include "musclesim/simulation/PendulumDrop.h"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

namespace musclesim::python {

namespace {

/// A model with the run-specific changes a clinical test takes from Python (as simulate).
ModelSpec withReflexes(const Model& model, const std::vector<std::string>& reflexes,
                       const std::string& clamp) {
    ModelSpec spec = model.spec();
    for (const std::string& reflex : reflexes) {
        io::applyReflexText(spec, reflex, "reflex");
    }
    spec.setEveryExcitationClamp(parseExcitationClamp(clamp));
    spec.validate();
    return spec;
}

SimulationOptions clinicalOptions(const std::string& integrator, double accuracy,
                                  double output_interval) {
    SimulationOptions options;
    options.integrator = parseIntegratorKind(integrator);
    options.accuracy = accuracy;
    options.output_interval_s = output_interval;
    return options;
}

py::array_t<double> arrayOf(const std::vector<double>& values) {
    return py::array_t<double>(static_cast<py::ssize_t>(values.size()), values.data());
}

constexpr double kDeg = M_PI / 180.0;

py::dict runPythonClinicalStretch(const Model& model, const std::vector<double>& speeds_degps,
                                  double from_deg, double to_deg,
                                  const std::vector<std::string>& reflexes, double hold_before,
                                  double hold_after, double corner, bool gravity,
                                  double onset_threshold, const std::string& integrator,
                                  double accuracy, double output_interval,
                                  const std::string& clamp) {
    const ModelSpec spec = withReflexes(model, reflexes, clamp);
    ClinicalStretchOptions options;
    options.speeds_radps.clear();
    for (double speed : speeds_degps) {
        options.speeds_radps.push_back(speed * kDeg);
    }
    options.from_rad = from_deg * kDeg;
    options.to_rad = to_deg * kDeg;
    options.hold_before_s = hold_before;
    options.hold_after_s = hold_after;
    options.corner_s = corner;
    options.keep_gravity = gravity;
    options.onset_threshold = onset_threshold;
    options.simulation = clinicalOptions(integrator, accuracy, output_interval);
    ClinicalStretchResult test;
    {
        py::gil_scoped_release release;
        test = runClinicalStretch(spec, options);
    }
    std::vector<double> speed, onset_time, onset_angle, in_constant, peak, peak_angle, plateau,
        resistance, passive;
    py::list trials;
    for (StretchTrial& trial : test.trials) {
        speed.push_back(trial.speed_radps / kDeg);
        onset_time.push_back(trial.onset_time_s);
        onset_angle.push_back(trial.onset_angle_rad / kDeg);
        in_constant.push_back(trial.onset_in_constant_speed ? 1.0 : 0.0);
        peak.push_back(trial.peak_reflex_torque_Nm);
        peak_angle.push_back(trial.peak_reflex_torque_angle_rad / kDeg);
        plateau.push_back(trial.plateau_reflex_torque_Nm);
        resistance.push_back(trial.peak_resistance_Nm);
        passive.push_back(trial.peak_passive_resistance_Nm);
        py::dict runs;
        runs["reflex_torque"] = arrayOf(trial.reflex_torque_Nm);
        runs["resistance"] = arrayOf(trial.reflex_resistance_Nm);
        runs["passive_resistance"] = arrayOf(trial.passive_resistance_Nm);
        runs["passive"] = std::make_shared<Result>(Result{std::move(trial.passive)});
        runs["reflex"] = std::make_shared<Result>(Result{std::move(trial.reflex)});
        trials.append(runs);
    }
    py::dict summary;
    summary["speed_degps"] = arrayOf(speed);
    summary["onset_time"] = arrayOf(onset_time);
    summary["onset_angle_deg"] = arrayOf(onset_angle);
    summary["onset_in_constant_speed"] = arrayOf(in_constant);
    summary["peak_reflex_torque"] = arrayOf(peak);
    summary["peak_reflex_torque_angle_deg"] = arrayOf(peak_angle);
    summary["plateau_reflex_torque"] = arrayOf(plateau);
    summary["peak_resistance"] = arrayOf(resistance);
    summary["peak_passive_resistance"] = arrayOf(passive);
    summary["tsrt_deg"] = test.regression.intercept_rad / kDeg;
    summary["slope_s"] = test.regression.slope_s;
    summary["r_squared"] = test.regression.r_squared;
    summary["regression_trials"] = test.regression.num_trials;
    summary["trials"] = trials;
    return summary;
}

py::dict runPythonPendulumDrop(const Model& model, double release_deg, double duration,
                               const std::vector<std::string>& reflexes, double swing_threshold_deg,
                               const std::string& integrator, double accuracy,
                               double output_interval, const std::string& clamp) {
    const ModelSpec spec = withReflexes(model, reflexes, clamp);
    PendulumDropOptions options;
    options.release_rad = release_deg * kDeg;
    options.duration_s = duration;
    options.swing_threshold_rad = swing_threshold_deg * kDeg;
    options.simulation = clinicalOptions(integrator, accuracy, output_interval);
    PendulumDropResult test;
    {
        py::gil_scoped_release release;
        test = runPendulumDrop(spec, options);
    }
    py::dict result;
    for (auto* run : {&test.passive, &test.reflex}) {
        py::dict measures;
        measures["first_swing_deg"] = run->first_swing_rad / kDeg;
        measures["first_reversal_deg"] = run->first_reversal_angle_rad / kDeg;
        measures["swings"] = run->num_swings;
        measures["resting_angle_deg"] = run->resting_angle_rad / kDeg;
        measures["result"] = std::make_shared<Result>(Result{std::move(run->result)});
        result[run == &test.passive ? "passive" : "reflex"] = measures;
    }
    return result;
}

} // namespace

void bindClinicalTests(py::module_& m) {
    m.def("stretch_test", &runPythonClinicalStretch, py::arg("model"),
          py::arg("speeds") = std::vector<double>(ClinicalStretchDefaults::speeds_degps.begin(),
                                                  ClinicalStretchDefaults::speeds_degps.end()),
          py::arg("from_") = ClinicalStretchDefaults::from_deg,
          py::arg("to") = ClinicalStretchDefaults::to_deg,
          py::arg("reflexes") = std::vector<std::string>{},
          py::arg("hold_before") = ClinicalStretchDefaults::hold_before_s,
          py::arg("hold_after") = ClinicalStretchDefaults::hold_after_s,
          py::arg("corner") = ClinicalStretchDefaults::corner_s, py::arg("gravity") = false,
          py::arg("onset_threshold") = ClinicalStretchDefaults::onset_threshold,
          py::arg("integrator") = toString(kDefaultIntegrator),
          py::arg("accuracy") = kDefaultAccuracy,
          py::arg("output_interval") = kClinicalTestOutputInterval_s,
          py::arg("clamp_excitation") = "none",
          "The virtual clinical stretch test, as `musclesim stretch` runs it (its --help says "
          "what each setting does); the GIL released. Returns per speed (arrays): speed_degps, "
          "onset_time [s], onset_angle_deg, onset_in_constant_speed, peak_reflex_torque, "
          "peak_reflex_torque_angle_deg, plateau_reflex_torque, peak_resistance, "
          "peak_passive_resistance [N m]; the regression: tsrt_deg, slope_s, r_squared, "
          "regression_trials; and trials: per speed the passive and reflex Results and the "
          "reflex_torque, resistance and passive_resistance per row.");
    m.def("pendulum_test", &runPythonPendulumDrop, py::arg("model"), py::arg("release"),
          py::arg("duration") = PendulumDropDefaults::duration_s,
          py::arg("reflexes") = std::vector<std::string>{},
          py::arg("swing_threshold") = PendulumDropDefaults::swing_threshold_deg,
          py::arg("integrator") = toString(kDefaultIntegrator),
          py::arg("accuracy") = kDefaultAccuracy,
          py::arg("output_interval") = kClinicalTestOutputInterval_s,
          py::arg("clamp_excitation") = "none",
          "The pendulum (drop) test, as `musclesim pendulum` runs it; the GIL released. Returns "
          "{'passive': ..., 'reflex': ...}, each with first_swing_deg, first_reversal_deg, "
          "swings, resting_angle_deg and its Result.");
}

} // namespace musclesim::python
