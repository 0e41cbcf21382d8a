/* SPDX-License-Identifier: Apache-2.0 */
/* ldc register map, mode poly (format ldc-regmap version 1), written by ldc generate.
 * AXI4-Lite, 32-bit data; 0x00-0x0f are the HLS block control registers.
 * Every field occupies bits [WIDTH-1:0] of its word. RESET and VALUE are the
 * field's bit pattern (two's complement for signed fields); the real value is
 * the sign-extended pattern times 2^-FRAC_BITS. */
#ifndef LDC_POLY_REGMAP_H
#define LDC_POLY_REGMAP_H

/* in_width: U12, source line length, pixels */
#define LDC_POLY_IN_WIDTH_OFFSET 0x0010u
#define LDC_POLY_IN_WIDTH_WIDTH 12u
#define LDC_POLY_IN_WIDTH_FRAC_BITS 0u
#define LDC_POLY_IN_WIDTH_SIGNED 0u
#define LDC_POLY_IN_WIDTH_RESET 0x00000000u
#define LDC_POLY_IN_WIDTH_VALUE 0x00000060u

/* in_height: U12, source lines per frame */
#define LDC_POLY_IN_HEIGHT_OFFSET 0x0014u
#define LDC_POLY_IN_HEIGHT_WIDTH 12u
#define LDC_POLY_IN_HEIGHT_FRAC_BITS 0u
#define LDC_POLY_IN_HEIGHT_SIGNED 0u
#define LDC_POLY_IN_HEIGHT_RESET 0x00000000u
#define LDC_POLY_IN_HEIGHT_VALUE 0x00000048u

/* out_width: U12, corrected line length, pixels */
#define LDC_POLY_OUT_WIDTH_OFFSET 0x0018u
#define LDC_POLY_OUT_WIDTH_WIDTH 12u
#define LDC_POLY_OUT_WIDTH_FRAC_BITS 0u
#define LDC_POLY_OUT_WIDTH_SIGNED 0u
#define LDC_POLY_OUT_WIDTH_RESET 0x00000000u
#define LDC_POLY_OUT_WIDTH_VALUE 0x00000060u

/* out_height: U12, corrected lines per frame */
#define LDC_POLY_OUT_HEIGHT_OFFSET 0x001cu
#define LDC_POLY_OUT_HEIGHT_WIDTH 12u
#define LDC_POLY_OUT_HEIGHT_FRAC_BITS 0u
#define LDC_POLY_OUT_HEIGHT_SIGNED 0u
#define LDC_POLY_OUT_HEIGHT_RESET 0x00000000u
#define LDC_POLY_OUT_HEIGHT_VALUE 0x00000048u

/* line_rows: U9, N: buffered source rows */
#define LDC_POLY_LINE_ROWS_OFFSET 0x0020u
#define LDC_POLY_LINE_ROWS_WIDTH 9u
#define LDC_POLY_LINE_ROWS_FRAC_BITS 0u
#define LDC_POLY_LINE_ROWS_SIGNED 0u
#define LDC_POLY_LINE_ROWS_RESET 0x00000000u
#define LDC_POLY_LINE_ROWS_VALUE 0x0000000fu

/* latency_rows: U12, L: output row y is produced while input row y+L arrives */
#define LDC_POLY_LATENCY_ROWS_OFFSET 0x0024u
#define LDC_POLY_LATENCY_ROWS_WIDTH 12u
#define LDC_POLY_LATENCY_ROWS_FRAC_BITS 0u
#define LDC_POLY_LATENCY_ROWS_SIGNED 0u
#define LDC_POLY_LATENCY_ROWS_RESET 0x00000000u
#define LDC_POLY_LATENCY_ROWS_VALUE 0x00000008u

/* border: U16, value of every tap outside the source (every channel) */
#define LDC_POLY_BORDER_OFFSET 0x0028u
#define LDC_POLY_BORDER_WIDTH 16u
#define LDC_POLY_BORDER_FRAC_BITS 0u
#define LDC_POLY_BORDER_SIGNED 0u
#define LDC_POLY_BORDER_RESET 0x00000000u
#define LDC_POLY_BORDER_VALUE 0x00000010u

