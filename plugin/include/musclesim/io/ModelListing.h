#pragma once
/** @file
A model as text: every property of a ModelSpec on its own line, `COMPONENT.PROPERTY = VALUE` with
OpenSim's property names (the names `--set` takes), numbers in the fewest digits that read back
exactly. What `musclesim model MODEL.osim` prints: what musclesim read, defaults included, so a
researcher sees every value the simulation uses; two models with the same listing and the same
excitations simulate the same.
*/

#include "musclesim/model/ModelSpec.h"

#include <string>

namespace musclesim::io {

/// One line per property, in the model's order: the model, bodies, joints and their
/// coordinates, muscles (parameters, curves, path points, excitation), coordinate limits.
std::string listModelProperties(const ModelSpec& model);

} // namespace musclesim::io
