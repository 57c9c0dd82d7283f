//! Driving a wrapped top ([`crate::top::video`]): what a video source and a
//! host do, as a list of [`Item`]s, played clock by clock natively (here)
//! or in Verilator (`synth/harness_video.cpp`, the same rules).
//!
//! - A beat is presented as the protocol allows: Avalon-ST, with ready
//!   latency 1, only in a clock after one with `ready` high; AXI4-Stream
//!   with `valid` held until a clock with `ready` high.
//! - A register write or read runs its bus protocol to completion before
//!   the next item: Avalon-MM one command clock (a read's data two clocks
//!   later); AXI4-Lite address and data until both are taken, then the
//!   response (`bready`, `rready` high).
//! - The record sink is ready in each clock unless a draw with probability
//!   `stall` says otherwise; a record is taken in a clock with it shown and
//!   the sink ready (ready latency 0).

use crate::design::{Design, FrameSettings, Interface, Pruning};
use crate::model::{Corner, Frame, Image};
use crate::sim::Rng;
use crate::top::video::{BusIn, Decoded, VideoTop, decode};
use rust_hdl::prelude::*;
use std::fmt::Write as _;

/// One step of a video source or host.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Item {
    /// A beat of the video input: data, start of packet or frame, end of
    /// packet or line.
    Beat(u8, bool, bool),
    /// The source idles one clock.
    Idle,
    /// Register write: word, value.
    Write(u8, u32),
    /// Register read of a word: its value goes to [`VideoRun::reads`].
    Read(u8),
}

/// Register words (see [`crate::stages::csr`]).
pub mod reg {
    /// CONTROL.
    pub const CONTROL: u8 = 0;
    /// STATUS.
    pub const STATUS: u8 = 1;
    /// THRESHOLD.
    pub const THRESHOLD: u8 = 2;
    /// PRUNE_NUM.
    pub const PRUNE_NUM: u8 = 3;
    /// WIDTH.
    pub const WIDTH: u8 = 4;
    /// HEIGHT.
    pub const HEIGHT: u8 = 5;
    /// FRAME_SIZE.
    pub const FRAME_SIZE: u8 = 6;
    /// CORNERS.
    pub const CORNERS: u8 = 7;
    /// PRUNED.
    pub const PRUNED: u8 = 8;
    /// FRAME_MAX.
    pub const FRAME_MAX: u8 = 9;
    /// PRUNE_T.
    pub const PRUNE_T: u8 = 10;
    /// FRAMES.
    pub const FRAMES: u8 = 11;
    /// ERR_SHORT.
    pub const ERR_SHORT: u8 = 12;
    /// ERR_LONG.
    pub const ERR_LONG: u8 = 13;
    /// ERR_CONTROL.
    pub const ERR_CONTROL: u8 = 14;
    /// INFO.
    pub const INFO: u8 = 15;
}

/// The beats of an Avalon-ST Video control packet for a `width x height`
/// frame (progressive).
pub fn control_packet(width: usize, height: usize) -> Vec<Item> {
    let mut items = vec![Item::Beat(0xf, true, false)];
    let nibbles = [
        width >> 12,
        width >> 8,
        width >> 4,
        width,
        height >> 12,
        height >> 8,
        height >> 4,
        height,
        0,
    ];
    for (i, n) in nibbles.iter().enumerate() {
        items.push(Item::Beat((n & 0xf) as u8, false, i == 8));
    }
    items
}

/// The beats of one frame: Avalon a video packet (header, pixels),
/// AXI4-Stream the pixels with `TUSER` on the first and `TLAST` on each
/// row's last.
pub fn frame_beats(interface: Interface, img: &Image) -> Vec<Item> {
    let mut items = Vec::with_capacity(img.pixels.len() + 1);
    let n = img.pixels.len();
    match interface {
        Interface::Avalon => {
            items.push(Item::Beat(0, true, false));
            for (i, &p) in img.pixels.iter().enumerate() {
                items.push(Item::Beat(p, false, i + 1 == n));
            }
        }
        _ => {
            for (i, &p) in img.pixels.iter().enumerate() {
                items.push(Item::Beat(p, i == 0, (i + 1) % img.width == 0));
            }
        }
    }
    items
}

