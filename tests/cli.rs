//! The command line as a user meets it.

mod common;

use std::path::Path;
use std::process::{Command, Output};

fn harris(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_harris-hdl"))
        .args(args)
        .output()
        .expect("run harris-hdl")
}

fn fixture(name: &str) -> String {
    common::fixtures_dir().join(name).display().to_string()
}

/// A failure: non-zero exit, one line on stderr, no panic, nothing on stdout.
fn assert_clean_failure(out: &Output, needle: &str) {
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success(), "should fail: {err}");
    assert_eq!(err.lines().count(), 1, "one line: {err:?}");
    assert!(err.contains(needle), "{err:?} should mention {needle:?}");
    assert!(
        !err.contains("panicked") && !err.contains("backtrace"),
        "{err}"
    );
    assert!(out.stdout.is_empty());
}

fn json(out: &Output) -> serde_json::Value {
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout.clone()).unwrap();
    assert_eq!(
        text.trim_end().lines().count(),
        1,
        "exactly one JSON object"
    );
    serde_json::from_str(&text).unwrap()
}

#[test]
fn every_engine_gives_the_same_json_for_every_architecture() {
    let img = fixture("camera-160x120.png");
    for arch in ["conventional", "proposed", "proposed-exact"] {
        let model = json(&harris(&["detect", &img, "--json", "--arch", arch]));
        let rtl = json(&harris(&[
            "detect", &img, "--json", "--arch", arch, "--engine", "rtl",
        ]));
        assert_eq!(model["engine"], "model");
        assert_eq!(rtl["engine"], "rtl");
        for key in ["width", "height", "arch", "threshold", "corners", "pruning"] {
            assert_eq!(model[key], rtl[key], "{arch}: {key}");
        }
        assert_eq!(model["width"], 160);
        assert_eq!(model["arch"], arch);
        let corners = model["corners"].as_array().unwrap();
        assert!(corners.len() > 50);
        // Raster order.
        let pos: Vec<(u64, u64)> = corners
            .iter()
            .map(|c| (c["y"].as_u64().unwrap(), c["x"].as_u64().unwrap()))
            .collect();
        assert!(pos.windows(2).all(|w| w[0] < w[1]));
        if arch == "conventional" {
            assert!(model.get("pruning").is_none());
        } else {
            let p = &model["pruning"];
            assert_eq!(p["centres"], 156 * 116);
            // Steady state: the second frame prunes most centres.
            assert!(p["pruned"].as_u64().unwrap() * 2 > p["centres"].as_u64().unwrap());
            assert!(p["prune_threshold"].as_u64().unwrap() > 0);
        }
    }
}

#[test]
fn cold_reports_the_first_frame_after_reset() {
    let img = fixture("camera-160x120.png");
    let cold = json(&harris(&[
        "detect", &img, "--json", "--arch", "proposed", "--cold",
    ]));
    assert_eq!(cold["pruning"]["prune_threshold"], 0);
    let warm = json(&harris(&["detect", &img, "--json", "--arch", "proposed"]));
    let (pruned, centres) = (
        warm["pruning"]["pruned"].as_u64().unwrap(),
        warm["pruning"]["centres"].as_u64().unwrap(),
    );
    assert_ne!(cold["pruning"], warm["pruning"]);
    // The summary shows the share, as the paper's Table II.
    let text = String::from_utf8(harris(&["detect", &img, "--arch", "proposed"]).stdout).unwrap();
    let share = format!(
        "pruned centres: {pruned} of {centres} ({:.2} %)",
        100.0 * pruned as f64 / centres as f64
    );
    assert!(text.contains(&share), "{text}");
}

