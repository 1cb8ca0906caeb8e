#pragma once

#include <string>

namespace terrain::detail {

class ByteReader;

// Walks a PNG file's chunks (length, type, data, CRC) without decoding them and returns what is
// wrong with its structure: "" when every chunk is whole and IEND is reached, or the file is not
// a PNG. libpng prints its errors to stderr itself before OpenImageIO sees them, so a truncated
// PNG is found here and never handed to it; the tools keep their one-line messages.
std::string pngStructureProblem(const ByteReader& bytes);

} // namespace terrain::detail
