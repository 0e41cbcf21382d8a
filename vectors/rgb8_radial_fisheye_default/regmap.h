/* SPDX-License-Identifier: Apache-2.0 */
/* ldc register map, mode radial (format ldc-regmap version 1), written by ldc generate.
 * AXI4-Lite, 32-bit data; 0x00-0x0f are the HLS block control registers.
 * Every field occupies bits [WIDTH-1:0] of its word. RESET and VALUE are the
 * field's bit pattern (two's complement for signed fields); the real value is
 * the sign-extended pattern times 2^-FRAC_BITS. */
#ifndef LDC_RADIAL_REGMAP_H
#define LDC_RADIAL_REGMAP_H

/* in_width: U12, source line length, pixels */
#define LDC_RADIAL_IN_WIDTH_OFFSET 0x0010u
#define LDC_RADIAL_IN_WIDTH_WIDTH 12u
#define LDC_RADIAL_IN_WIDTH_FRAC_BITS 0u
#define LDC_RADIAL_IN_WIDTH_SIGNED 0u
#define LDC_RADIAL_IN_WIDTH_RESET 0x00000000u
#define LDC_RADIAL_IN_WIDTH_VALUE 0x00000060u

/* in_height: U12, source lines per frame */
#define LDC_RADIAL_IN_HEIGHT_OFFSET 0x0014u
#define LDC_RADIAL_IN_HEIGHT_WIDTH 12u
#define LDC_RADIAL_IN_HEIGHT_FRAC_BITS 0u
#define LDC_RADIAL_IN_HEIGHT_SIGNED 0u
#define LDC_RADIAL_IN_HEIGHT_RESET 0x00000000u
#define LDC_RADIAL_IN_HEIGHT_VALUE 0x00000048u

/* out_width: U12, corrected line length, pixels */
#define LDC_RADIAL_OUT_WIDTH_OFFSET 0x0018u
#define LDC_RADIAL_OUT_WIDTH_WIDTH 12u
#define LDC_RADIAL_OUT_WIDTH_FRAC_BITS 0u
#define LDC_RADIAL_OUT_WIDTH_SIGNED 0u
#define LDC_RADIAL_OUT_WIDTH_RESET 0x00000000u
#define LDC_RADIAL_OUT_WIDTH_VALUE 0x00000060u

/* out_height: U12, corrected lines per frame */
#define LDC_RADIAL_OUT_HEIGHT_OFFSET 0x001cu
#define LDC_RADIAL_OUT_HEIGHT_WIDTH 12u
#define LDC_RADIAL_OUT_HEIGHT_FRAC_BITS 0u
#define LDC_RADIAL_OUT_HEIGHT_SIGNED 0u
#define LDC_RADIAL_OUT_HEIGHT_RESET 0x00000000u
#define LDC_RADIAL_OUT_HEIGHT_VALUE 0x00000048u

/* line_rows: U9, N: buffered source rows */
#define LDC_RADIAL_LINE_ROWS_OFFSET 0x0020u
#define LDC_RADIAL_LINE_ROWS_WIDTH 9u
#define LDC_RADIAL_LINE_ROWS_FRAC_BITS 0u
#define LDC_RADIAL_LINE_ROWS_SIGNED 0u
#define LDC_RADIAL_LINE_ROWS_RESET 0x00000000u
#define LDC_RADIAL_LINE_ROWS_VALUE 0x00000020u

/* latency_rows: U12, L: output row y is produced while input row y+L arrives */
#define LDC_RADIAL_LATENCY_ROWS_OFFSET 0x0024u
#define LDC_RADIAL_LATENCY_ROWS_WIDTH 12u
#define LDC_RADIAL_LATENCY_ROWS_FRAC_BITS 0u
#define LDC_RADIAL_LATENCY_ROWS_SIGNED 0u
#define LDC_RADIAL_LATENCY_ROWS_RESET 0x00000000u
#define LDC_RADIAL_LATENCY_ROWS_VALUE 0x00000010u

/* border: U16, value of every tap outside the source (every channel) */
#define LDC_RADIAL_BORDER_OFFSET 0x0028u
#define LDC_RADIAL_BORDER_WIDTH 16u
#define LDC_RADIAL_BORDER_FRAC_BITS 0u
#define LDC_RADIAL_BORDER_SIGNED 0u
#define LDC_RADIAL_BORDER_RESET 0x00000000u
#define LDC_RADIAL_BORDER_VALUE 0x00000028u

/* cu: Q13.8, evaluator centre x (output principal point) */
#define LDC_RADIAL_CU_OFFSET 0x002cu
#define LDC_RADIAL_CU_WIDTH 21u
#define LDC_RADIAL_CU_FRAC_BITS 8u
#define LDC_RADIAL_CU_SIGNED 1u
#define LDC_RADIAL_CU_RESET 0x00000000u
#define LDC_RADIAL_CU_VALUE 0x00002f80u

/* cv: Q13.8, evaluator centre y */
#define LDC_RADIAL_CV_OFFSET 0x0030u
#define LDC_RADIAL_CV_WIDTH 21u
#define LDC_RADIAL_CV_FRAC_BITS 8u
#define LDC_RADIAL_CV_SIGNED 1u
#define LDC_RADIAL_CV_RESET 0x00000000u
#define LDC_RADIAL_CV_VALUE 0x00002380u