/// The items that stream `frames` (each with its settings) through a
/// wrapped top from reset, as a host would: a register write before a frame
/// whose settings differ from the registers' (for AXI also its size), an
/// Avalon control packet before a frame whose size differs from the last
/// one sent; each beat preceded by idle clocks while `gap()` says so.
pub fn frames_items(
    design: &Design,
    frames: &[(&Image, FrameSettings)],
    mut gap: impl FnMut() -> bool,
) -> Vec<Item> {
    let interface = design.interface();
    let mut items = Vec::new();
    let (mut t, mut num) = (
        crate::params::DEFAULT_THRESHOLD,
        crate::stages::csr::DEFAULT_NUM as u32,
    );
    let mut size = design.max_size();
    let mut packet_size = None;
    for (img, set) in frames {
        if set.threshold != t {
            t = set.threshold;
            items.push(Item::Write(reg::THRESHOLD, t));
        }
        if set.fraction.num() != num {
            num = set.fraction.num();
            items.push(Item::Write(reg::PRUNE_NUM, num));
        }
        let wh = (img.width, img.height);
        if interface == Interface::Axis && wh != size {
            items.push(Item::Write(reg::WIDTH, wh.0 as u32));
            items.push(Item::Write(reg::HEIGHT, wh.1 as u32));
            size = wh;
        }
        if interface == Interface::Avalon && packet_size != Some(wh) {
            items.extend(control_packet(wh.0, wh.1));
            packet_size = Some(wh);
        }
        for b in frame_beats(interface, img) {
            while gap() {
                items.push(Item::Idle);
            }
            items.push(b);
        }
    }
    items
}

/// What a wrapped top gave back.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct VideoRun {
    /// The records the sink took, in order.
    pub records: Vec<Decoded>,
    /// The values of the [`Item::Read`]s, in order.
    pub reads: Vec<u32>,
    /// Clocks run.
    pub clocks: u64,
    /// Clocks with `irq` high.
    pub irq_clocks: u64,
}

impl VideoRun {
    /// The finished frames: corners up to each frame end, the statistics
    /// (for `stats`) with `centres` from `sizes`, the frames' sizes in order.
    pub fn frames(&self, stats: bool, sizes: &[(usize, usize)]) -> Vec<Frame> {
        let mut frames = Vec::new();
        let mut corners = Vec::new();
        for r in &self.records {
            match *r {
                Decoded::Corner(x, y, score) => corners.push(Corner { x, y, score }),
                Decoded::End(pruned, frame_max, prune_threshold) => {
                    let centres = sizes.get(frames.len()).map_or(0, |&(w, h)| {
                        (w.saturating_sub(4) * h.saturating_sub(4)) as u64
                    });
                    frames.push(Frame {
                        corners: std::mem::take(&mut corners),
                        pruning: stats.then_some(Pruning {
                            centres,
                            pruned,
                            frame_max,
                            prune_threshold,
                        }),
                    });
                }
            }
        }
        frames
    }
}

/// Settling passes allowed per half clock.
const MAX_SETTLE: usize = 1000;

