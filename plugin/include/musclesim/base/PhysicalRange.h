#pragma once
/** @file
The ranges a model's physical quantities may take, whatever the value came from (a model file,
--set, a sweep's grid or runs file, Python): each element checks its own when it is constructed.

The bounds are wide enough for any vertebrate's limb and muscles, with room (a mouse's fibers
are a few millimetres and its muscles' forces a fraction of a newton; a horse's tendons reach a
metre and its muscles ten kilonewtons), and narrow enough that no product the equations form
leaves a double's range or its precision: a fiber of 1e-300 m or a muscle of 1e30 N is no
animal's, and the integration cannot follow it.
*/

#include "musclesim/base/ParameterError.h"

#include <cmath>
#include <string>

namespace musclesim {

/// An inclusive range [min, max] of one kind of quantity, in `unit`.
struct PhysicalRange {
    const char* quantity; ///< what kind of quantity, for the message: "a muscle's length"
    double min;
    double max;
    const char* unit; ///< "m", "N", "s", ...; "" for a dimensionless quantity
};

/// Muscle and tendon lengths (optimal fiber, tendon slack, fiber) [m].
inline constexpr PhysicalRange kMuscleLengthRange{"a muscle's or tendon's length", 1e-4, 10.0, "m"};
/// A muscle's maximum isometric force [N].
inline constexpr PhysicalRange kMuscleForceRange{"a muscle's force", 1e-3, 1e6, "N"};
/// A muscle's maximum contraction velocity [optimal fiber lengths per second].
inline constexpr PhysicalRange kContractionVelocityRange{"a maximum contraction velocity", 1e-2,
                                                         1e3, "optimal fiber lengths/s"};
/// Time constants of activation, deactivation and a reflex's lag [s].
inline constexpr PhysicalRange kTimeConstantRange{"a time constant", 1e-4, 1e3, "s"};
/// A reflex's transmission delay, when it has one [s].
inline constexpr PhysicalRange kDelayRange{"a transmission delay", 1e-4, 1e3, "s"};
/// A body's mass [kg].
inline constexpr PhysicalRange kBodyMassRange{"a body's mass", 1e-6, 1e4, "kg"};
/// A body's moments and products of inertia, in magnitude [kg m^2].
inline constexpr PhysicalRange kInertiaRange{"a moment of inertia", 0.0, 1e4, "kg m^2"};
/// Positions and offsets of frames, mass centers and path points, each component [m].
inline constexpr PhysicalRange kPositionRange{"a position", -100.0, 100.0, "m"};
/// Joint angles and frame orientations [rad] (about 160 turns either way).
inline constexpr PhysicalRange kAngleRange{"an angle", -1e3, 1e3, "rad"};
/// Joint angular speeds [rad/s].
inline constexpr PhysicalRange kAngularSpeedRange{"an angular speed", -1e4, 1e4, "rad/s"};
/// Each component of gravity [m/s^2] (a hundred times the Earth's).
inline constexpr PhysicalRange kGravityRange{"gravity", -1e3, 1e3, "m/s^2"};
/// Thelen 2003's curve constants: strains at one normalized force (FmaxTendonStrain,
/// FmaxMuscleStrain) and shape factors (KshapeActive, KshapePassive, Af) [dimensionless]. Above
/// 100 the passive curve's exp(KshapePassive) leaves nothing of a double's precision.
inline constexpr PhysicalRange kCurveConstantRange{"a curve's strain or shape constant", 1e-4,
                                                   100.0, ""};
/// Thelen's maximum normalized lengthening force Flen and the extrapolation threshold
/// [normalized force].
inline constexpr PhysicalRange kLengtheningForceRange{"a normalized lengthening force", 1e-4, 100.0,
                                                      ""};

inline bool isWithin(const PhysicalRange& range, double value) {
    return value >= range.min && value <= range.max; // false for NaN
}

/// "0.0001 m to 10 m (a muscle's or tendon's length)": the allowed part of a message.
inline std::string describe(const PhysicalRange& range) {
    const std::string unit = range.unit[0] == '\0' ? "" : std::string(" ") + range.unit;
    return formatNumber(range.min, 6) + unit + " to " + formatNumber(range.max, 6) + unit + " (" +
           range.quantity + ")";
}

/// Throws the standard InvalidParameterError unless `value` is within `range`.
inline void requireWithin(const PhysicalRange& range, const std::string& component,
                          const std::string& parameter, double value) {
    if (!isWithin(range, value)) {
        throwInvalidParameter(component, parameter, value, describe(range));
    }
}

} // namespace musclesim
