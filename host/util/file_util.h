// SPDX-License-Identifier: Apache-2.0
// Output files are written to a temporary beside the target and renamed: never half-written.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace ldc {

/// Calls write(tmp_path) and renames tmp_path over path. If write throws, or the rename fails,
/// the temporary is removed and an ldc::Error naming `path` is thrown; `path` is untouched.
/// The temporary keeps path's extension so extension-driven writers (cv::imwrite) still work.
void atomic_write(const std::string& path, const std::function<void(const std::string&)>& write);

void atomic_write_text(const std::string& path, const std::string& text);
void atomic_write_bytes(const std::string& path, const std::vector<std::uint8_t>& bytes);

/// Whole file as bytes / text; ldc::Error naming the file if it cannot be read.
std::vector<std::uint8_t> read_file_bytes(const std::string& path);
std::string read_file_text(const std::string& path);

/// The output-path rule of every ldc command (README "Output paths"), checked when the command
/// line is parsed, before any work: an output file's directory must exist and the file must not
/// be a directory; an output directory may be missing (it is created) but its parent must exist.
/// ldc::Error (kOutput, exit 8) naming the path otherwise.
void check_output_file(const std::string& path);
void check_output_dir(const std::string& path);

/// Creates a directory (and parents); ldc::Error if it cannot.
void make_directories(const std::string& path);

}  // namespace ldc
