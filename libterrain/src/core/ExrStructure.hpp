#pragma once

#include "core/HeaderClaims.hpp"

namespace terrain::detail {

class ByteReader;

// What an OpenEXR file's headers say before a decoder allocates anything for them; bufferBytes:
// the largest buffer a reader sizes from them (the whole image in all its channels, one block of
// scan lines as its compression groups them, or one tile).
using ExrStructure = HeaderClaims;

// Walks an EXR file's headers (attributes: name, type, size, value) and the size of its chunk
// offset tables without decoding pixels. OpenEXR allocates what a header claims (an opaque
// attribute's size, a preview's width * height, a string vector's lengths, a chunk offset table
// of one entry per block of the data window) before it reads the bytes, so a 100-byte file could
// ask for gigabytes; here every claim is held against the bytes the file has.
ExrStructure exrStructure(const ByteReader& bytes);

} // namespace terrain::detail
