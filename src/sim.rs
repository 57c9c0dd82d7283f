//! Native simulation of a top level, driven clock by clock.
//!
//! The loop sets the inputs with the clock low, lets the logic settle, raises
//! the clock, settles again and reads the outputs: no testbench threads.

use crate::design::{Fraction, FrameSettings, Pruning};
use crate::model::{Corner, Frame, Image};
use crate::top::{StreamIn, StreamOut, StreamTop};
use anyhow::{Result, bail};
use rust_hdl::prelude::*;

/// Idle clocks of the source and stalls of the sink: before each pixel the
/// source idles one clock with probability `gaps`, and in each clock the
/// event sink holds `event_ready` low with probability `backpressure`
/// (both `0 ..=` [`crate::export::testbench::MAX_GAPS`]), drawn from
/// `seed`. The corners do not depend on them; the model ignores them.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Traffic {
    /// Probability of an idle clock before each pixel.
    pub gaps: f64,
    /// Probability that the sink stalls in a clock.
    pub backpressure: f64,
    /// Seed of the draws.
    pub seed: u64,
}

impl Traffic {
    /// Idle clocks allowed after the last pixel: the drain, and with a
    /// stalling sink time for it to take a full FIFO.
    pub fn idle_limit(&self, design: &crate::design::Design) -> usize {
        if self.backpressure <= 0.0 {
            return design.drain_clocks();
        }
        let stalled = (1.0 / (1.0 - self.backpressure.min(0.99))).ceil() as usize;
        design.drain_clocks() + 4 * crate::stages::events::DEPTH * stalled
    }
}

/// Settling passes allowed per half clock before the logic counts as stuck.
const MAX_SETTLE: usize = 1000;

/// A top level under native simulation.
pub struct Driver<T: StreamTop> {
    uut: T,
    /// Clock edges so far.
    pub cycle: u64,
}

impl<T: StreamTop> Driver<T> {
    /// Connects the design and settles it with the clock low and reset high.
    pub fn new(mut uut: T) -> Self {
        uut.connect_all();
        uut.set_clock(false);
        uut.set_inputs(&StreamIn::default());
        simulate(&mut uut, MAX_SETTLE);
        Self { uut, cycle: 0 }
    }

    /// One clock: `inp` is sampled at the rising edge; returns the outputs after it.
    pub fn step(&mut self, inp: &StreamIn) -> StreamOut {
        self.step_probed(inp, &mut |_| {})
    }

    /// [`Self::step`], calling `probe` after each half clock has settled.
    pub fn step_probed(&mut self, inp: &StreamIn, probe: &mut dyn FnMut(&T)) -> StreamOut {
        self.uut.set_clock(false);
        self.uut.set_inputs(inp);
        assert!(simulate(&mut self.uut, MAX_SETTLE), "logic did not settle");
        probe(&self.uut);
        self.uut.set_clock(true);
        assert!(simulate(&mut self.uut, MAX_SETTLE), "logic did not settle");
        probe(&self.uut);
        self.cycle += 1;
        self.uut.outputs()
    }

    /// The design, for probing.
    pub fn uut(&self) -> &T {
        &self.uut
    }
}

/// A record the sink took, with the clock edge after which it appeared.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Event {
    Corner {
        cycle: u64,
        corner: Corner,
    },
    FrameDone {
        cycle: u64,
        pruning: Option<Pruning>,
    },
}

/// Runs `inputs`, one per clock, then idles (valid low) until `frames`
/// `frame_done` pulses have come out or `idle_limit` idle clocks have passed.
pub fn run<T: StreamTop>(
    driver: &mut Driver<T>,
    inputs: impl IntoIterator<Item = StreamIn>,
    frames: usize,
    idle_limit: usize,
    progress: impl FnMut(u64),
) -> Vec<Event> {
    run_with_sink(driver, inputs, frames, idle_limit, || false, progress)
}

/// [`run`] with a sink that stalls (`event_ready` low) in the clocks where
/// `stall()` says so. The source honours `pixel_ready` (ready latency 1): a
/// valid pixel waits, the source idling, while the clock before it had
/// `pixel_ready` low.
pub fn run_with_sink<T: StreamTop>(
    driver: &mut Driver<T>,
    inputs: impl IntoIterator<Item = StreamIn>,
    frames: usize,
    idle_limit: usize,
    mut stall: impl FnMut() -> bool,
    mut progress: impl FnMut(u64),
) -> Vec<Event> {
    let mut events = Vec::new();
    let mut done = 0;
    let mut sizes = FrameSizes::default();
    let mut ready = true;
    // The record on the outputs, if any (ready latency 0: it is taken at
    // the end of a clock whose input has the sink ready).
    let mut shown = StreamOut::default();
    // One clock: its input, and the record it takes.
    let mut step = |driver: &mut Driver<T>, inp: &StreamIn, done: &mut usize| {
        sizes.offer(inp);
        let taken = !inp.sink_stall;
        // The edge after which the record appeared.
        let cycle = driver.cycle;
        if taken && shown.corner_valid {
            events.push(Event::Corner {
                cycle,
                corner: Corner {
                    x: shown.corner_x,
                    y: shown.corner_y,
                    score: shown.corner_score,
                },
            });
        }
        if taken && shown.frame_done {
            let pruning = driver.uut().pruning().map(|p| Pruning {
                centres: sizes.finished(),
                ..p
            });
            events.push(Event::FrameDone { cycle, pruning });
            *done += 1;
        }
        shown = driver.step(inp);
        shown.pixel_ready
    };
    let mut last = StreamIn::default();
    for inp in inputs {
        let idle = StreamIn {
            pixel_valid: false,
            sof: false,
            reset: false,
            ..inp
        };
        while inp.pixel_valid && !ready {
            let held = StreamIn {
                sink_stall: stall(),
                ..idle
            };
            ready = step(driver, &held, &mut done);
        }
        let inp = StreamIn {
            sink_stall: stall(),
            ..inp
        };
        ready = step(driver, &inp, &mut done);
        last = inp;
        if driver.cycle.is_multiple_of(4096) {
            progress(driver.cycle);
        }
    }
    let idle = StreamIn {
        pixel_valid: false,
        sof: false,
        reset: false,
        ..last
    };
    // One clock more than the drain: the last record is taken in the
    // clock after it appears.
    for _ in 0..=idle_limit {
        if done >= frames {
            break;
        }
        let idle = StreamIn {
            sink_stall: stall(),
            ..idle
        };
        step(driver, &idle, &mut done);
    }
    progress(driver.cycle);
    events
}

