#pragma once
// The files of one tiled export: each written to a temporary name and renamed into place, and
// remembered with the folders made for them, so a failed export can take back what it wrote and
// leave the output folder as it found it (tiles it replaced in an older pyramid stay replaced).

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <mutex>
#include <vector>

namespace terrain::detail {

class TileOutput {
public:
    // Creates `directory` (and its missing parents) when needed; throws Error naming it when
    // it cannot.
    TileOutput(std::filesystem::path directory, bool syncToDisk);

    // Writes `bytes` to directory / relative; returns their size. Thread-safe. Throws Error
    // naming the file (a full disk: "is the disk full?").
    std::size_t write(const std::filesystem::path& relative,
                      const std::vector<std::uint8_t>& bytes);

    // Removes every file this export wrote that did not exist before, then the folders it made,
    // deepest first. Never throws.
    void rollback() noexcept;

    const std::filesystem::path& directory() const { return m_directory; }

private:
    // Creates `folder` and its missing parents, remembering those it made.
    void makeFolders(const std::filesystem::path& folder);

    std::filesystem::path m_directory;
    bool m_sync;
    std::mutex m_mutex;
    std::vector<std::filesystem::path> m_newFiles;
    std::vector<std::filesystem::path> m_newFolders;
};

} // namespace terrain::detail
