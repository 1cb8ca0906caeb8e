#pragma once

#include "core/HeaderClaims.hpp"

namespace terrain::detail {

class ByteReader;

// Reads a BMP's file and DIB headers (BITMAPCOREHEADER or BITMAPINFOHEADER and its successors)
// without decoding pixels. OpenImageIO decodes a run-length-encoded BMP whole inside open(), into
// a buffer sized from the header's width and height, before any size check of ours could run: a
// 70-byte file claiming 16711684 x 238 pixels made it throw std::length_error.
// bufferBytes: the pixel buffer the headers claim, as a reader sizes it, width x height at 4
// bytes a pixel (palette and RLE images expand to RGB or RGBA).
HeaderClaims bmpStructure(const ByteReader& bytes);

} // namespace terrain::detail