#[test]
fn human_summary_and_overlay() {
    let dir = tempfile::tempdir().unwrap();
    let out_png = dir.path().join("corners.png");
    let out_s = out_png.display().to_string();
    let out = harris(&["detect", &fixture("square.png"), "--overlay", &out_s]);
    assert!(out.status.success());
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("4 corners"), "{text}");
    let overlay = image::open(&out_png).unwrap().to_rgb8();
    assert_eq!(overlay.dimensions(), (32, 24));
    assert!(
        overlay.pixels().any(|p| p.0 == [255, 32, 32]),
        "corners are marked"
    );
    // An existing file is not replaced without --force, and stays as it was.
    let before = std::fs::read(&out_png).unwrap();
    let again = harris(&["detect", &fixture("checker.png"), "--overlay", &out_s]);
    assert_clean_failure(&again, "--force");
    assert_eq!(std::fs::read(&out_png).unwrap(), before);
    let forced = harris(&[
        "detect",
        &fixture("checker.png"),
        "--overlay",
        &out_s,
        "--force",
    ]);
    assert!(forced.status.success());
    assert_ne!(std::fs::read(&out_png).unwrap(), before);
    // The input image is never the overlay.
    let input = dir.path().join("in.png");
    std::fs::copy(fixture("square.png"), &input).unwrap();
    let inp = input.display().to_string();
    let same = harris(&["detect", &inp, "--overlay", &inp, "--force"]);
    assert_clean_failure(&same, "would replace the input");
    assert_eq!(
        std::fs::read(&input).unwrap(),
        std::fs::read(fixture("square.png")).unwrap()
    );
}

fn write_png(path: &Path, w: u32, h: u32) {
    image::GrayImage::from_pixel(w, h, image::Luma([7]))
        .save(path)
        .unwrap();
}

#[test]
fn bad_input_gets_one_line_and_a_nonzero_exit() {
    let dir = tempfile::tempdir().unwrap();
    let p = |n: &str| dir.path().join(n).display().to_string();
    // Missing file.
    assert_clean_failure(&harris(&["detect", &p("missing.png")]), "cannot read");
    // A file that is not an image.
    std::fs::write(p("notes.txt"), "hello\n").unwrap();
    assert_clean_failure(&harris(&["detect", &p("notes.txt")]), "not an image");
    // A truncated PNG.
    let full = std::fs::read(fixture("camera-160x120.png")).unwrap();
    std::fs::write(p("cut.png"), &full[..full.len() / 2]).unwrap();
    assert_clean_failure(&harris(&["detect", &p("cut.png")]), "cannot be decoded");
    // Too small, too wide.
    write_png(Path::new(&p("tiny.png")), 6, 20);
    assert_clean_failure(&harris(&["detect", &p("tiny.png")]), "at least 7 x 7");
    write_png(Path::new(&p("wide.png")), 4097, 8);
    assert_clean_failure(
        &harris(&["detect", &p("wide.png"), "--engine", "rtl"]),
        "at most 4096",
    );
    // Traffic probabilities out of range; an overlay for several images.
    let noise = fixture("noise.png");
    for (opt, v) in [
        ("--gaps", "2"),
        ("--backpressure", "0.95"),
        ("--backpressure", "-1"),
    ] {
        assert_clean_failure(
            &harris(&["detect", &noise, &format!("{opt}={v}")]),
            "is not a probability",
        );
    }
    assert_clean_failure(
        &harris(&["detect", &noise, &noise, "--overlay", &p("two.png")]),
        "--overlay takes one image",
    );
    assert!(!Path::new(&p("two.png")).exists());
    // Larger than the core's --max-size.
    assert_clean_failure(
        &harris(&["detect", &fixture("noise.png"), "--max-size", "16x16"]),
        "--max-size",
    );
    // Unknown option values.
    let img = fixture("square.png");
    assert_clean_failure(
        &harris(&["detect", &img, "--engine", "gpu"]),
        "possible values",
    );
    assert_clean_failure(
        &harris(&["detect", &img, "--arch", "fancy"]),
        "possible values",
    );
    assert_clean_failure(
        &harris(&["detect", &img, "--threshold", "4294967296"]),
        "threshold",
    );
    assert_clean_failure(
        &harris(&["detect", &img, "--threshold", "lots"]),
        "threshold",
    );
    assert_clean_failure(&harris(&["frobnicate"]), "frobnicate");
    // The area by stage is of the raw core's stages.
    assert_clean_failure(
        &harris(&["area", "--by-stage", "--interface", "avalon"]),
        "--interface raw",
    );
    // An unwritable overlay.
    assert_clean_failure(
        &harris(&["detect", &img, "--overlay", &p("no/such/dir/x.png")]),
        "cannot write",
    );
}

