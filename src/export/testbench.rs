//! The self-checking testbench of an export: its stimulus encoding, the
//! model's expected events and the Verilog that compares them.

use super::verilog::Port;
use crate::design::{Design, Pruning};
use crate::model::{Corner, Image, fast};
use crate::sim::{self, Rng};
use crate::top::StreamIn;
use std::fmt::Write as _;

/// Stimulus of a testbench: one line per clock, `{prune_num, width,
/// height, reset, sof, pixel_valid, pixel}` (12, 13, 13, 1, 1, 1 and 8 bits)
/// in hex.
pub fn stimulus_hex(inputs: &[StreamIn]) -> String {
    let mut s = String::with_capacity(inputs.len() * 14);
    for i in inputs {
        let word = (u64::from(i.prune_num & 0xfff) << 37)
            | (u64::from(i.width & 0x1fff) << 24)
            | (u64::from(i.height & 0x1fff) << 11)
            | (u64::from(i.reset) << 10)
            | (u64::from(i.sof) << 9)
            | (u64::from(i.pixel_valid) << 8)
            | u64::from(i.pixel);
        let _ = writeln!(s, "{word:013x}");
    }
    s
}

/// An expected event of a testbench.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Expected {
    /// A corner event.
    Corner(Corner),
    /// A `frame_done`, with the statistics of a proposed architecture.
    FrameDone(Option<Pruning>),
}

/// Expected events, 96-bit hex words: kind in bits 95..88 (1 corner, 2
/// frame done); a corner has `x` in 55..44, `y` in 43..32, score in 31..0;
/// a frame done has the pruned count in 78..55, the frame maximum in 54..32
/// and `t` in 31..0.
pub fn expected_hex(events: &[Expected]) -> String {
    let mut s = String::new();
    for e in events {
        let word: u128 = match *e {
            Expected::Corner(c) => {
                (1u128 << 88) | ((c.x as u128) << 44) | ((c.y as u128) << 32) | c.score as u128
            }
            Expected::FrameDone(p) => {
                let p = p.unwrap_or_default();
                (2u128 << 88)
                    | ((p.pruned as u128) << 55)
                    | ((p.frame_max as u128) << 32)
                    | p.prune_threshold as u128
            }
        };
        let _ = writeln!(s, "{word:024x}");
    }
    s
}

/// The model's events for `frames` streamed through `design` from reset.
pub fn model_events(design: &Design, frames: &[&Image], t: u32) -> Vec<Expected> {
    let mut out = Vec::new();
    for f in fast::stream(frames, t, design.pruning()) {
        out.extend(f.corners.into_iter().map(Expected::Corner));
        out.push(Expected::FrameDone(f.pruning));
    }
    out
}

/// The largest `gaps` of [`stream_inputs`]: on average at most nine idle
/// clocks per pixel, so the stimulus stays within ten clocks per pixel.
pub const MAX_GAPS: f64 = 0.9;

/// The testbench's data files for top level `top`: stimulus and expected
/// events, named per top so that several exports can share a folder.
pub fn data_files(top: &str) -> (String, String) {
    (format!("stimulus_{top}.hex"), format!("expected_{top}.hex"))
}

/// Clock inputs for a testbench or a Verilator run: two clocks of reset,
/// then the frames, each pixel after idle clocks with probability `gaps`
/// (`0 <= gaps <=` [`MAX_GAPS`]).
pub fn stream_inputs(
    design: &Design,
    frames: &[&Image],
    t: u32,
    gaps: f64,
    seed: u64,
) -> Vec<StreamIn> {
    let mut inputs = vec![
        StreamIn {
            reset: true,
            threshold: t,
            ..Default::default()
        };
        2
    ];
    let mut rng = Rng::new(seed);
    inputs.extend(sim::frame_inputs_with(&design.settings(frames, t), || {
        gaps > 0.0 && rng.chance(gaps)
    }));
    inputs
}

/// A testbench's declarations of the top's ports (inputs as `reg`, outputs
/// as `wire`) and its instance connections.
fn port_wiring(ports: &[Port]) -> (String, Vec<String>) {
    let mut decl = String::new();
    let mut conn = Vec::new();
    for p in ports {
        let range = if p.width > 1 {
            format!("[{}:0] ", p.width - 1)
        } else {
            String::new()
        };
        let kind = if p.input { "reg " } else { "wire" };
        let _ = writeln!(decl, "    {kind} {range}{};", p.name);
        conn.push(format!("        .{0}({0})", p.name));
    }
    (decl, conn)
}

