#include <terrain/Log.hpp>

#include <cstdio>
#include <mutex>

namespace terrain {
namespace {

std::mutex& logMutex() {
    static std::mutex mutex;
    return mutex;
}

LogHandler& currentHandler() {
    static LogHandler handler;
    return handler;
}

const char* levelName(LogLevel level) {
    switch (level) {
    case LogLevel::Debug:
        return "debug";
    case LogLevel::Info:
        return "info";
    case LogLevel::Warning:
        return "warning";
    case LogLevel::Error:
        return "error";
    }
    return "?";
}

} // namespace

void setLogHandler(LogHandler handler) {
    std::lock_guard lock(logMutex());
    currentHandler() = std::move(handler);
}

void log(LogLevel level, std::string_view message) {
    std::lock_guard lock(logMutex());
    if (currentHandler()) {
        currentHandler()(level, message);
        return;
    }
    if (level >= LogLevel::Warning) {
        std::fprintf(stderr, "libterrain %s: %.*s\n", levelName(level), int(message.size()),
                     message.data());
    }
}

} // namespace terrain
