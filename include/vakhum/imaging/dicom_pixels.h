#pragma once
// Decoding the pixel data of one slice into Hounsfield units. Native
// (uncompressed) little-endian data, what CT scanners write, are read
// straight from the file at the offset read_dicom_header found (PS3.5 A.1,
// A.2: the value is the pixels, row by row); big endian, RLE, JPEG lossless
// and lossy, JPEG-LS and JPEG 2000 go through GDCM, as far as the installed
// GDCM decodes them. The Modality LUT (PS3.3 C.11.1.1.2) gives
// HU = RescaleSlope * stored + RescaleIntercept.

#include <cstdint>
#include <vector>

#include "vakhum/imaging/dicom_header.h"

namespace vakhum {

/// Decodes `slice` into `hu`, slice.rows * slice.columns int16 HU in row-major
/// order (rounded to the nearest HU, clamped to int16). 16-bit data are
/// read or decoded in place in `hu`; `buffer` is scratch space for 8-bit data,
/// reused from one call to the next. Throws ParseError naming the file for
/// pixel data that cannot be decoded (the transfer syntax is named), damaged
/// data or native data cut short (the file changed since its header was
/// read), an image whose size differs from its header, or BitsStored, HighBit
/// and rescale outside what read_dicom_header accepts (checked again here:
/// a shift or a cast out of them would wrap).
void decode_dicom_pixels(const DicomSlice& slice, std::int16_t* hu, std::vector<char>& buffer);

}  // namespace vakhum
