// The arm's animation (io/Animation.h): the pictures are the simulated arm (segment lengths are
// the model's, the drawn elbow angle and muscle lengths are the trajectory's), a frame every
// 40 ms played in real time, each muscle coloured by its own activation; the GIF holds one image
// per frame; and what cannot be drawn is refused.

#include "musclesim/io/Animation.h"
#include "musclesim/io/OsimReader.h"
#include "musclesim/io/Plot.h"
#include "musclesim/simulation/Simulation.h"
#include "musclesim/simulation/TrajectoryColumns.h"

#include "support/TempFolder.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>

namespace musclesim::io {
namespace {

const std::string kStudyArm = std::string(MUSCLESIM_MODELS_DIR) + "/study_arm.osim";
const std::string kFlexorExtensor = std::string(MUSCLESIM_MODELS_DIR) + "/flexor_extensor_arm.osim";

SimulationResult runFor(const BuiltModel& model, double t_end_s) {
    SimulationOptions options;
    options.t_end_s = t_end_s;
    options.integrator = IntegratorKind::BogackiShampineRosenbrock;
    options.accuracy = 1e-7;
    return simulate(model, options);
}

double distance(const ScenePoint& a, const ScenePoint& b) {
    return std::hypot(a.x_m - b.x_m, a.y_m - b.y_m);
}

/// The row of `trajectory` at `time_s` (the frames are samples, so exactly one matches).
std::size_t rowAt(const Trajectory& trajectory, double time_s) {
    const std::size_t time = trajectory.findColumn("time");
    for (std::size_t r = 0; r < trajectory.getNumRows(); ++r) {
        if (trajectory.get(r, time) == time_s) {
            return r;
        }
    }
    ADD_FAILURE() << "no row at t = " << time_s;
    return 0;
}

TEST(ArmAnimation, TheFramesDrawTheSimulatedArm) {
    const BuiltModel model(readOsimFile(kStudyArm));
    const SimulationResult run = runFor(model, 2.0);
    ASSERT_TRUE(run.completed);
    const Trajectory& t = run.trajectory;
    const Animation animation = makeArmAnimation(model, t, "study arm");
    // Samples every 10 ms, a frame every 4th: 0, 0.04, ..., 2.0 s, played in real time.
    ASSERT_EQ(animation.frames.size(), 51u);
    EXPECT_DOUBLE_EQ(animation.frame_interval_s, 0.04);
    const std::size_t angle = t.findColumn("elbow_angle");
    const std::size_t length = t.findColumn("mtu_length");
    const std::size_t activation = t.findColumn("activation");
    for (const SceneFrame& f : animation.frames) {
        const std::size_t row = rowAt(t, f.time_s);
        ASSERT_EQ(f.bodies.size(), 2u);
        const SceneBody& humerus = f.bodies[0];
        const SceneBody& radius = f.bodies[1];
        // Rigid bodies of the study's Table 1 (0.32 m, 0.25 m); 1e-12 m: rounding only.
        EXPECT_NEAR(distance(humerus.segment[0], humerus.segment[1]), 0.32, 1e-12);
        EXPECT_NEAR(distance(radius.segment[0], radius.segment[1]), 0.25, 1e-12);
        // The elbow angle between the drawn segments is the simulated one (1e-9 rad: rounding).
        const double hx = humerus.segment[0].x_m - humerus.segment[1].x_m;
        const double hy = humerus.segment[0].y_m - humerus.segment[1].y_m;
        const double rx = radius.segment[1].x_m - radius.segment[0].x_m;
        const double ry = radius.segment[1].y_m - radius.segment[0].y_m;
        const double drawn = std::atan2(hx * ry - hy * rx, hx * rx + hy * ry);
        EXPECT_NEAR(std::fabs(drawn), SimTK::Pi - t.get(row, angle), 1e-9) << f.time_s;
        // The drawn path is as long as the simulated musculotendon; the colour is its activation.
        ASSERT_EQ(f.muscles.size(), 1u);
        EXPECT_NEAR(distance(f.muscles[0].path[0], f.muscles[0].path[1]), t.get(row, length),
                    1e-12);
        EXPECT_EQ(f.muscles[0].activation, t.get(row, activation));
        EXPECT_EQ(f.joints.size(), 2u); // shoulder and elbow
        EXPECT_NE(f.caption.find("elbow"), std::string::npos) << f.caption;
    }
}

TEST(ArmAnimation, EachMuscleOfTheFlexorExtensorArmHasItsOwnActivation) {
    const BuiltModel model(readOsimFile(kFlexorExtensor));
    const SimulationResult run = runFor(model, 5.0);
    ASSERT_TRUE(run.completed);
    const Animation animation = makeArmAnimation(model, run.trajectory, "two muscles");
    const auto columns = findMuscleColumns(run.trajectory, "activation");
    ASSERT_EQ(columns.size(), 2u);
    // At 4.8 s the biceps is fully excited and the triceps at 0.3 (the model's excitations).
    const SceneFrame& f = animation.frames.at(120);
    ASSERT_DOUBLE_EQ(f.time_s, 4.8);
    ASSERT_EQ(f.muscles.size(), 2u);
    EXPECT_EQ(f.muscles[0].name, "biceps");
    EXPECT_EQ(f.muscles[1].name, "triceps");
    const std::size_t row = rowAt(run.trajectory, 4.8);
    EXPECT_EQ(f.muscles[0].activation,
              run.trajectory.get(row, run.trajectory.findColumn("biceps.activation")));
    EXPECT_EQ(f.muscles[1].activation,
              run.trajectory.get(row, run.trajectory.findColumn("triceps.activation")));
    EXPECT_GT(f.muscles[0].activation, 0.9);
    EXPECT_NEAR(f.muscles[1].activation, 0.3, 0.05); // settled to its excitation within 0.6 s
}

/// The images and the delay of a GIF, read block by block (GIF89a: header, screen descriptor,
/// global colour table, then extensions and images until the trailer).
struct GifContents {
    int width = 0, height = 0, images = 0, first_delay_cs = -1;
    bool loops = false;
};

GifContents readGif(const std::string& path) {
    std::ifstream file(path, std::ios::binary);
    const std::vector<unsigned char> b((std::istreambuf_iterator<char>(file)),
                                       std::istreambuf_iterator<char>());
    GifContents gif;
    EXPECT_GE(b.size(), 13u);
    EXPECT_EQ(std::string(b.begin(), b.begin() + 6), "GIF89a");
    gif.width = b[6] | (b[7] << 8);
    gif.height = b[8] | (b[9] << 8);
    std::size_t at = 13 + ((b[10] & 0x80) ? 3u * (2u << (b[10] & 7)) : 0u);
    auto skipSubBlocks = [&] {
        while (at < b.size() && b[at] != 0) {
            at += b[at] + 1u;
        }
        ++at;
    };
    while (at < b.size() && b[at] != 0x3B) {
        if (b[at] == 0x21) { // extension: label, sub-blocks
            const unsigned char label = b[at + 1];
            if (label == 0xF9 && gif.first_delay_cs < 0) {
                gif.first_delay_cs = b[at + 4] | (b[at + 5] << 8);
            }
            if (label == 0xFF &&
                std::string(b.begin() + at + 3, b.begin() + at + 14) == "NETSCAPE2.0") {
                gif.loops = true;
            }
            at += 2;
            skipSubBlocks();
        } else if (b[at] == 0x2C) { // image: descriptor, local colour table, LZW data
            const unsigned char flags = b[at + 9];
            at += 10 + ((flags & 0x80) ? 3u * (2u << (flags & 7)) : 0u);
            ++at; // LZW minimum code size
            skipSubBlocks();
            ++gif.images;
        } else {
            ADD_FAILURE() << "unexpected GIF block 0x" << std::hex << int(b[at]) << " at " << at;
            break;
        }
    }
    EXPECT_LT(at, b.size()) << "no GIF trailer";
    return gif;
}

TEST(ArmAnimation, TheGifHasAnImagePerFramePlayedInRealTime) {
    if (!isGnuplotAvailable()) {
        GTEST_SKIP() << "gnuplot is not installed";
    }
    const BuiltModel model(readOsimFile(kStudyArm));
    const SimulationResult run = runFor(model, 1.0);
    const Animation animation = makeArmAnimation(model, run.trajectory, "study arm");
    const test::TempFolder folder("animation");
    renderAnimatedGif(animation, folder.file("arm.gif"));
    const GifContents gif = readGif(folder.file("arm.gif"));
    EXPECT_EQ(gif.images, static_cast<int>(animation.frames.size()));
    EXPECT_EQ(gif.first_delay_cs, 4); // 40 ms
    EXPECT_EQ(gif.width, 480);
    EXPECT_EQ(gif.height, 520);
    EXPECT_TRUE(gif.loops); // gnuplot loops an animation unless told otherwise
    renderFrameStrip(animation, {0, 10, 25}, folder.file("stills.png"));
    std::ifstream png(folder.file("stills.png"), std::ios::binary);
    char signature[8] = {};
    png.read(signature, 8);
    EXPECT_EQ(std::string(signature + 1, 3), "PNG");
    EXPECT_THROW(renderFrameStrip(animation, {0, 26}, folder.file("bad.png")),
                 std::invalid_argument);
}

TEST(ArmAnimation, NothingToDrawIsRefused) {
    ModelSpec empty;
    empty.name = "nothing";
    try {
        requireSomethingToDraw(empty);
        FAIL() << "accepted a model with no body and no muscle";
    } catch (const std::invalid_argument& e) {
        EXPECT_EQ(std::string(e.what()),
                  "cannot animate model 'nothing': it has no body and no muscle to draw");
    }
    const BuiltModel model(readOsimFile(kStudyArm));
    Trajectory no_rows = makeTrajectory(model);
    EXPECT_THROW(makeArmAnimation(model, no_rows, "empty"), std::invalid_argument);
    EXPECT_THROW(renderAnimatedGif(Animation{"none", {}, 0.04}, "unused.gif"),
                 std::invalid_argument);
}

} // namespace
} // namespace musclesim::io