/* cu: Q13.8, evaluator centre x (output principal point) */
#define LDC_POLY_CU_OFFSET 0x002cu
#define LDC_POLY_CU_WIDTH 21u
#define LDC_POLY_CU_FRAC_BITS 8u
#define LDC_POLY_CU_SIGNED 1u
#define LDC_POLY_CU_RESET 0x00000000u
#define LDC_POLY_CU_VALUE 0x00002e78u

/* cv: Q13.8, evaluator centre y */
#define LDC_POLY_CV_OFFSET 0x0030u
#define LDC_POLY_CV_WIDTH 21u
#define LDC_POLY_CV_FRAC_BITS 8u
#define LDC_POLY_CV_SIGNED 1u
#define LDC_POLY_CV_RESET 0x00000000u
#define LDC_POLY_CV_VALUE 0x00002314u

/* gx: UQ1.17, normalization mantissa x */
#define LDC_POLY_GX_OFFSET 0x0034u
#define LDC_POLY_GX_WIDTH 18u
#define LDC_POLY_GX_FRAC_BITS 17u
#define LDC_POLY_GX_SIGNED 0u
#define LDC_POLY_GX_RESET 0x00000000u
#define LDC_POLY_GX_VALUE 0x00021bd4u

/* gy: UQ1.17, normalization mantissa y */
#define LDC_POLY_GY_OFFSET 0x0038u
#define LDC_POLY_GY_WIDTH 18u
#define LDC_POLY_GY_FRAC_BITS 17u
#define LDC_POLY_GY_SIGNED 0u
#define LDC_POLY_GY_RESET 0x00000000u
#define LDC_POLY_GY_VALUE 0x00022267u

/* shx: U4, normalization shift x: X = (u - cu) gx 2^-shx */
#define LDC_POLY_SHX_OFFSET 0x003cu
#define LDC_POLY_SHX_WIDTH 4u
#define LDC_POLY_SHX_FRAC_BITS 0u
#define LDC_POLY_SHX_SIGNED 0u
#define LDC_POLY_SHX_RESET 0x00000000u
#define LDC_POLY_SHX_VALUE 0x00000006u

/* shy: U4, normalization shift y */
#define LDC_POLY_SHY_OFFSET 0x0040u
#define LDC_POLY_SHY_WIDTH 4u
#define LDC_POLY_SHY_FRAC_BITS 0u
#define LDC_POLY_SHY_SIGNED 0u
#define LDC_POLY_SHY_RESET 0x00000000u
#define LDC_POLY_SHY_VALUE 0x00000006u

/* s_limit: UQ3.24, largest fitted s = X^2 + Y^2; beyond it the pixel is outside */
#define LDC_POLY_S_LIMIT_OFFSET 0x0044u
#define LDC_POLY_S_LIMIT_WIDTH 27u
#define LDC_POLY_S_LIMIT_FRAC_BITS 24u
#define LDC_POLY_S_LIMIT_SIGNED 0u
#define LDC_POLY_S_LIMIT_RESET 0x00000000u
#define LDC_POLY_S_LIMIT_VALUE 0x00ff7e1du

/* q1: Q1.23, tangential coefficient (p1 rho) */
#define LDC_POLY_Q1_OFFSET 0x0048u
#define LDC_POLY_Q1_WIDTH 24u
#define LDC_POLY_Q1_FRAC_BITS 23u
#define LDC_POLY_Q1_SIGNED 1u
#define LDC_POLY_Q1_RESET 0x00000000u
#define LDC_POLY_Q1_VALUE 0x00002005u

/* q2: Q1.23, tangential coefficient (p2 rho) */
#define LDC_POLY_Q2_OFFSET 0x004cu
#define LDC_POLY_Q2_WIDTH 24u
#define LDC_POLY_Q2_FRAC_BITS 23u
#define LDC_POLY_Q2_SIGNED 1u
#define LDC_POLY_Q2_RESET 0x00000000u
#define LDC_POLY_Q2_VALUE 0x00ffcff8u

