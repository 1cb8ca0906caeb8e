#pragma once

namespace terrain {

// What kind of failure a terrain::Error reports.
enum class ErrorCode {
    Unspecified,   // not classified
    InvalidValue,  // a setting, field or argument outside what it accepts (the key is named)
    Io,            // a file that cannot be opened, read, written or renamed (the path is named)
    BadData,       // a file's contents are malformed, truncated or of an unsupported kind
    LimitExceeded, // a size beyond a configured or driver limit (maxBytes, GL_MAX_TEXTURE_SIZE)
    Gl,            // the GL context or driver: creation, a missing entry point, a shader's compile
    ContextLost,   // the driver reset the GL context: remake it and everything made in it
};

} // namespace terrain
