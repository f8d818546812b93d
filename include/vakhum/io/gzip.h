#pragma once
// gzip (RFC 1952) through zlib: gzip-compressed VRML (.wrl.gz), .nii.gz and
// gzip-encoded NRRD.

#include <cstddef>
#include <string>
#include <string_view>

namespace vakhum {

/// True if `bytes` begins with the gzip magic 1f 8b.
bool is_gzip(std::string_view bytes);

/// One gzip member holding `data` (zlib level 1 to 9).
std::string gzip_compress(std::string_view data, int level = 6);

/// Inflates `compressed` (concatenated members allowed, trailing zero
/// padding tolerated) to at most `max_bytes` bytes, growing the output 1 MiB
/// at a time so that the limit is checked before memory is taken (a
/// decompression bomb is refused, not allocated). Throws ParseError naming
/// `name` on damaged, truncated or oversized data, with the byte offset.
std::string gzip_decompress(std::string_view compressed, std::size_t max_bytes, const std::string& name);

}  // namespace vakhum
