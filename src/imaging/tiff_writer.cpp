// TIFF 6.0 through libtiff, encoded into memory by TIFFClientOpen, then
// written atomically.
#include "vakhum/imaging/tiff_writer.h"

#include <tiffio.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>

#include "vakhum/io/atomic_output.h"
#include "vakhum/io/parse_error.h"

namespace vakhum {
namespace {

// A growable file in memory for libtiff's client procedures.
struct MemoryFile {
  std::string bytes;
  toff_t position = 0;
};

tsize_t memory_read(thandle_t handle, tdata_t data, tsize_t size) {
  auto* file = static_cast<MemoryFile*>(handle);
  const toff_t available = file->position < file->bytes.size() ? file->bytes.size() - file->position : 0;
  const toff_t count = std::min<toff_t>(available, static_cast<toff_t>(size));
  std::memcpy(data, file->bytes.data() + file->position, count);
  file->position += count;
  return static_cast<tsize_t>(count);
}

tsize_t memory_write(thandle_t handle, tdata_t data, tsize_t size) {
  auto* file = static_cast<MemoryFile*>(handle);
  const auto count = static_cast<toff_t>(size);
  if (file->position + count > file->bytes.size()) file->bytes.resize(file->position + count);
  std::memcpy(file->bytes.data() + file->position, data, count);
  file->position += count;
  return size;
}

toff_t memory_seek(thandle_t handle, toff_t offset, int whence) {
  auto* file = static_cast<MemoryFile*>(handle);
  const toff_t base = whence == SEEK_CUR ? file->position : whence == SEEK_END ? file->bytes.size() : 0;
  file->position = base + offset;
  return file->position;
}

int memory_close(thandle_t) { return 0; }
toff_t memory_size(thandle_t handle) { return static_cast<MemoryFile*>(handle)->bytes.size(); }
int no_map(thandle_t, tdata_t*, toff_t*) { return 0; }
void no_unmap(thandle_t, tdata_t, toff_t) {}

}  // namespace

void write_tiff_rgb8(const std::filesystem::path& path, const RgbImage& image, const std::string& description) {
  if (image.width == 0 || image.height == 0 || image.width > 0xffffffu || image.height > 0xffffffu) {
    throw InputError(path.string() + ": cannot write a " + std::to_string(image.width) + " x " +
                     std::to_string(image.height) + " TIFF");
  }
  MemoryFile memory;
  TIFF* tiff = TIFFClientOpen(path.string().c_str(), "w", &memory, memory_read, memory_write, memory_seek,
                              memory_close, memory_size, no_map, no_unmap);
  if (tiff == nullptr) throw std::runtime_error(path.string() + ": libtiff could not start the file");
  const auto width = static_cast<std::uint32_t>(image.width);
  const auto height = static_cast<std::uint32_t>(image.height);
  TIFFSetField(tiff, TIFFTAG_IMAGEWIDTH, width);
  TIFFSetField(tiff, TIFFTAG_IMAGELENGTH, height);
  TIFFSetField(tiff, TIFFTAG_SAMPLESPERPIXEL, 3);
  TIFFSetField(tiff, TIFFTAG_BITSPERSAMPLE, 8);
  TIFFSetField(tiff, TIFFTAG_PHOTOMETRIC, PHOTOMETRIC_RGB);
  TIFFSetField(tiff, TIFFTAG_PLANARCONFIG, PLANARCONFIG_CONTIG);
  TIFFSetField(tiff, TIFFTAG_ORIENTATION, ORIENTATION_TOPLEFT);
  TIFFSetField(tiff, TIFFTAG_COMPRESSION, COMPRESSION_ADOBE_DEFLATE);
  TIFFSetField(tiff, TIFFTAG_PREDICTOR, PREDICTOR_HORIZONTAL);
  TIFFSetField(tiff, TIFFTAG_ROWSPERSTRIP, 64u);
  TIFFSetField(tiff, TIFFTAG_SOFTWARE, "vakhum");
  if (!description.empty()) TIFFSetField(tiff, TIFFTAG_IMAGEDESCRIPTION, description.c_str());
  // libtiff's predictor works in place: give it a copy of each row.
  std::vector<std::uint8_t> row(image.width * 3);
  bool ok = true;
  for (std::uint32_t y = 0; y < height && ok; ++y) {
    std::memcpy(row.data(), &image.pixels[y * image.width * 3], row.size());
    ok = TIFFWriteScanline(tiff, row.data(), y, 0) == 1;
  }
  TIFFClose(tiff);
  if (!ok) throw std::runtime_error(path.string() + ": libtiff failed to encode the image");
  write_file_atomically(path, memory.bytes);
}

}  // namespace vakhum
