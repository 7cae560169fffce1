#pragma once
// The reflex laws as the command line and MusclesimReflex give them: each law's name, what it
// computes, and its keys (where each value goes, its unit, its default from the law's own
// Parameters), from which both the parser and the help text are made. Internal to the io library.

#include "KeyValues.h"

#include "musclesim/model/ModelSpec.h"

#include <memory>
#include <string>

namespace musclesim::io::detail {

/// The law `law` with the keys `keys` holds (the law's own keys; the caller reads the rest and
/// calls keys.finish()). A parameter the law refuses is reported as keys.fail does.
std::shared_ptr<const ReflexLaw> makeLawFromKeys(const std::string& law, KeyValues& keys,
                                                 const ModelSpec& spec);

/// Every law with its keys and defaults, one paragraph (the --reflex help).
std::string describeLawForms();

} // namespace musclesim::io::detail
