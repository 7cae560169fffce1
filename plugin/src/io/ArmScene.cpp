// The arm's pictures: body segments, joints and muscle paths in ground, frame by frame, from a
// run's sampled joint angles and activations.

#include "musclesim/io/Animation.h"

#include "musclesim/base/NumberText.h"
#include "musclesim/simulation/TrajectoryColumns.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

namespace musclesim::io {

namespace {

/// The column `name` of `trajectory`, if it has one.
std::optional<std::size_t> columnOf(const Trajectory& trajectory, const std::string& name) {
    const auto& names = trajectory.getColumnNames();
    const auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end()) {
        return std::nullopt;
    }
    return static_cast<std::size_t>(it - names.begin());
}

SimTK::Vec3 toVec3(const Vec3d& v) {
    return {v[0], v[1], v[2]};
}

/// A body's segment as stations on it: where its parent joint holds it, then where each child
/// joint attaches; a body with one attachment reaches to its origin (the hand end of the study's
/// radius) or, if that is the attachment itself, to its mass center.
struct BodyStations {
    std::string name;
    std::vector<SimTK::Vec3> stations_m;
};

std::vector<BodyStations> bodyStations(const ModelSpec& spec) {
    std::vector<BodyStations> bodies;
    for (const BodySpec& body : spec.bodies) {
        BodyStations b{body.name, {}};
        for (const PinJointSpec& joint : spec.joints) {
            if (joint.child_body == body.name) {
                b.stations_m.insert(b.stations_m.begin(), toVec3(joint.child_frame.translation_m));
            }
            if (joint.parent_body == body.name) {
                b.stations_m.push_back(toVec3(joint.parent_frame.translation_m));
            }
        }
        // Every body is some joint's child (ModelSpec::validate), so it has an attachment.
        if (b.stations_m.size() == 1) {
            const SimTK::Vec3 attachment = b.stations_m[0];
            b.stations_m.push_back(attachment.norm() > 0 ? SimTK::Vec3(0)
                                                         : toVec3(body.mass_center_m));
        }
        bodies.push_back(b);
    }
    return bodies;
}

ScenePoint inGround(const SimTK::State& state, const SimTK::MobilizedBody& body,
                    const SimTK::Vec3& station) {
    const SimTK::Vec3 p = body.findStationLocationInGround(state, station);
    return {p[0], p[1]};
}

std::string captionOf(double time_s, const BuiltModel& model, const SimTK::State& state) {
    std::string caption = "t = " + formatNumber(std::round(time_s * 100) / 100, 6) + " s";
    for (const BuiltCoordinate& c : model.getCoordinates()) {
        if (!c.locked) {
            const double degrees = c.body.getOneQ(state, 0) * 180.0 / SimTK::Pi;
            caption +=
                "\n" + c.joint_name + " " + formatNumber(std::round(degrees * 10) / 10, 6) + " deg";
        }
    }
    return caption;
}

} // namespace

void requireSomethingToDraw(const ModelSpec& model) {
    if (model.bodies.empty() && model.muscles.empty()) {
        throw std::invalid_argument("cannot animate model '" + model.name +
                                    "': it has no body and no muscle to draw");
    }
}

Animation makeArmAnimation(const BuiltModel& model, const Trajectory& trajectory,
                           const std::string& title) {
    const ModelSpec& spec = model.getSpec();
    requireSomethingToDraw(spec);
    if (trajectory.getNumRows() == 0) {
        throw std::invalid_argument("cannot animate model '" + spec.name +
                                    "': the run has no sampled rows");
    }
    const std::size_t time = trajectory.findColumn("time");
    const double interval_s =
        trajectory.getNumRows() > 1 ? trajectory.get(1, time) - trajectory.get(0, time) : 0.04;
    const std::size_t stride =
        std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(0.04 / interval_s)));

    const std::vector<BodyStations> bodies = bodyStations(spec);
    std::vector<std::optional<std::size_t>> angle_columns, activation_columns;
    for (const BuiltCoordinate& c : model.getCoordinates()) {
        angle_columns.push_back(columnOf(trajectory, c.joint_name + "_angle"));
    }
    const std::vector<std::string> activations = findMuscleColumns(trajectory, "activation");
    for (std::size_t m = 0; m < spec.muscles.size(); ++m) {
        activation_columns.push_back(m < activations.size() ? columnOf(trajectory, activations[m])
                                                            : std::nullopt);
    }

    Animation animation{title, {}, interval_s * static_cast<double>(stride)};
    SimTK::State state = model.makeInitialState(false);
    for (std::size_t row = 0; row < trajectory.getNumRows(); row += stride) {
        for (std::size_t k = 0; k < angle_columns.size(); ++k) {
            if (angle_columns[k]) {
                model.getCoordinates()[k].body.setOneQ(state, 0,
                                                       trajectory.get(row, *angle_columns[k]));
            }
        }
        model.getSystem().realize(state, SimTK::Stage::Position);
        SceneFrame frame{trajectory.get(row, time), {}, {}, {}, {}};
        for (const BodyStations& b : bodies) {
            SceneBody drawn{b.name, {}};
            for (const SimTK::Vec3& station : b.stations_m) {
                drawn.segment.push_back(inGround(state, model.getBody(b.name), station));
            }
            frame.bodies.push_back(drawn);
        }
        for (const PinJointSpec& joint : spec.joints) {
            frame.joints.push_back(inGround(state, model.getBody(joint.parent_body),
                                            toVec3(joint.parent_frame.translation_m)));
        }
        for (std::size_t m = 0; m < spec.muscles.size(); ++m) {
            SceneMuscle muscle{spec.muscles[m].name, {}, 0.0};
            for (const PathPoint& point : model.getMuscles()[m].getPath().getPoints()) {
                if (!point.isActive(state)) {
                    continue; // a conditional point off the path in this pose
                }
                muscle.path.push_back(inGround(state, point.body, point.calcLocation(state)));
            }
            muscle.activation =
                activation_columns[m] ? trajectory.get(row, *activation_columns[m]) : 0.0;
            frame.muscles.push_back(muscle);
        }
        frame.caption = captionOf(frame.time_s, model, state);
        animation.frames.push_back(frame);
    }
    return animation;
}

} // namespace musclesim::io
