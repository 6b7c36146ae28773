// Which image format an output name asks for, and whether it can hold what
// is rendered: `--aov depth -o out.png` or `-o out.jpg` is refused rather
// than written as bytes of another format.
#pragma once

#include <string>

#include "render/aov.h"

namespace smoothrt {

enum class ImageFormat { Png, Pfm, Exr };

// The format of `path` (by its extension, any case) for writing `aov`.
// Throws InputError (exit 2) naming the path for an extension no format has,
// or one whose format cannot hold `aov` (a float AOV in an 8-bit PNG, `all`
// in anything but EXR). A device or FIFO (-o /dev/stdout) gets the first
// format of the table that holds `aov`: PNG for colour, PFM for one AOV,
// EXR for `all`.
ImageFormat output_format(const std::string& path, Aov aov);

// "png", "pfm" or "exr".
const char* to_string(ImageFormat format);

// Throws InputError naming `name` unless `bytes`, an image file in
// `format`, holds the channels a render of `aov` writes there (stitch: a
// part whose record names another AOV than its image holds).
void check_image_holds_aov(const std::string& bytes, ImageFormat format, Aov aov,
                           const std::string& name);

}  // namespace smoothrt
