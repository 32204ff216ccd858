// Images to and from the bytes a Frame carries: PNG with libpng (lossless; the only encoding
// of a 16-bit depth image) and JPEG with libjpeg-turbo (lossy, about a tenth of the size of a
// camera picture's PNG). Both from Debian; no encoder of our own. Not for drawing (the
// simulator's cameras draw their overlays, pbs/sim/camera.h).
//
// @code
//   const std::string png = pbs::vision::EncodeImage(image, pbs::vision::Encoding::kPng);
//   const pbs::vision::Image back = pbs::vision::DecodeImage(png);  // the same pixels
// @endcode
#pragma once

#include <string>
#include <string_view>

#include "pbs/vision/camera.h"

namespace pbs::vision {

struct EncodeOptions {
  int png_level = 1;      ///< zlib level 0..9: 1 is several times faster than 6 for camera noise
  int jpeg_quality = 85;  ///< 1..100
};

/// Encodes `image`. Throws pbs::Error for JPEG of a depth image, an empty or inconsistent image,
/// or a library failure (with the library's message).
std::string EncodeImage(const Image& image, Encoding encoding, const EncodeOptions& options = {});

/// Decodes a PNG or JPEG file (told apart by its signature). A 16-bit grey PNG becomes
/// kDepth16, an 8-bit grey image kGray8, everything else kRgb8 (alpha dropped, palettes
/// expanded). Throws pbs::Error naming the format and what is wrong.
Image DecodeImage(std::string_view bytes);

/// The encoding of a file by its signature; throws pbs::Error when it is neither.
Encoding SniffEncoding(std::string_view bytes);

}  // namespace pbs::vision
