// SPDX-License-Identifier: Apache-2.0
// Keeps a library target non-empty while its component has no sources yet.
namespace ldc {
namespace detail {
int empty_translation_unit_anchor = 0;
}
}  // namespace ldc
