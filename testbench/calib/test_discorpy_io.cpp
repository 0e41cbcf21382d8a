// SPDX-License-Identifier: Apache-2.0
// Tests of calib/discorpy_io: discorpy coefficient text files, both separators, round trips.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "calib/discorpy_io.h"
#include "host/util/error.h"
#include "host/util/file_util.h"
#include "testbench/shared_data.h"

namespace ldc {
namespace {

const std::string kData = LDC_SOURCE_DIR "/../shared/data/discorpy";

std::string out_dir() {
  const std::string d = std::string(LDC_BINARY_DIR) + "/test_out/discorpy_io";
  make_directories(d);
  return d;
}

TEST(DiscorpyIo, ReadsColonFileShippedWithDotPattern05) {
  const std::string path = kData + "/coef_dot_05.txt";
  LDC_REQUIRE_SHARED_FILE(path);
  const DiscorpyCoefficients c = read_discorpy_coefficients(path);
  EXPECT_DOUBLE_EQ(c.xcenter, 588.692801577);
  EXPECT_DOUBLE_EQ(c.ycenter, 462.092631791);
  ASSERT_EQ(c.factors.size(), 5u);
  EXPECT_DOUBLE_EQ(c.factors[0], 1.00227490554);
  EXPECT_DOUBLE_EQ(c.factors[1], -2.99523692178e-05);
  EXPECT_DOUBLE_EQ(c.factors[2], 8.99519088e-08);
  EXPECT_DOUBLE_EQ(c.factors[3], -1.57066461911e-10);
  EXPECT_DOUBLE_EQ(c.factors[4], 8.08880211618e-14);
}

TEST(DiscorpyIo, EqualsFileRoundTripsByteForByte) {
  const std::string path = kData + "/perseverance_Sol0_coefficients.txt";
  LDC_REQUIRE_SHARED_FILE(path);
  const std::string text = read_file_text(path);
  const DiscorpyCoefficients c = parse_discorpy_coefficients(text, path);
  EXPECT_DOUBLE_EQ(c.xcenter, 750.0);
  EXPECT_DOUBLE_EQ(c.ycenter, 460.0);
  ASSERT_EQ(c.factors.size(), 5u);
  EXPECT_DOUBLE_EQ(c.factors[1], -0.000598116611318232);
  EXPECT_DOUBLE_EQ(c.factors[4], -1.3532961611487033e-14);
  // discorpy writes Python reprs; so do we.
  EXPECT_EQ(format_discorpy_coefficients(c), text);
}

TEST(DiscorpyIo, ColonFileRoundTripsThroughWriteAndRead) {
  const std::string path = kData + "/coef_dot_05.txt";
  LDC_REQUIRE_SHARED_FILE(path);
  const DiscorpyCoefficients c = read_discorpy_coefficients(path);
  const std::string out = out_dir() + "/coef_dot_05_rewritten.txt";
  write_discorpy_coefficients(c, out);
  const DiscorpyCoefficients back = read_discorpy_coefficients(out);
  EXPECT_EQ(back.xcenter, c.xcenter);
  EXPECT_EQ(back.ycenter, c.ycenter);
  EXPECT_EQ(back.factors, c.factors);
  EXPECT_EQ(read_file_text(out).substr(0, 24), "xcenter = 588.692801577\n");
}

TEST(DiscorpyIo, FormatsLikePythonRepr) {
  const DiscorpyCoefficients c{750.0, 1e-5, {1.0, -2.5e-7, 0.1}};
  EXPECT_EQ(format_discorpy_coefficients(c),
            "xcenter = 750.0\nycenter = 1e-05\nfactor0 = 1.0\nfactor1 = -2.5e-07\nfactor2 = 0.1\n");
}

TEST(DiscorpyIo, ConvertsToAndFromRadialLens) {
  const DiscorpyCoefficients c{12.5, 7.25, {1.0, -1e-6}};
  const LensModel lens = discorpy_to_lens(c, MapDirection::kUndistortedToDistorted, 640, 480);
  EXPECT_EQ(lens.kind, LensKind::kRadial);
  EXPECT_EQ(lens.direction, MapDirection::kUndistortedToDistorted);
  EXPECT_EQ(lens.image_width, 640);
  EXPECT_EQ(lens.xcenter, 12.5);
  EXPECT_EQ(lens.radial, c.factors);
  const DiscorpyCoefficients back = lens_to_discorpy(lens);
  EXPECT_EQ(back.ycenter, 7.25);
  EXPECT_EQ(back.factors, c.factors);
  LensModel brown;
  brown.kind = LensKind::kBrown;
  EXPECT_THROW(lens_to_discorpy(brown), Error);
}

TEST(DiscorpyIo, SkipsBlankAndCommentLines) {
  const auto c = parse_discorpy_coefficients(
      "# written by hand\n\nxcenter = 1\n  ycenter : 2  \nfactor0=1.0\n", "mem");
  EXPECT_EQ(c.xcenter, 1.0);
  EXPECT_EQ(c.ycenter, 2.0);
  EXPECT_EQ(c.factors.size(), 1u);
}

void expect_error(const std::string& text, const std::string& needle) {
  try {
    parse_discorpy_coefficients(text, "bad.txt");
    ADD_FAILURE() << "no error for: " << text;
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), Error::kInput);
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("bad.txt"), std::string::npos) << e.what();
  }
}

TEST(DiscorpyIo, RejectsMalformedFilesNamingTheProblem) {
  expect_error("xcenter = 1\nycenter = 2\nfactor0 = abc\n", "factor0");
  expect_error("xcenter = 1\nycenter = 2\nfactor0 = 1\nfoo = 3\n", "unknown key 'foo'");
  expect_error("xcenter = 1\nycenter = 2\nfactor0 = 1\nfactor2 = 3\n", "factor1 is missing");
  expect_error("xcenter = 1\nfactor0 = 1\n", "missing ycenter");
  expect_error("xcenter = 1\nycenter = 2\n", "no factor");
  expect_error("xcenter = 1\nxcenter = 2\nycenter = 2\nfactor0 = 1\n", "twice");
  expect_error("xcenter 1\n", "bad.txt:1");
  expect_error("xcenter = nan\nycenter = 2\nfactor0 = 1\n", "finite");
}

TEST(DiscorpyIo, MissingFileIsAnInputError) {
  try {
    read_discorpy_coefficients(out_dir() + "/does_not_exist.txt");
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), Error::kInput);
    EXPECT_NE(std::string(e.what()).find("does_not_exist.txt"), std::string::npos);
  }
}

}  // namespace
}  // namespace ldc
