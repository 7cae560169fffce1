#include "musclesim/support/Log.h"

#include <cstdio>
#include <mutex>

namespace musclesim {

namespace {
std::mutex g_sink_mutex;
LogSink g_sink;

void defaultSink(LogLevel level, const std::string& message) {
    if (level == LogLevel::Warning) {
        std::fprintf(stderr, "musclesim: warning: %s\n", message.c_str());
    }
}
} // namespace

LogSink setLogSink(LogSink sink) {
    std::lock_guard<std::mutex> lock(g_sink_mutex);
    LogSink previous = std::move(g_sink);
    g_sink = std::move(sink);
    return previous;
}

void logMessage(LogLevel level, const std::string& message) {
    std::lock_guard<std::mutex> lock(g_sink_mutex);
    if (g_sink) {
        g_sink(level, message);
    } else {
        defaultSink(level, message);
    }
}

} // namespace musclesim
