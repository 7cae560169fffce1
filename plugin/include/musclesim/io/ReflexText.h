#pragma once
/** @file
The command line's reflexes (`--reflex [MUSCLE=]LAW:KEY=VALUE,...`), each a law of
physics/reflexes/ReflexLaw.h added to the muscle's excitation (without MUSCLE, to every muscle's).
The laws, their keys and defaults are listed by reflexTextHelp() (`musclesim run --help`), which is
made from the same table as the parser; docs/REFLEXES.md has the equations. Every law also takes
`delay_ms` (a pure transmission delay of what it senses), `lag_ms` (a first-order lag on its
output) and `name`.
*/

#include "musclesim/model/ModelSpec.h"

#include <string>

namespace musclesim::io {

/// Adds the reflex `text` describes to its muscle(s) in `spec`. Throws std::invalid_argument
/// starting "<where> <text>: " for an unknown law, key, muscle or a bad value.
void applyReflexText(ModelSpec& spec, const std::string& text, const std::string& where);

/// The law `law` ("toy", "tsrt", "muscle", "falisse", "spindle") with its keys `keys`
/// ("KEY=VALUE,...", the law's own keys only: no delay, lag or name), as the .osim's
/// MusclesimReflex gives them. Throws std::invalid_argument starting "<context>: ".
std::shared_ptr<const ReflexLaw> makeReflexLaw(const std::string& law, const std::string& keys,
                                               const ModelSpec& spec, const std::string& context);

/// The forms and keys, one paragraph, for the app's --help.
const std::string& reflexTextHelp();

} // namespace musclesim::io