/// The sizes of the frames an input stream starts, in order, for the
/// centre count of each finished frame's statistics (the hardware reports
/// the pruned count; the count of centres follows from the frame's size).
/// A frame starts with a valid pixel with `sof`; `reset` forgets the frames
/// in flight.
#[derive(Clone, Debug, Default)]
pub struct FrameSizes {
    started: std::collections::VecDeque<(usize, usize)>,
}

impl FrameSizes {
    /// Notes the input of one clock.
    pub fn offer(&mut self, inp: &StreamIn) {
        if inp.reset {
            self.started.clear();
        } else if inp.pixel_valid && inp.sof {
            self.started
                .push_back((usize::from(inp.width), usize::from(inp.height)));
        }
    }

    /// The centre count, `(W-4) * (H-4)`, of the oldest unfinished frame,
    /// which has just finished.
    pub fn finished(&mut self) -> u64 {
        self.started.pop_front().map_or(0, |(w, h)| {
            (w.saturating_sub(4) * h.saturating_sub(4)) as u64
        })
    }
}

/// Splits events into frames at each `frame_done`; a trailing unfinished
/// frame is dropped.
pub fn frame_results(events: &[Event]) -> Vec<Frame> {
    let mut frames = Vec::new();
    let mut current = Vec::new();
    for e in events {
        match e {
            Event::Corner { corner, .. } => current.push(*corner),
            Event::FrameDone { pruning, .. } => frames.push(Frame {
                corners: std::mem::take(&mut current),
                pruning: *pruning,
            }),
        }
    }
    frames
}

/// The corners of each finished frame.
pub fn corners_by_frame(events: &[Event]) -> Vec<Vec<Corner>> {
    frame_results(events)
        .into_iter()
        .map(|f| f.corners)
        .collect()
}

/// A small deterministic generator for stimulus (SplitMix64).
#[derive(Clone, Debug)]
pub struct Rng(u64);

impl Rng {
    pub fn new(seed: u64) -> Self {
        Self(seed)
    }
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }
    /// True with probability `p`.
    pub fn chance(&mut self, p: f64) -> bool {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64 <= p
    }
}

/// The input clocks that stream `frames` back to back, each pixel preceded
/// by idle clocks while `gap()` says so; `sof` with every first pixel; the
/// default pruning fraction.
pub fn frame_inputs(frames: &[&Image], threshold: u32, gap: impl FnMut() -> bool) -> Vec<StreamIn> {
    let settings = FrameSettings {
        threshold,
        fraction: Fraction::default(),
    };
    let frames: Vec<_> = frames.iter().map(|&f| (f, settings)).collect();
    frame_inputs_with(&frames, gap)
}

/// [`frame_inputs`] with each frame's own settings.
pub fn frame_inputs_with(
    frames: &[(&Image, FrameSettings)],
    mut gap: impl FnMut() -> bool,
) -> Vec<StreamIn> {
    let mut out = Vec::new();
    for (img, set) in frames {
        let held = StreamIn {
            threshold: set.threshold,
            prune_num: set.fraction.num() as u16,
            width: img.width as u16,
            height: img.height as u16,
            ..Default::default()
        };
        for (i, &p) in img.pixels.iter().enumerate() {
            while gap() {
                out.push(held);
            }
            out.push(StreamIn {
                pixel: p,
                pixel_valid: true,
                sof: i == 0,
                ..held
            });
        }
    }
    out
}

/// Streams `frames` through a fresh top level with one pixel per clock and
/// returns the corners of each frame.
pub fn detect_frames<T: StreamTop>(
    uut: T,
    frames: &[&Image],
    threshold: u32,
    progress: impl FnMut(u64),
) -> Result<Vec<Vec<Corner>>> {
    Ok(run_frames(uut, frames, threshold, progress)?
        .into_iter()
        .map(|f| f.corners)
        .collect())
}

/// Streams `frames` through a fresh top level with one pixel per clock and
/// returns each finished frame.
pub fn run_frames<T: StreamTop>(
    uut: T,
    frames: &[&Image],
    threshold: u32,
    progress: impl FnMut(u64),
) -> Result<Vec<Frame>> {
    let (w, h) = uut.max_size();
    for img in frames {
        if let Err(e) = crate::params::check_fits(img.width, img.height, w, h) {
            bail!("{e}");
        }
    }
    let drain = uut.drain_clocks();
    let mut driver = Driver::new(uut);
    let events = run(
        &mut driver,
        frame_inputs(frames, threshold, || false),
        frames.len(),
        drain,
        progress,
    );
    let result = frame_results(&events);
    if result.len() != frames.len() {
        bail!(
            "{} of {} frames finished: the pipeline did not drain",
            result.len(),
            frames.len()
        );
    }
    Ok(result)
}
