// SPDX-License-Identifier: Apache-2.0
// One line-buffer bank: a simple-dual-port RAM (one write port, one synchronous read port),
// written in the shape Yosys, Vivado and Quartus infer as block RAM. The read data register is
// the RAM's own output latch (S2 of the core's pipeline); it only loads when re is high.
// The core never reads the word it writes in the same clock (the row window rule), so the
// read-during-write mode does not matter.
module ldc_bank_ram #(
    parameter int WIDTH = 8,
    parameter int DEPTH = 1024,
    parameter int AW = (DEPTH > 1) ? $clog2(DEPTH) : 1
) (
    input  logic             clk,
    input  logic             we,
    input  logic [   AW-1:0] waddr,
    input  logic [WIDTH-1:0] wdata,
    input  logic             re,
    input  logic [   AW-1:0] raddr,
    output logic [WIDTH-1:0] rdata
);
  logic [WIDTH-1:0] mem[DEPTH];

  always_ff @(posedge clk) begin
    if (we) mem[waddr] <= wdata;
  end
  always_ff @(posedge clk) begin
    if (re) rdata <= mem[raddr];
  end
endmodule
