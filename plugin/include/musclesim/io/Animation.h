#pragma once
/** @file
Seeing the arm move: a run's sampled outputs drawn as an animated GIF (gnuplot's gif terminal,
Debian's gnuplot-nox): the bodies as thick grey segments between their joints, each joint as a
dot, each muscle's path coloured by its activation (blue at 0, red at 1), and the time and joint
angles in a caption. The view is ground's x-y plane, in which every pin of the study's arm turns
(OpenSim's sagittal view of these models), at the same scale on both axes.

makeArmAnimation computes the pictures from a model and its trajectory (pure data: positions in
metres), renderAnimatedGif draws them; a test can check the first without drawing.
*/

#include "musclesim/model/BuiltModel.h"
#include "musclesim/simulation/Trajectory.h"

#include <string>
#include <vector>

namespace musclesim::io {

struct ScenePoint {
    double x_m;
    double y_m;
};

struct SceneBody {
    std::string name;
    std::vector<ScenePoint> segment; ///< joint to joint (or to the body's origin at a free end)
};

struct SceneMuscle {
    std::string name;
    std::vector<ScenePoint> path; ///< origin, via points, insertion
    double activation;            ///< [normalized], the colour
};

struct SceneFrame {
    double time_s;
    std::vector<SceneBody> bodies;
    std::vector<ScenePoint> joints;
    std::vector<SceneMuscle> muscles;
    std::string caption; ///< a line each: "t = 1.2 s", "elbow 95.3 deg", ...
};

struct Animation {
    std::string title;
    std::vector<SceneFrame> frames;
    double frame_interval_s; ///< simulated time between frames (played in real time)
};

/// Throws std::invalid_argument unless `model` has a body or a muscle to draw (checked before a
/// run that is to be animated, not after it).
void requireSomethingToDraw(const ModelSpec& model);

/// The pictures of `trajectory` (a run of `model`: its `<joint>_angle` and
/// `<muscle>.activation` columns; a coordinate without a column stays at its default), about 25
/// per simulated second (every sample if they are sparser). Throws std::invalid_argument if
/// the model has no body and no muscle to draw, or the trajectory has no rows.
Animation makeArmAnimation(const BuiltModel& model, const Trajectory& trajectory,
                           const std::string& title);

/// Draws `animation` into `gif_path` (complete or not at all). Throws PlotError if gnuplot is
/// missing or fails, std::invalid_argument if there are no frames.
void renderAnimatedGif(const Animation& animation, const std::string& gif_path);

/// Draws the frames numbered `frames` side by side into one PNG (a still of the animation, e.g.
/// for a report). Throws std::invalid_argument for a frame the animation does not have.
void renderFrameStrip(const Animation& animation, const std::vector<std::size_t>& frames,
                      const std::string& png_path);

} // namespace musclesim::io
