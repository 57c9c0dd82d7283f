//! `harris-hdl bench`: the speed of each engine on one frame size, file I/O
//! and process start excluded.

use crate::design::Design;
use crate::engine::Engine;
use crate::model::Image;
use anyhow::Result;
use serde::Serialize;

/// One measurement.
#[derive(Clone, Debug, Serialize)]
pub struct BenchResult {
    /// The engine's name.
    pub engine: &'static str,
    /// The architecture's name.
    pub arch: &'static str,
    /// The ports, for a wrapped top (absent for the raw core).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub interface: Option<&'static str>,
    /// Frame width.
    pub width: usize,
    /// Frame height.
    pub height: usize,
    /// Frames run.
    pub frames: usize,
    /// Seconds of computation.
    pub seconds: f64,
    /// Mpixel per second.
    pub mpix_per_s: f64,
    /// Clocks per second of the hardware engines (`null` for the model).
    pub clocks_per_s: Option<f64>,
    /// Runs made, of which this is the fastest (see [`fastest`]).
    pub rounds: usize,
    /// Its speed over the conventional top's in the same rounds (clocks
    /// per second, the model's pixels per second); absent when the
    /// conventional top was not measured with it.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub vs_conventional: Option<f64>,
}

impl BenchResult {
    /// The speed that the ratios compare: clocks per second of a hardware
    /// engine, pixels per second of the model.
    pub fn speed(&self) -> f64 {
        self.clocks_per_s.unwrap_or(self.mpix_per_s * 1e6)
    }
}

/// The fastest run of each top over several rounds, each round's runs in
/// the tops' order. A round runs every top once, so a busy spell of a
/// shared machine falls on all of them alike (`harris-hdl bench` starts
/// each round one top later, so that no top always runs after the same
/// one); another process can only slow a run down, so the fastest is the
/// closest to the machine's own speed. With the conventional top among
/// them, each result gets its ratio to it.
pub fn fastest(runs: Vec<Vec<BenchResult>>) -> Vec<BenchResult> {
    let rounds = runs.len();
    let mut best: Vec<BenchResult> = Vec::new();
    for round in runs {
        for (i, r) in round.into_iter().enumerate() {
            match best.get_mut(i) {
                Some(b) if b.seconds <= r.seconds => {}
                Some(b) => *b = r,
                None => best.push(r),
            }
        }
    }
    let base = best
        .iter()
        .find(|r| r.arch == crate::design::Arch::Conventional.name())
        .map(BenchResult::speed);
    for r in &mut best {
        r.rounds = rounds;
        r.vs_conventional = base.map(|b| r.speed() / b);
    }
    best
}

/// The bundled camera image resized to `width x height` (triangle filter).
pub fn bench_image(width: usize, height: usize) -> Result<Image> {
    crate::io::resize(&camera()?, width, height)
}

/// The bundled camera fixture (160 x 120, 8-bit gray).
pub fn camera() -> Result<image::GrayImage> {
    Ok(image::load_from_memory(include_bytes!("../fixtures/camera-160x120.png"))?.to_luma8())
}

/// Frames a run uses unless told.
pub fn default_frames(engine: Engine) -> usize {
    match engine {
        Engine::Model => 50,
        Engine::Rtl => 1,
        Engine::Verilator => 10,
    }
}

/// Measures `engine` on `design` over `frames` frames of `img` at threshold `t`.
pub fn bench(
    engine: Engine,
    design: &Design,
    img: &Image,
    frames: usize,
    t: u32,
    progress: &mut dyn FnMut(u64),
) -> Result<BenchResult> {
    let (w, h) = (img.width, img.height);
    let run = crate::engine::run(engine, design, &vec![img; frames], t, progress)?;
    let seconds = run.seconds.max(1e-9);
    Ok(BenchResult {
        engine: engine.name(),
        arch: design.arch().name(),
        interface: (design.interface() != crate::design::Interface::Raw)
            .then(|| design.interface().name()),
        width: w,
        height: h,
        frames,
        seconds,
        mpix_per_s: (w * h * frames) as f64 / seconds / 1e6,
        clocks_per_s: run.clocks.map(|c| c as f64 / seconds),
        rounds: 1,
        vs_conventional: None,
    })
}
