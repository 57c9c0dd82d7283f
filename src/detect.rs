//! One image through one architecture on one engine: what `detect` runs.

use crate::model::proposed::{Fraction, Mode, Pruning};
use crate::model::{Corner, Image, fast};
use crate::sim;
use crate::top::{HarrisConventional, HarrisProposed};
use anyhow::Result;

/// The three architectures.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Arch {
    Conventional,
    Proposed,
    ProposedExact,
}

impl Arch {
    pub const ALL: [Arch; 3] = [Arch::Conventional, Arch::Proposed, Arch::ProposedExact];

    /// The name used on the command line and in reports.
    pub fn name(self) -> &'static str {
        match self {
            Arch::Conventional => "conventional",
            Arch::Proposed => "proposed",
            Arch::ProposedExact => "proposed-exact",
        }
    }

    /// The zero-propagation mode of a proposed architecture.
    pub fn mode(self) -> Option<Mode> {
        match self {
            Arch::Conventional => None,
            Arch::Proposed => Some(Mode::Paper),
            Arch::ProposedExact => Some(Mode::Exact),
        }
    }
}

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
    pub fn name(self) -> &'static str {
        match self {
            Engine::Model => "model",
            Engine::Rtl => "rtl",
            Engine::Verilator => "verilator",
        }
    }
}

/// The reported frame.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Detection {
    pub corners: Vec<Corner>,
    pub pruning: Option<Pruning>,
}

/// Frames streamed for one report: the proposed architectures run two
/// identical frames and report the second (steady state) unless `cold`.
pub fn frames_streamed(arch: Arch, cold: bool) -> usize {
    if arch.mode().is_some() && !cold { 2 } else { 1 }
}

/// Runs `img` through `arch` on `engine` with threshold `t`; `progress`
/// gets the clock count of RTL runs.
pub fn detect(
    img: &Image,
    arch: Arch,
    engine: Engine,
    t: u32,
    cold: bool,
    progress: impl FnMut(u64),
) -> Result<Detection> {
    let n = frames_streamed(arch, cold);
    let frames = vec![img; n];
    let fraction = Fraction::default();
    let mut results = match (engine, arch.mode()) {
        // The fast model, proven equal to the reference model in tests.
        (Engine::Model, None) => vec![Detection {
            corners: fast::detect(img, t),
            pruning: None,
        }],
        (Engine::Model, Some(mode)) => fast::detect_stream(&frames, t, mode, fraction)
            .into_iter()
            .map(|f| Detection {
                corners: f.corners,
                pruning: f.pruning,
            })
            .collect(),
        (Engine::Verilator, mode) => {
            let binary = crate::verilator::build(arch, img.width, img.height)?;
            let inputs = sim::frame_inputs(&frames, t, || false);
            let (results, _, _) =
                crate::verilator::run(&binary, &inputs, t, sim::DRAIN_CLOCKS, mode.is_some())?;
            let centres = ((img.width - 4) * (img.height - 4)) as u64;
            results
                .into_iter()
                .map(|f| Detection {
                    corners: f.corners,
                    pruning: f.pruning.map(|p| Pruning { centres, ..p }),
                })
                .collect()
        }
        (Engine::Rtl, mode) => {
            let results = match mode {
                None => sim::run_frames(
                    HarrisConventional::new(img.width, img.height).map_err(anyhow::Error::msg)?,
                    &frames,
                    t,
                    progress,
                )?,
                Some(mode) => sim::run_frames(
                    HarrisProposed::new(img.width, img.height, mode, fraction)
                        .map_err(anyhow::Error::msg)?,
                    &frames,
                    t,
                    progress,
                )?,
            };
            results
                .into_iter()
                .map(|f| Detection {
                    corners: f.corners,
                    pruning: f.pruning,
                })
                .collect()
        }
    };
    if results.len() != n {
        anyhow::bail!("{} of {n} frames finished", results.len());
    }
    Ok(results.pop().expect("one frame at least"))
}
