// SPDX-License-Identifier: Apache-2.0
// discorpy coefficient text files (xcenter, ycenter, factor0..n): read, write, convert.
#pragma once

#include <string>
#include <vector>

#include "host/lens/lens_model.h"

namespace ldc {

/// The content of a discorpy coefficient file: centre of distortion (px from the left/top) and
/// the polynomial factors, in the file's own direction (discorpy does not record it: a file from
/// `calc_coef_backward` holds backward factors, r_d / r_u = sum f_i r_u^i).
struct DiscorpyCoefficients {
  double xcenter = 0, ycenter = 0;
  std::vector<double> factors;
};

/// Parses "key = value" (discorpy's save_metadata_txt) or "key : value" (older files) lines.
/// Keys: xcenter, ycenter, factor0..factorN (contiguous from 0). Blank lines and lines starting
/// with '#' are skipped. Throws ldc::Error(kInput) naming `origin` and the line for an unknown
/// key, a malformed or non-finite value, a repeated key, a missing centre or missing factors.
DiscorpyCoefficients parse_discorpy_coefficients(const std::string& text,
                                                 const std::string& origin);

/// Reads and parses a file (ldc::Error(kInput) naming it if unreadable or malformed).
DiscorpyCoefficients read_discorpy_coefficients(const std::string& path);

/// "xcenter = ...\nycenter = ...\nfactor0 = ...\n..." with the shortest text that reads back to
/// the same double (Python's repr, as discorpy writes).
std::string format_discorpy_coefficients(const DiscorpyCoefficients& coefficients);

/// Writes format_discorpy_coefficients atomically (ldc::atomic_write_text).
void write_discorpy_coefficients(const DiscorpyCoefficients& coefficients, const std::string& path);

/// A kRadial lens from discorpy factors. `direction` says what the factors are:
/// kUndistortedToDistorted for backward factors (the usual file), kDistortedToUndistorted for
/// forward ones. Image size is unknown to discorpy (0 unless given).
LensModel discorpy_to_lens(const DiscorpyCoefficients& coefficients,
                           MapDirection direction = MapDirection::kUndistortedToDistorted,
                           int image_width = 0, int image_height = 0);

/// The centre and radial coefficients of a kRadial lens (ldc::Error(kUsage) for another kind).
/// The factors are in the lens's own direction (backward for kUndistortedToDistorted), which the
/// discorpy file does not record.
DiscorpyCoefficients lens_to_discorpy(const LensModel& lens);

}  // namespace ldc