/// Plays `items` through a wrapped top from reset (two clocks), the sink
/// stalling with probability `stall` (draws from `seed`), then idles until
/// `frames` frame ends have been taken or `drain` idle clocks have passed.
pub fn run<T: VideoTop>(
    mut uut: T,
    items: &[Item],
    stall: f64,
    seed: u64,
    frames: usize,
    drain: usize,
) -> VideoRun {
    uut.connect_all();
    uut.set_clock(false);
    uut.set_bus(&BusIn::default());
    simulate(&mut uut, MAX_SETTLE);
    let avalon = uut.avalon();
    let mut rng = Rng::new(seed);
    let mut run = VideoRun::default();
    let mut shown = uut.bus();
    // One clock with inputs `b`: the sink's draw, the record it takes, the edge.
    let mut clock = |uut: &mut T, b: BusIn, run: &mut VideoRun| {
        let ready = !(stall > 0.0 && rng.chance(stall));
        if ready && shown.rec_valid {
            run.records.push(decode(shown.rec_word));
        }
        let b = BusIn {
            rec_ready: ready,
            ..b
        };
        uut.set_clock(false);
        uut.set_bus(&b);
        assert!(simulate(uut, MAX_SETTLE), "logic did not settle");
        uut.set_clock(true);
        assert!(simulate(uut, MAX_SETTLE), "logic did not settle");
        run.clocks += 1;
        shown = uut.bus();
        run.irq_clocks += u64::from(shown.irq);
        shown
    };
    let idle = BusIn::default();
    for _ in 0..2 {
        clock(
            &mut uut,
            BusIn {
                reset: true,
                ..idle
            },
            &mut run,
        );
    }
    let mut out = clock(&mut uut, idle, &mut run);
    for item in items {
        match *item {
            Item::Idle => out = clock(&mut uut, idle, &mut run),
            Item::Beat(data, first, last) => {
                let beat = BusIn {
                    data,
                    valid: true,
                    first,
                    last,
                    ..idle
                };
                if avalon {
                    while !out.ready {
                        out = clock(&mut uut, idle, &mut run);
                    }
                    out = clock(&mut uut, beat, &mut run);
                } else {
                    loop {
                        let taken = out.ready;
                        out = clock(&mut uut, beat, &mut run);
                        if taken {
                            break;
                        }
                    }
                }
            }
            Item::Write(word, value) => {
                if avalon {
                    let w = BusIn {
                        address: word,
                        write: true,
                        writedata: value,
                        ..idle
                    };
                    out = clock(&mut uut, w, &mut run);
                } else {
                    let (mut aw, mut wd) = (false, false);
                    while !(aw && wd) {
                        let w = BusIn {
                            address: word * 4,
                            aw_valid: !aw,
                            w_valid: !wd,
                            writedata: value,
                            ..idle
                        };
                        let (a, d) = (out.aw_ready, out.w_ready);
                        out = clock(&mut uut, w, &mut run);
                        aw |= a;
                        wd |= d;
                    }
                    loop {
                        let done = out.b_valid;
                        out = clock(
                            &mut uut,
                            BusIn {
                                b_ready: true,
                                ..idle
                            },
                            &mut run,
                        );
                        if done {
                            break;
                        }
                    }
                }
            }
            Item::Read(word) => {
                if avalon {
                    let r = BusIn {
                        address: word,
                        read: true,
                        ..idle
                    };
                    clock(&mut uut, r, &mut run);
                    out = clock(&mut uut, idle, &mut run);
                    run.reads.push(out.readdata);
                } else {
                    loop {
                        let taken = out.ar_ready;
                        let r = BusIn {
                            address: word * 4,
                            ar_valid: true,
                            ..idle
                        };
                        out = clock(&mut uut, r, &mut run);
                        if taken {
                            break;
                        }
                    }
                    loop {
                        let (valid, data) = (out.r_valid, out.readdata);
                        out = clock(
                            &mut uut,
                            BusIn {
                                r_ready: true,
                                ..idle
                            },
                            &mut run,
                        );
                        if valid {
                            run.reads.push(data);
                            break;
                        }
                    }
                }
            }
        }
    }
    let ends = |run: &VideoRun| {
        run.records
            .iter()
            .filter(|r| matches!(r, Decoded::End(..)))
            .count()
    };
    for _ in 0..drain {
        if ends(&run) >= frames {
            break;
        }
        clock(&mut uut, idle, &mut run);
    }
    run
}

/// The items as the Verilator harness and the exported testbench read them,
/// one per line: `B data first last`, `I`, `W word value`, `R word`.
pub fn items_text(items: &[Item]) -> String {
    let mut s = String::with_capacity(items.len() * 8);
    for i in items {
        let _ = match *i {
            Item::Beat(d, f, l) => writeln!(s, "B {d} {} {}", u8::from(f), u8::from(l)),
            Item::Idle => writeln!(s, "I"),
            Item::Write(w, v) => writeln!(s, "W {w} {v}"),
            Item::Read(w) => writeln!(s, "R {w}"),
        };
    }
    s
}
