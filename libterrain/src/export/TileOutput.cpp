#include "export/TileOutput.hpp"

#include <terrain/Error.hpp>

#include "core/AtomicFile.hpp"

#include <algorithm>
#include <fstream>

namespace terrain::detail {

namespace fs = std::filesystem;

TileOutput::TileOutput(fs::path directory, bool syncToDisk)
    : m_directory(std::move(directory))
    , m_sync(syncToDisk) {
    std::error_code ec;
    if (fs::exists(m_directory, ec) && !fs::is_directory(m_directory, ec)) {
        throw Error(ErrorCode::Io, "tiles: the output folder '" + m_directory.string() +
                                       "' is a file; give a folder");
    }
    makeFolders(m_directory);
}

void TileOutput::makeFolders(const fs::path& folder) {
    std::lock_guard<std::mutex> lock(m_mutex);
    std::vector<fs::path> missing;
    std::error_code ec;
    for (fs::path p = folder; !p.empty() && !fs::exists(p, ec); p = p.parent_path()) {
        missing.push_back(p);
        if (p == p.parent_path()) {
            break;
        }
    }
    for (auto it = missing.rbegin(); it != missing.rend(); ++it) {
        if (!fs::create_directory(*it, ec) && !fs::is_directory(*it)) {
            const std::string why = ec ? ec.message() : "not a folder";
            throw Error(ErrorCode::Io,
                        "tiles: cannot create the output folder '" + folder.string() + "'" +
                            (*it == folder ? "" : " (at '" + it->string() + "')") + ": " + why);
        }
        m_newFolders.push_back(*it);
    }
}

std::size_t TileOutput::write(const fs::path& relative, const std::vector<std::uint8_t>& bytes) {
    const fs::path path = m_directory / relative;
    makeFolders(path.parent_path());
    std::error_code ec;
    const bool existed = fs::exists(path, ec);
    AtomicFile file(path);
    {
        std::ofstream out(file.temporaryPath(), std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
        out.flush();
        if (!out) {
            throw Error(ErrorCode::Io,
                        "tiles: writing '" + path.string() + "' failed (is the disk full?)");
        }
    }
    file.commit(m_sync);
    if (!existed) {
        std::lock_guard<std::mutex> lock(m_mutex);
        m_newFiles.push_back(path);
    }
    return bytes.size();
}

void TileOutput::rollback() noexcept {
    std::lock_guard<std::mutex> lock(m_mutex);
    std::error_code ec;
    for (const fs::path& file : m_newFiles) {
        fs::remove(file, ec);
    }
    // Deepest first: a folder made later is never the parent of one made earlier... except
    // across threads, so sort by depth instead of trusting the order.
    std::sort(m_newFolders.begin(), m_newFolders.end(), [](const fs::path& a, const fs::path& b) {
        return std::distance(a.begin(), a.end()) > std::distance(b.begin(), b.end());
    });
    for (const fs::path& folder : m_newFolders) {
        fs::remove(folder, ec); // only when empty
    }
    m_newFiles.clear();
    m_newFolders.clear();
}

} // namespace terrain::detail
