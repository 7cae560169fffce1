#pragma once
// Applying --set settings to an .osim document (internal to the io library).

#include "OsimElement.h"

namespace musclesim::io::detail {

/// Writes `setting`'s value into `document` below `model`, creating the property if absent, and
/// records the element's origin in `context` for messages. Throws OsimError if the component
/// cannot be found (or is ambiguous) or the target is an object or an ignored element.
void applySetting(tinyxml2::XMLDocument& document, tinyxml2::XMLElement* model,
                  const PropertySetting& setting, OsimContext& context);

} // namespace musclesim::io::detail
