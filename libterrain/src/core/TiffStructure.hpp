#pragma once

#include "core/HeaderClaims.hpp"

namespace terrain::detail {

class ByteReader;

// Reads a classic TIFF's first directory (size, samples, bits, strips) without decoding pixels.
// OpenImageIO 2.4 reads a compressed, stripped TIFF in chunks of scanlines rounded up to whole
// strips, and sizes that buffer from RowsPerStrip as the file gives it, not clamped to the image:
// a 162-byte file of 2 x 1026 pixels claiming 721420389 rows per strip made it allocate 5.8 GB.
// bufferBytes: RowsPerStrip x one row's bytes when RowsPerStrip is set to more rows than the
// image has (2^32 - 1, the TIFF default for "one strip", is what readers expect and clamp), else
// 0 (a legal strip is within the image, which Image already holds against the limit). BigTIFF
// and tiled files claim nothing here; problem is always "": libtiff reports broken directories
// itself.
HeaderClaims tiffStructure(const ByteReader& bytes);

} // namespace terrain::detail
