#pragma once
// The properties musclesim reads of the OpenSim element types that carry its numbers
// (Millard2012EquilibriumMuscle, its four curves, Thelen2003Muscle, CoordinateLimitForce), one row
// each, in the order OpenSim 4.5.2 declares them and Object::print writes them, with where each
// value lives in the model description; and OpenSim's property order of every other type a `--set`
// may add to. The reader, the model listing and the written document's property order all come from
// these tables, so each property is named once. Internal to the io library.

#include "musclesim/model/ModelSpec.h"

#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace musclesim::io::detail {

/// Where a property's value lives: a number, a number a curve may instead derive from its other
/// properties (absent: derived), or a flag.
using PropertyField = std::variant<double*, std::optional<double>*, bool*>;

/// One property of an OpenSim element type whose values land in a `Target`.
template <class Target> struct PropertyRow {
    const char* name; ///< OpenSim's property name: the XML tag, and the name `--set` takes
    /// Where its value goes; null for a property the reader handles itself (an object such as a
    /// path or a curve, a socket, or one it checks and ignores).
    PropertyField (*field)(Target&);
    /// The value's unit as the listing shows it (ModelListing.h says the symbols); null for a
    /// flag or a row without a field.
    const char* unit = nullptr;
};

using MuscleRow = PropertyRow<MillardMuscleParameters>;
using LimitRow = PropertyRow<CoordinateLimitParameters>;
using ThelenRow = PropertyRow<ThelenMuscleParameters>;

/// Millard2012EquilibriumMuscle's properties, base classes' first.
const std::vector<MuscleRow>& millardMuscleProperties();
/// Thelen2003Muscle's properties, base classes' first.
const std::vector<ThelenRow>& thelenMuscleProperties();
/// The muscle's curve objects, in OpenSim's order: "ActiveForceLengthCurve", ...
const std::vector<std::string>& millardCurveTypes();
/// One curve's properties (`curve_type` one of millardCurveTypes()); their values land in the
/// muscle's parameters.
const std::vector<MuscleRow>& millardCurveProperties(const std::string& curve_type);
/// CoordinateLimitForce's numeric properties (its socket-like `coordinate` and its flags are read
/// by the reader itself; they are in propertyOrderOf's order).
const std::vector<LimitRow>& coordinateLimitProperties();

/// OpenSim's order of the properties of `type` (an element name such as "Coordinate"), or null
/// for a type whose order musclesim does not know.
const std::vector<std::string>* propertyOrderOf(const std::string& type);

} // namespace musclesim::io::detail
