#pragma once
/** @file
A model as a list of properties: every property of a ModelSpec under OpenSim's property names (the
names `--set` takes), `COMPONENT.PROPERTY`, with its typed value. As text, one
`COMPONENT.PROPERTY = VALUE` line each, numbers in the fewest digits that read back exactly: what
`musclesim model MODEL.osim` prints and Python's `Model.get` reads. It shows what musclesim read,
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
};

/// Every property, in the model's order: the model, bodies, joints and their coordinates,
/// muscles (parameters, curves, path points, excitation, reflexes), coordinate limits.
std::vector<ListedProperty> listModelPropertyValues(const ModelSpec& model);

/// The same as text: one `COMPONENT.PROPERTY = VALUE` line per property.
std::string listModelProperties(const ModelSpec& model);

/// One value as the text listing writes it.
std::string formatListedValue(const ListedValue& value);

} // namespace musclesim::io