/* fx: UQ13.11, affine step: source px per normalized unit, x */
#define LDC_POLY_FX_OFFSET 0x0050u
#define LDC_POLY_FX_WIDTH 24u
#define LDC_POLY_FX_FRAC_BITS 11u
#define LDC_POLY_FX_SIGNED 0u
#define LDC_POLY_FX_RESET 0x00000000u
#define LDC_POLY_FX_VALUE 0x0002733bu

/* fy: UQ13.11, affine step, y */
#define LDC_POLY_FY_OFFSET 0x0054u
#define LDC_POLY_FY_WIDTH 24u
#define LDC_POLY_FY_FRAC_BITS 11u
#define LDC_POLY_FY_SIGNED 0u
#define LDC_POLY_FY_RESET 0x00000000u
#define LDC_POLY_FY_VALUE 0x0002733bu

/* ox: Q14.10, affine step: source x where the displacement is 0 */
#define LDC_POLY_OX_OFFSET 0x0058u
#define LDC_POLY_OX_WIDTH 24u
#define LDC_POLY_OX_FRAC_BITS 10u
#define LDC_POLY_OX_SIGNED 1u
#define LDC_POLY_OX_RESET 0x00000000u
#define LDC_POLY_OX_VALUE 0x0000bdfeu

/* oy: Q14.10, affine step, y */
#define LDC_POLY_OY_OFFSET 0x005cu
#define LDC_POLY_OY_WIDTH 24u
#define LDC_POLY_OY_FRAC_BITS 10u
#define LDC_POLY_OY_SIGNED 1u
#define LDC_POLY_OY_RESET 0x00000000u
#define LDC_POLY_OY_VALUE 0x00008e01u

/* c0: Q4.22, radial polynomial coefficient of s^0 */
#define LDC_POLY_C0_OFFSET 0x0060u
#define LDC_POLY_C0_WIDTH 26u
#define LDC_POLY_C0_FRAC_BITS 22u
#define LDC_POLY_C0_SIGNED 1u
#define LDC_POLY_C0_RESET 0x00000000u
#define LDC_POLY_C0_VALUE 0x00400005u

/* c1: Q4.22, radial polynomial coefficient of s^1 */
#define LDC_POLY_C1_OFFSET 0x0064u
#define LDC_POLY_C1_WIDTH 26u
#define LDC_POLY_C1_FRAC_BITS 22u
#define LDC_POLY_C1_SIGNED 1u
#define LDC_POLY_C1_RESET 0x00000000u
#define LDC_POLY_C1_VALUE 0x03ec546bu

/* c2: Q4.22, radial polynomial coefficient of s^2 */
#define LDC_POLY_C2_OFFSET 0x0068u
#define LDC_POLY_C2_WIDTH 26u
#define LDC_POLY_C2_FRAC_BITS 22u
#define LDC_POLY_C2_SIGNED 1u
#define LDC_POLY_C2_RESET 0x00000000u
#define LDC_POLY_C2_VALUE 0x00054f61u

/* c3: Q4.22, radial polynomial coefficient of s^3 */
#define LDC_POLY_C3_OFFSET 0x006cu
#define LDC_POLY_C3_WIDTH 26u
#define LDC_POLY_C3_FRAC_BITS 22u
#define LDC_POLY_C3_SIGNED 1u
#define LDC_POLY_C3_RESET 0x00000000u
#define LDC_POLY_C3_VALUE 0x000001b3u

/* c4: Q4.22, radial polynomial coefficient of s^4 */
#define LDC_POLY_C4_OFFSET 0x0070u
#define LDC_POLY_C4_WIDTH 26u
#define LDC_POLY_C4_FRAC_BITS 22u
#define LDC_POLY_C4_SIGNED 1u
#define LDC_POLY_C4_RESET 0x00000000u
#define LDC_POLY_C4_VALUE 0x03ffff14u

#endif /* LDC_POLY_REGMAP_H */
