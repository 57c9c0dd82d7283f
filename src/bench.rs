//! `harris-hdl bench`: the speed of each engine on one frame size, file I/O
//! and process start excluded.

use crate::detect::{Arch, Engine};
use crate::model::proposed::Fraction;
use crate::model::{Image, fast};
use crate::sim::{self, Driver};
use crate::top::{HarrisConventional, HarrisProposed, StreamTop};
use anyhow::Result;
use serde::Serialize;
use std::time::Instant;

/// One measurement.
#[derive(Clone, Debug, Serialize)]
pub struct BenchResult {
    pub engine: &'static str,
    pub arch: &'static str,
    pub width: usize,
    pub height: usize,
    pub frames: usize,
    pub seconds: f64,
    pub mpix_per_s: f64,
    /// Clocks per second of the hardware engines (`null` for the model).
    pub clocks_per_s: Option<f64>,
}

/// The bundled camera image resized to `width x height` (triangle filter).
pub fn bench_image(width: usize, height: usize) -> Result<Image> {
    let src = image::load_from_memory(include_bytes!("../fixtures/camera-160x120.png"))?.to_luma8();
    let src = Image::new(src.width() as usize, src.height() as usize, src.into_raw())
        .map_err(anyhow::Error::msg)?;
    crate::io::resize(&src, width, height)
}

/// Frames a run uses unless told.
pub fn default_frames(engine: Engine) -> usize {
    match engine {
        Engine::Model => 50,
        Engine::Rtl => 1,
        Engine::Verilator => 10,
    }
}

fn run_rtl<T: StreamTop>(
    uut: T,
    frames: &[&Image],
    t: u32,
    progress: &mut dyn FnMut(u64),
) -> (f64, u64) {
    let inputs = sim::frame_inputs(frames, t, || false);
    let mut driver = Driver::new(uut);
    let start = Instant::now();
    for (i, inp) in inputs.iter().enumerate() {
        driver.step(inp);
        if i % 4096 == 0 {
            progress(i as u64);
        }
    }
    (start.elapsed().as_secs_f64(), inputs.len() as u64)
}

/// Measures `engine` on `arch` over `frames` frames of `img` at threshold `t`.
pub fn bench(
    engine: Engine,
    arch: Arch,
    img: &Image,
    frames: usize,
    t: u32,
    progress: &mut dyn FnMut(u64),
) -> Result<BenchResult> {
    let (w, h) = (img.width, img.height);
    let list = vec![img; frames];
    let (seconds, clocks) = match engine {
        Engine::Model => {
            let mut ws = fast::Workspace::default();
            let mut m_prev = 0;
            let start = Instant::now();
            for _ in 0..frames {
                let prune = arch.mode().map(|mode| fast::Prune {
                    mode,
                    fraction: Fraction::default(),
                    m_prev,
                });
                let f = std::hint::black_box(fast::detect_frame(img, t, prune, &mut ws));
                m_prev = f.pruning.map_or(0, |p| p.frame_max);
            }
            (start.elapsed().as_secs_f64(), None)
        }
        Engine::Rtl => {
            let (s, c) = match arch.mode() {
                None => run_rtl(
                    HarrisConventional::new(w, h).map_err(anyhow::Error::msg)?,
                    &list,
                    t,
                    progress,
                ),
                Some(mode) => run_rtl(
                    HarrisProposed::new(w, h, mode, Fraction::default())
                        .map_err(anyhow::Error::msg)?,
                    &list,
                    t,
                    progress,
                ),
            };
            (s, Some(c))
        }
        Engine::Verilator => {
            let binary = crate::verilator::build(arch, w, h)?;
            let inputs = sim::frame_inputs(&list, t, || false);
            let (_, c, s) = crate::verilator::run(
                &binary,
                &inputs,
                t,
                sim::DRAIN_CLOCKS,
                arch.mode().is_some(),
            )?;
            (s, Some(c))
        }
    };
    let seconds = seconds.max(1e-9);
    Ok(BenchResult {
        engine: engine.name(),
        arch: arch.name(),
        width: w,
        height: h,
        frames,
        seconds,
        mpix_per_s: (w * h * frames) as f64 / seconds / 1e6,
        clocks_per_s: clocks.map(|c| c as f64 / seconds),
    })
}
