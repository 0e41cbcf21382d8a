// SPDX-License-Identifier: Apache-2.0
// Register maps of the generator modes: AXI4-Lite offsets, field widths, Q-formats, reset and
// programmed values; JSON and C-header writers, the JSON reader, and the register ROM words.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "host/hw/coord_modes.h"

namespace ldc {

constexpr int kRegmapVersion = 1;
/// Bytes 0x00..0x0f are the HLS block-level control registers (ap_ctrl: start/done/idle, GIE, IER,
/// ISR); the fields follow, one 32-bit word each.
constexpr std::uint32_t kRegmapFirstField = 0x10;
/// Offset of the first memory (the radial table), 4 bytes per entry.
constexpr std::uint32_t kRegmapMemoryBase = 0x1000;

/// One register: a field of `width` bits in bits [width-1:0] of the 32-bit word at `offset`.
/// Values are raw integers: the field's Q-format value times 2^frac_bits (sign-extended when
/// signed); `value` is what this core programs, `reset` the power-on value.
struct RegField {
  std::string name;
  std::uint32_t offset = 0;
  int width = 0;
  int frac_bits = 0;
  bool is_signed = false;
  std::string qformat;  ///< "Q13.8", "UQ1.17", "U12" (plain unsigned integer)
  std::int64_t reset = 0;
  std::int64_t value = 0;
  std::string description;
};

/// A memory behind the register block (the radial table): `depth` words of `width` bits, one per
/// 4 bytes from `offset`; its contents are the ROM file `rom`.
struct RegMemory {
  std::string name;
  std::uint32_t offset = 0;
  int depth = 0;
  int width = 0;
  int frac_bits = 0;
  bool is_signed = false;
  std::string qformat;
  std::string rom;  ///< ROM base name (e.g. "table": table.mem, table.bin, ...)
  std::string description;
};

struct RegisterMap {
  CoordMode mode = CoordMode::kPoly;
  std::vector<RegField> fields;
  std::vector<RegMemory> memories;
  std::string stream;  ///< description of a streamed input (mesh nodes), empty if none
  const RegField& field(const std::string& name) const;  ///< ldc::Error if absent
};

/// The core registers every generator top shares (CoreConfig of hls/ldc_types.h).
struct CoreRegisterValues {
  int in_width = 0, in_height = 0, out_width = 0, out_height = 0;
  int line_rows = 0, latency_rows = 0;
  std::uint32_t border = 0;
};

/// The map of a poly/radial/mesh core with its programmed values (`radial` for poly/radial,
/// `mesh` for mesh; the other may be null). ldc::Error(kUsage) for lut.
RegisterMap generator_register_map(CoordMode mode, const GenFormat& fmt,
                                   const CoreRegisterValues& core, const RadialParams* radial,
                                   const MeshParams* mesh);

/// JSON document (format "ldc-regmap", version kRegmapVersion).
nlohmann::json regmap_to_json(const RegisterMap& map);
/// Strict reader of regmap_to_json's document; errors name `origin` and the key.
RegisterMap regmap_from_json(const nlohmann::json& doc, const std::string& origin);
/// C header: for every field NAME, LDC_<MODE>_<NAME>_{OFFSET,WIDTH,FRAC_BITS,SIGNED,RESET,VALUE}
/// (RESET and VALUE as the unsigned bit pattern of the field), memories' OFFSET/DEPTH/WIDTH.
std::string regmap_to_c_header(const RegisterMap& map);

/// The fields' programmed values as 32-bit words in map order (the "regs" ROM): each the raw value
/// masked to its width.
std::vector<std::uint64_t> regmap_words(const RegisterMap& map);
/// Loads register words (a "regs" ROM) into the values of `map` (sign-extending signed fields).
/// ldc::Error if the count differs or a word has bits above its field.
void regmap_load_words(RegisterMap& map, const std::vector<std::uint64_t>& words);

/// The generator parameters held by a map's values (the inverse of generator_register_map for the
/// registers; tables and mesh nodes come from their ROMs).
RadialParams radial_params_of(const RegisterMap& map, const GenFormat& fmt);
MeshParams mesh_params_of(const RegisterMap& map);
CoreRegisterValues core_values_of(const RegisterMap& map);

}  // namespace ldc
