// The musclesim command line as a user meets it: each option of `run`, --help, the error paths
// with their messages, a mid-run failure that keeps its rows, and `study`'s results folder.

#include "support/AppInvocation.h"
#include "support/Convergence.h"
#include "support/CsvTable.h"
#include "support/TempFolder.h"

#include "musclesim/base/NumberText.h"
#include "musclesim/io/Plot.h"
#include "musclesim/io/Sto.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/wait.h>
#include <tuple>

namespace musclesim {
namespace {

namespace fs = std::filesystem;

using test::contains;
using test::fileText;
using test::Invocation;
using ::testing::HasSubstr;
using ::testing::Not;

Invocation run(const std::string& arguments, const std::string& environment = "") {
    return test::runApp(arguments, environment);
}

class AppCli : public ::testing::Test {
protected:
    std::string path(const std::string& name) const { return m_folder.file(name); }
    static std::string model() { return test::modelPath("study_arm.osim"); }
    test::TempFolder m_folder{"cli"};
    const fs::path& m_dir = m_folder.getPath();
};

TEST_F(AppCli, HelpDocumentsEveryRunOption) {
    const Invocation help = run("run --help");
    EXPECT_EQ(help.exit_code, 0);
    for (const char* option : {"--t-end", "--output-interval", "--accuracy", "--integrator",
                               "--excitation", "--set", "--out", "--plot", "--no-equilibrate"}) {
        EXPECT_TRUE(contains(help.output, option)) << option << "\n" << help.output;
    }
    EXPECT_TRUE(contains(run("--help").output, "study"));
}

TEST_F(AppCli, RunWritesCsvWithTheReferenceColumnsAndASummary) {
    const Invocation r = run("run " + model() + " --t-end 1 --out " + path("out.csv"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_TRUE(contains(r.output, "wrote " + path("out.csv") + " (101 rows)"));
    EXPECT_TRUE(contains(r.output, "musclesim: 1 s simulated in ")) << r.output;
    EXPECT_TRUE(contains(r.output, " steps (")) << r.output;
    const auto table = test::CsvTable::read(path("out.csv"));
    const auto reference = test::CsvTable::read(test::dataPath("simulations/paper_sim1.csv"));
    EXPECT_EQ(table.getColumnNames(), reference.getColumnNames());
    EXPECT_EQ(table.getNumRows(), 101u);
}

TEST_F(AppCli, RunAtAccuracy1e9ReproducesOpenSim) {
    const Invocation r =
        run("run " + model() + " --t-end 2 --accuracy 1e-9 --out " + path("out.csv"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const auto ours = test::CsvTable::read(path("out.csv"));
    const auto reference = test::CsvTable::read(test::dataPath("simulations/paper_sim1.csv"));
    const auto angle = ours.getColumn("elbow_angle"),
               ref_angle = reference.getColumn("elbow_angle");
    const auto force = ours.getColumn("fiber_force"),
               ref_force = reference.getColumn("fiber_force");
    for (std::size_t i = 0; i < angle.size(); ++i) {
        EXPECT_NEAR(angle[i], ref_angle[i], 1e-5) << i; // a whole run's promised agreement
        EXPECT_NEAR(force[i], ref_force[i], 1e-4) << i;
    }
}

TEST_F(AppCli, TheDefaultRunStaysWithinOpenSimsOwnError) {
    // No integrator or accuracy given: auto at OpenSim's 1e-5, so bs23-rosw at its calibrated
    // tolerance (1.6e-7, AccuracyCalibration.h). Against OpenSim's accuracy-1e-9 run it
    // must do no worse than OpenSim at its own forward-tool setting 1e-5, which is what makes it a
    // fair default. That budget is OpenSim's 1e-5 run (its own .sto) against its 1e-9 run.
    const auto reference = test::CsvTable::read(test::dataPath("simulations/paper_sim1.csv"));
    const io::StoTable opensim_1e5 = io::readSto(test::dataPath("sto/paper_sim1_outputs.sto"));
    ASSERT_EQ(opensim_1e5.rows.size(), reference.getNumRows()); // both every 10 ms over 10 s
    const double budget_angle =
        test::worstDifference(opensim_1e5.getColumn("/jointset/elbow/elbow_coord_0|value"),
                              reference.getColumn("elbow_angle"));
    const double budget_force = test::worstDifference(
        opensim_1e5.getColumn("/forceset/biceps|fiber_force"), reference.getColumn("fiber_force"));
    const double budget_activation = test::worstDifference(
        opensim_1e5.getColumn("/forceset/biceps|activation"), reference.getColumn("activation"));

    const Invocation r = run("run " + model() + " --out " + path("out.csv"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const auto ours = test::CsvTable::read(path("out.csv"));
    ASSERT_EQ(ours.getNumRows(), reference.getNumRows());
    auto worst = [&](const char* column) {
        return test::worstDifference(ours.getColumn(column), reference.getColumn(column));
    };
    const double angle = worst("elbow_angle"), force = worst("fiber_force"),
                 activation = worst("activation");
    std::cout << "[ measured ] vs OpenSim at 1e-9: default run " << angle << " rad, " << force
              << " N, " << activation << "; OpenSim at 1e-5 " << budget_angle << " rad, "
              << budget_force << " N, " << budget_activation << "\n";
    EXPECT_LT(angle, budget_angle);
    EXPECT_LT(force, budget_force);
    EXPECT_LT(activation, budget_activation);
    // Measured 8.3e-8 rad, 9.4e-5 N, 7.1e-7; bounds ~10x, so a loss of the default's accuracy
    // shows long before it reaches OpenSim's budget (1.1e-7 rad, 7.7e-3 N, 5.3e-6 measured).
    EXPECT_LT(angle, 6e-7);
    EXPECT_LT(force, 7.5e-4);
    EXPECT_LT(activation, 4e-6);
}

TEST_F(AppCli, RunWritesStoWithOpenSimLabels) {
    const Invocation r = run("run " + model() + " --t-end 0.5 --out " + path("out.sto"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const io::StoTable table = io::readSto(path("out.sto"));
    EXPECT_EQ(table.labels[3], "/jointset/elbow/elbow_coord_0/value");
    EXPECT_EQ(table.labels[18], "/forceset/biceps|fiber_force");
    EXPECT_EQ(table.rows.size(), 51u);
}

TEST_F(AppCli, OptionsChangeTheRun) {
    auto lastRow = [&](const std::string& options) {
        const Invocation r = run("run " + model() + " " + options + " --out " + path("o.csv"));
        EXPECT_EQ(r.exit_code, 0) << r.output;
        const auto table = test::CsvTable::read(path("o.csv"));
        return std::make_pair(table.getNumRows(), table.getRow(table.getNumRows() - 1));
    };
    const auto base = lastRow("--t-end 1");
    const std::size_t excitation = 1, time = 0, angle = 3;
    // --output-interval: rows every 0.25 s.
    EXPECT_EQ(lastRow("--t-end 1 --output-interval 0.25").first, 5u);
    // --excitation replaces the model's step.
    EXPECT_EQ(lastRow("--t-end 1 --excitation constant:0.8").second[excitation], 0.8);
    EXPECT_DOUBLE_EQ(lastRow("--t-end 1 --excitation step:0,0.5,0.2,0.6").second[excitation], 0.6);
    // --set changes a property: a stronger biceps flexes the elbow further (1.87 vs 1.47 rad).
    EXPECT_GT(lastRow("--t-end 1 --set biceps.max_isometric_force=300").second[angle],
              base.second[angle] + 0.2);
    // --set on a coordinate's default value by path moves the start.
    EXPECT_NE(
        lastRow("--t-end 1 --set /jointset/elbow/elbow_coord_0.default_value=1.2").second[angle],
        base.second[angle]);
    // --integrator: another error-controlled method ends within its tolerance of the default.
    EXPECT_NEAR(lastRow("--t-end 1 --integrator rk-feldberg").second[angle], base.second[angle],
                1e-4);
    EXPECT_EQ(base.second[time], 1.0);
}

TEST_F(AppCli, NoEquilibrateStartsFromTheDefaultFiberLength) {
    ASSERT_EQ(
        run("run " + model() + " --t-end 0.1 --no-equilibrate --out " + path("o.csv")).exit_code,
        0);
    const auto table = test::CsvTable::read(path("o.csv"));
    // default_fiber_length 0.1 m is below l_min = 0.4441 x 0.34 m: the state starts at l_min.
    EXPECT_DOUBLE_EQ(table.getColumn("fiber_length")[0], 0.4441 * 0.34);
    ASSERT_EQ(run("run " + model() + " --t-end 0.1 --out " + path("e.csv")).exit_code, 0);
    EXPECT_NEAR(test::CsvTable::read(path("e.csv")).getColumn("fiber_length")[0],
                0.2128720913656761, 1e-9);
}

TEST_F(AppCli, PlotWritesAPng) {
    const Invocation r = run("run " + model() + " --t-end 1 --plot " + path("fig.png"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    std::ifstream png(path("fig.png"), std::ios::binary);
    char signature[8] = {};
    png.read(signature, 8);
    EXPECT_EQ(std::string(signature + 1, 3), "PNG");
}

/// A command line musclesim must refuse: its arguments, the exit code and a part of the message
/// that says what is wrong.
struct Refusal {
    std::string arguments;
    std::string message_part;
    int exit_code = 1;
};

TEST_F(AppCli, ErrorsSayWhatIsWrong) {
    std::ofstream(path("bad.osim")) << "<OpenSimDocument Version=\"40600\"><Model>\n</Modl>";
    std::ofstream(path("weld.osim"))
        << "<OpenSimDocument Version=\"40600\"><Model name=\"m\">\n<JointSet><objects>\n"
           "<WeldJoint name=\"w\"/></objects></JointSet></Model></OpenSimDocument>";
    const std::string m = model();
    fs::copy_file(m, path("copy.osim"));
    fs::create_directories(path("folder.csv"));
    const std::vector<Refusal> refusals = {
        {"run " + path("missing.osim"),
         "musclesim: error: " + path("missing.osim") + ": cannot open the model file"},
        {"run " + path("bad.osim"), path("bad.osim") + ":1: malformed XML"},
        {"run " + path("weld.osim"),
         path("weld.osim") +
             ":3: unsupported joint WeldJoint 'w' (musclesim reads PinJoint and CustomJoint)"},
        {"run " + m + " --set biceps.max_isometric_forse=1",
         "--set biceps.max_isometric_forse=1: unknown property <max_isometric_forse> in "
         "Millard2012EquilibriumMuscle 'biceps'"},
        {"run " + m + " --set biceps.max_isometric_force=strong", "is 'strong', not a number"},
        // What no animal has, refused with the range, the same in every command (it crashed,
        // ran without end, or wrote garbage with exit 0).
        {"run " + m + " --set biceps.optimal_fiber_length=1e-300",
         "optimal_fiber_length = 1e-300 is out of range; allowed: 0.0001 m to 10 m"},
        {"stretch " + m + " --set biceps.max_isometric_force=1e30",
         "max_isometric_force = 1e+30 is out of range; allowed: 0.001 N to 1e+06 N"},
        {"sweep " + m + " --grid biceps.max_isometric_force=100:1e30:2",
         "max_isometric_force = 1e+30 is out of range"},
        {"run " + m + " --set /jointset/elbow/elbow_coord_0.default_value=1e300",
         "default_value = 1e+300 rad is out of range; allowed: -1000 rad to 1000 rad"},
        {"run " + m + " --reflex toy:lag_ms=1e-300",
         "s; allowed: 0 (none) or 0.0001 s to 1000 s (a time constant)"},
        // A range error is bad input (exit 1, not CLI11's own code) and reads as a rule.
        {"run " + m + " --t-end -1", "--t-end: -1 is not allowed; it must be > 0 s"},
        {"run " + m + " --accuracy 2",
         "--accuracy: 2 is not allowed; it must be from 1e-10 to 0.001"},
        // Outside what the accuracy study calibrates: 0.1 ended the arm on the far side of the
        // joint with exit 0, 1e-20 ran the study without end.
        {"run " + m + " --accuracy 0.1", "--accuracy: 0.1 is not allowed; it must be from 1e-10"},
        {"study --accuracy 1e-20", "--accuracy: 1e-20 is not allowed; it must be from 1e-10"},
        {"run " + m + " --no-such-option", "--no-such-option"},
        {"sweep " + m + " --threads 0",
         "--threads: 0 is not allowed; it must be a whole number >= 1"},
        // A non-finite constant is refused like a non-finite step (it ran to the end with NaN).
        {"run " + m + " --t-end 0.1 --excitation constant:nan",
         "Constant: value = nan is out of range; allowed: a finite value"},
        // An output folder that does not exist is found before the run, not after it.
        {"run " + m + " --out " + path("missing/out.csv"), "--out " + path("missing/out.csv") +
                                                               ": the folder " + path("missing") +
                                                               " does not exist"},
        {"run " + m + " --plot " + path("missing/figure.png"),
         "--plot " + path("missing/figure.png") + ": the folder"},
        // The seeds' activation formulations are chosen by name; a wrong name is refused.
        {"run " + m + " --activation-formulation hill",
         "activation formulation 'hill' is not allowed"},
        {"run " + m + " --out " + path("out.txt"), "the extension must be .sto or .csv"},
        {"run " + m + " --integrator euler",
         "--integrator euler: allowed: auto, bs23-rosw, bs23, rk-merson, rk-feldberg, rk3, "
         "cpodes"},
        {"run " + m + " --excitation step:1,2", "--excitation step:1,2: allowed: step:T0,T1,U0,U1"},
        // A table no memory holds is refused before the run (a row count that overflowed wrote
        // one row and exited 0).
        {"run " + m + " --t-end 1e20", "is 1e+22 rows; a run keeps at most 10000000"},
        {"run " + m + " --output-interval 1e-9",
         "is 10000000001 rows; a run keeps at most 10000000"},
        // Messages that say what happened.
        {"runn " + m, "'runn' is not a command; the commands are run, model, sweep"},
        {"", "give a command; the commands are run, model"},
        {"run " + m_dir.string(), m_dir.string() + ": a folder, not the model file"},
        {"run /dev/zero", "/dev/zero: not a regular file (a device or a pipe)"},
        {"run " + m + " --t-end 1e400", "'1e400' is too large for a double"},
        {"run " + m + " --excitation constant:1e999", "'1e999' is too large for a double"},
        // An output never replaces an input, another output or what is not a file.
        {"run " + path("copy.osim") + " --plot " + path("copy.osim"),
         "--plot " + path("copy.osim") + ": the same file as the model"},
        {"run " + m + " --out " + path("x.csv") + " --plot " + m_dir.string() + "/./x.csv",
         "the same file as --out " + path("x.csv") + "; give each output its own file"},
        {"run " + m + " --out " + m_dir.string(), "the extension must be .sto or .csv"},
        {"run " + m + " --out " + path("folder.csv"),
         "--out " + path("folder.csv") + ": not a regular file"},
    };
    for (const Refusal& refusal : refusals) {
        SCOPED_TRACE(refusal.arguments);
        const Invocation r = run(refusal.arguments);
        EXPECT_EQ(r.exit_code, refusal.exit_code) << r.output;
        EXPECT_THAT(r.output, HasSubstr(refusal.message_part));
        EXPECT_THAT(r.output, Not(HasSubstr("simulated in"))); // refused before running
        EXPECT_LT(r.output.size(), 2000u) << "a message, not a dump";
    }
    EXPECT_EQ(fileText(path("copy.osim")), fileText(m)); // the input is as it was
}

TEST_F(AppCli, AMissingControlsFileIsRefusedWithItsLine) {
    // OpenSim would take the excitation from the file; running with zero excitation instead
    // (exit 0) would be a silent wrong answer.
    std::string text = fileText(model());
    const std::string controller = "<PrescribedController";
    const auto at = text.find(controller);
    ASSERT_NE(at, std::string::npos);
    const auto open_end = text.find('>', at);
    text.insert(open_end + 1, "\n<controls_file>excitations.sto</controls_file>");
    std::ofstream(path("controls.osim")) << text;
    const Invocation r =
        run("run " + path("controls.osim") + " --t-end 0.1 --out " + path("c.csv"));
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_FALSE(fs::exists(path("c.csv")));
    EXPECT_TRUE(contains(r.output, "controls file 'excitations.sto' is neither in the working "
                                   "folder"))
        << r.output;
    EXPECT_TRUE(contains(r.output, path("controls.osim") + ":")) << r.output; // with the line
}

TEST_F(AppCli, AGnuplotThatStopsReadingIsAnErrorWithAMessage) {
    // A gnuplot that exits at once: the app used to die of SIGPIPE (status 141, no message).
    fs::create_directories(path("bin"));
    std::ofstream(path("bin/gnuplot")) << "#!/bin/sh\n[ \"$1\" = --version ] && exit 0\nexit 7\n";
    fs::permissions(path("bin/gnuplot"), fs::perms::owner_all);
    // 10,001 rows: the script is far larger than a pipe's buffer, so the write itself fails.
    const Invocation r = run("run " + model() + " --output-interval 0.001 --out " + path("o.csv") +
                                 " --plot " + path("o.png"),
                             "PATH=" + path("bin") + ":$PATH ");
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_TRUE(contains(r.output, "musclesim: error: gnuplot failed drawing " + path("o.png")))
        << r.output;
    EXPECT_TRUE(fs::exists(path("o.csv"))); // the table was written before the figure
    EXPECT_FALSE(fs::exists(path("o.png")));
}

TEST_F(AppCli, AFigureGnuplotCouldNotWriteWholeIsAnErrorAndNothingIsLeft) {
    // A gnuplot that reports success but writes half a PNG (as on a full disk) and the rest of
    // the image to its standard output (as where it cannot open the file): musclesim said
    // "wrote", exit 0, and the image's bytes reached its own output.
    fs::create_directories(path("bin"));
    std::ofstream(path("bin/gnuplot"))
        << "#!/bin/sh\n[ \"$1\" = --version ] && exit 0\n"
           "out=$(sed -n \"s/^set output '\\(.*\\)'$/\\1/p\" | head -n 1)\n"
           "printf '\\211PNG\\r\\n\\032\\n0123456789abcdef' > \"$out\"\n"
           "printf 'IMAGE-BYTES-ON-STDOUT'\nexit 0\n";
    fs::permissions(path("bin/gnuplot"), fs::perms::owner_all);
    const Invocation r = run("run " + model() + " --t-end 0.2 --plot " + path("o.png"),
                             "PATH=" + path("bin") + ":$PATH ");
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_THAT(r.output, HasSubstr("cannot write " + path("o.png") +
                                    ": gnuplot could not write the figure whole"));
    EXPECT_THAT(r.output, Not(HasSubstr("IMAGE-BYTES-ON-STDOUT")));
    EXPECT_THAT(r.output, Not(HasSubstr("wrote " + path("o.png"))));
    for (const auto& entry : fs::directory_iterator(m_dir)) { // neither it nor a partial file
        EXPECT_EQ(entry.path().filename().string().find("o.png"), std::string::npos)
            << entry.path();
    }
}

TEST_F(AppCli, AMidRunFailureKeepsTheRowsAndSaysWhere) {
    // An absurd excitation from 0.5 s on drives the activation state to overflow: the integrator
    // cannot advance past 0.5 s.
    const Invocation r = run(
        "run " + model() + " --t-end 2 --excitation step:0.5,0.6,0.3,1e300 --out " + path("o.csv"));
    EXPECT_EQ(r.exit_code, 3);
    EXPECT_TRUE(contains(r.output, "musclesim: error: integration stopped at t = 0.5 s"))
        << r.output;
    EXPECT_TRUE(contains(r.output, "elbow_coord_0 = ")) << r.output;
    const auto table = test::CsvTable::read(path("o.csv"));
    EXPECT_EQ(table.getNumRows(), 51u); // 0, 0.01, ..., 0.5 s
    // Beside the .csv, a sidecar says where and why it stopped.
    std::ifstream sidecar(path("o.csv.error"));
    std::string marker;
    std::getline(sidecar, marker);
    EXPECT_EQ(marker.rfind("stopped at t = 0.5 s: integration stopped at t = 0.5 s", 0), 0u)
        << marker;
    // A .sto carries the same marker as a header line and stays readable.
    EXPECT_EQ(run("run " + model() + " --t-end 2 --excitation step:0.5,0.6,0.3,1e300 --out " +
                  path("o.sto"))
                  .exit_code,
              3);
    const io::StoTable sto = io::readSto(path("o.sto"));
    EXPECT_EQ(sto.rows.size(), 51u);
    EXPECT_EQ(sto.getMetadata("musclesim_incomplete").rfind("stopped at t = 0.5 s: ", 0), 0u);
    // A later complete run to the same file removes the stale sidecar.
    ASSERT_EQ(run("run " + model() + " --t-end 0.1 --out " + path("o.csv")).exit_code, 0);
    EXPECT_FALSE(fs::exists(path("o.csv.error")));
}

TEST_F(AppCli, AKilledRunLeavesNoTruncatedFile) {
    // A long run killed while it integrates must not leave a file under the final name: outputs
    // are written to a temporary name and renamed when complete. 1000 s by rk-merson take ~11 s
    // on this project's 2-core VM, 20x the 0.5 s before the kill (the default integrator now
    // finishes them, its table written, in ~0.5 s: the kill came too late in some runs).
    const std::string command = std::string(MUSCLESIM_APP) + " run " + model() +
                                " --t-end 1000 --integrator rk-merson --out " + path("long.csv") +
                                " > /dev/null 2>&1 & pid=$!; sleep 0.5; kill -9 $pid; wait $pid "
                                "2>/dev/null; true";
    ASSERT_EQ(std::system(command.c_str()), 0);
    EXPECT_FALSE(fs::exists(path("long.csv")));
    // And a finished write leaves no temporary file behind.
    ASSERT_EQ(run("run " + model() + " --t-end 0.1 --out " + path("short.csv")).exit_code, 0);
    for (const auto& entry : fs::directory_iterator(m_dir)) {
        EXPECT_EQ(entry.path().filename().string().find("short.csv.partial-"), std::string::npos)
            << entry.path();
    }
}

TEST_F(AppCli, StudyFillsTheResultsFolder) {
    const Invocation r = run("study --out-dir " + path("results"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    for (const char* file :
         {"study_sim1.sto", "study_sim2.csv", "study_sim3.png", "study_combined.png",
          "study_sim1.gif", "study_sim1_frames.png", "study_summary.md"}) {
        EXPECT_TRUE(fs::exists(path("results/") + file)) << file;
    }
    std::ifstream summary(path("results/study_summary.md"));
    const std::string text((std::istreambuf_iterator<char>(summary)),
                           std::istreambuf_iterator<char>());
    // The table the README and docs/STUDY.md show, row for row.
    for (const char* row : {"| 1 (0.5, 3, 0.3, 1) | 79.44° at 0.47 s | 108.14° at 3.00 s | 108.13° "
                            "| 23.69 N at 0.33 s |",
                            "| 2 (3, 7, 0.3, 1) | 79.44° at 0.47 s | 108.13° at 6.96 s | 108.13° | "
                            "23.69 N at 0.33 s |",
                            "| 3 (1, 10, 0.5, 1) | 89.78° at 0.03 s | 108.13° at 9.96 s | 108.13° "
                            "| 27.76 N at 0.04 s |"}) {
        EXPECT_TRUE(contains(text, row)) << row << "\n" << text;
    }
    EXPECT_TRUE(contains(text, "What the study reports")) << text;
    // Every run's last row is at 10 s.
    EXPECT_EQ(test::CsvTable::read(path("results/study_sim3.csv")).getColumn("time").back(), 10.0);

    // The spasticity section: a healthy biceps, its reflex threshold outside the joint's range,
    // runs simulation 1 as without any reflex (to the integrators' accuracy: its 30 ms delay caps
    // the steps, so the runs step differently); the spastic one catches the arm's first drop.
    for (const char* file : {"study_sim1_healthy.csv", "study_sim1_spastic.csv",
                             "study_spasticity.png", "study_stretch_summary.md",
                             "study_stretch_torque_angle.png", "study_stretch_60dps.csv"}) {
        EXPECT_TRUE(fs::exists(path("results/") + file)) << file;
    }
    EXPECT_TRUE(contains(text, "## Spasticity: simulation 1 with a healthy and a spastic biceps"));
    EXPECT_TRUE(contains(text, "TSRT 84.43°, slope μ 0.2200 s")) << text; // 85° less thr/g
    // The spastic reflex catches the first drop at 84.4° (docs/STUDY.md), the healthy arm at 79.4°.
    EXPECT_THAT(text, HasSubstr("| spastic (TSRT 85°) | 84.40° at 0.80 s |"));
    EXPECT_THAT(text, HasSubstr("| healthy (TSRT -20°) | 79.44° at 0.47 s |"));
    const auto plain =
        test::CsvTable::read(path("results/study_sim1.csv")).getColumn("elbow_angle");
    const auto healthy =
        test::CsvTable::read(path("results/study_sim1_healthy.csv")).getColumn("elbow_angle");
    const auto spastic =
        test::CsvTable::read(path("results/study_sim1_spastic.csv")).getColumn("elbow_angle");
    ASSERT_EQ(healthy.size(), plain.size());
    double largest_difference_rad = 0.0;
    for (std::size_t k = 0; k < plain.size(); ++k) {
        largest_difference_rad = std::max(largest_difference_rad, std::abs(healthy[k] - plain[k]));
    }
    EXPECT_LT(largest_difference_rad, 3e-7); // measured 2.6e-8 rad (bs23-rosw at 1e-7); ~10x
    EXPECT_GT(*std::min_element(spastic.begin(), spastic.end()),
              *std::min_element(plain.begin(), plain.end()) + 3.0 * M_PI / 180.0); // 84.4 vs 79.4
}

TEST_F(AppCli, AStudyWhoseRunStopsSaysSoAndExitsAsRunDoes) {
    // The spastic arm (a 30 ms delayed reflex) made as stiff as the physical ranges allow: the
    // largest muscle force on the lightest forearm. Each run stops at its step budget within one
    // reflex delay, within a few thousand steps.
    const Invocation made = run("model " + std::string(MUSCLESIM_MODELS_DIR) +
                                "/spastic_arm.osim --set biceps.max_isometric_force=1e6 " +
                                "--set radius.mass=1e-6 --set 'radius.inertia=1e-9 1e-9 1e-9 0 " +
                                "0 0' --out " + path("feather.osim"));
    ASSERT_EQ(made.exit_code, 0) << made.output;
    const Invocation r =
        run("study --model " + path("feather.osim") + " --out-dir " + path("results"));
    EXPECT_EQ(r.exit_code, 3) << r.output; // as `run` reports a stopped simulation
    EXPECT_TRUE(contains(r.output, "musclesim: simulation 1 failed: integration stopped at t = "))
        << r.output;
    EXPECT_TRUE(contains(r.output, "no combined figure")) << r.output;
    EXPECT_FALSE(fs::exists(path("results/study_combined.png")));
    EXPECT_TRUE(fs::exists(path("results/study_sim1.csv.error")));
    const std::string summary = fileText(path("results/study_summary.md"));
    EXPECT_TRUE(contains(summary, "| 1 (0.5, 3, 0.3, 1) | stopped at t = ")) << summary;
}

TEST_F(AppCli, SweepResultsDoNotDependOnThreadsOrShards) {
    const std::string sweep = "sweep " + model() +
                              " --t-end 0.5 --grid biceps.max_isometric_force=60:200:3 "
                              "--grid biceps.tendon_slack_length=0.12:0.13:2 ";
    ASSERT_EQ(run(sweep + "--threads 1 --out-dir " + path("one")).exit_code, 0);
    ASSERT_EQ(run(sweep + "--threads 2 --out-dir " + path("two")).exit_code, 0);
    ASSERT_EQ(run(sweep + "--shard 1/2 --out-dir " + path("shards")).exit_code, 0);
    const Invocation second = run(sweep + "--shard 2/2 --out-dir " + path("shards"));
    ASSERT_EQ(second.exit_code, 0);
    EXPECT_TRUE(contains(second.output, "musclesim sweep: 3 run(s) of 6 (shard 2/2), 0 failed"))
        << second.output;
    for (int k = 0; k < 6; ++k) {
        const std::string file = "/runs/00000/run_" + std::to_string(k) + ".csv";
        const std::string reference = fileText(path("one") + file);
        ASSERT_FALSE(reference.empty()) << file;
        EXPECT_EQ(fileText(path("two") + file), reference) << file;
        EXPECT_EQ(fileText(path("shards") + file), reference) << file;
    }
    EXPECT_EQ(fileText(path("two") + "/summary.csv"), fileText(path("one") + "/summary.csv"));
    const auto summary = fileText(path("one") + "/summary.csv");
    // Grid order: the last --grid varies fastest.
    EXPECT_TRUE(contains(summary, "\n1,\"biceps.max_isometric_force=60 "
                                  "biceps.tendon_slack_length=0.13\",\"\",0.5,completed,"))
        << summary;
}

TEST_F(AppCli, SweepReadsARunsFile) {
    std::ofstream(path("runs.csv")) << "biceps.max_isometric_force,excitation,t_end\n"
                                       "109,\"step:0.1,0.2,0.3,1\",0.3\n"
                                       "150,constant:0.5,0.2\n";
    const Invocation r = run("sweep " + model() + " --runs " + path("runs.csv") +
                             " --grid biceps.fiber_damping=0.1:0.2:2 --out-dir " + path("out"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_TRUE(contains(r.output, "4 run(s) of 4")) << r.output;
    const auto last = test::CsvTable::read(path("out/runs/00000/run_3.csv"));
    EXPECT_EQ(last.getColumn("time").back(), 0.2);       // the row's t_end
    EXPECT_EQ(last.getColumn("excitation").back(), 0.5); // the row's excitation
}

TEST_F(AppCli, SweepRunsFileEmptyFieldsKeepTheDefaults) {
    std::ofstream(path("runs.csv")) << "biceps.max_isometric_force,excitation,t_end\n"
                                       ",,0.2\n"
                                       "150,constant:0.5,\n";
    const Invocation r = run("sweep " + model() + " --runs " + path("runs.csv") +
                             " --t-end 0.3 --excitation constant:0.25 --out-dir " + path("out"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const auto first = test::CsvTable::read(path("out/runs/00000/run_0.csv"));
    EXPECT_EQ(first.getColumn("time").back(), 0.2);        // the row's t_end
    EXPECT_EQ(first.getColumn("excitation").back(), 0.25); // --excitation's
    const auto second = test::CsvTable::read(path("out/runs/00000/run_1.csv"));
    EXPECT_EQ(second.getColumn("time").back(), 0.3);       // --t-end's
    EXPECT_EQ(second.getColumn("excitation").back(), 0.5); // the row's
    const std::string summary = fileText(path("out") + "/summary.csv");
    EXPECT_TRUE(contains(summary, "\n0,\"\",")) << summary; // no setting: the model's strength
}

TEST_F(AppCli, SweepRefusesBadPlans) {
    std::ofstream(path("runs.csv")) << "strength\n109\n";
    const std::string m = model();
    const std::vector<Refusal> refusals = {
        {"sweep " + m + " --grid biceps.max_isometric_force=1:2",
         "--grid biceps.max_isometric_force=1:2: expected NAME=START:STOP:COUNT"},
        // A count that overflowed an int ran 0 runs with exit 0.
        {"sweep " + m + " --grid biceps.max_isometric_force=0:1:1e10",
         "--grid biceps.max_isometric_force=0:1:1e10: COUNT 1e10 is not allowed; it must be a "
         "whole number from 1 to 10000000"},
        {"sweep " + m +
             " --grid biceps.max_isometric_force=1:2:5000 --grid "
             "biceps.tendon_slack_length=0.1:0.2:5000",
         "the sweep would have 5000 x 5000 runs, more than 10000000"},
        {"sweep " + m + " --shard 3/2", "--shard 3/2: expected K/N with whole numbers 1 <= K <= N"},
        {"sweep " + m + " --runs " + path("runs.csv"),
         path("runs.csv") + ":1: column 'strength' is neither excitation, t_end nor a --set name"},
    };
    for (const Refusal& refusal : refusals) {
        SCOPED_TRACE(refusal.arguments);
        const Invocation r = run(refusal.arguments);
        EXPECT_EQ(r.exit_code, refusal.exit_code) << r.output;
        EXPECT_THAT(r.output, HasSubstr(refusal.message_part));
    }
    // A value the model refuses, in any run, stops the sweep before its first run.
    std::ofstream(path("runs2.csv")) << "biceps.max_isometric_force\n109\n-5\n";
    Invocation r = run("sweep " + model() + " --t-end 0.1 --runs " + path("runs2.csv") +
                       " --out-dir " + path("o"));
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_THAT(r.output, HasSubstr("sweep: run 1's biceps.max_isometric_force=-5: "));
    EXPECT_THAT(r.output, HasSubstr("max_isometric_force = -5 is out of range"));
    EXPECT_FALSE(fs::exists(path("o")));
    // Settings refused only together are that run's failure, reported in the summary; the
    // others run.
    std::ofstream(path("runs3.csv")) << "biceps.min_control,biceps.max_control\n0.01,1\n0.9,0.5\n";
    r = run("sweep " + model() + " --t-end 0.1 --runs " + path("runs3.csv") + " --out-dir " +
            path("p"));
    EXPECT_EQ(r.exit_code, 3);
    const std::string summary = fileText(path("p") + "/summary.csv");
    EXPECT_THAT(summary, HasSubstr("0,\"biceps.min_control=0.01 biceps.max_control=1\",\"\",0.1,"
                                   "completed"));
    EXPECT_THAT(summary, HasSubstr("max_control = 0.5 is out of range"));
}

/// The study arm with a second flexor: a copy of the biceps named "brachialis" with half its
/// strength, so the two muscles' columns differ.
std::string writeTwoMuscleArm(const std::string& to) {
    std::string text = fileText(std::string(MUSCLESIM_MODELS_DIR) + "/study_arm.osim");
    const std::string open = "<Millard2012EquilibriumMuscle name=\"biceps\">";
    const std::string close = "</Millard2012EquilibriumMuscle>";
    const auto first = text.find(open);
    const auto last = text.find(close, first) + close.size();
    std::string copy = text.substr(first, last - first);
    copy.replace(copy.find("name=\"biceps\""), 13, "name=\"brachialis\"");
    const auto force = copy.find("<max_isometric_force>");
    copy.replace(force, copy.find("</max_isometric_force>") - force, "<max_isometric_force>54.5");
    text.insert(last, "\n" + copy);
    std::ofstream(to) << text;
    return to;
}

TEST_F(AppCli, TwoMusclesRunPlotAndSweep) {
    const std::string arm = writeTwoMuscleArm(path("two.osim"));
    Invocation r = run("run " + arm + " --t-end 0.5 --excitation step:0.1,0.2,0.3,1 --out " +
                       path("two.csv") + " --plot " + path("two.png"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const auto table = test::CsvTable::read(path("two.csv"));
    const auto biceps = table.getColumn("biceps.fiber_force");
    const auto brachialis = table.getColumn("brachialis.fiber_force");
    EXPECT_GT(biceps.back(), 1.5 * brachialis.back()); // twice as strong, same path
    EXPECT_TRUE(fs::exists(path("two.png")));
    // The sweep's summary reads each muscle's force and the elbow (not a muscle's
    // "pennation_angle") as the joint: every run completes.
    r = run("sweep " + arm +
            " --t-end 0.5 --excitation step:0.1,0.2,0.3,1 --grid "
            "biceps.max_isometric_force=80:109:2 --out-dir " +
            path("sweep"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const std::string summary = fileText(path("sweep/summary.csv"));
    EXPECT_TRUE(contains(summary, "final_angle_rad,biceps.max_fiber_force_N,biceps.max_fiber_"
                                  "force_time_s,brachialis.max_fiber_force_N,"))
        << summary;
    EXPECT_FALSE(contains(summary, "failed")) << summary;
    const auto sweep_table = test::CsvTable::read(path("sweep/runs/00000/run_1.csv"));
    const auto angle = sweep_table.getColumn("elbow_angle");
    EXPECT_TRUE(contains(summary, formatNumber(angle.back(), 17))) << summary;
}

/// The excitation column of a 1 s run with `options`, sampled every 10 ms.
std::vector<double> excitationColumnOf(const Invocation& r, const std::string& csv,
                                       const std::string& column = "excitation") {
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return r.exit_code == 0 ? test::CsvTable::read(csv).getColumn(column) : std::vector<double>{};
}

TEST_F(AppCli, EveryExcitationFormDrivesTheRun) {
    auto excitation = [&](const std::string& form) {
        const Invocation r =
            run("run " + model() + " --t-end 1 --excitation '" + form + "' --out " + path("e.csv"));
        EXPECT_TRUE(contains(r.output, "musclesim: biceps excitation: ")) << r.output;
        return excitationColumnOf(r, path("e.csv"));
    };
    // Rows every 10 ms: row 25 is t = 0.25 s, row 70 t = 0.7 s.
    const auto linear = excitation("linear:0,0.2;0.5,1;1,0.4");
    ASSERT_EQ(linear.size(), 101u);
    EXPECT_DOUBLE_EQ(linear[25], 0.6);
    EXPECT_DOUBLE_EQ(linear[70], 0.76);
    const auto held = excitation("piecewise-constant:0,0.2;0.5,1;1,0.4");
    EXPECT_EQ(held[25], 0.2);
    EXPECT_EQ(held[70], 1.0);
    const auto spline = excitation("spline:0,0.2;0.5,1;1,0.4");
    EXPECT_EQ(spline[50], 1.0); // through its points
    const auto sine = excitation("sine:0.2,6.283185307179586,0,0.5");
    EXPECT_DOUBLE_EQ(sine[25], 0.7);
    std::ofstream(path("c.sto")) << "c\nendheader\ntime\tbiceps\n0\t0.2\n0.5\t0.6\n1\t0.4\n";
    const auto file = excitation("file:" + path("c.sto"));
    EXPECT_DOUBLE_EQ(file[25], 0.4); // linear (interpolation_method 1)
    const auto file_held = excitation("file:" + path("c.sto") + ":0");
    EXPECT_EQ(file_held[70], 0.6);
}

TEST_F(AppCli, EachMuscleCanHaveItsOwnExcitation) {
    const std::string arm = writeTwoMuscleArm(path("two.osim"));
    const Invocation r = run("run " + arm +
                             " --t-end 1 --excitation constant:0.3 --excitation "
                             "'brachialis=linear:0,0;1,1' --out " +
                             path("two.csv"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const auto table = test::CsvTable::read(path("two.csv"));
    EXPECT_EQ(table.getColumn("biceps.excitation")[50], 0.3);
    EXPECT_DOUBLE_EQ(table.getColumn("brachialis.excitation")[50], 0.5);
    EXPECT_TRUE(contains(r.output, "musclesim: brachialis excitation: piecewise linear"))
        << r.output;
}

TEST_F(AppCli, BadExcitationsExitOneAndWriteNothing) {
    std::ofstream(path("c.sto")) << "c\nendheader\ntime\ttriceps\n0\t0.2\n1\t0.4\n";
    const std::pair<std::string, std::string> cases[] = {
        {"linear:0,0.2;1,1;0.5,0", "PiecewiseLinearFunction: x[2] = 0.5 is out of range"},
        {"spline:0,0.2", "SimmSpline: 1 points; it needs at least 2"},
        {"triceps=constant:0.5", "the model has no muscle 'triceps' (its muscles: biceps)"},
        {"file:" + path("none.sto"), "controls file " + path("none.sto") + " does not exist"},
        {"file:" + path("c.sto"), "has a column 'triceps', which is not a muscle of the model"},
        {"file:" + path("c.sto") + ":9", "interpolation_method = 9 is out of range"},
        {"sine:1,2,3", "allowed: step:T0,T1,U0,U1, constant:U, linear:T,U;T,U;..."},
    };
    for (const auto& [form, message] : cases) {
        const Invocation r = run("run " + model() + " --t-end 0.1 --excitation '" + form +
                                 "' --out " + path("bad.csv"));
        EXPECT_EQ(r.exit_code, 1) << form << ": " << r.output;
        EXPECT_TRUE(contains(r.output, message)) << form << ": " << r.output;
        EXPECT_FALSE(fs::exists(path("bad.csv"))) << form;
    }
}

TEST_F(AppCli, SweepRowsTakeEveryExcitationForm) {
    std::ofstream(path("runs.csv")) << "excitation\n\"linear:0,0.2;1,0.8\"\n\"sine:0.1,3,0,0.5\"\n";
    const Invocation r = run("sweep " + model() + " --runs " + path("runs.csv") +
                             " --t-end 1 --out-dir " + path("o"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const auto first = test::CsvTable::read(path("o/runs/00000/run_0.csv")).getColumn("excitation");
    EXPECT_DOUBLE_EQ(first[50], 0.5);
    const auto second =
        test::CsvTable::read(path("o/runs/00000/run_1.csv")).getColumn("excitation");
    EXPECT_DOUBLE_EQ(second[50], 0.1 * std::sin(1.5) + 0.5);
    // A controls file the sweep cannot use is refused before any run.
    const Invocation bad = run("sweep " + model() + " --excitation file:" + path("none.sto") +
                               " --t-end 1 --out-dir " + path("o2"));
    EXPECT_EQ(bad.exit_code, 1) << bad.output;
    EXPECT_FALSE(fs::exists(path("o2/runs/00000/run_0.csv")));
}

TEST_F(AppCli, MotionFilesHoldTheJointAnglesInDegreesForOpenSimsGui) {
    const Invocation r = run("run " + model() + " --t-end 0.5 --out " + path("m.csv") +
                             " --motion " + path("arm.mot"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const io::StoTable motion = io::readSto(path("arm.mot"));
    EXPECT_EQ(motion.getMetadata("inDegrees"), "yes");
    EXPECT_EQ(motion.labels, (std::vector<std::string>{"time", "elbow_coord_0"}));
    const auto angle_rad = test::CsvTable::read(path("m.csv")).getColumn("elbow_angle");
    const auto angle_deg = motion.getColumn("elbow_coord_0");
    ASSERT_EQ(angle_deg.size(), angle_rad.size());
    EXPECT_EQ(angle_deg.front(), 90.0);
    for (std::size_t i = 0; i < angle_deg.size(); ++i) {
        EXPECT_NEAR(angle_deg[i], angle_rad[i] * 180.0 / M_PI, 1e-12) << i;
    }
    // A folder that is not there is refused before the run.
    const Invocation missing =
        run("run " + model() + " --t-end 0.5 --motion " + path("nowhere/arm.mot"));
    EXPECT_EQ(missing.exit_code, 1) << missing.output;
}

TEST_F(AppCli, ModelListsEveryPropertyAndWritesTheChangedModel) {
    // The listing: every property with what --set would name it, defaults included.
    const Invocation listing = run("model " + model() + " --set biceps.fiber_damping=0.2");
    ASSERT_EQ(listing.exit_code, 0) << listing.output;
    EXPECT_TRUE(contains(listing.output, "biceps.max_isometric_force = 109  # N\n"))
        << listing.output;
    EXPECT_TRUE(contains(listing.output, "biceps.fiber_damping = 0.2  # F_max/v_max\n"))
        << listing.output;
    EXPECT_TRUE(contains(listing.output, "biceps.deactivation_time_constant = 0.04  # s\n"));
    EXPECT_TRUE(
        contains(listing.output, "elbow_coord_0.default_value = 1.5707963267948966  # rad\n"));
    EXPECT_TRUE(contains(listing.output, "biceps.ignore_tendon_compliance = false\n")); // no unit

    // Written with a setting, the new file runs as the original does with that setting.
    const Invocation written =
        run("model " + model() + " --set biceps.max_isometric_force=150 --out " + path("new.osim"));
    ASSERT_EQ(written.exit_code, 0) << written.output;
    EXPECT_TRUE(contains(written.output, "1 setting(s) applied")) << written.output;
    ASSERT_EQ(run("run " + path("new.osim") + " --t-end 1 --out " + path("new.csv")).exit_code, 0);
    ASSERT_EQ(run("run " + model() + " --set biceps.max_isometric_force=150 --t-end 1 --out " +
                  path("set.csv"))
                  .exit_code,
              0);
    EXPECT_EQ(fileText(path("new.csv")), fileText(path("set.csv")));

    // Never over its own input; a bad setting writes nothing.
    const std::string copy = path("arm.osim");
    std::ofstream(copy) << fileText(model());
    const Invocation over = run("model " + copy + " --set biceps.fiber_damping=0.2 --out " + copy);
    EXPECT_EQ(over.exit_code, 1) << over.output;
    EXPECT_TRUE(contains(over.output, "that is the model file itself")) << over.output;
    EXPECT_EQ(fileText(copy), fileText(model()));
    const Invocation bad =
        run("model " + model() + " --set biceps.fiber_damping=lots --out " + path("bad.osim"));
    EXPECT_EQ(bad.exit_code, 1) << bad.output;
    EXPECT_TRUE(contains(bad.output, "--set biceps.fiber_damping=lots")) << bad.output;
    EXPECT_FALSE(fs::exists(path("bad.osim")));
}

TEST_F(AppCli, RunAnimatesTheArmAndRefusesWhatItCannotDraw) {
    const std::string models = MUSCLESIM_MODELS_DIR;
    const Invocation r = run("run " + models + "/flexor_extensor_arm.osim --t-end 1 --animate " +
                             path("arm.gif") + " --stills " + path("arm.png"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_TRUE(contains(r.output, "arm.gif (26 frames)")) << r.output; // 0, 0.04, ..., 1 s
    EXPECT_EQ(fileText(path("arm.gif")).substr(0, 6), "GIF89a");
    EXPECT_EQ(fileText(path("arm.png")).substr(1, 3), "PNG");
    // Refused before the run, nothing written: another format, a missing folder, a study of a
    // model that is not the study's one-muscle arm.
    const Invocation png = run("run " + model() + " --animate " + path("arm.mp4"));
    EXPECT_EQ(png.exit_code, 1) << png.output;
    EXPECT_TRUE(contains(png.output, "--animate " + path("arm.mp4") +
                                         ": '.mp4' is not what --animate writes; give a .gif file"))
        << png.output;
    EXPECT_FALSE(contains(png.output, "simulated in")) << png.output;
    const Invocation missing = run("run " + model() + " --animate " + path("nowhere/arm.gif"));
    EXPECT_EQ(missing.exit_code, 1) << missing.output;
    const Invocation stills = run("run " + model() + " --stills " + path("still.gif"));
    EXPECT_EQ(stills.exit_code, 1) << stills.output;
    EXPECT_TRUE(contains(stills.output, "'.gif' is not what --stills writes; give a .png file"))
        << stills.output;
    EXPECT_FALSE(fs::exists(path("still.gif")));
    const Invocation study =
        run("study --model " + models + "/flexor_extensor_arm.osim --out-dir " + path("s"));
    EXPECT_EQ(study.exit_code, 1) << study.output;
    EXPECT_TRUE(contains(study.output, "the study's arm has one muscle; this model has 2"))
        << study.output;
}

TEST_F(AppCli, ReflexesFromTheCommandLineActAsFromTheModelFile) {
    // --reflex toy:gain=2 on the study's arm is data/reflex/toy_reflex.osim (OpenSim's
    // ToyReflexController "reflex" on the same arm): the same run, to the bit.
    const std::string models = MUSCLESIM_MODELS_DIR;
    const Invocation cli =
        run("run " + models + "/study_arm.osim --reflex toy:gain=2,name=reflex " +
            "--t-end 2 --out " + path("cli.csv"));
    ASSERT_EQ(cli.exit_code, 0) << cli.output;
    EXPECT_TRUE(contains(cli.output, "biceps reflex 'reflex': ToyReflexController gain 2"))
        << cli.output;
    const Invocation file = run("run " + test::dataPath("reflex/toy_reflex.osim") +
                                " --t-end 2 --out " + path("file.csv"));
    ASSERT_EQ(file.exit_code, 0) << file.output;
    EXPECT_EQ(fileText(path("cli.csv")), fileText(path("file.csv")));
    const auto table = test::CsvTable::read(path("cli.csv"));
    const auto reflex = table.getColumn("reflex_reflex");
    EXPECT_GT(*std::max_element(reflex.begin(), reflex.end()), 0.01); // it acted

    // models/spastic_arm.osim, musclesim's own MusclesimReflex element in the ControllerSet, is
    // the same reflex given on the command line.
    const Invocation spastic_file =
        run("run " + models + "/spastic_arm.osim --t-end 2 --out " + path("spastic_file.csv"));
    ASSERT_EQ(spastic_file.exit_code, 0) << spastic_file.output;
    const Invocation spastic_cli =
        run("run " + models + "/study_arm.osim --t-end 2 --out " + path("spastic_cli.csv") +
            " --reflex biceps=tsrt:threshold_deg=85,stretch=decreasing,mu_s=0.25,gain_per_rad=1," +
            "delay_ms=30,name=spastic");
    ASSERT_EQ(spastic_cli.exit_code, 0) << spastic_cli.output;
    EXPECT_EQ(fileText(path("spastic_file.csv")), fileText(path("spastic_cli.csv")));

    // Two laws on one muscle, each with its column; the total is the excitation column.
    const Invocation two =
        run("run " + models + "/study_arm.osim --t-end 1 --reflex toy " +
            "--reflex biceps=tsrt:threshold_deg=100,stretch=decreasing,mu_s=0.2 " + "--out " +
            path("two.csv"));
    ASSERT_EQ(two.exit_code, 0) << two.output;
    const auto both = test::CsvTable::read(path("two.csv"));
    const auto tsrt = both.getColumn("reflex_tsrt");
    EXPECT_NEAR(tsrt.front(), 10.0 * M_PI / 180.0, 1e-12); // 90° is 10° below λ, gain 1/rad

    // Bad reflexes: exit 1, nothing run, the message names the form and what is allowed.
    const std::vector<std::pair<std::string, std::string>> bad = {
        {"spindel:gain=1",
         "unknown reflex law 'spindel' (allowed: toy, tsrt, muscle, falisse, spindle)"},
        {"spindle:exponent=2", "velocity_exponent = 2 is out of range"},
        {"toy:lag_ms=-1", "lag_ms = -1; allowed: a time constant >= 0 ms"},
        {"toy:gian=2", "unknown key 'gian' (allowed: delay_ms, gain, lag_ms, name)"},
        {"toy:delay_ms=-5", "delay_ms = -5; allowed: a delay >= 0 ms"},
        {"toy:delay_ms=20000", "its delay 20 s is not shorter than the run (10 s)"},
        {"toy:gain=-1", "gain = -1 is out of range"},
        {"toy:gain=lots", "gain = 'lots' is not a finite number"},
        {"tsrt:stretch=decreasing", "'threshold_deg' is required"},
        {"tsrt:threshold_deg=60", "stretch=increasing or stretch=decreasing is required"},
        {"tsrt:threshold_deg=60,stretch=decreasing,mu_s=-0.1", "mu = -0.1 is out of range"},
        {"tsrt:threshold_deg=60,stretch=decreasing,coordinate=knee",
         "reads coordinate 'knee', which is not the coordinate of any pin joint"},
        {"triceps=toy", "the model has no muscle 'triceps' (its muscles: biceps)"},
    };
    for (const auto& [form, message] : bad) {
        const Invocation r = run("run " + models + "/study_arm.osim --reflex '" + form + "'");
        EXPECT_EQ(r.exit_code, 1) << form << ": " << r.output;
        EXPECT_TRUE(contains(r.output, message)) << form << ": " << r.output;
        EXPECT_FALSE(contains(r.output, "simulated in")) << form;
    }
}

TEST_F(AppCli, TheSummedExcitationIsUnboundedAsInOpenSimUnlessClamped) {
    const std::string models = MUSCLESIM_MODELS_DIR;
    auto maxExcitation = [&](const std::string& clamp) {
        const Invocation r = run("run " + models + "/study_arm.osim --reflex toy:gain=50 " +
                                 "--clamp-excitation " + clamp + " --out " + path(clamp + ".csv"));
        EXPECT_EQ(r.exit_code, 0) << r.output;
        const auto u = test::CsvTable::read(path(clamp + ".csv")).getColumn("excitation");
        return *std::max_element(u.begin(), u.end());
    };
    // The step reaches 1 and the reflex adds to it: OpenSim's sum goes past 1 (measured
    // 1.002); clamped it stops at 1 (max_control is 1 too).
    EXPECT_GT(maxExcitation("none"), 1.0);
    EXPECT_EQ(maxExcitation("unit"), 1.0);
    EXPECT_EQ(maxExcitation("controls"), 1.0);
    const Invocation bad = run("run " + models + "/study_arm.osim --clamp-excitation half");
    EXPECT_EQ(bad.exit_code, 1) << bad.output;
    EXPECT_TRUE(contains(bad.output, "excitation clamp 'half' is not one of none")) << bad.output;
}

TEST_F(AppCli, AStoSaysWhatProducedItAndItsCommandReproducesIt) {
    const std::string copy = path("arm.osim");
    std::ofstream(copy) << fileText(model());
    const Invocation r = run(
        "run " + copy + " --t-end 0.3 --excitation 'linear:0,0.2;0.3,0.8' --out " + path("p.sto"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const io::StoTable first = io::readSto(path("p.sto"));
    EXPECT_EQ(first.getMetadata("musclesim_model"), copy);
    const std::string hash = first.getMetadata("musclesim_model_fnv1a64");
    EXPECT_EQ(hash.size(), 16u) << hash;
    EXPECT_EQ(hash.find_first_not_of("0123456789abcdef"), std::string::npos) << hash;
    EXPECT_FALSE(first.getMetadata("musclesim_version").empty());
    const std::string command = first.getMetadata("musclesim_command");
    EXPECT_TRUE(contains(command, "--excitation 'linear:0,0.2;0.3,0.8'")) << command;
    // The recorded command, run again through the shell, writes the same rows.
    std::filesystem::remove(path("p.sto"));
    ASSERT_EQ(std::system((command + " > /dev/null 2>&1").c_str()), 0) << command;
    EXPECT_EQ(io::readSto(path("p.sto")).rows, first.rows);
    // The hash follows the file's bytes.
    std::ofstream(copy, std::ios::app) << "\n<!-- edited -->\n";
    ASSERT_EQ(run("run " + copy + " --t-end 0.1 --out " + path("q.sto")).exit_code, 0);
    EXPECT_NE(io::readSto(path("q.sto")).getMetadata("musclesim_model_fnv1a64"), hash);
}

TEST_F(AppCli, AStretchWithoutOnsetLeavesItsOnsetFieldsEmptyNotNaN) {
    // A threshold the reflex never reaches: no onset, which the summary wrote as "nan" with exit
    // 0; an empty field is the CSV's missing value (pandas and R read it as NaN).
    const std::string out = path("no_onset");
    const Invocation r = run("stretch " + std::string(MUSCLESIM_MODELS_DIR) +
                             "/study_arm.osim --speeds 90 --hold-before 0.05 --hold-after 0.05 " +
                             "--reflex tsrt:threshold_deg=90,stretch=decreasing " +
                             "--onset-threshold 1e3 --out-dir " + out);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const std::string summary = test::fileText(out + "/stretch_summary.csv");
    EXPECT_THAT(summary, HasSubstr("\n90,,,0,")) << summary;
    EXPECT_THAT(summary, Not(HasSubstr("nan"))) << summary;
}

TEST_F(AppCli, StretchTestsTheArmAndWritesTablesSummaryAndFigures) {
    const std::string models = MUSCLESIM_MODELS_DIR;
    const std::string out = path("stretch");
    const Invocation r =
        run("stretch " + models + "/study_arm.osim --speeds 60,240 --hold-after 0.2 " +
            "--reflex tsrt:threshold_deg=40,stretch=decreasing,mu_s=0.25,delay_ms=30 " +
            "--out-dir " + out);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    // The summary: onset angles λ − thr/g + (μ − d)·V = 40° − 0.57° + 0.22 s·V (ClinicalStretch.h).
    EXPECT_TRUE(contains(r.output, "| 60 | ")) << r.output;
    EXPECT_TRUE(contains(r.output, "TSRT 39.43°, slope μ 0.2200 s")) << r.output;
    for (const char* file :
         {"stretch_60dps.csv", "stretch_240dps.csv", "stretch_summary.md", "stretch_summary.csv"}) {
        EXPECT_TRUE(fs::exists(fs::path(out) / file)) << file;
    }
    const auto summary = test::CsvTable::read(out + "/stretch_summary.csv");
    const auto onset = summary.getColumn("onset_angle_deg");
    // Rounding only (ClinicalStretchTest says why): measured 1.4e-14 deg; bound ~10x.
    EXPECT_NEAR(onset[0], 40.0 - 0.01 * 180.0 / M_PI + 0.22 * 60.0, 2e-13);
    EXPECT_NEAR(onset[1], 40.0 - 0.01 * 180.0 / M_PI + 0.22 * 240.0, 2e-13);
    // A per-speed table: the outputs and, beside them, the torques of both runs.
    const auto table = test::CsvTable::read(out + "/stretch_240dps.csv");
    const auto resistance = table.getColumn("resistance_torque");
    const auto passive = table.getColumn("passive_resistance_torque");
    const auto reflex = table.getColumn("reflex_torque");
    for (std::size_t k = 0; k < reflex.size(); ++k) {
        ASSERT_NEAR(reflex[k], resistance[k] - passive[k], 1e-12);
    }
    if (io::isGnuplotAvailable()) {
        for (const char* figure :
             {"stretch_torque_angle.png", "stretch_onset_speed.png", "stretch_peak_speed.png"}) {
            EXPECT_GT(fs::file_size(fs::path(out) / figure), 10000u) << figure;
        }
    }

    // Bad input: exit 1 and a message naming the option.
    const std::vector<std::pair<std::string, std::string>> bad = {
        {"--speeds 0", "--speeds 0: '0' is not a speed > 0 deg/s"},
        {"--speeds 30,fast", "'fast' is not a speed > 0 deg/s"},
        {"--speeds 5000", "speed [deg/s] = 5000 is out of range"},
        {"--to 120", "to [deg] = 120 is out of range; allowed: finite and != from = 120"},
        {"--coordinate knee", "has no coordinate 'knee'"},
        {"--format xml", "--format xml: allowed: csv or sto"},
        {"--hold-after -1", "--hold-after: -1 is not allowed; it must be >= 0 s"},
        {"--onset-threshold 0", "it must be > 0"},
        {"--corner 0", "--corner: 0 is not allowed; it must be > 0 s"},
        {"--coordinate shoulder_coord_0", "coordinate 'shoulder_coord_0' is locked"},
        // Runs beyond the row limit are refused before the first run, naming speed and holds
        // (they were refused by the run itself, after the folder was made).
        {"--speeds 1e-9", "the run at speed 1e-09 deg/s lasts 100000000001.54997 s"},
        {"--hold-after 1e9", "hold_after 1e+09 s): simulation: 1000000007.2166667 s sampled"},
    };
    for (const auto& [options, message] : bad) {
        const Invocation b =
            run("stretch " + models + "/study_arm.osim " + options + " --out-dir " + out + "2");
        EXPECT_EQ(b.exit_code, 1) << options << ": " << b.output;
        EXPECT_TRUE(contains(b.output, message)) << options << ": " << b.output;
        EXPECT_FALSE(fs::exists(out + "2")) << options << ": nothing written, not even the folder";
    }
}

TEST_F(AppCli, PendulumDropsTheArmWithAndWithoutReflexes) {
    const std::string models = MUSCLESIM_MODELS_DIR;
    const std::string out = path("pendulum");
    const std::string posed =
        models + "/study_arm.osim --set " +
        "/jointset/shoulder/shoulder_coord_0.default_value=-1.5707963267948966";
    const Invocation r = run("pendulum " + posed + " --release 120 --duration 2 " +
                             "--reflex tsrt:threshold_deg=100,stretch=decreasing,mu_s=0.25," +
                             "delay_ms=30 --out-dir " + out);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_TRUE(contains(r.output, "| reflexes off (passive) | 52.6")) << r.output;
    for (const char* file :
         {"pendulum_passive.csv", "pendulum_reflex.csv", "pendulum_summary.md"}) {
        EXPECT_TRUE(fs::exists(fs::path(out) / file)) << file;
    }
    // The passive run is a plain run of the relaxed arm released at 120°: the same rows.
    const auto passive = test::CsvTable::read(out + "/pendulum_passive.csv");
    EXPECT_DOUBLE_EQ(passive.getColumn("elbow_angle").front(), 120.0 * M_PI / 180.0);
    EXPECT_EQ(passive.getColumn("excitation").back(), 0.0);
    const Invocation missing = run("pendulum " + posed + " --out-dir " + out);
    EXPECT_EQ(missing.exit_code, 1);
    EXPECT_TRUE(contains(missing.output, "--release is required")) << missing.output;
    const std::vector<std::pair<std::string, std::string>> bad = {
        {"--release 30 --coordinate shoulder_coord_0", "coordinate 'shoulder_coord_0' is locked"},
        {"--release 30 --duration 0", "--duration: 0 is not allowed; it must be > 0 s"},
        {"--release 30 --swing-threshold 0", "--swing-threshold: 0 is not allowed"},
        {"--release 30 --format xml", "--format xml: allowed: csv or sto"},
        {"--release ninety", "--release"},
        // A run beyond the row limit is refused before the first run, naming the option (it
        // was refused by the run itself, after the folder was made).
        {"--release 30 --duration 1e9", "pendulum test: duration [s] = 1e+09: simulation: 1e+09 "
                                        "s sampled every 0.005 s is 200000000001 rows"},
    };
    for (const auto& [options, message] : bad) {
        const Invocation b = run("pendulum " + posed + " " + options + " --out-dir " + out + "2");
        EXPECT_EQ(b.exit_code, 1) << options << ": " << b.output;
        EXPECT_TRUE(contains(b.output, message)) << options << ": " << b.output;
        EXPECT_FALSE(fs::exists(out + "2")) << options << ": nothing written, not even the folder";
    }
}

TEST_F(AppCli, ForwardRunsOpenSimsSetupAndWritesItsThreeFiles) {
    const std::string models = MUSCLESIM_MODELS_DIR;
    const std::string out = path("forward");
    const Invocation r = run("forward " + models + "/arm26_Setup_Forward.xml --results-dir " + out);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_TRUE(contains(r.output, "1 controller(s) added")) << r.output;
    const io::StoTable states = io::readSto(out + "/arm26_states.sto");
    EXPECT_EQ(states.rows.front()[0], 0.0);
    EXPECT_EQ(states.rows.back()[0], 1.0);
    // The states file's elbow (0.5 rad, under its 3.x name) and activation (0.01) start it.
    EXPECT_EQ(states.rows.front()[states.findColumn("/jointset/r_elbow/r_elbow_flex/value")], 0.5);
    EXPECT_EQ(states.rows.front()[states.findColumn("/forceset/BRA/activation")], 0.01);
    // The ControlSet's BRA nodes at 0.5 s and 0.75 s: 0.1 and 0.05; at 1 s, 0.02.
    const io::StoTable controls = io::readSto(out + "/arm26_controls.sto");
    EXPECT_EQ(controls.rows.back()[controls.findColumn("BRA")], 0.02);
    const io::StoTable degrees = io::readSto(out + "/arm26_states_degrees.mot");
    EXPECT_EQ(degrees.getMetadata("datarows"), std::to_string(states.rows.size()));

    // Bad input: exit 1, the file and what is wrong named, nothing written.
    const std::string setup = path("setup.xml");
    auto write = [&](const std::string& controls_name, const std::string& states_name) {
        std::ofstream(setup) << "<OpenSimDocument Version=\"40600\"><ForwardTool name=\"t\">"
                             << "<model_file>" << models << "/arm26_nowrap.osim</model_file>"
                             << "<results_directory>res</results_directory>"
                             << "<ControllerSet><objects><ControlSetController><controls_file>"
                             << controls_name << "</controls_file></ControlSetController>"
                             << "</objects></ControllerSet><states_file>" << states_name
                             << "</states_file></ForwardTool></OpenSimDocument>";
    };
    std::ofstream(path("deltoid.xml"))
        << "<ControlSet><objects><ControlLinear name=\"deltoid.excitation\"><x_nodes>"
           "<ControlLinearNode><t>0</t><value>0.1</value></ControlLinearNode></x_nodes>"
           "</ControlLinear></objects></ControlSet>";
    std::ofstream(path("partial.sto"))
        << "version=1\nnRows=1\nnColumns=2\ninDegrees=no\nendheader\ntime\tr_elbow_flex\n0\t1\n";
    const std::vector<std::tuple<std::string, std::string, std::string>> bad = {
        {"deltoid.xml", "", "names actuator 'deltoid' (a control of"},
        {models + "/arm26_controls.xml", "partial.sto",
         "has no column for /jointset/r_shoulder/r_shoulder_elev/value"},
        {"absent.xml", "", "absent.xml"},
    };
    for (const auto& [controls_name, states_name, message] : bad) {
        write(controls_name, states_name);
        const Invocation b = run("forward " + setup);
        EXPECT_EQ(b.exit_code, 1) << b.output;
        EXPECT_TRUE(contains(b.output, message)) << b.output;
        EXPECT_FALSE(fs::exists(path("res"))) << controls_name << ": nothing written";
    }
    // A results folder that is a file: refused, and the file left as it was.
    std::ofstream(path("taken")) << "mine";
    const Invocation taken =
        run("forward " + models + "/arm26_Setup_Forward.xml --results-dir " + path("taken"));
    EXPECT_EQ(taken.exit_code, 1) << taken.output;
    EXPECT_TRUE(contains(taken.output, "results_directory " + path("taken"))) << taken.output;
    EXPECT_EQ(fileText(path("taken")), "mine");
    write(models + "/arm26_controls.xml", "partial.sto");
    const Invocation allowed = run("forward " + setup + " --allow-missing-states");
    EXPECT_EQ(allowed.exit_code, 0) << allowed.output;
    EXPECT_TRUE(fs::exists(path("res/t_states.sto")));
}

} // namespace
} // namespace musclesim
