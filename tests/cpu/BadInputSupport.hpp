#pragma once

// Helpers of the bad-input catalogue tests (docs/bad-input.md): scratch folders, crafted and
// truncated files, folder snapshots, and running a write under a file-size limit ("disk full").
#include <terrain/Error.hpp>

#include <gtest/gtest.h>

#include <array>
#include <csignal>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <iterator>
#include <map>
#include <string>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace terrain::test {

namespace fs = std::filesystem;

// What a call throws: the terrain::Error message, or a marker that fails every "names" check
// when it throws nothing or something else (a std::bad_alloc would be a crash to a tool).
inline std::string errorOf(const std::function<void()>& call) {
    try {
        call();
    } catch (const Error& e) {
        return e.what();
    } catch (const std::exception& e) {
        return std::string("(not a terrain::Error: ") + e.what() + ")";
    }
    return "(no error)";
}

// The call throws terrain::Error and the message contains every part (the input's name and the
// problem).
inline void expectErrorNaming(const std::function<void()>& call,
                              std::initializer_list<std::string> parts) {
    const std::string message = errorOf(call);
    for (const std::string& part : parts) {
        EXPECT_NE(message.find(part), std::string::npos)
            << "message lacks '" << part << "': " << message;
    }
}

// A fresh folder per test, removed afterwards.
class ScratchDir {
public:
    ScratchDir() {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        m_path = fs::temp_directory_path() / ("terrain-bad-input-" + std::to_string(::getpid()) +
                                              "-" + info->test_suite_name() + "-" + info->name());
        fs::remove_all(m_path);
        fs::create_directories(m_path);
    }
    ~ScratchDir() {
        std::error_code ec;
        fs::permissions(m_path, fs::perms::owner_all, ec);
        fs::remove_all(m_path, ec);
    }
    ScratchDir(const ScratchDir&) = delete;
    ScratchDir& operator=(const ScratchDir&) = delete;
    const fs::path& path() const { return m_path; }
    fs::path operator/(const std::string& name) const { return m_path / name; }

private:
    fs::path m_path;
};

inline void writeBytes(const fs::path& path, const std::string& bytes) {
    std::ofstream(path, std::ios::binary).write(bytes.data(), std::streamsize(bytes.size()));
}

inline std::string readBytes(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Keeps the first half of a file: a header that promises more pixels than follow.
inline void truncateToHalf(const fs::path& path) {
    const std::string bytes = readBytes(path);
    writeBytes(path, bytes.substr(0, bytes.size() / 2));
}

// Every file in a folder with its contents, to show that a failure changed nothing.
inline std::map<std::string, std::string> snapshot(const fs::path& dir) {
    std::map<std::string, std::string> files;
    for (const auto& entry : fs::directory_iterator(dir)) {
        files[entry.path().filename().string()] =
            entry.is_regular_file() ? readBytes(entry.path()) : std::string("(folder)");
    }
    return files;
}

inline std::uint32_t crc32(const std::string& bytes) {
    std::uint32_t crc = 0xFFFFFFFFu;
    for (const char c : bytes) {
        crc ^= std::uint8_t(c);
        for (int k = 0; k < 8; ++k) {
            crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
        }
    }
    return ~crc;
}

inline std::string bigEndian(std::uint32_t v) {
    return {char(v >> 24), char(v >> 16), char(v >> 8), char(v)};
}

// A PNG whose header claims width x height 8-bit grey pixels, with a few bytes of data: whole
// chunks, so only the header's size is wrong, and the header alone must get the file refused.
inline std::string pngClaiming(std::uint32_t width, std::uint32_t height) {
    auto chunk = [](const std::string& type, const std::string& data) {
        return bigEndian(std::uint32_t(data.size())) + type + data + bigEndian(crc32(type + data));
    };
    const std::string ihdr =
        bigEndian(width) + bigEndian(height) + std::string("\x08\x00\x00\x00\x00", 5);
    return std::string("\x89PNG\r\n\x1a\n", 8) + chunk("IHDR", ihdr) +
           chunk("IDAT", std::string("\x78\x9c\x63\x00\x00", 5)) + chunk("IEND", "");
}

// Runs `write` in a child process whose files may not grow past `limitBytes`, with SIGXFSZ
// ignored so a write past the limit fails with EFBIG (a full disk, as far as the writer can
// tell) instead of killing the process. Returns the terrain::Error message the child got.
inline std::string errorUnderFileSizeLimit(rlim_t limitBytes, const std::function<void()>& write) {
    std::array<int, 2> pipeEnds{};
    if (::pipe(pipeEnds.data()) != 0) {
        return "(pipe failed)";
    }
    const pid_t child = ::fork();
    if (child == 0) {
        ::close(pipeEnds[0]);
        std::signal(SIGXFSZ, SIG_IGN);
        const rlimit limit{limitBytes, limitBytes};
        ::setrlimit(RLIMIT_FSIZE, &limit);
        const std::string message = errorOf(write);
        const ssize_t written = ::write(pipeEnds[1], message.data(), message.size());
        ::_exit(written == ssize_t(message.size()) ? 0 : 1);
    }
    ::close(pipeEnds[1]);
    std::string message;
    std::array<char, 512> buffer{};
    for (ssize_t n; (n = ::read(pipeEnds[0], buffer.data(), buffer.size())) > 0;) {
        message.append(buffer.data(), std::size_t(n));
    }
    ::close(pipeEnds[0]);
    int status = 0;
    ::waitpid(child, &status, 0);
    if (!WIFEXITED(status)) {
        return "(child died of signal " + std::to_string(WTERMSIG(status)) + ")";
    }
    return message;
}

// A folder the process cannot create files in. Root ignores permission bits, so root gets
// /proc, which refuses new files whatever the user; others get a read-only copy of `dir`.
inline fs::path unwritableFolder(const ScratchDir& scratch) {
    if (::geteuid() == 0) {
        return "/proc";
    }
    const fs::path dir = scratch / "read-only";
    fs::create_directories(dir);
    fs::permissions(dir, fs::perms::owner_read | fs::perms::owner_exec);
    return dir;
}

} // namespace terrain::test
