#pragma once
// SHA-256 (FIPS 180-4) through OpenSSL's EVP interface: the catalog's
// content hash of every entry (and the server's strong ETag).

#include <string>
#include <string_view>

namespace vakhum {

/// The SHA-256 of `bytes` as 64 lowercase hexadecimal digits.
std::string sha256_hex(std::string_view bytes);

}  // namespace vakhum
