#include "core/AtomicFile.hpp"

#include <terrain/Error.hpp>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <unistd.h>

namespace terrain {

AtomicFile::AtomicFile(const std::filesystem::path& destination)
    : m_destination(destination) {
    std::error_code ec;
    const std::string name = destination.string();
    if (destination.empty() || destination.filename().empty()) {
        throw Error(ErrorCode::Io, "output '" + name + "': not a file name");
    }
    if (std::filesystem::is_directory(destination, ec)) {
        throw Error(ErrorCode::Io, "output '" + name + "': is a directory; give a file name");
    }
    const std::filesystem::path folder =
        destination.has_parent_path() ? destination.parent_path() : std::filesystem::path(".");
    if (!std::filesystem::is_directory(folder, ec)) {
        throw Error(ErrorCode::Io,
                    "output '" + name + "': folder '" + folder.string() + "' does not exist");
    }
    if (::access(folder.c_str(), W_OK) != 0) {
        throw Error(ErrorCode::Io, "output '" + name + "': folder '" + folder.string() +
                                       "' is not writable: " + std::strerror(errno));
    }
    // The extension stays last so writers that choose a format by extension still do. Built
    // by appending: GCC 12 at -O3 gives a false -Wrestrict for chains of operator+.
    static std::atomic<unsigned> counter{0};
    std::string temporary = ".";
    temporary += destination.stem().string();
    temporary += ".tmp-";
    temporary += std::to_string(::getpid());
    temporary += '-';
    temporary += std::to_string(counter.fetch_add(1));
    temporary += destination.extension().string();
    m_temporary = folder / temporary;
}

AtomicFile::~AtomicFile() {
    if (!m_committed) {
        std::error_code ec;
        std::filesystem::remove(m_temporary, ec);
    }
}

void AtomicFile::commit(bool syncToDisk) {
    const std::string name = m_destination.string();
    if (syncToDisk) {
        const int fd = ::open(m_temporary.c_str(), O_RDONLY);
        if (fd < 0) {
            throw Error(ErrorCode::Io,
                        "output '" + name + "': temporary file vanished: " + std::strerror(errno));
        }
        const bool synced = ::fsync(fd) == 0;
        const int syncErrno = errno;
        ::close(fd);
        if (!synced) {
            throw Error(ErrorCode::Io, "output '" + name + "': flushing to disk failed: " +
                                           std::strerror(syncErrno));
        }
    }
    std::error_code ec;
    std::filesystem::rename(m_temporary, m_destination, ec);
    if (ec) {
        throw Error(ErrorCode::Io,
                    "output '" + name + "': cannot replace the file: " + ec.message());
    }
    m_committed = true;
}

} // namespace terrain
