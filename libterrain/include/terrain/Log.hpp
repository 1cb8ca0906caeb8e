#pragma once

#include <functional>
#include <string_view>

namespace terrain {

enum class LogLevel { Debug, Info, Warning, Error };

// Where libterrain's messages go (driver debug output in debug builds, notices, warnings).
// The default handler prints warnings and errors to stderr; pass an empty function to restore it.
using LogHandler = std::function<void(LogLevel, std::string_view)>;
void setLogHandler(LogHandler handler);

// Sends one message to the current handler. Thread-safe.
void log(LogLevel level, std::string_view message);

} // namespace terrain
