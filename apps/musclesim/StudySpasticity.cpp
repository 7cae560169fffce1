#include "StudySpasticity.h"

#include "Provenance.h"
#include "StretchReport.h"
#include "musclesim/io/Plot.h"
#include "musclesim/io/ResultTable.h"
#include "musclesim/model/ArmModels.h"
#include "musclesim/simulation/ClinicalStretch.h"
#include "musclesim/simulation/TrajectoryStatistics.h"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace musclesim::app {

namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kSpasticThreshold_deg = 85.0, kHealthyThreshold_deg = -20.0;

/// The study's arm with a biceps whose TSRT reflex has threshold λ.
ModelSpec withStretchReflex(ModelSpec arm, double threshold_deg) {
    StretchThresholdLaw::Parameters p;
    p.coordinate = arm.findUnlockedJoint("", "study").coordinate_name;
    p.stretch_sign = -1.0; // extending the elbow stretches the biceps
    p.threshold_rad = threshold_deg * kDeg;
    p.velocity_sensitivity_s = 0.25;
    p.gain = 1.0;
    for (MuscleSpec& muscle : arm.muscles) {
        muscle.reflexes.push_back({"tsrt", std::make_shared<StretchThresholdLaw>(p), 0.03});
    }
    arm.setEveryExcitationClamp(ExcitationClamp::ZeroToOne);
    return arm;
}

struct Biceps {
    const char* name = "";
    double threshold_deg = 0.0;
    SimulationResult result;
};

io::Figure sideBySide(const std::vector<Biceps>& runs) {
    io::Figure figure;
    figure.title = "Simulation 1 with a healthy and a spastic biceps (TSRT reflex, 30 ms delay)";
    figure.x_label = "time [s]";
    figure.panels = {
        {"excitation (control + reflex)", {}}, {"elbow angle [deg]", {}}, {"fiber force [N]", {}}};
    for (const Biceps& b : runs) {
        const Trajectory& t = b.result.trajectory;
        const auto time = t.getColumn("time");
        auto angle = t.getColumn("elbow_angle");
        for (double& v : angle) {
            v /= kDeg;
        }
        char label[64];
        std::snprintf(label, sizeof label, "%s (TSRT %g deg)", b.name, b.threshold_deg);
        figure.panels[0].series.push_back({label, time, t.getColumn("excitation")});
        figure.panels[1].series.push_back({label, time, angle});
        figure.panels[2].series.push_back({label, time, t.getColumn("fiber_force")});
    }
    return figure;
}

std::string runsTable(const std::vector<Biceps>& runs) {
    std::ostringstream out;
    out << "| biceps | min elbow angle | max elbow angle | final angle (10 s) | max fiber force | "
           "max reflex excitation |\n|---|---|---|---|---|---|\n";
    char line[256];
    for (const Biceps& b : runs) {
        const Trajectory& t = b.result.trajectory;
        if (!b.result.completed || t.getNumRows() == 0) {
            out << "| " << b.name << " | stopped at t = " << b.result.stopped_at_s
                << " s | | | | |\n";
            continue;
        }
        const ColumnExtremes angle = findExtremes(t, "elbow_angle");
        const ColumnExtremes force = findExtremes(t, "fiber_force");
        const ColumnExtremes reflex = findExtremes(t, "reflex_tsrt");
        std::snprintf(line, sizeof line,
                      "| %s (TSRT %g°) | %.2f° at %.2f s | %.2f° at %.2f s | %.2f° | %.2f N at "
                      "%.2f s | %.3f at %.2f s |\n",
                      b.name, b.threshold_deg, angle.minimum / kDeg, angle.minimum_time_s,
                      angle.maximum / kDeg, angle.maximum_time_s,
                      t.getColumn("elbow_angle").back() / kDeg, force.maximum, force.maximum_time_s,
                      reflex.maximum, reflex.maximum_time_s);
        out << line;
    }
    return out.str();
}

} // namespace

SpasticityReport runStudySpasticity(const ModelSpec& arm, const StudyOptions& options,
                                    const std::filesystem::path& directory) {
    SpasticityReport report;
    SimulationOptions simulation;
    simulation.accuracy = options.accuracy;
    simulation.integrator = options.integrator;
    simulation.output_interval_s = options.output_interval_s;

    ModelSpec sim1 = arm;
    sim1.setEveryExcitation(std::make_shared<StepExcitation>(studyExcitation(1)));
    if (options.activation_formulation) {
        sim1.setEveryActivationFormulation(*options.activation_formulation);
    }
    std::vector<Biceps> runs(2);
    runs[0].name = "healthy";
    runs[0].threshold_deg = kHealthyThreshold_deg;
    runs[1].name = "spastic";
    runs[1].threshold_deg = kSpasticThreshold_deg;
    for (Biceps& b : runs) {
        const BuiltModel model(withStretchReflex(sim1, b.threshold_deg));
        b.result = simulate(model, simulation);
        const std::string file = std::string("study_sim1_") + b.name + ".csv";
        io::writeResultTable(b.result, (directory / file).string(), file);
        report.written.push_back(file);
        report.completed = report.completed && b.result.completed;
    }
    io::renderPng(sideBySide(runs), (directory / "study_spasticity.png").string());
    report.written.push_back("study_spasticity.png");

    // The clinic's view of the spastic biceps: the stretch test on the study's arm.
    ClinicalStretchOptions stretch;
    stretch.simulation = simulation;
    stretch.simulation.output_interval_s = 0.005;
    ModelSpec spastic = withStretchReflex(arm, kSpasticThreshold_deg);
    if (options.activation_formulation) {
        spastic.setEveryActivationFormulation(*options.activation_formulation);
    }
    const ClinicalStretchResult test = runClinicalStretch(spastic, stretch);
    const std::string title = "Stretch test of the study's arm, spastic biceps (TSRT 85 deg)";
    for (const std::string& path :
         writeStretchReport(test, directory, "study_stretch", "csv", title).written) {
        report.written.push_back(std::filesystem::path(path).filename().string());
    }
    report.completed = report.completed && test.completed();

    std::ostringstream md;
    md << "\n## Spasticity: simulation 1 with a healthy and a spastic biceps\n\n"
       << "Both biceps have a tonic stretch reflex (TSRT law u = max(0, λ − q − μ·q̇) per rad, "
          "μ 0.25 s, 30 ms delay, the summed excitation clamped to [0, 1]); they differ in its "
          "threshold λ: 85° for the spastic one (severe: stroke subjects measure 33-88°; "
          "simulation "
          "1's arm never extends below 79°, so a lower threshold would never act in it), −20° "
          "(outside the joint's range, as in healthy subjects) for the healthy one. Figure: "
          "study_spasticity.png.\n\n"
       << runsTable(runs) << "\n"
       << "##" // the stretch summary's heading, one level down inside this section
       << formatStretchSummary(test, "The spastic biceps' stretch test (study_stretch_*)");
    report.markdown = md.str();
    return report;
}

} // namespace musclesim::app
