//! The conventional top level, simulated natively, against the model.

mod common;

use common::{fixture, sim_fixtures};
use harris_hdl::model::{self, Corner, Image};
use harris_hdl::params::THRESHOLD_MAX;
use harris_hdl::sim::{self, Driver, Event, Rng, corners_by_frame, frame_inputs};
use harris_hdl::top::{HarrisConventional, StreamIn, conventional::LATENCY};

const T: u32 = 1_000_000;

fn top(img: &Image) -> HarrisConventional {
    HarrisConventional::new(img.width, img.height).expect("size")
}

/// Streams `inputs` and returns the corners of each finished frame.
fn stream(img: &Image, inputs: Vec<StreamIn>, frames: usize) -> (Vec<Vec<Corner>>, Vec<Event>) {
    let mut driver = Driver::new(top(img));
    let events = sim::run(&mut driver, inputs, frames, LATENCY + 4, |_| {});
    (corners_by_frame(&events), events)
}

#[test]
fn every_fixture_two_frames_equals_model() {
    let mut total = 0;
    for (name, img) in sim_fixtures() {
        for t in [0, T] {
            let want = model::detect(&img, t);
            let got = sim::detect_frames(top(&img), &[&img, &img], t, |_| {}).unwrap();
            assert_eq!(got, vec![want.clone(), want.clone()], "{name}, T = {t}");
            total += want.len();
        }
    }
    assert!(total > 100, "the fixtures have corners to find ({total})");
}

#[test]
fn random_valid_gaps_and_different_frames_back_to_back() {
    let names = [
        "checker.png",
        "square.png",
        "step.png",
        "flat.png",
        "checker.png",
    ];
    let imgs: Vec<Image> = names.iter().map(|n| fixture(n)).collect();
    let refs: Vec<&Image> = imgs.iter().collect();
    for (seed, p) in [(7u64, 0.3), (8, 0.8)] {
        let mut rng = Rng::new(seed);
        let inputs = frame_inputs(&refs, T, || rng.chance(p));
        let (got, _) = stream(&imgs[0], inputs, imgs.len());
        let want: Vec<Vec<Corner>> = imgs.iter().map(|i| model::detect(i, T)).collect();
        assert_eq!(got, want, "gap probability {p}");
    }
}

#[test]
fn frames_follow_each_other_without_sof() {
    let img = fixture("noise.png");
    let mut inputs = frame_inputs(&[&img, &img, &img], T, || false);
    for inp in inputs.iter_mut().skip(1) {
        inp.sof = false;
    }
    let (got, _) = stream(&img, inputs, 3);
    assert_eq!(got, vec![model::detect(&img, T); 3]);
}

/// Corners that came out before and after clock `split`.
fn split_at(events: &[Event], split: u64) -> (Vec<Corner>, Vec<Corner>) {
    let (mut before, mut after) = (Vec::new(), Vec::new());
    for e in events {
        if let Event::Corner { cycle, corner } = *e {
            if cycle <= split {
                before.push(corner)
            } else {
                after.push(corner)
            }
        }
    }
    (before, after)
}

#[test]
fn reset_mid_frame_then_a_clean_frame() {
    let noise = fixture("noise.png");
    let want = model::detect(&noise, T);
    let mut inputs = frame_inputs(&[&noise], T, || false);
    inputs.truncate(noise.pixels.len() * 2 / 3);
    let reset_at = inputs.len() as u64 + 1;
    // Reset for two clocks, with pixels still offered (they are ignored).
    for _ in 0..2 {
        inputs.push(StreamIn {
            pixel: 9,
            pixel_valid: true,
            sof: true,
            reset: true,
            threshold: T,
            ..Default::default()
        });
    }
    let mut rng = Rng::new(9);
    inputs.extend(frame_inputs(&[&noise], T, || rng.chance(0.2)));
    let (got, events) = stream(&noise, inputs, 1);
    let (before, after) = split_at(&events, reset_at);
    // Before the reset: the decisions made so far; the ones in flight are
    // dropped, and after it exactly the clean frame.
    assert!(!before.is_empty() && before.len() < want.len());
    assert_eq!(before[..], want[..before.len()]);
    assert_eq!(after, want);
    assert_eq!(
        got.len(),
        1,
        "one frame_done: the interrupted frame has none"
    );
}

