#pragma once
/** @file
ModelSpec: one in-memory description of the class of model musclesim builds (and the .osim reader
accepts): rigid bodies joined to ground or to each other by pin joints with offset frames, and
Millard or Thelen muscles along straight-segment paths, each driven by one excitation source.

Conventions (OpenSim's): a body's mass center and inertia are given in its own frame, the inertia
about the mass center; a pin joint rotates its child about a common axis of two offset frames (z for
OpenSim's PinJoint, any for a CustomJoint of one rotation), one fixed on the parent and one on the
child, each given by a translation and a body-fixed X-Y-Z
rotation sequence; the joint coordinate is the rotation angle [rad]. Ground is named "ground".

validate() checks the description as a whole (names unique and resolvable, a tree rooted at
ground, parameters in range) and throws InvalidModelError naming the element and field.
*/

#include "musclesim/physics/CoordinateLimit.h"
#include "musclesim/physics/Excitation.h"
#include "musclesim/physics/MillardMuscle.h"
#include "musclesim/physics/MuscleModel.h"
#include "musclesim/physics/motions/PrescribedAngle.h"
#include "musclesim/physics/reflexes/ReflexLaw.h"
#include "musclesim/physics/thelen/ThelenMuscle.h"

#include <array>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace musclesim {

/// A three-vector of plain doubles (kept free of Simbody types so descriptions stay simple).
using Vec3d = std::array<double, 3>;

/// The kinds of element a model description holds, as an InvalidModelError names them.
enum class ModelElementKind { Model, Body, Joint, Muscle, CoordinateLimit };

/// "model", "body", "joint", "muscle", "coordinate limit".
const char* toString(ModelElementKind kind);

/// A model description that cannot be built. When the fault is in one element, the error names
/// it as fields (kind and name), so a reader can point at that element's place in its file, and
/// in its message: "muscle 'biceps': ...".
class InvalidModelError : public std::invalid_argument {
public:
    /// A fault of the model as a whole, or of no one element.
    explicit InvalidModelError(const std::string& message) : std::invalid_argument(message) {}
    InvalidModelError(ModelElementKind kind, const std::string& element_name,
                      const std::string& message);

    ModelElementKind getElementKind() const { return m_kind; }
    /// Empty for a fault of the model as a whole.
    const std::string& getElementName() const { return m_element_name; }

private:
    ModelElementKind m_kind = ModelElementKind::Model;
    std::string m_element_name;
};

struct BodySpec {
    std::string name;
    double mass_kg = 0.0;         ///< > 0
    Vec3d mass_center_m{0, 0, 0}; ///< in the body frame
    /// [Ixx Iyy Izz Ixy Ixz Iyz] about the mass center, in the body frame [kg m²].
    std::array<double, 6> inertia_kgm2{0, 0, 0, 0, 0, 0};
};

/// A frame fixed on a body: translation from the body origin and body-fixed X-Y-Z rotations.
struct OffsetFrameSpec {
    Vec3d translation_m{0, 0, 0};
    Vec3d orientation_rad{0, 0, 0};
};

/// One axis of a CustomJoint's SpatialTransform (OpenSim's TransformAxis).
struct TransformAxisSpec {
    Vec3d axis{1.0, 0.0, 0.0}; ///< as given (Simbody normalizes it)
    /// The angle [rad] about the axis (a rotation) or the displacement [m] along it (a
    /// translation) as a function of the joint's coordinate q [rad] (ExcitationSource read as
    /// a function of one argument); it needs its second derivative. Null: 0.
    std::shared_ptr<const ExcitationSource> function;
    bool of_coordinate = false; ///< false: the function at 0, whatever q is (no coordinate listed)
};

struct PinJointSpec {
    std::string name;                 ///< e.g. "elbow"
    std::string parent_body;          ///< "ground" or a body name
    OffsetFrameSpec parent_frame;     ///< the joint frame on the parent
    std::string child_body;           ///< the body this joint moves
    OffsetFrameSpec child_frame;      ///< the joint frame on the child
    /// The rotation axis, the same in both joint frames, as given (not necessarily unit):
    /// (0, 0, 1) for OpenSim's PinJoint, a CustomJoint's rotation axis otherwise.
    Vec3d axis{0.0, 0.0, 1.0};
    /// Not empty: a CustomJoint that is not a pin, its six axes in OpenSim's order (rotation1-3,
    /// a body-fixed sequence, then translation1-3 along the parent frame's axes), each a
    /// function of the one coordinate; built as Simbody's function-based mobilizer, and `axis`
    /// is then unused.
    std::vector<TransformAxisSpec> spatial_transform;
    bool isFunctionBased() const { return !spatial_transform.empty(); }
    std::string coordinate_name;      ///< e.g. "elbow_coord_0"
    double default_value_rad = 0.0;   ///< initial angle
    double default_speed_radps = 0.0; ///< initial angular speed
    bool locked = false;              ///< held at default_value_rad (speed 0)
    /// The coordinate's range [rad] (OpenSim's default [-10, 10]): what a MovingPathPoint's
    /// argument is clamped to; no limit on the motion (OpenSim's forward dynamics has none).
    double range_min_rad = -10.0;
    double range_max_rad = 10.0;
    /// Non-null: the angle follows this function of time exactly (a motor moves the joint;
    /// default_value_rad and default_speed_radps are then unused). Not with `locked`.
    std::shared_ptr<const PrescribedAngle> prescribed_angle;
};

