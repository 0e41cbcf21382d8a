// SPDX-License-Identifier: Apache-2.0
// The one exception type of the host tools: a message that names the file and the problem.
#pragma once

#include <stdexcept>
#include <string>

namespace ldc {

/// Thrown for every user-facing failure (bad file, impossible coefficients, capacity exceeded).
/// The CLI prints what() and exits with the code; nothing is half-written when it is thrown.
class Error : public std::runtime_error {
 public:
  /// Exit codes of the ldc CLI (documented in README "Exit codes").
  enum Code : int {
    kUsage = 2,     ///< bad command line
    kInput = 3,     ///< unreadable or malformed input file
    kModel = 4,     ///< model or map impossible (folding, root in range, ...)
    kCapacity = 5,  ///< exceeds the compiled hardware capacity
    kBound = 6,     ///< a requested error bound cannot be met
    kHardware = 7,  ///< the bit-accurate model raised a status error
    kOutput = 8,    ///< output could not be written
  };
  explicit Error(const std::string& what, Code code = kInput)
      : std::runtime_error(what), code_(code) {}
  Code code() const { return code_; }

 private:
  Code code_;
};

}  // namespace ldc