#[test]
fn sof_resynchronises_after_a_truncated_frame() {
    let img = fixture("noise.png");
    let want = model::detect(&img, T);
    let mut inputs = frame_inputs(&[&img], T, || false);
    inputs.truncate(img.pixels.len() / 2 + 5);
    // In-flight decisions of the truncated frame still come out in the next
    // LATENCY clocks; everything later belongs to the new frame.
    let sof_at = inputs.len() as u64 + LATENCY as u64;
    inputs.extend(frame_inputs(&[&img], T, || false));
    let (_, events) = stream(&img, inputs, 1);
    let (before, after) = split_at(&events, sof_at);
    assert_eq!(before[..], want[..before.len()]);
    assert_eq!(after, want);
}

#[test]
fn threshold_zero_and_maximum() {
    let img = fixture("camera-160x120.png");
    let all = sim::detect_frames(top(&img), &[&img], 0, |_| {}).unwrap();
    assert_eq!(all[0], model::detect(&img, 0));
    assert!(
        all[0].len() > 200,
        "T = 0 finds every local maximum ({})",
        all[0].len()
    );
    let none = sim::detect_frames(top(&img), &[&img], THRESHOLD_MAX as u32, |_| {}).unwrap();
    assert_eq!(none, vec![vec![]]);
    let checker = fixture("checker.png");
    let none =
        sim::detect_frames(top(&checker), &[&checker], THRESHOLD_MAX as u32, |_| {}).unwrap();
    assert_eq!(none, vec![vec![]]);
}

#[test]
fn odd_and_smallest_sizes() {
    for img in [fixture("noise.png"), fixture("smallest.png")] {
        for t in [0, T] {
            let got = sim::detect_frames(top(&img), &[&img, &img], t, |_| {}).unwrap();
            assert_eq!(
                got,
                vec![model::detect(&img, t); 2],
                "{} x {}",
                img.width,
                img.height
            );
        }
    }
    let smallest = fixture("smallest.png");
    assert_eq!((smallest.width, smallest.height), (7, 7));
    assert_eq!(
        model::detect(&smallest, 0).len(),
        1,
        "the 7 x 7 fixture has its one decision as a corner"
    );
}

#[test]
fn latency_is_fixed_with_and_without_gaps() {
    let img = fixture("checker.png");
    for p in [0.0, 0.4] {
        let mut rng = Rng::new(10);
        let inputs = frame_inputs(&[&img], T, || rng.chance(p));
        // The clock at which each pixel was on the input (1-based, as Driver counts).
        let mut at = Vec::new();
        for (i, inp) in inputs.iter().enumerate() {
            if inp.pixel_valid {
                at.push(i as u64 + 1);
            }
        }
        let (_, events) = stream(&img, inputs, 1);
        let mut corners = 0;
        for e in &events {
            match *e {
                Event::Corner { cycle, corner } => {
                    let trigger = at[(corner.y + 3) * img.width + corner.x + 3];
                    // Read after the edge: high in the LATENCY-th clock after the pixel's.
                    assert_eq!(cycle + 1, trigger + LATENCY as u64, "{corner:?}");
                    corners += 1;
                }
                Event::FrameDone { cycle, .. } => {
                    assert_eq!(cycle + 1, at[at.len() - 1] + LATENCY as u64 + 1);
                }
            }
        }
        assert!(corners > 10);
    }
    // The input registers (1), the five stages with their row buffers (17,
    // of which six are for 150 MHz: the DSP blocks' input registers in
    // Product and Response, R, NMS's compares and the row buffers' output
    // registers) and the event FIFO (2).
    assert_eq!(LATENCY, 20);
}