/// The self-checking testbench: it honours `pixel_ready` (a valid pixel
/// waits while the clock before had it low) and stalls the event sink with
/// probability `stall_ppm / 1e6` in each clock.
pub fn testbench(
    design: &Design,
    ports: &[Port],
    stimulus_len: usize,
    expected_len: usize,
    t: u32,
    stall_ppm: u32,
    drain: usize,
) -> String {
    let top = design.module_name();
    let has_stats = ports.iter().any(|p| p.name == "event_pruned");
    let (decl, conn) = port_wiring(ports);
    let stats_check = if has_stats {
        "            if ({event_pruned, event_frame_max, event_prune_threshold} !== want[78:0]) begin\n\
                        errors = errors + 1;\n\
                        $display(\"FAIL: frame %0d statistics %0d %0d %0d, expected %0d %0d %0d\", frames, event_pruned, event_frame_max, event_prune_threshold, want[78:55], want[54:32], want[31:0]);\n\
                    end\n"
    } else {
        ""
    };
    format!(
        r#"// Self-checking testbench for {top}, written by `harris-hdl export`.
// Reads {stim_file} (one line per source clock: {{prune_num, width, height,
// reset, sof, pixel_valid, pixel}}) and {exp_file} (the model's records, see
// harris_hdl::export::expected_hex), drives the design at 10 ns per clock,
// holds a pixel while pixel_ready was low, stalls the event sink in
// STALL_PPM of a million clocks, and compares every record it takes (valid
// and ready in one clock), in order.
// Icarus: iverilog -o tb.vvp tb_{top}.v {top}.v && vvp tb.vvp
`timescale 1ns/1ps
module tb_{top};
    localparam N_STIM = {stimulus_len};
    localparam N_EXPECTED = {expected_len};
    localparam DRAIN = {drain};
    localparam STALL_PPM = {stall_ppm};
{decl}
    reg [48:0] stim [0:N_STIM-1];
    reg [48:0] w;
    reg [95:0] expected [0:N_EXPECTED-1];
    reg [95:0] want;
    integer cycle, consumed, idle, e, errors, frames, seed;

    {top} dut (
{conn}
    );

    initial begin
        $readmemh("{stim_file}", stim);
        $readmemh("{exp_file}", expected);
        cycle = 0; consumed = 0; idle = 0; e = 0; errors = 0; frames = 0; seed = 1;
        clock = 0; reset = 1; sof = 0; pixel_valid = 0; pixel = 0; width = 0; height = 0; prune_num = 0;
        event_ready = 1;
        threshold = 32'd{t};
    end

    always #5 clock = ~clock;

    // Outputs are registered on the rising edge: on the falling edge, say
    // whether the sink takes the record shown (it is taken at the next
    // rising edge), check it if so, and drive the next inputs.
    always @(negedge clock) begin
        event_ready = !(STALL_PPM > 0 && ({{$random(seed)}} % 1000000) < STALL_PPM);
        if (event_ready !== 1'b1) begin
        end else if (event_valid === 1'b1 && event_eof === 1'b0) begin
            want = (e < N_EXPECTED) ? expected[e] : 96'd0;
            if (want[95:88] !== 8'd1 || {{event_x, event_y, event_score}} !== want[55:0]) begin
                errors = errors + 1;
                $display("FAIL: corner (%0d, %0d) score %0d at record %0d, expected kind %0d (%0d, %0d) score %0d",
                         event_x, event_y, event_score, e, want[95:88], want[55:44], want[43:32], want[31:0]);
            end
            e = e + 1;
        end else if (event_valid === 1'b1 && event_eof === 1'b1) begin
            want = (e < N_EXPECTED) ? expected[e] : 96'd0;
            if (want[95:88] !== 8'd2) begin
                errors = errors + 1;
                $display("FAIL: frame end at record %0d, expected kind %0d", e, want[95:88]);
            end
{stats_check}            e = e + 1;
            frames = frames + 1;
        end else if (event_valid !== 1'b0) begin
            errors = errors + 1;
            $display("FAIL: event_valid is %b (eof %b) at clock %0d", event_valid, event_eof, cycle);
        end
        if (consumed < N_STIM) begin
            w = stim[consumed];
            if (w[8] && pixel_ready !== 1'b1) w[10:0] = 11'd0;
            else consumed = consumed + 1;
        end else begin
            w = 49'd0;
            idle = idle + 1;
        end
        {{prune_num, width, height, reset, sof, pixel_valid, pixel}} = w;
        cycle = cycle + 1;
        if (idle > DRAIN) begin
            if (e != N_EXPECTED) begin
                errors = errors + 1;
                $display("FAIL: %0d records of %0d came out", e, N_EXPECTED);
            end
            if (errors == 0) $display("PASS: %0d records in %0d frames over %0d clocks", e, frames, cycle);
            else $display("FAIL: %0d errors", errors);
            $finish;
        end
    end
endmodule
"#,
        stim_file = data_files(top).0,
        exp_file = data_files(top).1,
        conn = conn.join(",\n"),
    )
}

/// Items of a wrapped top's testbench, 48-bit hex words: kind in bits
/// 47..44 (0 idle, 1 beat, 2 register write, 3 register read); a beat has
/// `first` in bit 9, `last` in bit 8 and the data in 7..0; a write has the
/// word in 39..36 and the value in 31..0; a read the word in 39..36.
pub fn items_hex(items: &[crate::stream::Item]) -> String {
    use crate::stream::Item;
    let mut s = String::with_capacity(items.len() * 13);
    for i in items {
        let word: u64 = match *i {
            Item::Idle => 0,
            Item::Beat(d, f, l) => 1 << 44 | u64::from(f) << 9 | u64::from(l) << 8 | u64::from(d),
            Item::Write(w, v) => 2 << 44 | u64::from(w) << 36 | u64::from(v),
            Item::Read(w) => 3 << 44 | u64::from(w) << 36,
        };
        let _ = writeln!(s, "{word:012x}");
    }
    s
}

/// The model's records for `frames` through a wrapped `design`, as the
/// 96-bit words of [`crate::top::video`], in hex.
pub fn records_hex(
    design: &Design,
    frames: &[(&Image, crate::design::FrameSettings)],
) -> (String, usize, usize) {
    let mut s = String::new();
    let mut n = 0;
    let out = fast::stream_with(frames, design.mode());
    for f in &out {
        for c in &f.corners {
            let w = (c.x as u128) << 48 | (c.y as u128) << 32 | c.score as u128;
            let _ = writeln!(s, "{w:024x}");
        }
        let p = f.pruning.unwrap_or_default();
        let w = crate::top::video::RECORD_EOF
            | (p.pruned as u128) << 64
            | (p.frame_max as u128) << 32
            | p.prune_threshold as u128;
        let _ = writeln!(s, "{w:024x}");
        n += f.corners.len() + 1;
    }
    (s, n, out.len())
}

/// The self-checking testbench of a wrapped top: it plays the items as
/// [`crate::stream`] does (a beat as the protocol allows, register writes
/// to completion), stalls the record sink in `stall_ppm` of a million
/// clocks and compares every record taken with the expected words.
pub fn video_testbench(
    design: &Design,
    ports: &[Port],
    n_items: usize,
    n_expected: usize,
    n_frames: usize,
    stall_ppm: u32,
    drain: usize,
) -> String {
    let top = design.module_name();
    let avalon = design.interface() == crate::design::Interface::Avalon;
    let (decl, conn) = port_wiring(ports);
    let (items_file, exp_file) = video_files(top);
    // The interface's names for the same roles.
    let (idle, beat, write, rec) = if avalon {
        (
            "din_valid = 0; din_startofpacket = 0; din_endofpacket = 0; csr_write = 0; csr_read = 0;",
            "din_data = it[7:0]; din_startofpacket = it[9]; din_endofpacket = it[8];\n                while (din_ready !== 1'b1) step;\n                din_valid = 1; step; idle;",
            "csr_address = it[39:36]; csr_writedata = it[31:0]; csr_write = 1; step; idle;",
            ("dout_valid", "dout_data", "dout_ready"),
        )
    } else {
        (
            "s_axis_tvalid = 0; s_axis_tuser = 0; s_axis_tlast = 0; s_axi_awvalid = 0; s_axi_wvalid = 0; s_axi_bready = 0; s_axi_arvalid = 0; s_axi_rready = 0;",
            "s_axis_tdata = it[7:0]; s_axis_tuser = it[9]; s_axis_tlast = it[8]; s_axis_tvalid = 1;\n                taken = 0;\n                while (!taken) begin taken = (s_axis_tready === 1'b1); step; end\n                idle;",
            "s_axi_awaddr = {it[39:36], 2'b00}; s_axi_wdata = it[31:0]; s_axi_wstrb = 4'hf;\n                aw = 0; wd = 0;\n                while (!(aw && wd)) begin\n                    s_axi_awvalid = !aw; s_axi_wvalid = !wd;\n                    a = (s_axi_awready === 1'b1); d = (s_axi_wready === 1'b1);\n                    step; aw = aw || a; wd = wd || d;\n                end\n                idle; s_axi_bready = 1;\n                taken = 0;\n                while (!taken) begin taken = (s_axi_bvalid === 1'b1); step; end\n                idle;",
            ("m_axis_tvalid", "m_axis_tdata", "m_axis_tready"),
        )
    };
    let (rec_valid, rec_data, rec_ready) = rec;
    format!(
        r#"// Self-checking testbench for {top}, written by `harris-hdl export`.
// Plays {items_file} (see harris_hdl::export::testbench::items_hex: beats as
// the protocol allows, register writes to completion), stalls the record
// sink in STALL_PPM of a million clocks, and compares every record it takes
// with {exp_file} (the model's 96-bit records), in order.
// Icarus: iverilog -o tb.vvp tb_{top}.v {top}.v && vvp tb.vvp
`timescale 1ns/1ps
module tb_{top};
    localparam N_ITEMS = {n_items};
    localparam N_EXPECTED = {n_expected};
    localparam N_FRAMES = {n_frames};
    localparam DRAIN = {drain};
    localparam STALL_PPM = {stall_ppm};
{decl}
    reg [47:0] items [0:N_ITEMS-1];
    reg [47:0] it;
    reg [95:0] expected [0:N_EXPECTED-1];
    integer i, e, errors, frames, seed, clocks, idles;
    reg taken, aw, wd, a, d;

    {top} dut (
{conn}
    );

    always #5 clock = ~clock;

    // One clock: the sink's draw, the record it takes (checked), the edge.
    task step;
        begin
            {rec_ready} = !(STALL_PPM > 0 && ({{$random(seed)}} % 1000000) < STALL_PPM);
            if ({rec_ready} && {rec_valid} === 1'b1) begin
                if (e >= N_EXPECTED || {rec_data} !== expected[e]) begin
                    errors = errors + 1;
                    $display("FAIL: record %0d is %h, expected %h", e, {rec_data}, (e < N_EXPECTED) ? expected[e] : 96'd0);
                end
                if ({rec_data}[95]) frames = frames + 1;
                e = e + 1;
            end
            @(posedge clock); #1;
            clocks = clocks + 1;
        end
    endtask

    task idle;
        begin
            {idle}
        end
    endtask

    initial begin
        $readmemh("{items_file}", items);
        $readmemh("{exp_file}", expected);
        e = 0; errors = 0; frames = 0; seed = 1; clocks = 0;
        clock = 0;
        idle;
        reset = 1;
        step; step;
        reset = 0;
        step;
        for (i = 0; i < N_ITEMS; i = i + 1) begin
            it = items[i];
            case (it[47:44])
            4'd1: begin
                {beat}
            end
            4'd2: begin
                {write}
            end
            default: step;
            endcase
        end
        idles = 0;
        while (frames < N_FRAMES && idles < DRAIN) begin
            step;
            idles = idles + 1;
        end
        if (e != N_EXPECTED) begin
            errors = errors + 1;
            $display("FAIL: %0d records of %0d came out", e, N_EXPECTED);
        end
        if (errors == 0) $display("PASS: %0d records in %0d frames over %0d clocks", e, frames, clocks);
        else $display("FAIL: %0d errors", errors);
        $finish;
    end
endmodule
"#,
        conn = conn.join(",\n"),
    )
}

/// The data files of a wrapped top's testbench: items and expected records.
pub fn video_files(top: &str) -> (String, String) {
    (format!("items_{top}.hex"), format!("expected_{top}.hex"))
}
