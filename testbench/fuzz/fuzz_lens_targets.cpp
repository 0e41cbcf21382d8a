// SPDX-License-Identifier: Apache-2.0
// Harnesses of the readers in host/util and host/lens (and calib's discorpy reader): lens files,
// discorpy text, external maps, images.
#include "calib/discorpy_io.h"
#include "host/lens/external_map.h"
#include "host/lens/lens_io.h"
#include "host/util/image_io.h"
#include "testbench/fuzz/fuzz_harness.h"

namespace ldc::fuzz {
namespace {

void lens(const std::uint8_t* d, std::size_t n) {
  via_file(".lens", d, n, [](const std::string& p) { (void)load_lens(p); });
}

void discorpy(const std::uint8_t* d, std::size_t n) {
  via_file(".txt", d, n, [](const std::string& p) { (void)read_discorpy_coefficients(p); });
}

template <char... kExt>
void external_map(const std::uint8_t* d, std::size_t n) {
  static const char ext[] = {'.', kExt..., '\0'};
  via_file(ext, d, n, [](const std::string& p) { (void)load_external_map(p, p); });
}

template <char... kExt>
void image(const std::uint8_t* d, std::size_t n) {
  static const char ext[] = {'.', kExt..., '\0'};
  via_file(ext, d, n, [](const std::string& p) {
    (void)read_image(p);
    (void)read_gray_image(p);
  });
}

const Registrar kRegistrar{
    {"lens", lens, "load_lens: ldc JSON, OpenCV YAML/XML/JSON, discorpy text (host/lens)"},
    {"discorpy", discorpy, "read_discorpy_coefficients (calib/discorpy_io)"},
    {"map_yml", external_map<'y', 'm', 'l'>, "load_external_map, FileStorage YAML"},
    {"map_xml", external_map<'x', 'm', 'l'>, "load_external_map, FileStorage XML"},
    {"map_tif", external_map<'t', 'i', 'f'>, "load_external_map, 32-bit float TIFF"},
    {"image_png", image<'p', 'n', 'g'>, "read_image / read_gray_image, PNG"},
    {"image_jpg", image<'j', 'p', 'g'>, "read_image / read_gray_image, JPEG"},
    {"image_tif", image<'t', 'i', 'f'>, "read_image / read_gray_image, TIFF"},
    {"image_pnm", image<'p', 'g', 'm'>, "read_image / read_gray_image, PGM/PPM"},
};

}  // namespace
}  // namespace ldc::fuzz
