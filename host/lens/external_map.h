// SPDX-License-Identifier: Apache-2.0
// Reads a backward map computed elsewhere (OpenCV FileStorage matrices or 32-bit float TIFFs).
#pragma once

#include <string>

#include "host/lens/dense_map.h"

namespace ldc {

/// Reads map_x and map_y (source x / y for each output pixel, OpenCV remap convention) from
/// OpenCV FileStorage files (.yml/.yaml/.xml/.json; CV_32FC1 or CV_64FC1; the node named
/// map_x/map_y/mapx/mapy/x/y, else the first top-level matrix) or 32-bit float TIFFs.
/// Both must have the same size. Non-finite values become NaN (no source). Throws
/// ldc::Error(kInput) naming the file.
DenseMap load_external_map(const std::string& path_x, const std::string& path_y);

}  // namespace ldc
