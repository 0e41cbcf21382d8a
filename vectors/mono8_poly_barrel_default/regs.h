// name: ldc_poly_regs
// width: 32 bits, depth: 25 words
#ifndef LDC_ROM_LDC_POLY_REGS_H
#define LDC_ROM_LDC_POLY_REGS_H

#include <stdint.h>

#define LDC_POLY_REGS_DEPTH 25
#define LDC_POLY_REGS_WIDTH 32

static const uint32_t ldc_poly_regs[LDC_POLY_REGS_DEPTH] = {
    0x00000060u, 0x00000048u, 0x00000060u, 0x00000048u, 0x0000000fu, 0x00000008u, 0x00000010u, 0x00002e78u,
    0x00002314u, 0x00021bd4u, 0x00022267u, 0x00000006u, 0x00000006u, 0x00ff7e1du, 0x00002005u, 0x00ffcff8u,
    0x0002733bu, 0x0002733bu, 0x0000bdfeu, 0x00008e01u, 0x00400005u, 0x03ec546bu, 0x00054f61u, 0x000001b3u,
    0x03ffff14u,
};

#endif  // LDC_ROM_LDC_POLY_REGS_H
