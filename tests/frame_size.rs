//! Run-time frame size: frames of different sizes stream back to back
//! through one core built for a larger maximum, and a frame cut short by
//! `sof`, exact against the model on the native simulation and in
//! Verilator, with random gaps.

mod common;

use common::{fixture, random_image};
use harris_hdl::design::{Arch, Design, Fraction, FrameSettings};
use harris_hdl::engine::{self, Engine};
use harris_hdl::export::testbench::stream_inputs;
use harris_hdl::model::{Frame, Image, fast};
use harris_hdl::sim::{self, Driver};
use harris_hdl::top::{StreamIn, Top};

const T: u32 = 1_000_000;

/// The frames `inputs` give through `design` natively ("rtl") and in
/// Verilator (`frames`: the frame ends the native run waits for).
fn both_engines(
    design: &Design,
    inputs: &[StreamIn],
    frames: usize,
) -> [(&'static str, Vec<Frame>); 2] {
    let mut driver = Driver::new(Top::new(design));
    let events = sim::run(
        &mut driver,
        inputs.iter().copied(),
        frames,
        design.drain_clocks(),
        |_| {},
    );
    let binary = harris_hdl::verilator::build(design).unwrap();
    let got = harris_hdl::verilator::run(&binary, design, inputs, T).unwrap();
    [
        ("rtl", sim::frame_results(&events)),
        ("verilator", got.frames),
    ]
}

/// `inputs` through `design` natively and in Verilator; both must give the
/// model's frames of `frames`.
fn exact(design: &Design, frames: &[&Image], inputs: &[StreamIn], what: &str) -> Vec<Frame> {
    let want = fast::stream(frames, T, design.pruning());
    let arch = design.arch().name();
    for (engine, got) in both_engines(design, inputs, frames.len()) {
        assert_eq!(got, want, "{what}: {arch}, {engine}");
    }
    want
}

#[test]
fn frames_of_different_sizes_follow_each_other_through_one_core() {
    let camera = fixture("camera-160x120.png");
    let big = Image::from_fn(97, 71, |x, y| camera.at(x + 30, y + 20));
    let smallest = Image::from_fn(7, 7, |x, y| camera.at(x + 70, y + 50));
    let wide = random_image(150, 9, 5, 1);
    let tall = random_image(9, 40, 6, 1);
    let frames = [&big, &smallest, &wide, &camera, &tall, &big, &smallest];
    for arch in Arch::ALL {
        let design = Design::with_size(arch, 160, 120).unwrap();
        let inputs = stream_inputs(&design, &frames, T, 0.3, 17);
        let got = exact(&design, &frames, &inputs, "mixed sizes with gaps");
        assert!(got[0].corners.len() > 3 && got[3].corners.len() > 10);
        if let Some(p) = got[5].pruning {
            // Frame 5 prunes with the maximum of frame 4 (another size).
            assert_eq!(p.centres, 93 * 67);
            assert!(p.pruned > 0 && p.pruned < p.centres, "{p:?}");
        }
    }
}

#[test]
fn the_size_is_taken_at_the_first_pixel_only() {
    // The ports take other values on every pixel but each frame's first:
    // nothing changes, the position counter holds the size it took.
    let a = random_image(23, 17, 8, 1);
    let b = random_image(31, 12, 9, 1);
    let frames = [&a, &b, &a];
    let design = Design::with_size(Arch::ProposedExact, 40, 20).unwrap();
    let mut inputs = stream_inputs(&design, &frames, T, 0.1, 3);
    for (n, inp) in inputs.iter_mut().enumerate() {
        if !(inp.pixel_valid && inp.sof) {
            (inp.width, inp.height) = ((n % 4096) as u16, (n * 7 % 4096) as u16);
            inp.prune_num = (n * 13 % 4096) as u16;
        }
    }
    exact(&design, &frames, &inputs, "size ports changing mid-frame");
}

#[test]
fn threshold_and_fraction_are_taken_with_each_frame_and_held() {
    // Each frame its own T and fraction; between frames' first pixels the
    // ports take other values, which change nothing: the frame's last
    // decisions, still in flight when the next frame starts, keep theirs.
    let camera = fixture("camera-160x120.png");
    let a = Image::from_fn(40, 30, |x, y| camera.at(x + 50, y + 40));
    let b = random_image(23, 17, 8, 1);
    let f = |num| Fraction::new(num).unwrap();
    let sets = [
        (&a, 4_000_000, 205),
        (&b, 2_000_000, 40),
        (&a, 10_000, 1000),
        (&a, 900_000, 4095),
        (&b, 0, 1),
    ];
    let frames: Vec<_> = sets
        .iter()
        .map(|&(img, threshold, num)| {
            (
                img,
                FrameSettings {
                    threshold,
                    fraction: f(num),
                },
            )
        })
        .collect();
    let mut rng = sim::Rng::new(5);
    let mut inputs = sim::frame_inputs_with(&frames, || rng.chance(0.2));
    for (n, inp) in inputs.iter_mut().enumerate() {
        if !(inp.pixel_valid && inp.sof) {
            inp.threshold = (n as u32).wrapping_mul(2_654_435_761);
            inp.prune_num = (n * 37 % 4096) as u16;
        }
    }
    for arch in Arch::ALL {
        let design = Design::with_size(arch, 40, 30).unwrap();
        let want = fast::stream_with(&frames, design.mode());
        let mut driver = Driver::new(Top::new(&design));
        let events = sim::run(
            &mut driver,
            inputs.iter().copied(),
            frames.len(),
            design.drain_clocks(),
            |_| {},
        );
        let got = sim::frame_results(&events);
        assert_eq!(got, want, "{arch:?}");
        // The same image with a lower T: more corners.
        let n: Vec<usize> = got.iter().map(|f| f.corners.len()).collect();
        if arch == Arch::Conventional {
            assert!(n[0] < n[2], "{n:?}");
        }
        if let Some(p) = got[3].pruning {
            assert_eq!(
                p.prune_threshold,
                ((u64::from(got[2].pruning.unwrap().frame_max) * 4095) >> 12) as u32
            );
        }
    }
}

#[test]
fn a_frame_cut_short_by_sof_leaves_the_next_one_exact() {
    // A frame, the same frame cut short past its first centres, then a
    // clean one whose `sof` resynchronises, each with a fraction of its
    // own: the cut frame reports nothing and leaves `M_prev` alone, its
    // held columns do not leak into the clean frame, whose corners have
    // their own positions and whose statistics start again at its own
    // first centre, with its own fraction. Natively and in Verilator.
    let img = fixture("camera-160x120.png");
    let set = |num| FrameSettings {
        threshold: T,
        fraction: Fraction::new(num).unwrap(),
    };
    let (first, cut, clean) = (set(205), set(100), set(300));
    let mut inputs = sim::frame_inputs_with(&[(&img, first), (&img, cut)], || false);
    inputs.truncate(img.pixels.len() * 3 / 2 + 5);
    inputs.extend(sim::frame_inputs_with(&[(&img, clean)], || false));
    for arch in Arch::ALL {
        let design = Design::with_size(arch, img.width, img.height).unwrap();
        let want = fast::stream_with(&[(&img, first), (&img, clean)], design.mode());
        // The cut frame's decisions before the cut are the model's first
        // ones of that frame, with its own fraction.
        let uncut = fast::stream_with(&[(&img, first), (&img, cut)], design.mode());
        if design.mode().is_some() {
            assert_ne!(uncut[1].pruning, want[1].pruning, "the fractions differ");
        }
        for (engine, got) in both_engines(&design, &inputs, 2) {
            let what = format!("{}, {engine}", arch.name());
            assert_eq!(got.len(), 2, "{what}: the cut frame reports nothing");
            assert_eq!(got[0], want[0], "{what}");
            assert_eq!(got[1].pruning, want[1].pruning, "{what}");
            let (between, corners) = (&got[1].corners, &want[1].corners);
            let n = between.len().saturating_sub(corners.len());
            assert!(
                n > 0 && n < uncut[1].corners.len(),
                "{what}: {n} decided before the cut"
            );
            assert_eq!(
                between[..n],
                uncut[1].corners[..n],
                "{what}: before the cut"
            );
            assert_eq!(between[n..], corners[..], "{what}: the clean frame");
        }
    }
}

/// The architectures the 1080p builds are checked on: the conventional
/// one and the one with the most logic (every proposed one shares its
/// stages, row buffers and counters, checked at every size below).
const LARGE: [Arch; 2] = [Arch::Conventional, Arch::ProposedGated];

#[test]
fn a_full_vga_frame_between_small_ones_in_a_core_built_for_1080p() {
    let camera = harris_hdl::bench::camera().unwrap();
    let vga = harris_hdl::io::resize(&camera, 640, 480).unwrap();
    let small = Image::from_fn(97, 71, |x, y| vga.at(x * 6, y * 6));
    let frames = [&small, &vga, &small];
    // The camera scaled up four times is smooth: a lower threshold.
    let t = 20_000;
    for arch in LARGE {
        let design = Design::with_size(arch, 1920, 1080).unwrap();
        let want = engine::run(Engine::Model, &design, &frames, t, &mut |_| {}).unwrap();
        for e in [Engine::Rtl, Engine::Verilator] {
            let got = engine::run(e, &design, &frames, t, &mut |_| {}).unwrap();
            assert_eq!(got.frames, want.frames, "{arch:?} {e:?}");
        }
        assert!(
            want.frames[1].corners.len() > 20,
            "{}",
            want.frames[1].corners.len()
        );
    }
}

/// `harris-hdl detect ARGS... --json`: its lines without the engine's name.
fn detect_json(args: &[&str]) -> Vec<String> {
    let text = common::harris_stdout(&[&["detect"], args, &["--json"]].concat());
    text.lines()
        .map(|l| {
            let mut v: serde_json::Value = serde_json::from_str(l).unwrap();
            v.as_object_mut().unwrap().remove("engine");
            v.to_string()
        })
        .collect()
}

#[test]
fn detect_streams_images_of_several_sizes_one_json_line_each() {
    let f = |n: &str| common::fixtures_dir().join(n).display().to_string();
    let (camera, noise, smallest) = (f("camera-160x120.png"), f("noise.png"), f("smallest.png"));
    for arch in Arch::ALL {
        let a = arch.name();
        let args = [
            &camera, &noise, &smallest, &noise, "--arch", a, "--gaps", "0.2",
        ];
        let model = detect_json(&[&args[..], &["--engine", "model"]].concat());
        assert_eq!(model.len(), 4);
        for e in ["rtl", "verilator"] {
            let got = detect_json(&[&args[..], &["--engine", e, "--seed", "5"]].concat());
            assert_eq!(got, model, "{a} {e}");
        }
        // Each line is what the image gives alone after the same frames:
        // the first image alone is today's single-image object.
        assert_eq!(
            detect_json(&[&camera, "--arch", a])[0],
            model[0],
            "{a}: first image"
        );
    }
}

#[test]
fn a_1080p_frame_is_the_same_on_the_model_and_in_verilator() {
    let scene = common::fixtures_dir().join("scene-1920x1080.png");
    let scene = scene.display().to_string();
    for arch in LARGE {
        let a = arch.name();
        let model = detect_json(&[&scene, "--arch", a, "--engine", "model"]);
        let verilator = detect_json(&[&scene, "--arch", a, "--engine", "verilator"]);
        assert_eq!(verilator, model, "{a}");
        let v: serde_json::Value = serde_json::from_str(&model[0]).unwrap();
        assert!(v["corners"].as_array().unwrap().len() > 100, "{a}");
    }
}

#[test]
fn a_4096_pixel_wide_frame_is_the_same_on_the_model_and_in_rtl() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("wide.png");
    // Blocks of several contrasts every 50 columns, the last against the
    // right border.
    let img = image::GrayImage::from_fn(4096, 12, |x, y| {
        let block = (x % 50 >= 40 || x >= 4090) && (3..8).contains(&y);
        image::Luma([if block {
            100 + (x / 50 % 7) as u8 * 20
        } else {
            30
        }])
    });
    img.save(&path).unwrap();
    let p = path.display().to_string();
    for arch in Arch::ALL {
        let a = arch.name();
        let model = detect_json(&[&p, "--arch", a, "--engine", "model"]);
        let rtl = detect_json(&[&p, "--arch", a, "--engine", "rtl"]);
        assert_eq!(rtl, model, "{a}");
        let v: serde_json::Value = serde_json::from_str(&model[0]).unwrap();
        let xs: Vec<u64> = v["corners"]
            .as_array()
            .unwrap()
            .iter()
            .map(|c| c["x"].as_u64().unwrap())
            .collect();
        assert!(
            xs.iter().any(|&x| x > 4000),
            "{a}: corners up to the last columns"
        );
    }
}
