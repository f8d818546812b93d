// gzip (RFC 1952) through zlib.
#include "vakhum/io/gzip.h"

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
  constexpr std::size_t chunk = std::size_t{1} << 20;
  z_stream stream{};
  if (inflateInit2(&stream, 16 + MAX_WBITS) != Z_OK) throw ParseError(name, 0, "cannot initialise zlib");
  struct End {
    z_stream& s;
    ~End() { inflateEnd(&s); }
  } end_guard{stream};

  std::string out;
  std::size_t consumed = 0;
  while (true) {
    const std::size_t input_left = compressed.size() - consumed;
    stream.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(compressed.data() + consumed));
    stream.avail_in = static_cast<uInt>(std::min<std::size_t>(input_left, chunk));
    const uInt given = stream.avail_in;
    const std::size_t old_size = out.size();
    // One byte beyond the limit is room enough to tell "exactly max_bytes"
    // from "more".
    const std::size_t room = std::min(chunk, max_bytes - old_size + 1);
    out.resize(old_size + room);
    stream.next_out = reinterpret_cast<Bytef*>(out.data() + old_size);
    stream.avail_out = static_cast<uInt>(room);
    const int status = inflate(&stream, Z_NO_FLUSH);
    consumed += given - stream.avail_in;
    out.resize(old_size + (room - stream.avail_out));
    if (out.size() > max_bytes) {
      throw ParseError(name, 0, "gzip content inflates to more than " + std::to_string(max_bytes) +
                                    " bytes, the most this input may hold; refused as a decompression bomb");
    }
    if (status == Z_STREAM_END) {
      // Another member may follow; trailing zero padding is tolerated.
      const std::string_view rest = compressed.substr(consumed);
      if (rest.find_first_not_of('\0') == std::string_view::npos) return out;
      if (!is_gzip(rest)) {
        throw ParseError(name, 0, "byte " + std::to_string(consumed) + ": unexpected data after the gzip stream");
      }
      inflateReset(&stream);
      continue;
    }
    if (status == Z_BUF_ERROR && consumed == compressed.size() && stream.avail_out != 0) {
      throw ParseError(name, 0, "gzip stream is truncated (ends before its end marker)");
    }
    if (status != Z_OK && status != Z_BUF_ERROR) {
      throw ParseError(name, 0, "byte " + std::to_string(consumed) + ": damaged gzip stream: " +
                                    (stream.msg != nullptr ? stream.msg : "zlib error " + std::to_string(status)));
    }
  }
}

}  // namespace vakhum
