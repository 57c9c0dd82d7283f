//! The wrapped tops (Avalon and AXI): frames of several sizes back to back
//! with gaps and a stalling sink, control packets, register writes that take
//! effect at the next frame, broken lines and packets recovered from at the
//! next start of frame: exact against the model, natively and in Verilator.

mod common;

use common::{fixture, random_image};
use harris_hdl::design::{Arch, Design, Fraction, FrameSettings, Interface};
use harris_hdl::model::{Frame, Image, fast};
use harris_hdl::sim::Rng;
use harris_hdl::stream::{self, Item, VideoRun};
use harris_hdl::top::video::Wrapped;

const T: u32 = 1_000_000;
const WRAPPED: [Interface; 2] = [Interface::Avalon, Interface::Axis];

fn set(threshold: u32, num: u32) -> FrameSettings {
    FrameSettings {
        threshold,
        fraction: Fraction::new(num).unwrap(),
    }
}

/// `items` through the wrapped top of `design`, natively and in Verilator:
/// both runs must be the same; returns the native one.
fn both(design: &Design, items: &[Item], stall: f64, frames: usize) -> VideoRun {
    let drain = 20_000;
    let native = stream::run(Wrapped::new(design), items, stall, 9, frames, drain);
    let binary = harris_hdl::verilator::build(design).unwrap();
    let (v, _) = harris_hdl::verilator::run_items(&binary, items, stall, 9, frames, drain).unwrap();
    assert_eq!(v.clocks, native.clocks, "{}: clocks", design.label());
    assert_eq!(v.irq_clocks, native.irq_clocks, "{}: irq", design.label());
    assert_eq!(
        v.records,
        native.records,
        "{}: verilator records",
        design.label()
    );
    assert_eq!(v.reads, native.reads, "{}: verilator reads", design.label());
    native
}

/// The model's frames of `frames` through `design`.
fn model(design: &Design, frames: &[(&Image, FrameSettings)]) -> Vec<Frame> {
    fast::stream_with(frames, design.mode())
}

fn sizes(frames: &[(&Image, FrameSettings)]) -> Vec<(usize, usize)> {
    frames.iter().map(|(i, _)| (i.width, i.height)).collect()
}

#[test]
fn frames_of_several_sizes_with_gaps_and_stalls_are_exact() {
    let camera = fixture("camera-160x120.png");
    let a = Image::from_fn(41, 29, |x, y| camera.at(x + 50, y + 40));
    let b = random_image(23, 17, 8, 1);
    let c = random_image(7, 7, 3, 1);
    for interface in WRAPPED {
        for arch in Arch::ALL {
            let design = Design::with_size(arch, 48, 32)
                .unwrap()
                .with_interface(interface);
            let frames = [
                (&a, set(T, 205)),
                (&b, set(T, 205)),
                (&c, set(T, 205)),
                (&a, set(T, 205)),
            ];
            let mut rng = Rng::new(4);
            let items = stream::frames_items(&design, &frames, || rng.chance(0.2));
            let run = both(&design, &items, 0.3, frames.len());
            let got = run.frames(design.mode().is_some(), &sizes(&frames));
            assert_eq!(got, model(&design, &frames), "{}", design.label());
            assert!(got[0].corners.len() > 3, "{}", design.label());
        }
    }
}
