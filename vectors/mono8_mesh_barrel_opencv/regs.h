// name: ldc_mesh_regs
// width: 32 bits, depth: 8 words
#ifndef LDC_ROM_LDC_MESH_REGS_H
#define LDC_ROM_LDC_MESH_REGS_H

#include <stdint.h>

#define LDC_MESH_REGS_DEPTH 8
#define LDC_MESH_REGS_WIDTH 32

static const uint32_t ldc_mesh_regs[LDC_MESH_REGS_DEPTH] = {
    0x00000060u, 0x00000048u, 0x00000060u, 0x00000048u, 0x0000000fu, 0x00000008u, 0x00000010u, 0x00000003u,
};

#endif  // LDC_ROM_LDC_MESH_REGS_H
