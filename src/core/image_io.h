// Writing and reading images as files (PNG), for tools, docs and tests.
#pragma once
#include <string>

#include "core/image.h"
#include "core/status.h"

namespace star {

Status write_png(const std::string& path, const ImageView& rgb);
Result<RgbImage> read_png(const std::string& path);

}  // namespace star
