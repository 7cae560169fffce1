#pragma once
/** @file
Where musclesim reports what it did on the user's behalf: configuration it resolved as OpenSim does
(docs/PHYSICS.md §1.2), and numerical events in a simulation. Messages go to a sink; the default
sink prints warnings to stderr and drops informational messages. Embedders replace the sink to route
messages into their own logging. The sink may be called from any thread; it is called under a lock.
*/

#include <functional>
#include <string>

namespace musclesim {

enum class LogLevel { Info, Warning };

using LogSink = std::function<void(LogLevel level, const std::string& message)>;

/// Replaces the sink (an empty function restores the default). Returns the previous one.
LogSink setLogSink(LogSink sink);

/// Sends a message to the sink.
void logMessage(LogLevel level, const std::string& message);

} // namespace musclesim
