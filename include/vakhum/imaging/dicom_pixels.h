#pragma once
// Decoding the pixel data of one slice into Hounsfield units, with GDCM:
// native (uncompressed) little and big endian, RLE, JPEG lossless and lossy,
// JPEG-LS and JPEG 2000 as far as the installed GDCM decodes them. The
// Modality LUT (PS3.3 C.11.1.1.2) gives HU = RescaleSlope * stored + RescaleIntercept.

#include <cstdint>
#include <vector>

#include "vakhum/imaging/dicom_header.h"

namespace vakhum {

/// Decodes `slice` into `hu`, slice.rows * slice.columns int16 HU in row-major
/// order (rounded to the nearest HU, clamped to int16). 16-bit data are
/// decoded in place in `hu`; `buffer` is scratch space for 8-bit data,
/// reused from one call to the next. Throws ParseError naming the file for
/// pixel data that cannot be decoded (the transfer syntax is named), damaged
/// data, an image whose size differs from its header, or BitsStored, HighBit
/// and rescale outside what read_dicom_header accepts (checked again here:
/// a shift or a cast out of them would wrap).
void decode_dicom_pixels(const DicomSlice& slice, std::int16_t* hu, std::vector<char>& buffer);

}  // namespace vakhum
