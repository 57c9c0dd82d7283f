//! The wrapped tops (Avalon and AXI): frames of several sizes back to back
//! with gaps and a stalling sink, control packets, register writes that take
//! effect at the next frame, broken lines and packets recovered from at the
//! next start of frame: exact against the model, natively and in Verilator.

mod common;

use common::{fixture, random_image};
use harris_hdl::design::{Arch, Design, Fraction, FrameSettings, Interface};
use harris_hdl::model::{Frame, Image, fast};
use harris_hdl::sim::Rng;
use harris_hdl::stream::{self, Item, VideoRun, reg};
use harris_hdl::top::video::Wrapped;

const T: u32 = 1_000_000;
const WRAPPED: [Interface; 2] = [Interface::Avalon, Interface::Axis];

/// The cores the wrapped tops are simulated with here: the wrappers are the
/// same for every core, and the gated core's wrapped tops run their
/// exported testbenches in `tests/cosim.rs`.
const CORES: [Arch; 3] = [Arch::Conventional, Arch::Proposed, Arch::ProposedExact];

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
        for arch in CORES {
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

#[test]
fn a_sink_that_cannot_keep_up_holds_the_video_input_and_loses_no_record() {
    // Noise at T = 0: a corner for about one pixel in twenty, over 80 in
    // two 40 x 30 frames, while a sink ready one clock in a hundred takes
    // about 25 in the 2,400 clocks of their pixels. The 32-record event
    // FIFO must fill, so the core lowers `pixel_ready`, which the video
    // input registers (ready latency 2) and answers by holding its
    // beats: every record must still arrive.
    let img = random_image(40, 30, 7, 0);
    for interface in WRAPPED {
        for arch in CORES {
            let design = Design::with_size(arch, 48, 32)
                .unwrap()
                .with_interface(interface);
            let frames = [(&img, set(0, 205)), (&img, set(0, 205))];
            let items = stream::frames_items(&design, &frames, || false);
            let run = both(&design, &items, 0.99, frames.len());
            let got = run.frames(design.mode().is_some(), &sizes(&frames));
            assert_eq!(got, model(&design, &frames), "{}", design.label());
            let corners: usize = got.iter().map(|f| f.corners.len()).sum();
            assert!(corners > 80, "{}: {corners} corners", design.label());
        }
    }
}

/// `img` as the core receives it when only its first `n` pixels arrive:
/// the rest of the frame is zeros.
fn cut(img: &Image, n: usize) -> Image {
    let mut pixels = img.pixels.clone();
    pixels[n..].iter_mut().for_each(|p| *p = 0);
    Image::new(img.width, img.height, pixels).unwrap()
}

#[test]
fn short_and_long_lines_and_packets_are_counted_and_recovered_from() {
    let camera = fixture("camera-160x120.png");
    let a = Image::from_fn(41, 29, |x, y| camera.at(x + 60, y + 30));
    let b = Image::from_fn(41, 29, |x, y| camera.at(x + 20, y + 50));
    let w = a.width;
    for interface in WRAPPED {
        for arch in CORES {
            let design = Design::with_size(arch, 41, 29)
                .unwrap()
                .with_interface(interface);
            let beats = |img| stream::frame_beats(interface, img);
            let mut items = Vec::new();
            let mut want_frames: Vec<Image> = Vec::new();
            // A good frame.
            items.extend(beats(&a));
            want_frames.push(a.clone());
            // Frame 2 breaks: AXI a line of row 10 ends 5 pixels early (TLAST),
            // Avalon the packet ends there (endofpacket). Cut after the pixel
            // with the early end; padded; the rest up to the next start dropped.
            let n = 10 * w + (w - 5);
            let header = usize::from(interface == Interface::Avalon);
            let mut broken = beats(&b);
            if let Item::Beat(d, f, _) = broken[header + n - 1] {
                broken[header + n - 1] = Item::Beat(d, f, true);
            }
            items.extend(broken);
            want_frames.push(cut(&b, n));
            // Frame 3: a line (AXI) or packet (Avalon) too long: the end
            // mark is missing at row 3's end (AXI) or the frame's end (Avalon).
            let mut long = beats(&a);
            let (m, kept) = match interface {
                Interface::Axis => (3 * w + w - 1, 4 * w),
                _ => (header + w * a.height - 1, w * a.height),
            };
            if let Item::Beat(d, f, _) = long[m] {
                long[m] = Item::Beat(d, f, false);
            }
            if interface == Interface::Avalon {
                long.push(Item::Beat(7, false, false));
                long.push(Item::Beat(9, false, true));
            }
            items.extend(long);
            want_frames.push(cut(&a, kept));
            // Frame 4: a new frame starts inside frame 4 after 100 pixels.
            let early = beats(&b);
            items.extend(early[..header + 100].iter().copied());
            want_frames.push(cut(&b, 100));
            // Frame 5 and 6: good again.
            items.extend(beats(&b));
            want_frames.push(b.clone());
            items.extend(beats(&a));
            want_frames.push(a.clone());
            items.extend((0..400).map(|_| Item::Idle));
            items.extend([reg::ERR_SHORT, reg::ERR_LONG, reg::FRAMES].map(Item::Read));
            let run = both(&design, &items, 0.1, want_frames.len());
            let refs: Vec<_> = want_frames.iter().map(|f| (f, set(T, 205))).collect();
            let got = run.frames(design.mode().is_some(), &sizes(&refs));
            assert_eq!(got, model(&design, &refs), "{}", design.label());
            assert_eq!(
                run.reads,
                vec![2, 1, 6],
                "{} short, long, frames",
                design.label()
            );
        }
    }
}

#[test]
fn register_writes_take_effect_at_the_next_frame_and_status_reads_back() {
    let camera = fixture("camera-160x120.png");
    let a = Image::from_fn(41, 29, |x, y| camera.at(x + 60, y + 30));
    let b = random_image(19, 13, 8, 1);
    for interface in WRAPPED {
        for arch in CORES {
            let design = Design::with_size(arch, 41, 29)
                .unwrap()
                .with_interface(interface);
            let frames = [
                (&a, set(T, 205)),
                (&a, set(300_000, 205)),
                (&b, set(300_000, 1500)),
                (&a, set(300_000, 1500)),
            ];
            let mut items = stream::frames_items(&design, &frames[..1], || false);
            // Writes in the middle of frame 1 change nothing until frame 2.
            let mid = items.len() - 300;
            items.splice(
                mid..mid,
                [
                    Item::Write(reg::THRESHOLD, 300_000),
                    Item::Write(reg::CONTROL, 3),
                ],
            );
            let mut rest = stream::frames_items(&design, &frames, || false);
            // Frame 2 on (the first frame's items and its writes are done).
            let skip = stream::frames_items(&design, &frames[..1], || false).len();
            let tail: Vec<Item> = rest
                .drain(skip..)
                .filter(|i| !matches!(i, Item::Write(reg::THRESHOLD, _)))
                .collect();
            items.extend(tail);
            items.extend((0..400).map(|_| Item::Idle));
            let reads = [
                reg::CONTROL,
                reg::STATUS,
                reg::THRESHOLD,
                reg::PRUNE_NUM,
                reg::FRAME_SIZE,
                reg::CORNERS,
                reg::PRUNED,
                reg::FRAME_MAX,
                reg::PRUNE_T,
                reg::FRAMES,
                reg::INFO,
            ];
            items.extend(reads.map(Item::Read));
            // Clear the interrupt, then read STATUS again.
            items.extend([Item::Write(reg::STATUS, 1), Item::Read(reg::STATUS)]);
            let run = both(&design, &items, 0.2, frames.len());
            let want = model(&design, &frames);
            let got = run.frames(design.mode().is_some(), &sizes(&frames));
            assert_eq!(got, want, "{}", design.label());
            let last = want.last().unwrap();
            let p = last.pruning.unwrap_or_default();
            let code = match arch {
                Arch::Conventional => 0,
                Arch::Proposed => 1,
                Arch::ProposedExact => 2,
                Arch::ProposedGated => 3,
            };
            assert_eq!(
                run.reads,
                vec![
                    3,
                    1,
                    300_000,
                    1500,
                    (29 << 16) | 41,
                    last.corners.len() as u32,
                    p.pruned as u32,
                    p.frame_max,
                    p.prune_threshold,
                    4,
                    (code << 30) | (29 << 16) | 41,
                    0
                ],
                "{}",
                design.label()
            );
            assert!(run.irq_clocks > 0, "{}", design.label());
            // The first frame used T, the second the written threshold.
            if arch == Arch::Conventional {
                assert!(
                    got[1].corners.len() > got[0].corners.len(),
                    "{}",
                    design.label()
                );
            }
        }
    }
}

/// AXI4-Stream: WIDTH and HEIGHT take a write in range (a clock after the
/// bus's write, for the clock rate) and ignore one out of range; a read
/// right after the write's response sees the new value.
#[test]
fn size_registers_take_writes_in_range_and_read_back_at_once() {
    let design = Design::with_size(Arch::Conventional, 41, 29)
        .unwrap()
        .with_interface(Interface::Axis);
    let items = [
        Item::Write(reg::WIDTH, 30),
        Item::Read(reg::WIDTH),
        Item::Write(reg::WIDTH, 6),
        Item::Read(reg::WIDTH),
        Item::Write(reg::HEIGHT, 4000),
        Item::Read(reg::HEIGHT),
        Item::Write(reg::HEIGHT, 20),
        Item::Read(reg::HEIGHT),
        Item::Write(reg::WIDTH, 41),
        Item::Read(reg::WIDTH),
    ];
    let run = both(&design, &items, 0.0, 0);
    assert_eq!(run.reads, vec![30, 30, 29, 20, 41]);
}

#[test]
fn control_packets_resize_bad_ones_and_other_packets_are_skipped_and_disabled_frames_dropped() {
    let a = random_image(23, 17, 8, 1);
    let b = random_image(31, 12, 9, 1);
    for arch in CORES {
        let design = Design::with_size(arch, 40, 20)
            .unwrap()
            .with_interface(Interface::Avalon);
        let beats = |img| stream::frame_beats(Interface::Avalon, img);
        let mut items = stream::control_packet(23, 17);
        items.extend(beats(&a));
        // A user packet (type 3) and control packets out of range or cut
        // short change nothing.
        items.extend([
            Item::Beat(3, true, false),
            Item::Beat(1, false, false),
            Item::Beat(2, false, true),
        ]);
        items.extend(stream::control_packet(41, 12));
        items.extend(stream::control_packet(31, 6));
        items.extend(stream::control_packet(31, 12)[..5].iter().copied());
        items.extend(beats(&a));
        // A valid one resizes.
        items.extend(stream::control_packet(31, 12));
        items.extend(beats(&b));
        // Disabled: the frame is consumed and dropped; enabled again.
        items.push(Item::Write(reg::CONTROL, 0));
        items.extend(beats(&b));
        items.push(Item::Write(reg::CONTROL, 1));
        items.extend(beats(&b));
        items.extend((0..300).map(|_| Item::Idle));
        items.extend([reg::ERR_CONTROL, reg::WIDTH, reg::HEIGHT, reg::FRAMES].map(Item::Read));
        let frames = [
            (&a, set(T, 205)),
            (&a, set(T, 205)),
            (&b, set(T, 205)),
            (&b, set(T, 205)),
        ];
        let run = both(&design, &items, 0.0, frames.len());
        let got = run.frames(design.mode().is_some(), &sizes(&frames));
        assert_eq!(got, model(&design, &frames), "{}", design.label());
        assert_eq!(run.reads, vec![3, 31, 12, 4], "{}", design.label());
    }
}

#[test]
fn frames_of_three_sizes_through_a_larger_core_on_every_engine_and_interface() {
    // 97 x 71, 320 x 240 and 7 x 7 back to back through a core built for
    // 640 x 480, with random gaps and a stalling sink, as `detect` runs them.
    use harris_hdl::engine::{self, Engine};
    use harris_hdl::sim::Traffic;
    let camera = harris_hdl::bench::camera().unwrap();
    let mid = harris_hdl::io::resize(&camera, 320, 240).unwrap();
    let small = Image::from_fn(97, 71, |x, y| mid.at(x * 3, y * 3));
    let tiny = Image::from_fn(7, 7, |x, y| mid.at(x + 150, y + 100));
    let frames = [&small, &mid, &tiny, &small];
    let traffic = Traffic {
        gaps: 0.2,
        backpressure: 0.3,
        seed: 11,
    };
    for arch in CORES {
        let raw = Design::with_size(arch, 640, 480).unwrap();
        let want = engine::run(Engine::Model, &raw, &frames, 200_000, &mut |_| {}).unwrap();
        assert!(want.frames[1].corners.len() > 20);
        for interface in WRAPPED {
            let design = raw.with_interface(interface);
            for e in [Engine::Rtl, Engine::Verilator] {
                let got =
                    engine::run_with_traffic(e, &design, &frames, 200_000, traffic, &mut |_| {})
                        .unwrap();
                assert_eq!(got.frames, want.frames, "{} {e:?}", design.label());
            }
        }
    }
}

#[test]
fn detect_gives_the_same_json_on_every_engine_and_interface() {
    let img = common::fixtures_dir().join("camera-160x120.png");
    let img = img.to_str().unwrap();
    let run = |args: &[&str]| {
        let fixed = [
            "detect", img, img, "--arch", "proposed", "--json", "--gaps", "0.1",
        ];
        common::harris_stdout(&[&fixed[..], args].concat())
            .replace("\"engine\":\"rtl\"", "")
            .replace("\"engine\":\"verilator\"", "")
            .replace("\"engine\":\"model\"", "")
    };
    let want = run(&["--engine", "model"]);
    assert_eq!(want.lines().count(), 2);
    for interface in ["avalon", "axis"] {
        for engine in ["rtl", "verilator"] {
            let got = run(&[
                "--engine",
                engine,
                "--interface",
                interface,
                "--backpressure",
                "0.4",
            ]);
            assert_eq!(got, want, "{interface} {engine}");
        }
    }
}
