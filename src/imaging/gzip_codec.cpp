// gzip (RFC 1952) through zlib.
#include "vakhum/imaging/gzip_codec.h"

#include <zlib.h>

#include <algorithm>
#include <stdexcept>

#include "vakhum/io/parse_error.h"

namespace vakhum {

bool is_gzip(std::string_view bytes) {
  return bytes.size() >= 2 && static_cast<unsigned char>(bytes[0]) == 0x1f && static_cast<unsigned char>(bytes[1]) == 0x8b;
}

std::string gzip_compress(std::string_view data, int level) {
  z_stream stream{};
  if (deflateInit2(&stream, level, Z_DEFLATED, 16 + MAX_WBITS, 8, Z_DEFAULT_STRATEGY) != Z_OK) {
    throw std::runtime_error("cannot initialise zlib");
  }
  std::string out(deflateBound(&stream, static_cast<uLong>(data.size())), '\0');
  stream.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data.data()));
  stream.avail_in = static_cast<uInt>(data.size());
  stream.next_out = reinterpret_cast<Bytef*>(out.data());
  stream.avail_out = static_cast<uInt>(out.size());
  const int status = deflate(&stream, Z_FINISH);
  out.resize(stream.total_out);
  deflateEnd(&stream);
  if (status != Z_STREAM_END || data.size() > 0xffffffffu) throw std::runtime_error("zlib failed to compress");
  return out;
}

std::string gzip_decompress(std::string_view compressed, std::size_t max_bytes, const std::string& name) {
  z_stream stream{};
  if (inflateInit2(&stream, 16 + MAX_WBITS) != Z_OK) throw ParseError(name, 0, "cannot initialise zlib");
  std::string out;
  std::size_t consumed = 0;
  int status = Z_OK;
  char chunk[1 << 16];
  while (consumed < compressed.size()) {
    const std::size_t input = std::min<std::size_t>(compressed.size() - consumed, 1u << 30);
    stream.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(compressed.data() + consumed));
    stream.avail_in = static_cast<uInt>(input);
    do {
      stream.next_out = reinterpret_cast<Bytef*>(chunk);
      stream.avail_out = sizeof chunk;
      status = inflate(&stream, Z_NO_FLUSH);
      if (status != Z_OK && status != Z_STREAM_END && status != Z_BUF_ERROR) {
        const std::string message = stream.msg ? stream.msg : "zlib error " + std::to_string(status);
        inflateEnd(&stream);
        throw ParseError(name, 0, "byte " + std::to_string(consumed + input - stream.avail_in) +
                                      ": damaged gzip data: " + message);
      }
      out.append(chunk, sizeof chunk - stream.avail_out);
      if (out.size() > max_bytes) {
        inflateEnd(&stream);
        throw ParseError(name, 0, "gzip data inflate to more than the " + std::to_string(max_bytes) +
                                      " bytes the header announces");
      }
    } while (stream.avail_out == 0 && status != Z_STREAM_END);
    consumed += input - stream.avail_in;
    if (status == Z_STREAM_END) {
      if (consumed < compressed.size() && !is_gzip(compressed.substr(consumed))) break;  // trailing padding
      inflateReset(&stream);
    } else if (stream.avail_in == 0 && status == Z_BUF_ERROR) {
      break;
    }
  }
  inflateEnd(&stream);
  if (status != Z_STREAM_END) throw ParseError(name, 0, "gzip data cut short (no end marker)");
  return out;
}

}  // namespace vakhum
