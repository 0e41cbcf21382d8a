// SPDX-License-Identifier: Apache-2.0
// Image completeness check: hand-built JPEG/PNG/TIFF byte streams, complete, cut and corrupted.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "host/util/error.h"
#include "host/util/file_util.h"
#include "host/util/image_io.h"

namespace {
using ldc::check_image_complete;
using ldc::Error;
using Bytes = std::vector<std::uint8_t>;

// Expects an input error naming "img" and containing `what`.
void expect_refused(const Bytes& b, const std::string& what) {
  try {
    check_image_complete("img", b);
    ADD_FAILURE() << "accepted; expected '" << what << "'";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), Error::kInput);
    EXPECT_EQ(std::string(e.what()).rfind("img: ", 0), 0u) << e.what();
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
  }
}

// SOI, an APP1 segment that itself contains FF D9 (as an EXIF thumbnail does), SOS with
// entropy data holding a stuffed FF 00 and a restart marker FF D0, then EOI.
Bytes jpeg() {
  return {0xFF, 0xD8, 0xFF, 0xE1, 0x00, 0x06, 0xFF, 0xD9, 0x12, 0x34, 0xFF, 0xDA,
          0x00, 0x03, 0x01, 0x55, 0xFF, 0x00, 0x66, 0xFF, 0xD0, 0x77, 0xFF, 0xD9};
}

TEST(ImageComplete, JpegWithEndOfImageAccepted) {
  EXPECT_NO_THROW(check_image_complete("img", jpeg()));
}

TEST(ImageComplete, JpegCutInsideEntropyDataRefused) {
  Bytes b = jpeg();
  b.resize(b.size() - 2);  // EOI gone; the FF D9 inside APP1 must not count
  expect_refused(b, "truncated JPEG");
}

TEST(ImageComplete, JpegCutInsideSegmentRefused) {
  Bytes b = jpeg();
  b.resize(8);  // inside the APP1 segment
  expect_refused(b, "truncated JPEG (inside a marker segment)");
}

TEST(ImageComplete, JpegGarbageBetweenSegmentsRefused) {
  Bytes b = jpeg();
  b[10] = 0x00;  // where the SOS marker should start
  expect_refused(b, "corrupt JPEG (expected a marker at byte 10)");
}

// PNG signature, IHDR (1x1 grey 8-bit) and IEND with their CRCs (computed by Python's zlib.crc32).
Bytes png() {
  return {0x89, 0x50, 0x4E, 0x47, 0x0D, 0x0A, 0x1A, 0x0A, 0x00, 0x00, 0x00, 0x0D, 0x49, 0x48, 0x44,
          0x52, 0x00, 0x00, 0x00, 0x01, 0x00, 0x00, 0x00, 0x01, 0x08, 0x00, 0x00, 0x00, 0x00, 0x3A,
          0x7E, 0x9B, 0x55, 0x00, 0x00, 0x00, 0x00, 0x49, 0x45, 0x4E, 0x44, 0xAE, 0x42, 0x60, 0x82};
}

TEST(ImageComplete, PngWithIendAccepted) {
  EXPECT_NO_THROW(check_image_complete("img", png()));
}

TEST(ImageComplete, PngWithoutIendRefused) {
  Bytes b = png();
  b.resize(33);  // IHDR complete, IEND gone
  expect_refused(b, "truncated PNG (no IEND chunk)");
}

TEST(ImageComplete, PngChunkPastEndRefused) {
  Bytes b = png();
  b[11] = 0x40;  // IHDR length 64: runs past the file
  expect_refused(b, "truncated PNG (a chunk runs past the end of the file)");
}

TEST(ImageComplete, PngCrcMismatchRefused) {
  Bytes b = png();
  b[24] = 0x10;  // bit depth 16: the IHDR CRC no longer matches
  expect_refused(b, "corrupt PNG (CRC mismatch in chunk IHDR at byte 8)");
}

// Little-endian TIFF: header, IFD at 8 with StripOffsets = 100 (LONG) and StripByteCounts = 16.
Bytes tiff(std::size_t file_size) {
  Bytes b(file_size, 0);
  const Bytes head = {'I',  'I',  42, 0, 8, 0, 0, 0, 2,   0,        // 2 entries
                      0x11, 0x01, 4,  0, 1, 0, 0, 0, 100, 0, 0, 0,  // 273: 100
                      0x17, 0x01, 4,  0, 1, 0, 0, 0, 16,  0, 0, 0,  // 279: 16
                      0,    0,    0,  0};                           // no next IFD
  std::copy(head.begin(), head.end(), b.begin());
  return b;
}

TEST(ImageComplete, TiffStripInsideFileAccepted) {
  EXPECT_NO_THROW(check_image_complete("img", tiff(116)));
}

TEST(ImageComplete, TiffStripPastEndRefused) {
  expect_refused(tiff(115), "truncated TIFF (image data 0 runs past the end of the file)");
}

TEST(ImageComplete, OtherFormatsLeftToTheDecoder) {
  const std::string pgm = "P5\n1 1\n255\n";
  EXPECT_NO_THROW(check_image_complete("img", Bytes(pgm.begin(), pgm.end())));
}

TEST(ReadFile, DirectoryRefusedNamingIt) {
  try {
    ldc::read_file_bytes(LDC_SOURCE_DIR "/vectors");
    ADD_FAILURE() << "a directory was read";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), Error::kInput);
    EXPECT_NE(std::string(e.what()).find("vectors: is a directory"), std::string::npos) << e.what();
  }
}

TEST(OutputPaths, RuleRefusesMissingParentsAndDirectories) {
  EXPECT_NO_THROW(ldc::check_output_file(LDC_BINARY_DIR "/x.png"));
  EXPECT_NO_THROW(ldc::check_output_dir(LDC_BINARY_DIR "/new_dir_not_created_by_the_check"));
  EXPECT_NO_THROW(ldc::check_output_file("relative_in_cwd.png"));
  for (const char* bad : {LDC_BINARY_DIR "/no_such_dir/x.png", LDC_BINARY_DIR}) try {
      ldc::check_output_file(bad);
      ADD_FAILURE() << bad << " accepted";
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), Error::kOutput) << e.what();
    }
  try {
    ldc::check_output_dir(LDC_BINARY_DIR "/no_such_dir/sub");
    ADD_FAILURE() << "missing parent accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), Error::kOutput) << e.what();
  }
}

}  // namespace
