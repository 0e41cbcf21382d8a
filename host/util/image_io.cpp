// SPDX-License-Identifier: Apache-2.0
// Checked image I/O over cv::imread / cv::imwrite, with a structural completeness check first.
#include "host/util/image_io.h"

#include <array>
#include <cstdio>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "host/util/error.h"
#include "host/util/file_util.h"

namespace ldc {
namespace {

[[noreturn]] void corrupt(const std::string& path, const std::string& what) {
  throw Error(path + ": " + what, Error::kInput);
}

std::uint32_t be32(const std::vector<std::uint8_t>& b, std::size_t at) {
  return (std::uint32_t{b[at]} << 24) | (std::uint32_t{b[at + 1]} << 16) |
         (std::uint32_t{b[at + 2]} << 8) | std::uint32_t{b[at + 3]};
}

// CRC-32 (ISO 3309, the polynomial PNG uses), bitwise: images are read once, speed is moot.
std::uint32_t crc32(const std::uint8_t* p, std::size_t n) {
  std::uint32_t c = 0xFFFFFFFFu;
  for (std::size_t i = 0; i < n; ++i) {
    c ^= p[i];
    for (int k = 0; k < 8; ++k) c = (c & 1u) ? (0xEDB88320u ^ (c >> 1)) : (c >> 1);
  }
  return c ^ 0xFFFFFFFFu;
}

// JPEG: marker segments up to each SOS, entropy-coded data up to the next marker (FF followed by
// neither a stuffed 00 nor a restart marker D0..D7), until EOI (FFD9). A file that ends first is
// truncated: libjpeg only warns and fills the rest of the picture with grey.
void check_jpeg(const std::string& path, const std::vector<std::uint8_t>& b) {
  std::size_t i = 2;  // after SOI
  const std::size_t n = b.size();
  for (;;) {
    if (i >= n) corrupt(path, "truncated JPEG (no end-of-image marker FFD9)");
    if (b[i] != 0xFF)
      corrupt(path, "corrupt JPEG (expected a marker at byte " + std::to_string(i) + ")");
    while (i < n && b[i] == 0xFF) ++i;  // fill bytes
    if (i >= n) corrupt(path, "truncated JPEG (no end-of-image marker FFD9)");
    const std::uint8_t marker = b[i++];
    if (marker == 0xD9) return;                                          // EOI
    if (marker == 0x01 || (marker >= 0xD0 && marker <= 0xD7)) continue;  // no length
    if (i + 2 > n) corrupt(path, "truncated JPEG (inside a marker segment)");
    const std::size_t len = (std::size_t{b[i]} << 8) | b[i + 1];
    if (len < 2 || i + len > n) corrupt(path, "truncated JPEG (inside a marker segment)");
    i += len;
    if (marker != 0xDA) continue;  // not SOS
    while (i + 1 < n &&
           !(b[i] == 0xFF && b[i + 1] != 0x00 && !(b[i + 1] >= 0xD0 && b[i + 1] <= 0xD7)))
      ++i;
    if (i + 1 >= n)
      corrupt(path, "truncated JPEG (image data ends without end-of-image marker FFD9)");
  }
}

// PNG: every chunk inside the file with a matching CRC, up to IEND.
void check_png(const std::string& path, const std::vector<std::uint8_t>& b) {
  std::size_t i = 8;
  for (;;) {
    if (i + 12 > b.size()) corrupt(path, "truncated PNG (no IEND chunk)");
    const std::uint32_t len = be32(b, i);
    if (len > b.size() - i - 12)
      corrupt(path, "truncated PNG (a chunk runs past the end of the file)");
    const std::size_t data_end = i + 8 + len;
    if (crc32(&b[i + 4], len + 4) != be32(b, data_end)) {
      const std::string type(reinterpret_cast<const char*>(&b[i + 4]), 4);
      corrupt(path,
              "corrupt PNG (CRC mismatch in chunk " + type + " at byte " + std::to_string(i) + ")");
    }
    if (b[i + 4] == 'I' && b[i + 5] == 'E' && b[i + 6] == 'N' && b[i + 7] == 'D') return;
    i = data_end + 4;
  }
}

// TIFF (classic, first IFD): every strip or tile the IFD lists lies inside the file.
void check_tiff(const std::string& path, const std::vector<std::uint8_t>& b) {
  const bool le = b[0] == 'I';
  auto u16 = [&](std::size_t at) -> std::uint32_t {
    if (at + 2 > b.size())
      corrupt(path, "truncated TIFF (directory runs past the end of the file)");
    return le ? (std::uint32_t{b[at]} | (std::uint32_t{b[at + 1]} << 8))
              : ((std::uint32_t{b[at]} << 8) | std::uint32_t{b[at + 1]});
  };
  auto u32 = [&](std::size_t at) -> std::uint32_t {
    if (at + 4 > b.size())
      corrupt(path, "truncated TIFF (directory runs past the end of the file)");
    return le ? (u16(at) | (u16(at + 2) << 16)) : ((u16(at) << 16) | u16(at + 2));
  };
  if (u16(2) != 42) return;  // BigTIFF (43) and others: left to the decoder
  const std::size_t ifd = u32(4);
  const std::uint32_t entries = u16(ifd);
  struct Field {
    std::uint32_t type = 0, count = 0;
    std::size_t at = 0;  // where the values are
  };
  std::array<Field, 4> f{};  // StripOffsets, StripByteCounts, TileOffsets, TileByteCounts
  for (std::uint32_t e = 0; e < entries; ++e) {
    const std::size_t at = ifd + 2 + 12 * std::size_t{e};
    const std::uint32_t tag = u16(at);
    int slot = tag == 273 ? 0 : tag == 279 ? 1 : tag == 324 ? 2 : tag == 325 ? 3 : -1;
    if (slot < 0) continue;
    Field& fd = f[static_cast<std::size_t>(slot)];
    fd.type = u16(at + 2);
    fd.count = u32(at + 4);
    const std::size_t size = (fd.type == 3 ? 2u : 4u) * std::size_t{fd.count};
    fd.at = size <= 4 ? at + 8 : u32(at + 8);
  }
  auto value = [&](const Field& fd, std::uint32_t k) -> std::uint64_t {
    return fd.type == 3 ? u16(fd.at + 2 * std::size_t{k}) : u32(fd.at + 4 * std::size_t{k});
  };
  for (std::size_t pair = 0; pair < 4; pair += 2) {
    const Field& off = f[pair];
    const Field& cnt = f[pair + 1];
    if (off.count == 0) continue;
    if (cnt.count != off.count) corrupt(path, "corrupt TIFF (offset and byte-count tags disagree)");
    for (std::uint32_t k = 0; k < off.count; ++k)
      if (value(off, k) + value(cnt, k) > b.size())
        corrupt(path, "truncated TIFF (image data " + std::to_string(k) +
                          " runs past the end of the file)");
  }
}

}  // namespace

void check_image_complete(const std::string& path, const std::vector<std::uint8_t>& b) {
  if (b.size() >= 3 && b[0] == 0xFF && b[1] == 0xD8 && b[2] == 0xFF) return check_jpeg(path, b);
  static const std::uint8_t kPng[8] = {0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A};
  if (b.size() >= 8 && std::equal(kPng, kPng + 8, b.begin())) return check_png(path, b);
  if (b.size() >= 8 && ((b[0] == 'I' && b[1] == 'I') || (b[0] == 'M' && b[1] == 'M')))
    return check_tiff(path, b);
}

cv::Mat read_image(const std::string& path) {
  const std::vector<std::uint8_t> bytes = read_file_bytes(path);
  check_image_complete(path, bytes);
  cv::Mat img;
  try {
    img = cv::imdecode(bytes, cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception& e) {
    throw Error(path + ": cannot decode image: " + e.what(), Error::kInput);
  }
  if (img.empty())
    throw Error(path + ": not a readable image (PNG, PGM/PPM, TIFF, JPEG)", Error::kInput);
  if (img.depth() != CV_8U && img.depth() != CV_16U)
    throw Error(path + ": unsupported sample type (only 8- and 16-bit integer images)",
                Error::kInput);
  if (img.channels() == 4) {
    cv::Mat bgr;
    cv::cvtColor(img, bgr, cv::COLOR_BGRA2BGR);
    img = bgr;
  }
  if (img.channels() != 1 && img.channels() != 3)
    throw Error(path + ": " + std::to_string(img.channels()) + " channels (need 1 or 3)",
                Error::kInput);
  return img;
}

cv::Mat read_gray_image(const std::string& path) {
  check_image_file(path);
  cv::Mat image;
  try {
    image = cv::imread(path, cv::IMREAD_GRAYSCALE | cv::IMREAD_ANYDEPTH);
  } catch (const cv::Exception& e) {
    throw Error(path + ": cannot read the image (" + e.what() + ")", Error::kInput);
  }
  if (image.empty())
    throw Error(path + ": cannot read the image (missing or not an image)", Error::kInput);
  return image;
}

void check_image_file(const std::string& path) {
  check_image_complete(path, read_file_bytes(path));
}

void write_image(const std::string& path, const cv::Mat& image) {
  atomic_write(path, [&](const std::string& tmp) {
    bool ok = false;
    try {
      ok = cv::imwrite(tmp, image);
    } catch (const cv::Exception& e) {
      throw Error(path + ": cannot encode image: " + e.what(), Error::kOutput);
    }
    if (!ok) throw Error(path + ": cannot write image (unknown extension?)", Error::kOutput);
  });
}

void write_float_tiff(const std::string& path, const cv::Mat& image) {
  if (image.type() != CV_32FC1)
    throw Error(path + ": float TIFF needs a CV_32FC1 matrix", Error::kOutput);
  write_image(path, image);
}

}  // namespace ldc
