//! The design: which detector, for which frames, with which pruning.
//!
//! This is the crate's one description of a hardware configuration. Every
//! command builds a [`Design`] once from its options (validated here) and
//! hands it to the engines, the export, the area, timing and power flows;
//! nothing below the command line matches on the architecture to build a
//! top level (that is [`crate::top::Top::new`], the one place).
//!
//! It sits just above [`crate::params`]: the model and the stages take
//! their configuration types ([`Mode`], [`Fraction`]) and their statistics
//! type ([`Pruning`]) from here, and what needs the hardware itself (the top
//! level, its latency) is implemented in [`crate::top`].

use crate::model::Image;
use crate::params::{FRAC_NUM_BITS, FRAC_SHIFT, check_frame_size};
use serde::Serialize;

/// The four architectures.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, clap::ValueEnum)]
pub enum Arch {
    /// The five stages in a row.
    Conventional,
    /// The paper's low-power architecture (NCDZP and RPG, the paper's OR gate).
    Proposed,
    /// The proposed architecture in exact mode: candidates keep every column.
    ProposedExact,
    /// Exact mode's rule with clock enables: the later stages hold where
    /// exact mode feeds them zeros (the paper's clock-gating alternative).
    ProposedGated,
}

impl Arch {
    /// Every architecture, in the order the reports use.
    pub const ALL: [Arch; 4] = [
        Arch::Conventional,
        Arch::Proposed,
        Arch::ProposedExact,
        Arch::ProposedGated,
    ];

    /// The name used on the command line and in reports.
    pub fn name(self) -> &'static str {
        match self {
            Arch::Conventional => "conventional",
            Arch::Proposed => "proposed",
            Arch::ProposedExact => "proposed-exact",
            Arch::ProposedGated => "proposed-gated",
        }
    }

    /// The Verilog module name of its top level.
    pub fn module_name(self) -> &'static str {
        match self {
            Arch::Conventional => "harris_conventional",
            Arch::Proposed => "harris_proposed",
            Arch::ProposedExact => "harris_proposed_exact",
            Arch::ProposedGated => "harris_proposed_gated",
        }
    }

    /// The zero-propagation mode of a proposed architecture.
    pub fn mode(self) -> Option<Mode> {
        match self {
            Arch::Conventional => None,
            Arch::Proposed => Some(Mode::Paper),
            Arch::ProposedExact | Arch::ProposedGated => Some(Mode::Exact),
        }
    }

    /// Whether pruned columns and centres are held (clock enables) rather
    /// than fed zeros.
    pub fn gated(self) -> bool {
        self == Arch::ProposedGated
    }
}

/// The ports of a top level.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, clap::ValueEnum)]
pub enum Interface {
    /// The core's own ports (see [`crate::top::conventional`]).
    #[default]
    Raw,
    /// Avalon-ST Video in, Avalon-ST records out, Avalon-MM registers.
    Avalon,
    /// AXI4-Stream video in, AXI4-Stream records out, AXI4-Lite registers.
    Axis,
}

impl Interface {
    /// Every interface, in the order the reports use.
    pub const ALL: [Interface; 3] = [Interface::Raw, Interface::Avalon, Interface::Axis];

    /// The name used on the command line and in reports.
    pub fn name(self) -> &'static str {
        match self {
            Interface::Raw => "raw",
            Interface::Avalon => "avalon",
            Interface::Axis => "axis",
        }
    }
}

/// Where the row buffers and the NMS score rows are built.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, clap::ValueEnum)]
pub enum RowBuffers {
    /// Block RAM (M10K on Cyclone V).
    #[default]
    Bram,
    /// Registers, as the paper's design had them (the like-for-like build
    /// for its Tables III and IV).
    Registers,
}

impl RowBuffers {
    /// The name used on the command line and in reports.
    pub fn name(self) -> &'static str {
        match self {
            RowBuffers::Bram => "bram",
            RowBuffers::Registers => "registers",
        }
    }
}

/// Where zero propagation replaces a gradient column.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize)]
pub enum Mode {
    /// The paper's OR gate: the column's own centre and its left neighbour are NC.
    Paper,
    /// All three centres that use the column are NC: candidates keep every column.
    Exact,
}

/// The pruning fraction `num / 2^FRAC_SHIFT` (`0 < num < 2^FRAC_NUM_BITS`):
/// the prune threshold is `t = (M_prev * num) >> FRAC_SHIFT`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Fraction {
    num: u32,
}

impl Default for Fraction {
    /// 205 / 4096, about 0.05 as in the paper.
    fn default() -> Self {
        Self { num: 205 }
    }
}

impl Fraction {
    /// The fraction `num / 4096`.
    pub fn new(num: u32) -> Result<Self, String> {
        if num == 0 || num >= 1 << FRAC_NUM_BITS {
            return Err(format!(
                "pruning numerator {num}: the hardware takes 1 ..= {} (of {})",
                (1u32 << FRAC_NUM_BITS) - 1,
                1u32 << FRAC_SHIFT
            ));
        }
        Ok(Self { num })
    }

    /// The fraction's value, `num / 4096`.
    pub fn value(self) -> f64 {
        f64::from(self.num) / f64::from(1u32 << FRAC_SHIFT)
    }

    /// The fraction nearest `f`: `num = round(f * 4096)`; `f` must lie
    /// strictly between 0 and 1 and not round to 0 or 4096.
    pub fn from_f64(f: f64) -> Result<Self, String> {
        if !(f > 0.0 && f < 1.0) {
            return Err(format!(
                "--prune-fraction {f} is not a fraction strictly between 0 and 1"
            ));
        }
        let num = (f * f64::from(1u32 << FRAC_SHIFT)).round() as u32;
        Self::new(num).map_err(|_| {
            format!(
                "--prune-fraction {f} rounds to {num}/{}; the hardware takes 1/{0} ..= {}/{0}",
                1u32 << FRAC_SHIFT,
                (1u32 << FRAC_NUM_BITS) - 1
            )
        })
    }

