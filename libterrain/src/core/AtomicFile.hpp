#pragma once

#include <filesystem>

namespace terrain {

// Writes that never leave a partial file: callers write to temporaryPath() (a unique name in the
// destination's folder, so the final rename cannot cross file systems) and call commit(), which
// renames it over the destination. Without commit() the destructor removes the temporary file.
class AtomicFile {
public:
    // Throws Error when the destination is a directory or its folder does not exist.
    explicit AtomicFile(const std::filesystem::path& destination);
    ~AtomicFile();
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    const std::filesystem::path& temporaryPath() const { return m_temporary; }
    const std::filesystem::path& destination() const { return m_destination; }
    // Flushes the temporary file to disk (unless syncToDisk is false: then only the rename's
    // atomicity for readers remains, see docs/export.md) and renames it onto the destination;
    // throws Error on failure.
    void commit(bool syncToDisk = true);

private:
    std::filesystem::path m_destination;
    std::filesystem::path m_temporary;
    bool m_committed = false;
};

} // namespace terrain