#[test]
fn new_rejects_sizes_the_hardware_cannot_hold() {
    let err = HarrisConventional::new(4097, 100).err().unwrap();
    assert!(err.contains("4096"), "{err}");
    let err = HarrisConventional::new(6, 100).err().unwrap();
    assert!(err.contains("7 x 7"), "{err}");
    let err = HarrisConventional::new(100, 4097).err().unwrap();
    assert!(err.contains("4096"), "{err}");
    assert!(HarrisConventional::new(4096, 4096).is_ok());
}

#[test]
fn the_top_level_generates_checked_verilog() {
    use rust_hdl::prelude::*;
    let mut uut = HarrisConventional::new(60, 48).unwrap();
    uut.connect_all();
    // generate_verilog runs rust-hdl's connection and latch checks first.
    let v = generate_verilog(&uut);
    for port in [
        "pixel",
        "pixel_valid",
        "sof",
        "reset",
        "threshold",
        "width",
        "height",
        "event_ready",
        "pixel_ready",
        "event_valid",
        "event_eof",
        "event_x",
        "event_y",
        "event_score",
    ] {
        assert!(
            v.contains(&format!("input wire  {port}"))
                || v.contains(&format!("output reg  {port}"))
                || v.contains(&format!("] {port};")),
            "{port}"
        );
    }
    // Row buffers are memories, not flip-flop chains, and start empty: as
    // deep as the widest frame in the register build, to the next power of
    // two in block RAM (Gray-coded addresses, see stages::ram).
    assert_eq!(v.matches("reg [7:0] mem [0:59];").count(), 4);
    assert_eq!(v.matches("reg [7:0] mem [0:63];").count(), 4);
    // The score rows keep each score with its zero flag (see stages::nms).
    assert_eq!(v.matches("reg [32:0] mem [0:59];").count(), 2);
    assert_eq!(v.matches("reg [32:0] mem [0:63];").count(), 2);
    assert!(!v.contains("mem[0] ="), "no RAM initialisation");
}

/// Every design's latency is exact: `frame_done` comes `latency` clock
/// edges after the edge that took the frame's last pixel, so the derived
/// drain is the shortest that finishes a frame, and each corner is on the
/// outputs during the `latency`-th clock counted from the one that took the
/// pixel `(x+3, y+3)` completing its decision (edge `k + latency - 1`).
#[test]
fn every_design_drains_in_exactly_its_latency() {
    use harris_hdl::design::{Arch, Design};
    use harris_hdl::top::{StreamTop, Top};
    let img = common::fixture("noise.png");
    for arch in Arch::ALL {
        let design = Design::with_size(arch, img.width, img.height).unwrap();
        let inputs = frame_inputs(&[&img], 0, || false);
        let n = inputs.len() as u64;
        let mut driver = Driver::new(Top::new(&design));
        assert_eq!(driver.uut().latency(), design.latency());
        let events = sim::run(
            &mut driver,
            inputs.clone(),
            1,
            design.drain_clocks(),
            |_| {},
        );
        let done = events
            .iter()
            .find_map(|e| match e {
                Event::FrameDone { cycle, .. } => Some(*cycle),
                _ => None,
            })
            .unwrap_or_else(|| panic!("{arch:?}: no frame_done within the drain"));
        assert_eq!(done, n + design.drain_clocks() as u64, "{arch:?}");
        let mut short = Driver::new(Top::new(&design));
        let events = sim::run(&mut short, inputs, 1, design.drain_clocks() - 1, |_| {});
        assert!(
            corners_by_frame(&events).is_empty(),
            "{arch:?}: drain is not the shortest"
        );
        for e in &events {
            if let Event::Corner { cycle, corner } = e {
                let completing = ((corner.y + 3) * img.width + corner.x + 3 + 1) as u64;
                assert!(corner.x + 3 < img.width && corner.y + 3 < img.height);
                assert_eq!(
                    *cycle,
                    completing + design.latency() as u64 - 1,
                    "{arch:?} {corner:?}"
                );
            }
        }
    }
}
