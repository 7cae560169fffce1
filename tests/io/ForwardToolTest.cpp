// The forward tool (io/ForwardTool.h) against OpenSim 4.5.2's 3 s run of arm26 without wraps
// (data/arm26/arm26_nowrap_steps.csv, integrator accuracy 1e-9), its setup, states-file and
// ControlSet rules, and its refusals.

#include "support/CsvTable.h"
#include "support/TempFolder.h"

#include "musclesim/io/ControlsFile.h"
#include "musclesim/io/ForwardTool.h"
#include "musclesim/io/Sto.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>

namespace musclesim {
namespace {

const char* const kMuscles[] = {"TRIlong", "TRIlat", "TRImed", "BIClong", "BICshort", "BRA"};

struct SetupText {
    std::string model_file;
    double initial_time_s = 0.0;
    double final_time_s = 3.0;
    double tolerance = 1e-9;
    bool equilibrate = true;
    std::string states_file;
    std::string controllers; ///< the <objects> of the tool's ControllerSet
    std::string extra;       ///< more properties
};

std::string writeSetup(const test::TempFolder& folder, const SetupText& s,
                       const std::string& name = "setup.xml") {
    const std::string path = folder.file(name);
    std::ofstream out(path);
    out << "<?xml version=\"1.0\" encoding=\"UTF-8\" ?>\n<OpenSimDocument Version=\"40600\">\n"
        << "<ForwardTool name=\"arm26\">\n<model_file>" << s.model_file << "</model_file>\n"
        << "<results_directory>Results</results_directory>\n<initial_time>" << s.initial_time_s
        << "</initial_time>\n<final_time>" << s.final_time_s << "</final_time>\n"
        << "<solve_for_equilibrium_for_auxiliary_states>" << (s.equilibrate ? "true" : "false")
        << "</solve_for_equilibrium_for_auxiliary_states>\n<integrator_error_tolerance>"
        << s.tolerance << "</integrator_error_tolerance>\n"
        << "<ControllerSet name=\"Controllers\"><objects>" << s.controllers
        << "</objects><groups /></ControllerSet>\n<states_file>" << s.states_file
        << "</states_file>\n"
        << s.extra << "</ForwardTool>\n</OpenSimDocument>\n";
    return path;
}

/// OpenSim's column in the reference table for one of our state paths.
std::string referenceColumn(const std::string& path) {
    // "/jointset/r_elbow/r_elbow_flex/value" -> "r_elbow_flex"; ".../speed" ->
    // "r_elbow_flex.speed";
    // "/forceset/BRA/activation" -> "BRA.activation"
    std::vector<std::string> parts;
    for (std::size_t start = 1, slash; start <= path.size(); start = slash + 1) {
        slash = path.find('/', start);
        slash = slash == std::string::npos ? path.size() : slash;
        parts.push_back(path.substr(start, slash - start));
    }
    if (parts[0] == "jointset") {
        return parts[3] == "value" ? parts[2] : parts[2] + ".speed";
    }
    return parts[1] + "." + parts[2];
}

/// The bound of one state against OpenSim's 1e-9 run: ~10x the worst the whole-run comparison
/// measures (simulation/Arm26ReferenceTest.cpp says why each is what it is).
double boundFor(const std::string& path) {
    if (path.find("r_shoulder_elev/value") != std::string::npos)
        return 5e-7;
    if (path.find("r_elbow_flex/value") != std::string::npos)
        return 4e-7;
    if (path.find("r_shoulder_elev/speed") != std::string::npos)
        return 8e-6;
    if (path.find("r_elbow_flex/speed") != std::string::npos)
        return 2e-5;
    if (path.find("/activation") != std::string::npos)
        return 2e-9;
    return 4e-8; // fiber lengths
}

std::size_t referenceRowAt(const test::CsvTable& reference, double t_s) {
    const auto time = reference.getColumn("time");
    for (std::size_t k = 0; k < time.size(); ++k) {
        if (std::abs(time[k] - t_s) < 1e-12) {
            return k;
        }
    }
    throw std::runtime_error("no reference row at t = " + std::to_string(t_s));
}

/// Worst |ours - OpenSim's| / bound over every state of `row` of our run at reference row `k`.
void expectStatesMatchReference(const io::ForwardToolRun& run, std::size_t row,
                                const test::CsvTable& reference, std::size_t k) {
    for (std::size_t c = 0; c < run.state_names.size(); ++c) {
        const std::string& path = run.state_names[c];
        const double theirs = reference.getColumn(referenceColumn(path))[k];
        const double ours = run.states.rows[row][c + 1];
        EXPECT_LE(std::abs(ours - theirs), boundFor(path))
            << path << " at t = " << run.states.rows[row][0];
        std::cout << "[ measured ] " << path << " at t = " << run.states.rows[row][0]
                  << ": |error| " << std::abs(ours - theirs) << "\n";
    }
}

TEST(ForwardTool, RunsArm26FromItsSetupAsOpenSimDid) {
    test::TempFolder folder("forward");
    SetupText s;
    s.model_file = test::dataPath("arm26/arm26_nowrap_steps.osim");
    const io::ForwardSetup setup = io::readForwardSetup(writeSetup(folder, s));
    const io::ForwardToolRun run = io::runForwardTool(setup);
    ASSERT_TRUE(run.simulation.completed) << run.simulation.failure_message;
    // Every step recorded: the initial state, each accepted step, the end once.
    EXPECT_EQ(run.states.rows.size(),
              static_cast<std::size_t>(run.simulation.statistics.steps_taken) + 1);
    EXPECT_EQ(run.states.rows.front()[0], 0.0);
    EXPECT_EQ(run.states.rows.back()[0], 3.0);
    ASSERT_EQ(run.state_names.size(), 16u); // 2 coordinates x (q, u) + 6 muscles x 2
    EXPECT_EQ(run.state_names[0], "/jointset/r_shoulder/r_shoulder_elev/value");
    EXPECT_EQ(run.state_names[15], "/forceset/BRA/fiber_length");
    const auto reference = test::CsvTable::read(test::dataPath("arm26/arm26_nowrap_steps.csv"));
    expectStatesMatchReference(run, 0, reference, 0);
    expectStatesMatchReference(run, run.states.rows.size() - 1, reference,
                               reference.getNumRows() - 1);
    // The controls are the model's PrescribedController's, at each recorded time.
    ASSERT_EQ(run.controls.labels.size(), 7u);
    EXPECT_EQ(run.controls.labels[6], "BRA");
    EXPECT_EQ(run.controls.rows.back()[6], reference.getColumn("BRA.control").back());
}

/// A states file of OpenSim's reference run at its rows `times`, with labels `label` makes.
std::string writeStatesFile(const test::TempFolder& folder, const std::string& name,
                            const test::CsvTable& reference, const std::vector<double>& times,
                            const std::vector<std::string>& paths,
                            std::string (*label)(const std::string&)) {
    const std::string path = folder.file(name);
    std::ofstream out(path);
    out.precision(17);
    out << "states\nversion=1\nnRows=" << times.size() << "\nnColumns=" << paths.size() + 1
        << "\ninDegrees=no\nendheader\ntime";
    for (const std::string& p : paths) {
        out << "\t" << label(p);
    }
    out << "\n";
    for (double t : times) {
        const std::size_t k = referenceRowAt(reference, t);
        out << t;
        for (const std::string& p : paths) {
            out << "\t" << reference.getColumn(referenceColumn(p))[k];
        }
        out << "\n";
    }
    return path;
}

std::string fullPath(const std::string& path) {
    return path;
}
std::string openSim3Name(const std::string& path) {
    const std::string c =
        referenceColumn(path); // "r_elbow_flex", "r_elbow_flex.speed", "BRA.activation"
    const auto dot = c.find(".speed");
    return dot == std::string::npos ? c : c.substr(0, dot) + "_u";
}

TEST(ForwardTool, StartsFromTheStatesFilesRowAtOrBeforeTheInitialTime) {
    test::TempFolder folder("forward_states");
    const auto reference = test::CsvTable::read(test::dataPath("arm26/arm26_nowrap_steps.csv"));
    SetupText s;
    s.model_file = test::dataPath("arm26/arm26_nowrap_steps.osim");
    s.equilibrate = false;    // the file's fiber lengths, raw, as OpenSim's run had them
    s.initial_time_s = 1.505; // between the file's rows: the row at 1.5 s is taken
    const io::ForwardToolRun names =
        io::runForwardTool(io::readForwardSetup(writeSetup(folder, [&] {
            SetupText t = s;
            t.final_time_s = 0.01;
            t.initial_time_s = 0.0;
            return t;
        }())));
    s.states_file = writeStatesFile(folder, "states4.sto", reference, {1.0, 1.5, 2.0},
                                    names.state_names, fullPath);
    const io::ForwardToolRun run =
        io::runForwardTool(io::readForwardSetup(writeSetup(folder, s, "setup4.xml")));
    ASSERT_TRUE(run.simulation.completed) << run.simulation.failure_message;
    EXPECT_EQ(run.initial_time_s, 1.5);
    EXPECT_EQ(run.states.rows.front()[0], 1.5);
    expectStatesMatchReference(run, 0, reference, referenceRowAt(reference, 1.5));
    expectStatesMatchReference(run, run.states.rows.size() - 1, reference,
                               referenceRowAt(reference, 3.0));

    // The same states under OpenSim 3.x's names (r_elbow_flex, r_elbow_flex_u, BRA.activation)
    // give the same run to the last bit.
    s.states_file = writeStatesFile(folder, "states3.sto", reference, {1.0, 1.5, 2.0},
                                    names.state_names, openSim3Name);
    const io::ForwardToolRun run3 =
        io::runForwardTool(io::readForwardSetup(writeSetup(folder, s, "setup3.xml")));
    EXPECT_EQ(run3.states.rows, run.states.rows);
}

TEST(ForwardTool, FindsStateColumnsByOpenSimsRulesInOrder) {
    const std::string q = "/jointset/r_elbow/r_elbow_flex/value";
    EXPECT_EQ(io::findStateColumn({"time", q}, q), 1u);
    EXPECT_EQ(io::findStateColumn({"time", "r_elbow/r_elbow_flex/value"}, q), 1u);
    EXPECT_EQ(io::findStateColumn({"time", "r_elbow_flex"}, q), 1u);
    EXPECT_EQ(
        io::findStateColumn({"time", "r_elbow_flex_u"}, "/jointset/r_elbow/r_elbow_flex/speed"),
        1u);
    EXPECT_EQ(io::findStateColumn({"time", "BRA.fiber_length"}, "/forceset/BRA/fiber_length"), 1u);
    // The full path wins over a shorter form, a shorter path over a 3.x name.
    EXPECT_EQ(io::findStateColumn({"time", "r_elbow_flex", "r_elbow_flex/value", q}, q), 3u);
    EXPECT_EQ(io::findStateColumn({"time", "r_elbow_flex", "r_elbow_flex/value"}, q), 2u);
    // Another coordinate's name is not this one's.
    EXPECT_EQ(io::findStateColumn({"time", "r_shoulder_elev"}, q), 2u);
}

/// A ControlSet .xml driving every muscle with the reference run's own controls, one node per
/// `every` ms row.
std::string writeControlSet(const test::TempFolder& folder, const test::CsvTable& reference) {
    const std::string path = folder.file("controls.xml");
    std::ofstream out(path);
    out.precision(17);
    out << "<?xml version=\"1.0\" encoding=\"UTF-8\" ?>\n<OpenSimDocument Version=\"20302\">\n"
           "<ControlSet name=\"steps\"><objects>\n";
    const auto time = reference.getColumn("time");
    for (const char* m : kMuscles) {
        const auto u = reference.getColumn(std::string(m) + ".control");
        out << "<ControlLinear name=\"" << m << ".excitation\"><is_model_control>true"
            << "</is_model_control><extrapolate>true</extrapolate><default_min>0</default_min>"
            << "<default_max>1</default_max><filter_on>false</filter_on><use_steps>false"
            << "</use_steps><x_nodes>\n";
        for (std::size_t k = 0; k < time.size(); ++k) {
            out << "<ControlLinearNode><t>" << time[k] << "</t><value>" << u[k]
                << "</value></ControlLinearNode>\n";
        }
        out << "</x_nodes><min_nodes /><max_nodes /><kp>100</kp><kv>20</kv></ControlLinear>\n";
    }
    out << "</objects><groups /></ControlSet>\n</OpenSimDocument>\n";
    return path;
}

/// A copy of the model file at `path` without its ControllerSet.
std::string withoutControllers(const test::TempFolder& folder, const std::string& path) {
    std::ifstream in(path);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto begin = text.find("<ControllerSet");
    const std::string end_tag = "</ControllerSet>";
    const auto end = text.find(end_tag);
    if (begin == std::string::npos || end == std::string::npos) {
        throw std::runtime_error(path + " has no ControllerSet");
    }
    text.erase(begin, end + end_tag.size() - begin);
    const std::string copy = folder.file("model_without_controllers.osim");
    std::ofstream(copy) << text;
    return copy;
}

TEST(ForwardTool, ControlSetNodesDriveTheMusclesAsOpenSimsStepsDid) {
    test::TempFolder folder("forward_controls");
    const auto reference = test::CsvTable::read(test::dataPath("arm26/arm26_nowrap_steps.csv"));
    writeControlSet(folder, reference);
    SetupText s;
    s.model_file = withoutControllers(folder, test::dataPath("arm26/arm26_nowrap_steps.osim"));
    s.controllers = "<ControlSetController name=\"c\"><enabled>true</enabled>"
                    "<controls_file>controls.xml</controls_file></ControlSetController>";
    // The smooth steps sampled every 10 ms and joined by lines differ from them by up to
    // h^2/8 max|u''| = 1e-4/8 * 37.5 = 4.7e-4 (u'' of OpenSim's StepFunction rising by 0.25
    // over 0.2 s). Measured against OpenSim's run, at the end of each step's rise (0.7 s,
    // 1.7 s) and at the end: coordinates 2.4e-4 rad, speeds 5.4e-3 rad/s, activations 1.2e-4,
    // fiber lengths 1.1e-5 m (a muscle driven by another's controls would be off by ~0.1); the
    // bounds are ~10x.
    const auto bound = [](const std::string& path) {
        if (path.find("/value") != std::string::npos)
            return 2.5e-3;
        if (path.find("/speed") != std::string::npos)
            return 6e-2;
        if (path.find("/activation") != std::string::npos)
            return 1.2e-3;
        return 1.2e-4;
    };
    for (double t_end_s : {0.7, 1.7, 3.0}) {
        s.final_time_s = t_end_s;
        const io::ForwardToolRun run =
            io::runForwardTool(io::readForwardSetup(writeSetup(folder, s)));
        ASSERT_TRUE(run.simulation.completed) << run.simulation.failure_message;
        const std::size_t k = referenceRowAt(reference, t_end_s);
        for (std::size_t c = 0; c < run.state_names.size(); ++c) {
            const double theirs = reference.getColumn(referenceColumn(run.state_names[c]))[k];
            const double error = std::abs(run.states.rows.back()[c + 1] - theirs);
            std::cout << "[ measured ] " << run.state_names[c] << " at " << t_end_s
                      << " s: |error| " << error << "\n";
            EXPECT_LE(error, bound(run.state_names[c])) << run.state_names[c] << " at " << t_end_s;
        }
    }
    s.final_time_s = 3.0;
    const io::ForwardToolRun run = io::runForwardTool(io::readForwardSetup(writeSetup(folder, s)));
    // The controls written are the nodes' lines at each recorded time (OpenSim's
    // ControlLinear: v_j + ((v_j+1 - v_j) / (t_j+1 - t_j)) (t - t_j) on [t_j, t_j+1]).
    const auto times = reference.getColumn("time");
    const auto nodes = reference.getColumn("BRA.control");
    for (const std::vector<double>& row : run.controls.rows) {
        const double t = row[0];
        std::size_t j = static_cast<std::size_t>(std::upper_bound(times.begin(), times.end(), t) -
                                                 times.begin());
        j = std::min(std::max<std::size_t>(j, 1), times.size() - 1) - 1;
        const double line =
            nodes[j] + ((nodes[j + 1] - nodes[j]) / (times[j + 1] - times[j])) * (t - times[j]);
        EXPECT_NEAR(row[6], line, 1e-15) << "t = " << t; // the same operations: rounding only
    }
}

TEST(ForwardTool, WritesOpenSimsThreeFiles) {
    test::TempFolder folder("forward_files");
    SetupText s;
    s.model_file = test::dataPath("arm26/arm26_nowrap_steps.osim");
    s.final_time_s = 0.2;
    s.tolerance = 1e-5;
    const io::ForwardSetup setup = io::readForwardSetup(writeSetup(folder, s));
    EXPECT_EQ(setup.results_directory, folder.file("Results"));
    const io::ForwardToolRun run = io::runForwardTool(setup);
    const auto files = io::writeForwardToolResults(setup, run);
    ASSERT_EQ(files.size(), 3u);
    const io::StoTable states = io::readSto(folder.file("Results/arm26_states.sto"));
    EXPECT_EQ(states.name, "arm26_states");
    EXPECT_EQ(states.labels.size(), 17u);
    ASSERT_EQ(states.rows.size(), run.states.rows.size());
    // 8 decimals: every value within half a unit of the 8th.
    for (std::size_t r = 0; r < states.rows.size(); ++r) {
        for (std::size_t c = 0; c < 17; ++c) {
            EXPECT_LE(std::abs(states.rows[r][c] - run.states.rows[r][c]), 0.5e-8 + 1e-15);
        }
    }
    const io::StoTable degrees = io::readSto(folder.file("Results/arm26_states_degrees.mot"));
    EXPECT_EQ(degrees.getMetadata("inDegrees"), "yes");
    const std::size_t elbow = degrees.findColumn("/jointset/r_elbow/r_elbow_flex/value");
    EXPECT_NEAR(degrees.rows.back()[elbow], run.states.rows.back()[elbow] * 180.0 / M_PI, 0.5e-8);
    const std::size_t bra = degrees.findColumn("/forceset/BRA/fiber_length");
    EXPECT_NEAR(degrees.rows.back()[bra], run.states.rows.back()[bra], 0.5e-8); // not an angle
    const io::StoTable controls = io::readSto(folder.file("Results/arm26_controls.sto"));
    EXPECT_EQ(controls.name, "controls");
    EXPECT_EQ(controls.labels[1], "TRIlong");
}

TEST(ForwardTool, ReadsOpenSim2SetupsAsTheirOwnToolDoes) {
    // OpenSim 2.x's layout of the same setup as models/arm26_Setup_Forward.xml (OpenSim's own
    // Forward example is written so): padded values, isDisabled and an empty actuator_list in
    // the controller, the external-loads kinematics elements of that time, a disabled second
    // controller. The same run to the last bit.
    test::TempFolder folder("forward_2x");
    const std::string models = test::modelPath("");
    const std::string path = folder.file("setup_2x.xml");
    std::ofstream(path)
        << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<OpenSimDocument Version=\"20302\">\n"
        << "<ForwardTool name=\"arm26\">\n<model_file> " << models << "/arm26_nowrap.osim "
        << "</model_file>\n<replace_force_set> false </replace_force_set>\n"
        << "<force_set_files> </force_set_files>\n<results_directory> Results "
        << "</results_directory>\n<output_precision> 8 </output_precision>\n"
        << "<initial_time>       0.00000000 </initial_time>\n"
        << "<final_time>       1.00000000 </final_time>\n"
        << "<solve_for_equilibrium_for_auxiliary_states> true "
        << "</solve_for_equilibrium_for_auxiliary_states>\n"
        << "<maximum_number_of_integrator_steps> 30000 </maximum_number_of_integrator_steps>\n"
        << "<maximum_integrator_step_size>       1.00000000 </maximum_integrator_step_size>\n"
        << "<minimum_integrator_step_size>       0.00000001 </minimum_integrator_step_size>\n"
        << "<integrator_error_tolerance>       0.00001000 </integrator_error_tolerance>\n"
        << "<AnalysisSet name=\"Analyses\"><objects/><groups/></AnalysisSet>\n"
        << "<ControllerSet name=\"Controllers\"><objects>\n"
        << "<ControlSetController><isDisabled> false </isDisabled><actuator_list> "
        << "</actuator_list><controls_file> " << models << "/arm26_controls.xml "
        << "</controls_file></ControlSetController>\n"
        << "<ControlSetController><isDisabled> true </isDisabled><actuator_list> BRA "
        << "</actuator_list><controls_file> absent.xml </controls_file></ControlSetController>\n"
        << "</objects><groups/></ControllerSet>\n"
        << "<external_loads_file> </external_loads_file>\n"
        << "<external_loads_model_kinematics_file> </external_loads_model_kinematics_file>\n"
        << "<lowpass_cutoff_frequency_for_load_kinematics>      -1.00000000 "
        << "</lowpass_cutoff_frequency_for_load_kinematics>\n"
        << "<states_file> " << models << "/arm26_initial_states.sto </states_file>\n"
        << "<use_specified_dt> false </use_specified_dt>\n</ForwardTool>\n</OpenSimDocument>\n";
    const io::ForwardSetup old_setup = io::readForwardSetup(path);
    EXPECT_EQ(old_setup.num_controllers, 1);
    EXPECT_EQ(old_setup.maximum_number_of_integrator_steps, 30000);
    const io::ForwardToolRun old_run = io::runForwardTool(old_setup);
    const io::ForwardToolRun run =
        io::runForwardTool(io::readForwardSetup(test::modelPath("arm26_Setup_Forward.xml")));
    ASSERT_TRUE(run.simulation.completed) << run.simulation.failure_message;
    EXPECT_EQ(old_run.states.rows, run.states.rows);
    EXPECT_EQ(old_run.controls.rows, run.controls.rows);
}

/// The message of what `f` throws ("" if nothing).
template <class F> std::string errorOf(F&& f) {
    try {
        f();
    } catch (const std::exception& e) {
        return e.what();
    }
    return "";
}

TEST(ForwardTool, RefusesWhatItCannotRunNamingIt) {
    test::TempFolder folder("forward_refusals");
    SetupText s;
    s.model_file = test::dataPath("arm26/arm26_nowrap_steps.osim");
    s.final_time_s = 0.05;
    auto run = [&](const SetupText& t) {
        return errorOf([&] { io::runForwardTool(io::readForwardSetup(writeSetup(folder, t))); });
    };
    SetupText t = s;
    t.controllers = "<ControlSetController><controls_file>c.xml</controls_file>"
                    "</ControlSetController>";
    {
        std::ofstream(folder.file("c.xml"))
            << "<ControlSet><objects><ControlLinear name=\"deltoid.excitation\"><x_nodes>"
               "<ControlLinearNode><t>0</t><value>0.1</value></ControlLinearNode></x_nodes>"
               "</ControlLinear></objects></ControlSet>";
    }
    EXPECT_NE(run(t).find("actuator 'deltoid'"), std::string::npos) << run(t);
    t = s;
    t.states_file = "partial.sto";
    std::ofstream(folder.file("partial.sto"))
        << "version=1\nnRows=1\nnColumns=2\ninDegrees=no\nendheader\ntime\tr_elbow_flex\n0\t1\n";
    const std::string missing = run(t);
    EXPECT_NE(missing.find("/jointset/r_shoulder/r_shoulder_elev/value"), std::string::npos)
        << missing;
    EXPECT_NE(missing.find("--allow-missing-states"), std::string::npos) << missing;
    std::ofstream(folder.file("degrees.sto"))
        << "version=1\nnRows=1\nnColumns=2\ninDegrees=yes\nendheader\ntime\tr_elbow_flex\n0\t1\n";
    t.states_file = "degrees.sto";
    EXPECT_NE(run(t).find("inDegrees=yes"), std::string::npos) << run(t);
    std::ofstream(folder.file("nan.sto"))
        << "version=1\nnRows=1\nnColumns=2\ninDegrees=no\nendheader\ntime\tr_elbow_flex\n0\tnan\n";
    t.states_file = "nan.sto";
    EXPECT_NE(run(t).find("r_elbow_flex = nan at t = 0 s"), std::string::npos) << run(t);
    t = s;
    t.final_time_s = 1e7; // at most 1 s a step: 1e7 rows, more than the tool keeps
    EXPECT_NE(run(t).find("at least 1e+07 steps"), std::string::npos) << run(t);
    t = s;
    t.extra = "<use_specified_dt>true</use_specified_dt>";
    EXPECT_NE(run(t).find("use_specified_dt"), std::string::npos);
    t = s;
    t.extra = "<AnalysisSet><objects><Kinematics name=\"k\" /></objects></AnalysisSet>";
    EXPECT_NE(run(t).find("Kinematics 'k'"), std::string::npos) << run(t);
    t = s;
    t.tolerance = 2.0;
    EXPECT_NE(run(t).find("integrator_error_tolerance = 2"), std::string::npos) << run(t);
    t = s;
    t.extra = "<frobnicate>1</frobnicate>";
    EXPECT_NE(run(t).find("frobnicate"), std::string::npos) << run(t);
    t = s;
    t.model_file = "absent.osim";
    EXPECT_NE(run(t).find("absent.osim"), std::string::npos) << run(t);
}

TEST(ForwardTool, StartsMissingStatesFromTheModelsDefaultsWhenAllowed) {
    test::TempFolder folder("forward_missing");
    SetupText s;
    s.model_file = test::dataPath("arm26/arm26_nowrap_steps.osim");
    s.final_time_s = 0.05;
    s.equilibrate = false;
    s.states_file = "partial.sto";
    std::ofstream(folder.file("partial.sto"))
        << "version=1\nnRows=1\nnColumns=2\ninDegrees=no\nendheader\ntime\tr_elbow_flex\n0\t0.7\n";
    io::ForwardToolOptions options;
    options.allow_missing_states = true;
    const io::ForwardToolRun run =
        io::runForwardTool(io::readForwardSetup(writeSetup(folder, s)), options);
    EXPECT_EQ(run.missing_states.size(), 15u);
    EXPECT_EQ(run.states.rows.front()[3], 0.7);  // the file's elbow angle
    EXPECT_EQ(run.states.rows.front()[1], 0.0);  // the shoulder's default
    EXPECT_EQ(run.states.rows.front()[5], 0.05); // TRIlong's default_activation (Thelen's)
}

} // namespace
} // namespace musclesim
