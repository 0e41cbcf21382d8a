// name: ldc_radial_regs
// width: 32 bits, depth: 20 words
#ifndef LDC_ROM_LDC_RADIAL_REGS_H
#define LDC_ROM_LDC_RADIAL_REGS_H

#include <stdint.h>

#define LDC_RADIAL_REGS_DEPTH 20
#define LDC_RADIAL_REGS_WIDTH 32

static const uint32_t ldc_radial_regs[LDC_RADIAL_REGS_DEPTH] = {
    0x00000060u, 0x00000048u, 0x00000060u, 0x00000048u, 0x00000020u, 0x00000010u, 0x00000028u, 0x00002f80u,
    0x00002380u, 0x0002ab65u, 0x0002ab65u, 0x00000006u, 0x00000006u, 0x00ff7d09u, 0x00000000u, 0x00000000u,
    0x0002ff2fu, 0x0002ff2fu, 0x0000be00u, 0x00008e00u,
};

#endif  // LDC_ROM_LDC_RADIAL_REGS_H
