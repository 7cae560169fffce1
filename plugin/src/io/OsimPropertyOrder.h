#pragma once
// Where a property that a --set creates goes among its object's children: the place OpenSim
// 4.5.2 writes it, so a written model reads like one OpenSim saved. Internal to the io library.

#include <tinyxml2.h>

#include <string>

namespace musclesim::io::detail {

/// Inserts `property` (a new element) into `object` where OpenSim writes that property among
/// the ones `object` already has (before the description comment of the property that follows
/// it), or last when OpenSim's order for the object's type is not in musclesim's table. An
/// "All properties of this object have their default values." comment is removed: no longer
/// true.
void insertProperty(tinyxml2::XMLElement* object, tinyxml2::XMLElement* property);

} // namespace musclesim::io::detail