#[test]
fn prune_fraction_is_the_same_on_every_engine() {
    let img = fixture("camera-160x120.png");
    let mut outs = Vec::new();
    for engine in ["model", "rtl", "verilator"] {
        let out = harris(&[
            "detect",
            &img,
            "--arch",
            "proposed",
            "--prune-fraction",
            "0.1",
            "--engine",
            engine,
            "--json",
        ]);
        let mut v = json(&out);
        assert_eq!(v["engine"], engine);
        v["engine"] = serde_json::Value::Null;
        outs.push(v);
    }
    assert_eq!(outs[0], outs[1], "model and rtl");
    assert_eq!(outs[0], outs[2], "model and verilator");
    let p = &outs[0]["pruning"];
    assert_eq!(p["fraction_num"], 410);
    // Steady state: the second frame's t comes from the first frame's
    // maximum, which is the same image's.
    let m = p["frame_max"].as_u64().unwrap();
    assert_eq!(p["prune_threshold"].as_u64().unwrap(), (m * 410) >> 12);
    assert!(p["pruned"].as_u64().unwrap() > 0);
}

#[test]
fn bad_prune_fractions_get_one_line() {
    let img = fixture("noise.png");
    for bad in [
        "0", "1", "-0.1", "1.5", "nan", "inf", "0.00001", "0.99999", "x",
    ] {
        let out = harris(&["detect", &img, &format!("--prune-fraction={bad}")]);
        assert_clean_failure(&out, "prune-fraction");
    }
}

/// Output into a pipe whose reader has gone (`harris-hdl eval --help |
/// head -1`, `harris-hdl detect IMG | head -1`) ends quietly: no panic, no
/// backtrace.
#[test]
fn output_into_a_closed_pipe_does_not_panic() {
    for args in [
        vec!["eval", "--help"],
        vec!["detect", &fixture("checker.png")],
    ] {
        let mut child = Command::new(env!("CARGO_BIN_EXE_harris-hdl"))
            .args(&args)
            .stdout(std::process::Stdio::piped())
            .stderr(std::process::Stdio::piped())
            .spawn()
            .expect("harris-hdl runs");
        drop(child.stdout.take());
        let out = child.wait_with_output().expect("harris-hdl ends");
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(stderr.is_empty(), "{args:?}: {stderr}");
    }
}

/// `bench --rounds N` reports each top once, its fastest of N runs, and
/// with `--all` each top's speed over the conventional one's.
#[test]
fn bench_rounds_report_the_fastest_run_and_the_ratio() {
    let text = common::harris_stdout(&[
        "bench", "--engine", "rtl", "--all", "--size", "16x12", "--rounds", "2", "--json",
    ]);
    let runs: Vec<serde_json::Value> = text
        .lines()
        .map(|l| serde_json::from_str(l).expect("one JSON object per line"))
        .collect();
    let archs: Vec<&str> = runs.iter().map(|r| r["arch"].as_str().unwrap()).collect();
    let all: Vec<&str> = harris_hdl::design::Arch::ALL
        .iter()
        .map(|a| a.name())
        .collect();
    assert_eq!(archs, all);
    let base = runs[0]["clocks_per_s"].as_f64().unwrap();
    for r in &runs {
        assert_eq!(r["rounds"], 2);
        let ratio = r["vs_conventional"].as_f64().unwrap();
        assert_eq!(ratio, r["clocks_per_s"].as_f64().unwrap() / base);
    }
    assert_eq!(runs[0]["vs_conventional"], 1.0);
    // One architecture: no conventional run to compare with.
    let one = json(&harris(&[
        "bench", "--engine", "model", "--arch", "proposed", "--size", "16x12", "--json",
    ]));
    assert_eq!(one["rounds"], 1);
    assert!(one.get("vs_conventional").is_none());
    for bad in ["0", "101", "x"] {
        let out = harris(&["bench", "--size", "16x12", &format!("--rounds={bad}")]);
        assert_clean_failure(&out, "rounds");
    }
}