    /// The numerator.
    pub fn num(self) -> u32 {
        self.num
    }
}

/// What a frame is detected with, taken with its first pixel: the
/// threshold `T` and, on the proposed architectures, the pruning fraction.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct FrameSettings {
    /// The threshold `T`.
    pub threshold: u32,
    /// The pruning fraction.
    pub fraction: Fraction,
}

/// Per-frame pruning statistics of a proposed architecture.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize)]
pub struct Pruning {
    /// Centre positions of the frame, `(W-4) * (H-4)`.
    pub centres: u64,
    /// NC centres among them.
    pub pruned: u64,
    /// The frame's maximum `q`.
    pub frame_max: u32,
    /// The `t` the frame used.
    pub prune_threshold: u32,
}

/// One detector: architecture, the largest frame it takes and pruning
/// fraction, valid by construction. Frames of any size from 7 x 7 up to
/// that maximum go through it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Design {
    arch: Arch,
    width: usize,
    height: usize,
    fraction: Fraction,
    interface: Interface,
    row_buffers: RowBuffers,
}

impl Design {
    /// A design for frames of up to `width x height`, checked against the
    /// limits of the counters (7 ..= 4096 a side).
    pub fn new(
        arch: Arch,
        width: usize,
        height: usize,
        fraction: Fraction,
    ) -> Result<Self, String> {
        check_frame_size(width, height)?;
        Ok(Self {
            arch,
            width,
            height,
            fraction,
            interface: Interface::Raw,
            row_buffers: RowBuffers::Bram,
        })
    }

    /// The same design behind `interface`.
    pub fn with_interface(self, interface: Interface) -> Self {
        Self { interface, ..self }
    }

    /// The same design with its row buffers in `row_buffers`.
    pub fn with_row_buffers(self, row_buffers: RowBuffers) -> Self {
        Self {
            row_buffers,
            ..self
        }
    }

    /// Where the row buffers are built.
    pub fn row_buffers(&self) -> RowBuffers {
        self.row_buffers
    }

    /// The ports.
    pub fn interface(&self) -> Interface {
        self.interface
    }

    /// [`Design::new`] with the default fraction.
    pub fn with_size(arch: Arch, width: usize, height: usize) -> Result<Self, String> {
        Self::new(arch, width, height, Fraction::default())
    }

    /// The architecture.
    pub fn arch(&self) -> Arch {
        self.arch
    }

    /// The zero-propagation mode, for the proposed architectures.
    pub fn mode(&self) -> Option<Mode> {
        self.arch.mode()
    }

    /// The largest frame: the depth of the row buffers.
    pub fn max_size(&self) -> (usize, usize) {
        (self.width, self.height)
    }

    /// Checks that a `width x height` frame fits the design.
    pub fn check_fits(&self, width: usize, height: usize) -> Result<(), String> {
        crate::params::check_fits(width, height, self.width, self.height)
    }

    /// The pruning fraction (used by the proposed architectures only).
    pub fn fraction(&self) -> Fraction {
        self.fraction
    }

    /// Mode and fraction of a proposed architecture, `None` for the
    /// conventional one.
    pub fn pruning(&self) -> Option<(Mode, Fraction)> {
        self.mode().map(|m| (m, self.fraction))
    }

    /// Every frame of `frames` with threshold `t` and this design's fraction.
    pub fn settings<'a>(&self, frames: &[&'a Image], t: u32) -> Vec<(&'a Image, FrameSettings)> {
        let set = FrameSettings {
            threshold: t,
            fraction: self.fraction,
        };
        frames.iter().map(|&f| (f, set)).collect()
    }

    /// The Verilog module name of the top level: the architecture's, with
    /// `_avalon` or `_axis` for a wrapped top.
    pub fn module_name(&self) -> &'static str {
        use {Arch::*, Interface::*};
        match (self.arch, self.interface) {
            (_, Raw) => self.arch.module_name(),
            (Conventional, Avalon) => "harris_conventional_avalon",
            (Proposed, Avalon) => "harris_proposed_avalon",
            (ProposedExact, Avalon) => "harris_proposed_exact_avalon",
            (ProposedGated, Avalon) => "harris_proposed_gated_avalon",
            (Conventional, Axis) => "harris_conventional_axis",
            (Proposed, Axis) => "harris_proposed_axis",
            (ProposedExact, Axis) => "harris_proposed_exact_axis",
            (ProposedGated, Axis) => "harris_proposed_gated_axis",
        }
    }

    /// A short label: `proposed 640x480` (`proposed avalon 640x480` for a
    /// wrapped top), with the fraction where it is not the default.
    pub fn label(&self) -> String {
        let base = match self.interface {
            Interface::Raw => format!("{} {}x{}", self.arch.name(), self.width, self.height),
            i => format!(
                "{} {} {}x{}",
                self.arch.name(),
                i.name(),
                self.width,
                self.height
            ),
        };
        let base = match self.row_buffers {
            RowBuffers::Bram => base,
            r => format!("{base} {} row buffers", r.name()),
        };
        if self.arch.mode().is_some() && self.fraction != Fraction::default() {
            format!(
                "{base} fraction {}/{}",
                self.fraction.num,
                1u32 << FRAC_SHIFT
            )
        } else {
            base
        }
    }
}
