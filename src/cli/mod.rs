//! The commands of the command line, one module each: its options, its
//! validation and its printing. `src/main.rs` only parses and dispatches.

pub mod area;
pub mod bench;
pub mod detect;
pub mod eval;
pub mod export;
pub mod power;
pub mod timing;

use harris_hdl::design::{Arch, Design, Fraction, Interface, RowBuffers};
use indicatif::{ProgressBar, ProgressStyle};

/// Parses `WIDTHxHEIGHT` and checks it against the hardware's limits.
pub fn parse_size(s: &str) -> Result<(usize, usize), String> {
    let bad = || format!("'{s}' is not WIDTHxHEIGHT");
    let (w, h) = s.split_once('x').ok_or_else(bad)?;
    let w: usize = w.parse().map_err(|_| bad())?;
    let h: usize = h.parse().map_err(|_| bad())?;
    harris_hdl::params::check_frame_size(w, h)?;
    Ok((w, h))
}

/// Parses `--prune-fraction F` (`0 < F < 1`) into the hardware's `num / 4096`.
pub fn parse_fraction(s: &str) -> Result<Fraction, String> {
    let f: f64 = s.parse().map_err(|_| format!("'{s}' is not a number"))?;
    Fraction::from_f64(f)
}

/// The options every command shares that shape a design.
#[derive(clap::Args, Clone, Copy)]
pub struct DesignArgs {
    /// Pruning fraction F of the proposed architectures (0 < F < 1): the
    /// prune threshold is (M_prev * round(F * 4096)) >> 12.
    #[arg(long, value_name = "F", default_value = "0.05", value_parser = parse_fraction)]
    pub prune_fraction: Fraction,
    /// Where the row buffers and the NMS score rows are built: block RAM, or
    /// registers as in the paper's design (the Verilog's `ramstyle`
    /// attribute; the behaviour is the same).
    #[arg(long, value_name = "WHERE", default_value = "bram")]
    pub row_buffers: RowBuffers,
}

impl DesignArgs {
    /// The design of `arch` for `width x height` frames.
    pub fn design(&self, arch: Arch, width: usize, height: usize) -> anyhow::Result<Design> {
        Design::new(arch, width, height, self.prune_fraction)
            .map(|d| d.with_row_buffers(self.row_buffers))
            .map_err(anyhow::Error::msg)
    }

    /// The designs of `archs` for `width x height` frames.
    pub fn designs(
        &self,
        archs: &[Arch],
        width: usize,
        height: usize,
    ) -> anyhow::Result<Vec<Design>> {
        archs
            .iter()
            .map(|&a| self.design(a, width, height))
            .collect()
    }
}

/// The tops a flow runs on: `--arch A` or `--all`, and `--interface`.
#[derive(clap::Args, Clone, Copy)]
pub struct TopsArgs {
    /// Architecture.
    #[arg(long, value_enum, default_value_t = Arch::Conventional, conflicts_with = "all")]
    pub arch: Arch,
    /// All four architectures.
    #[arg(long)]
    pub all: bool,
    /// The ports: the core's own, or the Avalon or AXI wrapped top.
    #[arg(long, value_enum, default_value_t = Interface::Raw)]
    pub interface: Interface,
}

impl TopsArgs {
    /// The designs of these tops for `width x height` frames.
    pub fn designs(
        &self,
        design: &DesignArgs,
        width: usize,
        height: usize,
    ) -> anyhow::Result<Vec<Design>> {
        Ok(design
            .designs(&archs(self.arch, self.all), width, height)?
            .into_iter()
            .map(|d| d.with_interface(self.interface))
            .collect())
    }
}

/// `--arch A` or `--all`.
pub fn archs(arch: Arch, all: bool) -> Vec<Arch> {
    if all { Arch::ALL.to_vec() } else { vec![arch] }
}

/// A progress bar with `template`, drawn on a terminal only (indicatif
/// hides it otherwise).
pub fn bar(len: u64, template: &str) -> ProgressBar {
    ProgressBar::new(len).with_style(ProgressStyle::with_template(template).expect("template"))
}
