#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# ctest check: every C++ source of the project is clang-format clean (.clang-format: Google
# style, 100 columns). Fix with: clang-format -i $(git ls-files '*.h' '*.cpp')
set -euo pipefail
cd "$1"
mapfile -t files < <(find hls host calib rtl_model cli testbench cmake rtl -type f \
  \( -name '*.h' -o -name '*.cpp' \) 2>/dev/null | sort)
bad=0
for f in "${files[@]}"; do
  if ! clang-format --dry-run -Werror "$f" >/dev/null 2>&1; then
    echo "not clang-format clean: $f (clang-format -i $f)"
    bad=1
  fi
done
echo "checked ${#files[@]} files"
exit $bad
