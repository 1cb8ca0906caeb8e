#pragma once

#include <terrain/Log.hpp>

#include <mutex>
#include <string>
#include <vector>

namespace terrain::test {

// While alive, libterrain's warnings (from any thread) are collected here instead of printed;
// the default handler comes back when it goes.
class CapturedWarnings {
public:
    CapturedWarnings() {
        setLogHandler([this](LogLevel level, std::string_view message) {
            if (level == LogLevel::Warning) {
                const std::lock_guard lock(m_mutex);
                m_messages.emplace_back(message);
            }
        });
    }
    ~CapturedWarnings() { setLogHandler({}); }
    CapturedWarnings(const CapturedWarnings&) = delete;
    CapturedWarnings& operator=(const CapturedWarnings&) = delete;

    std::vector<std::string> messages() const {
        const std::lock_guard lock(m_mutex);
        return m_messages;
    }

private:
    mutable std::mutex m_mutex;
    std::vector<std::string> m_messages;
};

} // namespace terrain::test
