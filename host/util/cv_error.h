// SPDX-License-Identifier: Apache-2.0
// OpenCV exceptions as text for ldc::Error messages, and a size guard for FileStorage matrices.
#pragma once

#include <cstddef>
#include <opencv2/core.hpp>
#include <string>

namespace ldc {

/// OpenCV's own description of a failure, without its source location and trailing newlines.
/// (FileStorage parse errors carry the message in `func` and the parser name in `err`; they become
/// "parse error at line N: ...".)
std::string cv_reason(const cv::Exception& e);

/// Call before `node >> mat`: OpenCV allocates the declared rows x cols before it reads the data,
/// so a few bytes declaring 10^5 x 10^5 would allocate gigabytes (found by fuzzing). Every value
/// takes at least one byte of the file, so a matrix node declaring more values than
/// `file_bytes` is refused: ldc::Error(kInput) "<origin>: key '<key>' declares RxC values but the
/// file has only N bytes", or "... must give rows and cols as integers". Nodes that are not a map,
/// or have neither rows nor cols, pass (reading them fails with its own message).
void check_matrix_size(const cv::FileNode& node, std::size_t file_bytes, const std::string& origin,
                       const std::string& key);

}  // namespace ldc