struct PathPointSpec {
    std::string name;          ///< e.g. "origin"
    std::string body;          ///< "ground" or a body name
    Vec3d location_m{0, 0, 0}; ///< in that body's frame
    /// Not empty: OpenSim's ConditionalPathPoint, on the path only while this pin coordinate
    /// is within [range_min_rad, range_max_rad] (widened by 1e-5 rad, as OpenSim does).
    std::string condition_coordinate;
    double range_min_rad = 0.0;
    double range_max_rad = 0.0;
    /// Not empty: OpenSim's MovingPathPoint, whose location in its body is
    /// (f_x(q), f_y(q), f_z(q)) of this pin coordinate's angle q [rad], clamped to the
    /// coordinate's range; location_m is then unused.
    std::string moving_coordinate;
    /// f_x, f_y, f_z [m] of q (ExcitationSource read as a function of one argument, q for t).
    std::array<std::shared_ptr<const ExcitationSource>, 3> moving_location;
    bool isMoving() const { return !moving_coordinate.empty(); }
};

/// A reflex adding to a muscle's excitation (physics/reflexes/ReflexLaw.h), as OpenSim adds a
/// controller's output to the others'.
struct ReflexSpec {
    std::string name;                     ///< e.g. "reflex" (its controller's name)
    std::shared_ptr<const ReflexLaw> law; ///< its coordinate, if it reads one, must be a pin's
    /// Pure transmission delay of what the law senses [s], >= 0 (typically 0.02-0.04 s): the
    /// law reads the state at t − delay (before the start: the initial state).
    double delay_s = 0.0;
    /// > 0: a first-order lag on the law's output with this time constant [s] (a continuous
    /// state, Falisse et al. 2018's form); 0: none.
    double lag_s = 0.0;
};

/// What bounds a muscle's summed excitation (prescribed control plus reflexes) before it drives
/// the activation dynamics. OpenSim clamps nothing (its min_control and max_control are "used
/// primarily when solving for control values"); a reflex study may want the physiological range.
enum class ExcitationClamp {
    None,         ///< OpenSim's behaviour (the default)
    ZeroToOne,    ///< [0, 1]
    ControlRange, ///< [min_control, max_control]
};
/// "none", "unit" or "controls"; parseExcitationClamp throws std::invalid_argument otherwise.
const char* toString(ExcitationClamp clamp);
ExcitationClamp parseExcitationClamp(const std::string& name);

/// The muscle models a description may name, by OpenSim's class names.
enum class MuscleType { Millard2012EquilibriumMuscle, Thelen2003Muscle };
const char* toString(MuscleType type);

struct MuscleSpec {
    std::string name; ///< e.g. "biceps"
    MuscleType type = MuscleType::Millard2012EquilibriumMuscle;
    MillardMuscleParameters
        parameters;                ///< the Millard muscle's (type Millard2012EquilibriumMuscle)
    ThelenMuscleParameters thelen; ///< the Thelen muscle's (type Thelen2003Muscle)
    std::vector<PathPointSpec> path;                    ///< origin, via points, insertion
    std::shared_ptr<const ExcitationSource> excitation; ///< null: constant 0 (OpenSim's default)
    std::vector<ReflexSpec> reflexes; ///< added to the excitation (none: the excitation alone)
    ExcitationClamp excitation_clamp = ExcitationClamp::None;

    /// The muscle model this describes; throws InvalidParameterError as its constructor does.
    std::unique_ptr<MuscleModel> makeModel() const;
    /// The parameters of the chosen type that every muscle has.
    ActivationParameters& activation();
    const ActivationParameters& activation() const;
    double& defaultActivation();
    double minControl() const;
    double maxControl() const;
    bool hasRigidTendon() const;
    bool ignoresActivationDynamics() const;
};

/// OpenSim's CoordinateLimitForce on one pin coordinate (physics/CoordinateLimit.h).
struct CoordinateLimitSpec {
    std::string name;       ///< e.g. "elbow_limit"
    std::string coordinate; ///< a pin joint's coordinate_name, e.g. "elbow_coord_0"
    CoordinateLimitParameters parameters;
};

struct ModelSpec {
    std::string name = "model";
    Vec3d gravity_mps2{0.0, -9.80665, 0.0};
    std::vector<BodySpec> bodies;
    std::vector<PinJointSpec> joints;
    std::vector<MuscleSpec> muscles;
    std::vector<CoordinateLimitSpec> coordinate_limits;

    /// Throws InvalidModelError naming the element and field at the first problem.
    void validate() const;

    /// Drives every muscle with `excitation` (what `--excitation` does).
    void setEveryExcitation(const std::shared_ptr<const ExcitationSource>& excitation);
    /// Bounds every muscle's summed excitation so (what `--clamp-excitation` does).
    void setEveryExcitationClamp(ExcitationClamp clamp);
    /// Relaxes every muscle: excitation 0 and activation starting at that excitation's steady
    /// state (a_min), not default_activation, so nothing moves at rest (what the virtual clinical
    /// tests do).
    void relaxEveryMuscle();
    /// The joint of `coordinate`, or with "" the model's only unlocked one; throws
    /// InvalidModelError beginning with `context` if there is none, several, or it is locked.
    PinJointSpec& findUnlockedJoint(const std::string& coordinate, const std::string& context);
    /// Locks every joint but `moved` that is neither locked nor prescribed, at its default value
    /// (a clinician holds the rest of the limb still while testing one joint); returns their
    /// coordinates' names.
    std::vector<std::string> holdEveryJointBut(const PinJointSpec& moved);
    /// Gives every muscle this activation formulation (what `--activation-formulation` does).
    void setEveryActivationFormulation(ActivationFormulation formulation);
};

} // namespace musclesim
