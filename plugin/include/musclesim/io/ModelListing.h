#pragma once
/** @file
A model as a list of properties: every property of a ModelSpec under OpenSim's property names (the
names `--set` takes), `COMPONENT.PROPERTY`, with its typed value and unit. As text, one
`COMPONENT.PROPERTY = VALUE` line each, numbers in the fewest digits that read back exactly and a
number's unit after `  # `: what `musclesim model MODEL.osim` prints and Python's `Model.get`
reads.

Units are SI symbols (`N`, `m`, `s`, `rad`, `kg`, `kg m^2`, `m/s^2`, `rad/s`; OpenSim's
CoordinateLimitForce is in degrees: `deg`, `N m/deg`, `N m s/deg`), `1` for a pure number, and a
muscle's own scales for its normalized quantities: `l_opt` (its optimal_fiber_length), `l_s` (its
tendon_slack_length), `F_max` (its max_isometric_force), `v_max` (its max_contraction_velocity,
in l_opt/s); a strain is in the length it is a fraction of. It shows what musclesim read,
defaults included, so a researcher sees every value the simulation uses; two models with the same
listing and the same excitations simulate the same.
*/

#include "musclesim/model/ModelSpec.h"

#include <string>
#include <variant>
#include <vector>

namespace musclesim::io {

/// A listed value: a number, a flag, text, several numbers (a vector such as gravity [m/s²]), or
/// nothing (an optional curve property left to be derived from the curve's others).
using ListedValue = std::variant<double, bool, std::string, std::vector<double>, std::monostate>;

struct ListedProperty {
    std::string name; ///< `COMPONENT.PROPERTY`, as `--set` takes it
    ListedValue value;
    std::string unit; ///< a number's, as above; empty for a flag or text
};

/// Every property, in the model's order: the model, bodies, joints and their coordinates,
/// muscles (parameters, curves, path points, excitation, reflexes), coordinate limits.
std::vector<ListedProperty> listModelPropertyValues(const ModelSpec& model);

/// The same as text: one `COMPONENT.PROPERTY = VALUE` line per property.
std::string listModelProperties(const ModelSpec& model);

/// One value as the text listing writes it.
std::string formatListedValue(const ListedValue& value);

} // namespace musclesim::io
