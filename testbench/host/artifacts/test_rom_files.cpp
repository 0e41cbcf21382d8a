// SPDX-License-Identifier: Apache-2.0
// ROM image formats: hard-coded texts for a 3-word ROM, round trips, strict rejection.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "host/artifacts/rom_files.h"
#include "host/util/error.h"
#include "host/util/file_util.h"

namespace {

ldc::RomImage tiny_rom() {
  ldc::RomImage rom;
  rom.bits = 5;
  rom.words = {0b0'0001, 0b1'1111, 0b0'1010};
  rom.name = "demo";
  return rom;
}

// Runs `parse` and checks it throws ldc::Error whose message contains every fragment.
template <typename F>
void expect_error(F parse, const std::vector<std::string>& fragments) {
  try {
    parse();
    ADD_FAILURE() << "expected ldc::Error containing '" << fragments.front() << "'";
  } catch (const ldc::Error& e) {
    for (const std::string& f : fragments) {
      EXPECT_NE(std::string(e.what()).find(f), std::string::npos)
          << "message '" << e.what() << "' lacks '" << f << "'";
    }
  }
}

TEST(RomFiles, TinyMemText) {
  EXPECT_EQ(ldc::rom_to_mem(tiny_rom()),
            "// name: demo\n"
            "// width: 5 bits, depth: 3 words\n"
            "// Verilog $readmemh image: one hex word per line, address 0 first\n"
            "01\n"
            "1f\n"
            "0a\n");
}

TEST(RomFiles, TinyCoeText) {
  EXPECT_EQ(ldc::rom_to_coe(tiny_rom()),
            "; name: demo\n"
            "; width: 5 bits, depth: 3 words\n"
            "memory_initialization_radix=16;\n"
            "memory_initialization_vector=\n"
            "01,\n"
            "1f,\n"
            "0a;\n");
}

TEST(RomFiles, TinyMifText) {
  EXPECT_EQ(ldc::rom_to_mif(tiny_rom()),
            "-- name: demo\n"
            "-- width: 5 bits, depth: 3 words\n"
            "WIDTH=5;\n"
            "DEPTH=3;\n"
            "ADDRESS_RADIX=HEX;\n"
            "DATA_RADIX=HEX;\n"
            "\n"
            "CONTENT BEGIN\n"
            "\t0 : 01;\n"
            "\t1 : 1f;\n"
            "\t2 : 0a;\n"
            "END;\n");
}

TEST(RomFiles, TinyCHeaderText) {
  EXPECT_EQ(ldc::rom_to_c_header(tiny_rom(), "demo_rom"),
            "// name: demo\n"
            "// width: 5 bits, depth: 3 words\n"
            "#ifndef LDC_ROM_DEMO_ROM_H\n"
            "#define LDC_ROM_DEMO_ROM_H\n"
            "\n"
            "#include <stdint.h>\n"
            "\n"
            "#define DEMO_ROM_DEPTH 3\n"
            "#define DEMO_ROM_WIDTH 5\n"
            "\n"
            "static const uint8_t demo_rom[DEMO_ROM_DEPTH] = {\n"
            "    0x01, 0x1f, 0x0a,\n"
            "};\n"
            "\n"
            "#endif  // LDC_ROM_DEMO_ROM_H\n");
}

TEST(RomFiles, TinyBinBytes) {
  EXPECT_EQ(ldc::rom_to_bin(tiny_rom()), (std::vector<std::uint8_t>{0x01, 0x1f, 0x0a}));
  ldc::RomImage wide;
  wide.bits = 12;
  wide.words = {0xabc, 0x001};
  EXPECT_EQ(ldc::rom_to_bin(wide), (std::vector<std::uint8_t>{0xbc, 0x0a, 0x01, 0x00}));
}

TEST(RomFiles, CHeaderTypesAndSuffixes) {
  ldc::RomImage rom;
  rom.bits = 36;
  rom.words = {0x8'0000'0001, 0, 1, 2, 3, 4, 5, 6, 7};
  const std::string h = ldc::rom_to_c_header(rom, "lut36");
  EXPECT_NE(h.find("static const uint64_t lut36[LUT36_DEPTH] = {\n"), std::string::npos) << h;
  EXPECT_NE(h.find("    0x800000001ull, 0x000000000ull,"), std::string::npos) << h;
  // Eight words per line, the ninth on its own line.
  EXPECT_NE(h.find("0x000000006ull,\n    0x000000007ull,\n};"), std::string::npos) << h;
  EXPECT_EQ(h.find("name:"), std::string::npos);  // no name, no name line
  rom.bits = 17;
  rom.words = {0x1'ffff};
  EXPECT_NE(ldc::rom_to_c_header(rom, "w17")
                .find("static const uint32_t w17[W17_DEPTH] = {\n"
                      "    0x1ffffu,\n"),
            std::string::npos);
  rom.bits = 16;
  rom.words = {0xffff};
  EXPECT_NE(ldc::rom_to_c_header(rom, "w16").find("uint16_t w16[W16_DEPTH] = {\n    0xffff,\n"),
            std::string::npos);
  EXPECT_THROW(ldc::rom_to_c_header(rom, "9lives"), ldc::Error);
  EXPECT_THROW(ldc::rom_to_c_header(rom, "has-dash"), ldc::Error);
  EXPECT_THROW(ldc::rom_to_c_header(rom, ""), ldc::Error);
}

// Values of the 0x... literals of a generated header, to check the C writer round-trips too.
std::vector<std::uint64_t> c_header_values(const std::string& h) {
  std::vector<std::uint64_t> v;
  const std::size_t start = h.find("= {");
  for (std::size_t p = h.find("0x", start); p != std::string::npos; p = h.find("0x", p + 2)) {
    v.push_back(std::stoull(h.substr(p + 2), nullptr, 16));
  }
  return v;
}

TEST(RomFiles, RoundTripEveryFormatAndWidth) {
  const unsigned seed = 12345u;
  SCOPED_TRACE("seed " + std::to_string(seed));
  std::mt19937_64 rng(seed);
  for (int bits : {1, 5, 8, 36, 48, 64}) {
    SCOPED_TRACE("bits " + std::to_string(bits));
    const std::uint64_t mask = bits == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << bits) - 1;
    ldc::RomImage rom;
    rom.bits = bits;
    rom.name = "rom " + std::to_string(bits);
    rom.words = {0, mask, 1, mask >> 1};
    while (rom.words.size() < 37) rom.words.push_back(rng() & mask);

    const ldc::RomImage mem = ldc::rom_from_mem(ldc::rom_to_mem(rom), bits);
    EXPECT_EQ(mem.bits, bits);
    EXPECT_EQ(mem.words, rom.words);
    EXPECT_EQ(mem.name, rom.name);

    const ldc::RomImage coe = ldc::rom_from_coe(ldc::rom_to_coe(rom), bits);
    EXPECT_EQ(coe.bits, bits);
    EXPECT_EQ(coe.words, rom.words);
    EXPECT_EQ(coe.name, rom.name);

    const ldc::RomImage mif = ldc::rom_from_mif(ldc::rom_to_mif(rom));
    EXPECT_EQ(mif.bits, bits);
    EXPECT_EQ(mif.words, rom.words);
    EXPECT_EQ(mif.name, rom.name);

    const std::vector<std::uint8_t> bin = ldc::rom_to_bin(rom);
    EXPECT_EQ(bin.size(), rom.words.size() * static_cast<std::size_t>((bits + 7) / 8));
    const ldc::RomImage back = ldc::rom_from_bin(bin, bits);
    EXPECT_EQ(back.bits, bits);
    EXPECT_EQ(back.words, rom.words);

    EXPECT_EQ(c_header_values(ldc::rom_to_c_header(rom, "table")), rom.words);
  }
}

TEST(RomFiles, WritersRejectBadImages) {
  ldc::RomImage rom = tiny_rom();
  rom.words[1] = 0b10'0000;  // 6 bits in a 5-bit ROM
  EXPECT_THROW(ldc::rom_to_mem(rom), ldc::Error);
  EXPECT_THROW(ldc::rom_to_coe(rom), ldc::Error);
  EXPECT_THROW(ldc::rom_to_mif(rom), ldc::Error);
  EXPECT_THROW(ldc::rom_to_bin(rom), ldc::Error);
  EXPECT_THROW(ldc::rom_to_c_header(rom, "x"), ldc::Error);
  rom = tiny_rom();
  rom.bits = 0;
  EXPECT_THROW(ldc::rom_to_mem(rom), ldc::Error);
  rom.bits = 65;
  EXPECT_THROW(ldc::rom_to_mem(rom), ldc::Error);
  rom = tiny_rom();
  rom.words.clear();
  EXPECT_THROW(ldc::rom_to_mem(rom), ldc::Error);
  rom = tiny_rom();
  rom.name = "two\nlines";
  EXPECT_THROW(ldc::rom_to_mem(rom), ldc::Error);
  rom.name = " padded";
  EXPECT_THROW(ldc::rom_to_coe(rom), ldc::Error);
}

TEST(RomFiles, MemRejectsMalformedWithLineNumbers) {
  expect_error([] { ldc::rom_from_mem("01\n1f\n0a0\n", 5); }, {"line 3", "3 hex digits"});
  expect_error([] { ldc::rom_from_mem("01\n1\n", 5); }, {"line 2", "1 hex digits"});
  expect_error([] { ldc::rom_from_mem("01\n3f\n", 5); }, {"line 2", "does not fit in 5 bits"});
  expect_error([] { ldc::rom_from_mem("// c\n01\nzz\n", 5); }, {"line 3", "not a hex number"});
  expect_error([] { ldc::rom_from_mem("0x1\n", 5); }, {"line 1", "not a hex number"});
  expect_error([] { ldc::rom_from_mem("01 02\n", 5); }, {"line 1", "more than one word"});
  expect_error([] { ldc::rom_from_mem("\n@0\n01\n", 5); }, {"line 2", "@address"});
  expect_error([] { ldc::rom_from_mem("/* x */ 01\n", 5); }, {"line 1"});
  expect_error([] { ldc::rom_from_mem("// only a comment\n", 5); }, {"no words"});
  expect_error([] { ldc::rom_from_mem("// width: 5 bits, depth: 4 words\n01\n", 5); },
               {"line 1", "4 words"});
  expect_error([] { ldc::rom_from_mem("// width: 6 bits, depth: 1 words\n01\n", 5); },
               {"line 1", "6 bits"});
  EXPECT_THROW(ldc::rom_from_mem("01\n", 0), ldc::Error);
  EXPECT_THROW(ldc::rom_from_mem("01\n", 65), ldc::Error);
}

TEST(RomFiles, MemAcceptsCommentsBlankLinesAndCrLf) {
  const ldc::RomImage r = ldc::rom_from_mem("\r\n// hi\r\n1F // max\r\n\r\n  0a\r\n", 5);
  EXPECT_EQ(r.words, (std::vector<std::uint64_t>{0x1f, 0x0a}));
  EXPECT_EQ(r.name, "");
}

TEST(RomFiles, CoeRejectsMalformedWithLineNumbers) {
  expect_error([] { ldc::rom_from_coe("memory_initialization_vector=01;\n", 5); },
               {"line 1", "before memory_initialization_radix"});
  expect_error([] { ldc::rom_from_coe("memory_initialization_radix=10;\n", 5); },
               {"line 1", "unsupported radix 10"});
  expect_error(
      [] {
        ldc::rom_from_coe(
            "memory_initialization_radix=16;\nmemory_initialization_vector=\n01,\n02\n", 5);
      },
      {"line 4", "not terminated"});
  expect_error(
      [] {
        ldc::rom_from_coe(
            "memory_initialization_radix=16;\nmemory_initialization_vector=\n01,\n;\n", 5);
      },
      {"line 4", "expected a hex word"});
  expect_error(
      [] {
        ldc::rom_from_coe(
            "memory_initialization_radix=16;\nmemory_initialization_vector=\n01,\n"
            "001;\n",
            5);
      },
      {"line 4", "3 hex digits"});
  expect_error(
      [] {
        ldc::rom_from_coe("memory_initialization_radix=16;\nmemory_initialization_vector=01,20;\n",
                          5);
      },
      {"line 2", "does not fit"});
  expect_error([] { ldc::rom_from_coe("; c\nradix=16;\n", 5); }, {"line 2", "unknown keyword"});
  expect_error(
      [] {
        ldc::rom_from_coe("memory_initialization_radix=16;\nmemory_initialization_radix=16;\n", 5);
      },
      {"line 2", "twice"});
  expect_error([] { ldc::rom_from_coe("memory_initialization_radix=16;\n", 5); },
               {"no memory_initialization_vector"});
  expect_error([] { ldc::rom_from_coe("memory_initialization_radix 16;\n", 5); },
               {"line 1", "expected '='"});
  expect_error([] { ldc::rom_from_coe("memory_initialization_radix=16;\n#\n", 5); },
               {"line 2", "unexpected character"});
}

TEST(RomFiles, CoeAcceptsWhitespaceSeparatedVectorAndAnyCase) {
  const ldc::RomImage r = ldc::rom_from_coe(
      "; Vivado style\nMEMORY_INITIALIZATION_RADIX = 16 ;\n"
      "Memory_Initialization_Vector = 01 1F, 0a\n  10 ;\n; trailing comment\n",
      5);
  EXPECT_EQ(r.words, (std::vector<std::uint64_t>{0x01, 0x1f, 0x0a, 0x10}));
}

const char* const kMifHead = "WIDTH=5;\nDEPTH=3;\nADDRESS_RADIX=HEX;\nDATA_RADIX=HEX;\n";

TEST(RomFiles, MifRejectsMalformedWithLineNumbers) {
  const std::string head = kMifHead;  // CONTENT is on line 5
  expect_error(
      [] {
        ldc::rom_from_mif(
            "WIDTH=5;\nADDRESS_RADIX=HEX;\nDATA_RADIX=HEX;\nCONTENT BEGIN\n"
            "0 : 01;\nEND;\n");
      },
      {"line 4", "CONTENT before DEPTH"});
  expect_error([&] { ldc::rom_from_mif(head + "CONTENT BEGIN\n0 : 01;\n3 : 01;\nEND;\n"); },
               {"line 7", "outside DEPTH"});
  expect_error(
      [&] {
        ldc::rom_from_mif(head + "CONTENT BEGIN\n0 : 01;\n1 : 02;\n1 : 03;\n2 : 04;\nEND;\n");
      },
      {"line 8", "given twice", "line 7"});
  expect_error([&] { ldc::rom_from_mif(head + "CONTENT BEGIN\n0 : 01;\n1 : 02;\nEND;\n"); },
               {"0x2 has no value"});
  expect_error([&] { ldc::rom_from_mif(head + "CONTENT BEGIN\n[0..2] : 001;\nEND;\n"); },
               {"line 6", "3 hex digits"});
  expect_error([&] { ldc::rom_from_mif(head + "CONTENT BEGIN\n[0..2] : 3f;\nEND;\n"); },
               {"line 6", "does not fit in 5 bits"});
  expect_error([&] { ldc::rom_from_mif(head + "CONTENT BEGIN\n[0..2] : 01 02;\nEND;\n"); },
               {"line 6", "one word per entry"});
  expect_error([&] { ldc::rom_from_mif(head + "CONTENT BEGIN\n[2..0] : 01;\nEND;\n"); },
               {"line 6", "empty"});
  expect_error([&] { ldc::rom_from_mif(head + "CONTENT BEGIN\n[0..2] : 01;\nEND;\nWIDTH=3;\n"); },
               {"line 8", "text after END"});
  expect_error([&] { ldc::rom_from_mif(head + "CONTENT BEGIN\n[0..2] : 01;\n"); },
               {"line 6", "expected an address or END"});
  expect_error(
      [] {
        ldc::rom_from_mif(
            "WIDTH=5;\nDEPTH=3;\nADDRESS_RADIX=HEX;\nDATA_RADIX=BIN;\n"
            "CONTENT BEGIN\n[0..2] : 01;\nEND;\n");
      },
      {"line 4", "unsupported DATA_RADIX=BIN"});
  expect_error([] { ldc::rom_from_mif("WIDTH=65;\n"); }, {"line 1", "exceeds 64"});
  expect_error([] { ldc::rom_from_mif("WIDTH=0;\n"); }, {"line 1", "at least 1"});
  expect_error([] { ldc::rom_from_mif("WIDTH=5;\nDEPTH=99999999999;\n"); }, {"line 2", "DEPTH"});
  expect_error([] { ldc::rom_from_mif("WIDTH=5;\nFOO=1;\n"); }, {"line 2", "unknown keyword"});
  expect_error([] { ldc::rom_from_mif("WIDTH=5;\n% open\ncomment\n"); },
               {"line 2", "unterminated % comment"});
  expect_error([] { ldc::rom_from_mif("WIDTH=5;\nDEPTH=3\n"); }, {"line 2", "expected ';'"});
}

TEST(RomFiles, MifAcceptsRangesCommentsAndUpperCase) {
  const ldc::RomImage r = ldc::rom_from_mif(
      "% Quartus-style\n  block comment %\n"
      "WIDTH=12;   -- twelve bits\n"
      "depth = 6;\n"
      "address_radix = hex;\n"
      "DATA_RADIX=HEX;\n"
      "CONTENT\nBEGIN\n"
      "  [0..3] : ABC;\n"
      "  4 : 001;\n"
      "  05 : FFF;\n"
      "END;\n"
      "-- end\n");
  EXPECT_EQ(r.bits, 12);
  EXPECT_EQ(r.words, (std::vector<std::uint64_t>{0xabc, 0xabc, 0xabc, 0xabc, 0x001, 0xfff}));
  EXPECT_EQ(r.name, "");
}

TEST(RomFiles, BinRejectsMalformed) {
  expect_error([] { ldc::rom_from_bin({0x01, 0x02, 0x03}, 12); }, {"not a multiple of 2"});
  expect_error(
      [] {
        ldc::rom_from_bin({0x00, 0x00, 0x00, 0xf0}, 12);
      },
      {"byte offset 2", "does not fit in 12 bits"});
  expect_error([] { ldc::rom_from_bin({}, 8); }, {"no words"});
  const ldc::RomImage r = ldc::rom_from_bin({0xff, 0x0f, 0x01, 0x00}, 12);
  EXPECT_EQ(r.words, (std::vector<std::uint64_t>{0xfff, 0x001}));
}

TEST(RomFiles, FilesByExtension) {
  const std::string dir = std::string(LDC_BINARY_DIR) + "/test_rom_files";
  ldc::make_directories(dir);
  ldc::RomImage rom = tiny_rom();
  rom.name = "demo_rom";  // a C identifier, so the .h writer can use it as the symbol
  for (const char* ext : {".mem", ".coe", ".mif", ".bin"}) {
    const std::string path = dir + "/tiny" + ext;
    ldc::write_rom_file(path, rom);
    const ldc::RomImage back = ldc::read_rom_file(path, 5);
    EXPECT_EQ(back.words, rom.words) << path;
    EXPECT_EQ(back.bits, 5) << path;
  }
  ldc::write_rom_file(dir + "/tiny.h", rom);
  EXPECT_EQ(ldc::read_file_text(dir + "/tiny.h"), ldc::rom_to_c_header(rom, "demo_rom"));
  EXPECT_THROW(ldc::write_rom_file(dir + "/tiny.txt", rom), ldc::Error);
  EXPECT_THROW(ldc::read_rom_file(dir + "/tiny.h", 5), ldc::Error);
  const std::string bad = dir + "/bad.mem";
  ldc::atomic_write_text(bad, "01\nxyz\n");
  expect_error([&] { ldc::read_rom_file(bad, 5); }, {bad, "line 2"});
  rom.name = "not an identifier";
  expect_error([&] { ldc::write_rom_file(dir + "/bad.h", rom); }, {dir + "/bad.h"});
}

}  // namespace
