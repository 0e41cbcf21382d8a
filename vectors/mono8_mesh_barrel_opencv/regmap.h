/* SPDX-License-Identifier: Apache-2.0 */
/* ldc register map, mode mesh (format ldc-regmap version 1), written by ldc generate.
 * AXI4-Lite, 32-bit data; 0x00-0x0f are the HLS block control registers.
 * Every field occupies bits [WIDTH-1:0] of its word. RESET and VALUE are the
 * field's bit pattern (two's complement for signed fields); the real value is
 * the sign-extended pattern times 2^-FRAC_BITS. */
#ifndef LDC_MESH_REGMAP_H
#define LDC_MESH_REGMAP_H

/* in_width: U12, source line length, pixels */
#define LDC_MESH_IN_WIDTH_OFFSET 0x0010u
#define LDC_MESH_IN_WIDTH_WIDTH 12u
#define LDC_MESH_IN_WIDTH_FRAC_BITS 0u
#define LDC_MESH_IN_WIDTH_SIGNED 0u
#define LDC_MESH_IN_WIDTH_RESET 0x00000000u
#define LDC_MESH_IN_WIDTH_VALUE 0x00000060u

/* in_height: U12, source lines per frame */
#define LDC_MESH_IN_HEIGHT_OFFSET 0x0014u
#define LDC_MESH_IN_HEIGHT_WIDTH 12u
#define LDC_MESH_IN_HEIGHT_FRAC_BITS 0u
#define LDC_MESH_IN_HEIGHT_SIGNED 0u
#define LDC_MESH_IN_HEIGHT_RESET 0x00000000u
#define LDC_MESH_IN_HEIGHT_VALUE 0x00000048u

/* out_width: U12, corrected line length, pixels */
#define LDC_MESH_OUT_WIDTH_OFFSET 0x0018u
#define LDC_MESH_OUT_WIDTH_WIDTH 12u
#define LDC_MESH_OUT_WIDTH_FRAC_BITS 0u
#define LDC_MESH_OUT_WIDTH_SIGNED 0u
#define LDC_MESH_OUT_WIDTH_RESET 0x00000000u
#define LDC_MESH_OUT_WIDTH_VALUE 0x00000060u

/* out_height: U12, corrected lines per frame */
#define LDC_MESH_OUT_HEIGHT_OFFSET 0x001cu
#define LDC_MESH_OUT_HEIGHT_WIDTH 12u
#define LDC_MESH_OUT_HEIGHT_FRAC_BITS 0u
#define LDC_MESH_OUT_HEIGHT_SIGNED 0u
#define LDC_MESH_OUT_HEIGHT_RESET 0x00000000u
#define LDC_MESH_OUT_HEIGHT_VALUE 0x00000048u

/* line_rows: U9, N: buffered source rows */
#define LDC_MESH_LINE_ROWS_OFFSET 0x0020u
#define LDC_MESH_LINE_ROWS_WIDTH 9u
#define LDC_MESH_LINE_ROWS_FRAC_BITS 0u
#define LDC_MESH_LINE_ROWS_SIGNED 0u
#define LDC_MESH_LINE_ROWS_RESET 0x00000000u
#define LDC_MESH_LINE_ROWS_VALUE 0x0000000fu

/* latency_rows: U12, L: output row y is produced while input row y+L arrives */
#define LDC_MESH_LATENCY_ROWS_OFFSET 0x0024u
#define LDC_MESH_LATENCY_ROWS_WIDTH 12u
#define LDC_MESH_LATENCY_ROWS_FRAC_BITS 0u
#define LDC_MESH_LATENCY_ROWS_SIGNED 0u
#define LDC_MESH_LATENCY_ROWS_RESET 0x00000000u
#define LDC_MESH_LATENCY_ROWS_VALUE 0x00000008u

/* border: U16, value of every tap outside the source (every channel) */
#define LDC_MESH_BORDER_OFFSET 0x0028u
#define LDC_MESH_BORDER_WIDTH 16u
#define LDC_MESH_BORDER_FRAC_BITS 0u
#define LDC_MESH_BORDER_SIGNED 0u
#define LDC_MESH_BORDER_RESET 0x00000000u
#define LDC_MESH_BORDER_VALUE 0x00000010u

/* log2_spacing: U3, m: mesh nodes every 2^m output pixels (2..7) */
#define LDC_MESH_LOG2_SPACING_OFFSET 0x002cu
#define LDC_MESH_LOG2_SPACING_WIDTH 3u
#define LDC_MESH_LOG2_SPACING_FRAC_BITS 0u
#define LDC_MESH_LOG2_SPACING_SIGNED 0u
#define LDC_MESH_LOG2_SPACING_RESET 0x00000000u
#define LDC_MESH_LOG2_SPACING_VALUE 0x00000003u

/* s_mesh: AXI4-Stream of 36-bit node words, row-major, 10 rows of 13 nodes per frame (ROM 'mesh'); dx = bits [17:0], dy = bits [35:18], each Q12.6 source - output offset in pixels */

#endif /* LDC_MESH_REGMAP_H */
