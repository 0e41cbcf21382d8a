// SPDX-License-Identifier: Apache-2.0
// Lens file readers (OpenCV FileStorage YAML/XML, discorpy text, ldc JSON) and the JSON writer.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "host/lens/lens_model.h"

namespace ldc {

/// Current (and only) version of the ldc JSON lens file (docs/lens-file.md).
constexpr int kLensFileVersion = 1;

/// Reads a lens file, recognising the format from its content (ldc JSON, OpenCV FileStorage
/// YAML/XML/JSON with camera_matrix + distortion_coefficients, discorpy coefficient text).
/// `force_kind` overrides the detected model family of an OpenCV file (kFisheye for a file
/// without `fisheye_model: 1`); for the other formats it must agree with the file.
/// Discorpy text has no image size: image_width/height are left 0.
/// Throws ldc::Error(kInput) naming the file and the key or line.
LensModel load_lens(const std::string& path, std::optional<LensKind> force_kind = std::nullopt);

/// Writes the ldc JSON lens file atomically (ldc::atomic_write_text).
void save_lens_json(const LensModel& lens, const std::string& path);

/// The ldc JSON lens document (format "ldc-lens", version kLensFileVersion).
nlohmann::json lens_to_json(const LensModel& lens);

/// Parses an ldc JSON lens document; errors name `origin_for_errors` and the key.
LensModel lens_from_json(const nlohmann::json& doc, const std::string& origin_for_errors);

}  // namespace ldc
