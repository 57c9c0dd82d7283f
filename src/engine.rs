//! The engines: one interface to the three ways of computing a design's
//! corners, which `detect`, `eval`, `bench` and `power` all call.
//!
//! - [`Engine::Model`]: the fast integer model ([`crate::model::fast`],
//!   proven equal to the reference model in `tests/fast_model.rs`).
//! - [`Engine::Rtl`]: the native simulation of the rust-hdl top level
//!   ([`crate::sim`]), clock by clock.
//! - [`Engine::Verilator`]: the exported Verilog compiled by Verilator
//!   ([`crate::verilator`]).
//!
//! Each returns the same [`Frame`]s, complete: the statistics of a
//! proposed architecture include the centre count on every engine.

use crate::design::{Design, Interface};
use crate::model::{Frame, Image, fast};
use crate::sim::{self, Driver, Traffic};
use crate::stream;
use crate::top::{Top, video::Wrapped};
use anyhow::{Result, bail};
use std::time::Instant;

/// Mixed into the seed of the sink's stalls, so that they do not follow
/// the source's gaps.
const SINK_SEED: u64 = 0x5bd1_e995_9e37_79b9;

/// What computes the corners.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Engine {
    /// The integer model.
    Model,
    /// Native simulation of the rust-hdl top level.
    Rtl,
    /// The exported Verilog, compiled with Verilator.
    Verilator,
}

impl Engine {
    /// The name used on the command line and in reports.
    pub fn name(self) -> &'static str {
        match self {
            Engine::Model => "model",
            Engine::Rtl => "rtl",
            Engine::Verilator => "verilator",
        }
    }
}

/// Frames streamed back to back through one design, and how long it took.
#[derive(Clone, Debug)]
pub struct Run {
    /// Every finished frame, in order.
    pub frames: Vec<Frame>,
    /// Seconds of computation (the clock loop for the hardware engines;
    /// building a simulator and file I/O excluded).
    pub seconds: f64,
    /// Clocks simulated, for the hardware engines.
    pub clocks: Option<u64>,
}

/// Streams `frames` (each of any size the design takes) back to back from
/// reset through `design` on `engine` at threshold `t`, one pixel per
/// clock; `progress` gets the clock count of RTL runs.
pub fn run(
    engine: Engine,
    design: &Design,
    frames: &[&Image],
    t: u32,
    progress: &mut dyn FnMut(u64),
) -> Result<Run> {
    run_with_traffic(engine, design, frames, t, Traffic::default(), progress)
}

/// [`run`] with idle clocks between the pixels and a stalling sink.
pub fn run_with_traffic(
    engine: Engine,
    design: &Design,
    frames: &[&Image],
    t: u32,
    traffic: Traffic,
    progress: &mut dyn FnMut(u64),
) -> Result<Run> {
    let mut rng = sim::Rng::new(traffic.seed);
    let p = traffic.gaps;
    let settings = design.settings(frames, t);
    let mut inputs = || sim::frame_inputs_with(&settings, || p > 0.0 && rng.chance(p));
    for img in frames {
        if let Err(e) = design.check_fits(img.width, img.height) {
            bail!("{e}");
        }
    }
    let run = match (engine, design.interface()) {
        (Engine::Model, _) => {
            let start = Instant::now();
            let frames = fast::stream(frames, t, design.pruning());
            Run {
                frames,
                seconds: start.elapsed().as_secs_f64(),
                clocks: None,
            }
        }
        (Engine::Rtl, Interface::Raw) => {
            let mut driver = Driver::new(Top::new(design));
            let inputs = inputs();
            let start = Instant::now();
            let mut sink = sim::Rng::new(traffic.seed ^ SINK_SEED);
            let b = traffic.backpressure;
            let events = sim::run_with_sink(
                &mut driver,
                inputs,
                frames.len(),
                traffic.idle_limit(design),
                || b > 0.0 && sink.chance(b),
                progress,
            );
            Run {
                seconds: start.elapsed().as_secs_f64(),
                clocks: Some(driver.cycle),
                frames: sim::frame_results(&events),
            }
        }
        (Engine::Verilator, Interface::Raw) => {
            let binary = crate::verilator::build(design)?;
            let inputs = inputs();
            let out = crate::verilator::run_with_traffic(&binary, design, &inputs, t, traffic)?;
            Run {
                frames: out.frames,
                seconds: out.seconds,
                clocks: Some(out.clocks),
            }
        }
        (engine, _) => {
            // A wrapped top: the frames as a video source and host send them.
            let items = stream::frames_items(design, &settings, || p > 0.0 && rng.chance(p));
            // The drain, the video input's latency and room for its beat FIFO.
            let drain = traffic.idle_limit(design) + crate::stages::video_in::LATENCY + 8;
            let (seed, stall, n) = (traffic.seed ^ SINK_SEED, traffic.backpressure, frames.len());
            let (out, seconds) = if engine == Engine::Rtl {
                let start = Instant::now();
                let out = stream::run(Wrapped::new(design), &items, stall, seed, n, drain);
                (out, start.elapsed().as_secs_f64())
            } else {
                let binary = crate::verilator::build(design)?;
                crate::verilator::run_items(&binary, &items, stall, seed, n, drain)?
            };
            progress(out.clocks);
            let sizes: Vec<_> = frames.iter().map(|f| (f.width, f.height)).collect();
            Run {
                frames: out.frames(design.mode().is_some(), &sizes),
                seconds,
                clocks: Some(out.clocks),
            }
        }
    };
    if run.frames.len() != frames.len() {
        bail!(
            "{} of {} frames finished: the pipeline did not drain",
            run.frames.len(),
            frames.len()
        );
    }
    Ok(run)
}

/// Frames streamed for one report: the proposed architectures run two
/// identical frames and report the second (steady state, as with video)
/// unless `cold`.
pub fn frames_streamed(design: &Design, cold: bool) -> usize {
    if design.mode().is_some() && !cold {
        2
    } else {
        1
    }
}

/// The reported frame of `img` (see [`frames_streamed`]).
pub fn detect(
    engine: Engine,
    design: &Design,
    img: &Image,
    t: u32,
    cold: bool,
    progress: &mut dyn FnMut(u64),
) -> Result<Frame> {
    let frames = vec![img; frames_streamed(design, cold)];
    let mut run = run(engine, design, &frames, t, progress)?;
    Ok(run.frames.pop().expect("one frame at least"))
}