/* gx: UQ1.17, normalization mantissa x */
#define LDC_RADIAL_GX_OFFSET 0x0034u
#define LDC_RADIAL_GX_WIDTH 18u
#define LDC_RADIAL_GX_FRAC_BITS 17u
#define LDC_RADIAL_GX_SIGNED 0u
#define LDC_RADIAL_GX_RESET 0x00000000u
#define LDC_RADIAL_GX_VALUE 0x0002ab65u

/* gy: UQ1.17, normalization mantissa y */
#define LDC_RADIAL_GY_OFFSET 0x0038u
#define LDC_RADIAL_GY_WIDTH 18u
#define LDC_RADIAL_GY_FRAC_BITS 17u
#define LDC_RADIAL_GY_SIGNED 0u
#define LDC_RADIAL_GY_RESET 0x00000000u
#define LDC_RADIAL_GY_VALUE 0x0002ab65u

/* shx: U4, normalization shift x: X = (u - cu) gx 2^-shx */
#define LDC_RADIAL_SHX_OFFSET 0x003cu
#define LDC_RADIAL_SHX_WIDTH 4u
#define LDC_RADIAL_SHX_FRAC_BITS 0u
#define LDC_RADIAL_SHX_SIGNED 0u
#define LDC_RADIAL_SHX_RESET 0x00000000u
#define LDC_RADIAL_SHX_VALUE 0x00000006u

/* shy: U4, normalization shift y */
#define LDC_RADIAL_SHY_OFFSET 0x0040u
#define LDC_RADIAL_SHY_WIDTH 4u
#define LDC_RADIAL_SHY_FRAC_BITS 0u
#define LDC_RADIAL_SHY_SIGNED 0u
#define LDC_RADIAL_SHY_RESET 0x00000000u
#define LDC_RADIAL_SHY_VALUE 0x00000006u

/* s_limit: UQ3.24, largest fitted s = X^2 + Y^2; beyond it the pixel is outside */
#define LDC_RADIAL_S_LIMIT_OFFSET 0x0044u
#define LDC_RADIAL_S_LIMIT_WIDTH 27u
#define LDC_RADIAL_S_LIMIT_FRAC_BITS 24u
#define LDC_RADIAL_S_LIMIT_SIGNED 0u
#define LDC_RADIAL_S_LIMIT_RESET 0x00000000u
#define LDC_RADIAL_S_LIMIT_VALUE 0x00ff7d09u

/* q1: Q1.23, tangential coefficient (p1 rho) */
#define LDC_RADIAL_Q1_OFFSET 0x0048u
#define LDC_RADIAL_Q1_WIDTH 24u
#define LDC_RADIAL_Q1_FRAC_BITS 23u
#define LDC_RADIAL_Q1_SIGNED 1u
#define LDC_RADIAL_Q1_RESET 0x00000000u
#define LDC_RADIAL_Q1_VALUE 0x00000000u

/* q2: Q1.23, tangential coefficient (p2 rho) */
#define LDC_RADIAL_Q2_OFFSET 0x004cu
#define LDC_RADIAL_Q2_WIDTH 24u
#define LDC_RADIAL_Q2_FRAC_BITS 23u
#define LDC_RADIAL_Q2_SIGNED 1u
#define LDC_RADIAL_Q2_RESET 0x00000000u
#define LDC_RADIAL_Q2_VALUE 0x00000000u

/* fx: UQ13.11, affine step: source px per normalized unit, x */
#define LDC_RADIAL_FX_OFFSET 0x0050u
#define LDC_RADIAL_FX_WIDTH 24u
#define LDC_RADIAL_FX_FRAC_BITS 11u
#define LDC_RADIAL_FX_SIGNED 0u
#define LDC_RADIAL_FX_RESET 0x00000000u
#define LDC_RADIAL_FX_VALUE 0x0002ff2fu

/* fy: UQ13.11, affine step, y */
#define LDC_RADIAL_FY_OFFSET 0x0054u
#define LDC_RADIAL_FY_WIDTH 24u
#define LDC_RADIAL_FY_FRAC_BITS 11u
#define LDC_RADIAL_FY_SIGNED 0u
#define LDC_RADIAL_FY_RESET 0x00000000u
#define LDC_RADIAL_FY_VALUE 0x0002ff2fu

/* ox: Q14.10, affine step: source x where the displacement is 0 */
#define LDC_RADIAL_OX_OFFSET 0x0058u
#define LDC_RADIAL_OX_WIDTH 24u
#define LDC_RADIAL_OX_FRAC_BITS 10u
#define LDC_RADIAL_OX_SIGNED 1u
#define LDC_RADIAL_OX_RESET 0x00000000u
#define LDC_RADIAL_OX_VALUE 0x0000be00u

/* oy: Q14.10, affine step, y */
#define LDC_RADIAL_OY_OFFSET 0x005cu
#define LDC_RADIAL_OY_WIDTH 24u
#define LDC_RADIAL_OY_FRAC_BITS 10u
#define LDC_RADIAL_OY_SIGNED 1u
#define LDC_RADIAL_OY_RESET 0x00000000u
#define LDC_RADIAL_OY_VALUE 0x00008e00u

/* table: 257 x Q3.21, radial scale P at s = k / 256, linear interpolation; loaded at the start of every frame (contents: table.h) */
#define LDC_RADIAL_TABLE_OFFSET 0x1000u
#define LDC_RADIAL_TABLE_DEPTH 257u
#define LDC_RADIAL_TABLE_WIDTH 24u
#define LDC_RADIAL_TABLE_FRAC_BITS 21u
#define LDC_RADIAL_TABLE_STRIDE 4u

#endif /* LDC_RADIAL_REGMAP_H */
