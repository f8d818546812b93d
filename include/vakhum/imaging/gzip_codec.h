#pragma once
// Whole-buffer gzip (RFC 1952) through zlib, for .nii.gz and gzip-encoded
// NRRD, where the decompressed size is known from the header.

#include <cstddef>
#include <string>
#include <string_view>

namespace vakhum {

/// True if `bytes` begins with the gzip magic 1f 8b.
bool is_gzip(std::string_view bytes);

/// One gzip member holding `data` (zlib level 1 to 9).
std::string gzip_compress(std::string_view data, int level = 6);

/// Inflates `compressed` (concatenated members allowed) to at most `max_bytes`
/// bytes. Throws ParseError naming `name` on damaged, truncated or oversized data.
std::string gzip_decompress(std::string_view compressed, std::size_t max_bytes, const std::string& name);

}  // namespace vakhum
