//! Repeatability, homographies and `harris-hdl eval`, against values worked
//! out by hand.

use harris_hdl::eval::{Homography, repeatability};
use harris_hdl::model::Corner;
use std::process::Command;

fn c(x: usize, y: usize) -> Corner {
    Corner { x, y, score: 1 }
}

#[test]
fn repeatability_by_hand() {
    let size = (64, 48);
    // A shift of 2 columns: (10,10) -> (12,10) matches (12,10) at 0 px,
    // (20,20) -> (22,20) matches (20,21) at sqrt(5) = 2.24 px < 2.5,
    // (30,30) -> (32,30) matches nothing; (50,40) maps back to (48,40).
    let h = Homography([[1.0, 0.0, 2.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]);
    let a = [c(10, 10), c(20, 20), c(30, 30)];
    let b = [c(12, 10), c(20, 21), c(50, 40)];
    let r = repeatability(&a, size, &b, size, &h, 2.5);
    assert_eq!((r.n1, r.n_n, r.repeated), (3, 3, 2));
    assert!((r.r - 2.0 / 3.0).abs() < 1e-12);
    // One-to-one: two corners near one are one match.
    let r = repeatability(&[c(10, 10), c(11, 10)], size, &[c(12, 10)], size, &h, 2.5);
    assert_eq!((r.n1, r.n_n, r.repeated), (2, 1, 1));
    assert_eq!(r.r, 1.0);
    // Greedy nearest first: (11,10)->(13,10) takes (13,10) at 0 px; (10,10)->(12,10) is left with nothing.
    let r = repeatability(&[c(10, 10), c(11, 10)], size, &[c(13, 10)], size, &h, 2.5);
    assert_eq!(r.repeated, 1);
    // Corners mapped outside the other image's decision domain are not counted.
    let r = repeatability(&[c(59, 10)], size, &[], size, &h, 2.5);
    assert_eq!((r.n1, r.n_n, r.r), (0, 0, 0.0));
    // Identity: the same corners repeat fully.
    let same = [c(5, 5), c(30, 20), c(40, 40)];
    let r = repeatability(&same, size, &same, size, &Homography::identity(), 2.5);
    assert_eq!((r.repeated, r.r), (3, 1.0));
}

#[test]
fn rotation_and_negated_matrices() {
    // 90 degrees about (20, 20): (x, y) -> (40 - y, x).
    let h = Homography([[0.0, -1.0, 40.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]);
    let (x, y) = h.map(10.0, 15.0).unwrap();
    assert!((x - 25.0).abs() < 1e-12 && (y - 10.0).abs() < 1e-12);
    let a = [c(10, 15), c(30, 20)];
    let b = [c(25, 10), c(20, 30)];
    let r = repeatability(&a, (48, 48), &b, (48, 48), &h, 2.5);
    assert_eq!((r.repeated, r.r), (2, 1.0));
    // A negated matrix (w < 0, as leuven H1to5p) maps the same points.
    let neg = Homography(h.0.map(|row| row.map(|v| -v)));
    assert_eq!(neg.map(10.0, 15.0), h.map(10.0, 15.0));
    let inv = h.inverse().mul(&h);
    for (i, row) in inv.0.iter().enumerate() {
        for (j, v) in row.iter().enumerate() {
            assert!((v - f64::from(u8::from(i == j))).abs() < 1e-12);
        }
    }
}

#[test]
fn homographies_follow_the_resize() {
    // Pixel centres: x' = (x + 0.5) * s - 0.5. Halving: 0.5 -> 0, 1.5 -> 0.5.
    let s = Homography::scaling((100, 80), (50, 40));
    assert_eq!(s.map(0.5, 1.5), Some((0.0, 0.5)));
    // A shift by 10 px in the originals is a shift by 5 px after halving both.
    let h = Homography([[1.0, 0.0, 10.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]);
    let a = h.adapted((100, 80), (50, 40), (100, 80), (50, 40));
    let (x, y) = a.map(7.0, 3.0).unwrap();
    assert!(
        (x - 12.0).abs() < 1e-12 && (y - 3.0).abs() < 1e-12,
        "({x}, {y})"
    );
}

#[test]
fn homography_files_in_every_style_of_the_dataset() {
    let trees = "0.9912089374539974  0.04561277689934186  16.430575146746467  \n-0.047962294548037  0.9957951079956443  17.73539383094122  \n-8.73992330142086E-6  1.1499680166976166E-6  1.0  \n\n";
    let h = Homography::parse(trees).unwrap();
    assert_eq!(h.0[2][0], -8.73992330142086e-6);
    let bikes = "   1.0107879e+00   8.2814684e-03   1.8576800e+01\n  -4.9128885e-03   1.0148779e+00  -2.8851517e+01\n  -1.9166087e-06   8.1537620e-06   1.0000000e+00\n";
    assert_eq!(Homography::parse(bikes).unwrap().0[0][2], 18.5768);
    assert_eq!(
        Homography::parse("1 0 0\n0 1 0\n0 0 1\n").unwrap(),
        Homography::identity()
    );
    assert!(
        Homography::parse("1 0 0\n0 1 0\n")
            .unwrap_err()
            .contains("6 numbers")
    );
    assert!(
        Homography::parse("1 0 0\n0 1 x\n0 0 1")
            .unwrap_err()
            .contains("not a number")
    );
    assert!(
        Homography::parse("1 2 3\n2 4 6\n0 0 1")
            .unwrap_err()
            .contains("degenerate")
    );
}

fn harris(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_harris-hdl"))
        .args(args)
        .output()
        .unwrap()
}

/// `harris-hdl eval ARGS --json`, which must succeed: its object.
fn eval_json(args: &[&str]) -> serde_json::Value {
    let mut all = vec!["eval"];
    all.extend_from_slice(args);
    all.push("--json");
    let out = harris(&all);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

/// `harris-hdl power IMG --all` at the RTL level on the native engine,
/// T = 1000, with `extra` options: its object.
fn rtl_power_json(img: &str, extra: &[&str]) -> serde_json::Value {
    let mut args = vec![
        "power",
        img,
        "--all",
        "--engine",
        "rtl",
        "--level",
        "rtl",
        "--threshold",
        "1000",
        "--json",
    ];
    args.extend_from_slice(extra);
    let out = harris(&args);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

fn write_set(dir: &std::path::Path, name: &str) {
    let d = dir.join(name);
    std::fs::create_dir_all(&d).unwrap();
    let img = image::GrayImage::from_fn(40, 30, |x, y| {
        image::Luma([if (x / 6 + y / 6) % 2 == 0 { 20 } else { 220 }])
    });
    for n in 1..=6 {
        img.save(d.join(format!("img{n}.png"))).unwrap();
    }
    for n in 2..=6 {
        std::fs::write(d.join(format!("H1to{n}p")), "1 0 0\n0 1 0\n0 0 1\n").unwrap();
    }
}

/// Image `n` of the squares set, `scale` times 64 x 32: two dark squares
/// of side 10 at (8, 8) and (36, 8) on a bright ground, shifted right by
/// [`SQUARE_SHIFTS`] `[n-1]`; `H1ton` claims the shift [`CLAIMED`] `[n-2]`.
fn squares(scale: u32, n: usize) -> image::GrayImage {
    let (a, b) = SQUARE_SHIFTS[n - 1];
    image::GrayImage::from_fn(64 * scale, 32 * scale, |x, y| {
        let inside = |left: u32| {
            (left * scale..(left + 10) * scale).contains(&x) && (8 * scale..18 * scale).contains(&y)
        };
        image::Luma([if inside(8 + a) || inside(36 + b) {
            30
        } else {
            220
        }])
    })
}

/// The true shifts of squares A and B in img1..img6.
const SQUARE_SHIFTS: [(u32, u32); 6] = [(0, 0), (1, 1), (4, 4), (2, 2), (0, 0), (0, 4)];
/// The shift each `H1ton` (n = 2..6) claims.
const CLAIMED: [u32; 5] = [1, 1, 0, 0, 0];

fn write_squares(dir: &std::path::Path, name: &str, scale: u32) {
    let d = dir.join(name);
    std::fs::create_dir_all(&d).unwrap();
    for n in 1..=6 {
        squares(scale, n)
            .save(d.join(format!("img{n}.png")))
            .unwrap();
    }
    for n in 2..=6 {
        let shift = CLAIMED[n - 2] * scale;
        std::fs::write(
            d.join(format!("H1to{n}p")),
            format!("1 0 {shift}\n0 1 0\n0 0 1\n"),
        )
        .unwrap();
    }
}

#[test]
fn eval_on_shifted_squares_worked_out_by_hand() {
    // Each square has four corners, found at the same offsets from it
    // wherever it is (the detector is shift-invariant away from the border),
    // and every image has the same maximum R. Against img1's eight corners,
    // mapped by the claimed shift, with epsilon = 2.5:
    // img2: shifted 1, claimed 1: all 8 match, r = 1.
    // img3: shifted 4, claimed 1: 3 px off, none match, r = 0.
    // img4: shifted 2, claimed 0: 2 px off, all match, r = 1.
    // img5: not shifted, claimed 0: r = 1.
    // img6: A not shifted, B shifted 4, claimed 0: A's 4 match, r = 4/8.
    let want_r = [1.0, 0.0, 1.0, 1.0, 0.5];
    let dir = tempfile::tempdir().unwrap();
    write_squares(dir.path(), "squares", 1);
    // The same set drawn twice as large, resized back with --size: even
    // shifts of the large images are whole-pixel shifts of the small ones.
    write_squares(dir.path(), "large", 2);
    let root = dir.path().display().to_string();
    for (set, size) in [("squares", "native"), ("large", "64x32")] {
        let v = eval_json(&[
            "--dataset",
            &root,
            "--sets",
            set,
            "--size",
            size,
            "--relative-threshold",
            "0.5",
        ]);
        let r = &v["results"][0];
        assert_eq!(r["policy"], serde_json::json!({"Relative": 0.5}), "{set}");
        for arch in 0..3 {
            let pairs = r["repeatability"][arch].as_array().unwrap();
            let got: Vec<f64> = pairs.iter().map(|p| p["r"].as_f64().unwrap()).collect();
            assert_eq!(got, want_r, "{set}, architecture {arch}");
            for p in pairs {
                assert_eq!(
                    (p["n1"].as_u64(), p["n_n"].as_u64()),
                    (Some(8), Some(8)),
                    "{set}"
                );
            }
        }
        assert_eq!(r["corners_img1"], serde_json::json!([8, 8, 8]), "{set}");
    }
}

#[test]
fn eval_bad_input() {
    let dir = tempfile::tempdir().unwrap();
    write_set(dir.path(), "toy");
    let root = dir.path().display().to_string();
    // Bad input: one line, the set named, non-zero exit.
    let fail = |args: &[&str], needle: &str| {
        let out = harris(args);
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(
            !out.status.success() && err.lines().count() == 1 && err.contains(needle),
            "{err}"
        );
    };
    fail(
        &["eval", "--dataset", &root, "--sets", "nothere"],
        "set nothere",
    );
    std::fs::remove_file(dir.path().join("toy/img4.png")).unwrap();
    fail(
        &[
            "eval",
            "--dataset",
            &root,
            "--sets",
            "toy",
            "--size",
            "native",
        ],
        "no img4",
    );
    write_set(dir.path(), "toy");
    std::fs::write(dir.path().join("toy/H1to3p"), "1 0 0\n0 1 0\n0 0 0\n").unwrap();
    fail(
        &[
            "eval",
            "--dataset",
            &root,
            "--sets",
            "toy",
            "--size",
            "native",
        ],
        "degenerate",
    );
    std::fs::write(dir.path().join("toy/H1to3p"), "garbage").unwrap();
    fail(
        &[
            "eval",
            "--dataset",
            &root,
            "--sets",
            "toy",
            "--size",
            "native",
        ],
        "H1to3p",
    );
    fail(
        &[
            "eval",
            "--dataset",
            &root,
            "--sets",
            "toy",
            "--size",
            "5000x100",
        ],
        "at most 4096",
    );
}

#[test]
fn eval_on_the_paper_sets() {
    let root =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../shared/data/oxford-affine");
    assert!(
        root.join("ubc/H1to2p").exists(),
        "the Oxford sets are missing: {} (see the README)",
        root.display()
    );
    let v = eval_json(&[
        "--dataset",
        &root.display().to_string(),
        "--sets",
        "ubc",
        "--threshold",
        "1000000",
    ]);
    let r = &v["results"][0];
    // Regression values (ubc at 640 x 480, T = 1000000, the current design;
    // tests/golden holds every set): a change here is a change of the
    // detector or of the evaluation, to be explained in its commit.
    let conventional = r["repeatability"][0].as_array().unwrap();
    let counts: Vec<[u64; 3]> = conventional
        .iter()
        .map(|p| ["n1", "n_n", "repeated"].map(|k| p[k].as_u64().unwrap()))
        .collect();
    assert_eq!(
        counts,
        [
            [1967, 1868, 1719],
            [1967, 1780, 1565],
            [1967, 1688, 1383],
            [1967, 1676, 1154],
            [1967, 1704, 916]
        ]
    );
    // r = repeated / min(n1, n_n).
    assert_eq!(conventional[0]["r"].as_f64().unwrap(), 1719.0 / 1868.0);
    assert_eq!(r["corners_img1"], serde_json::json!([1968, 1894, 1966]));
    // 259112 of the 636 x 476 centres pruned.
    assert_eq!(
        r["pruned_percent"].as_f64().unwrap(),
        100.0 * 259_112.0 / (636.0 * 476.0)
    );
}

#[test]
fn eval_report_with_power_columns() {
    let dir = tempfile::tempdir().unwrap();
    write_set(dir.path(), "toy");
    let root = dir.path().display().to_string();
    let out_dir = dir.path().join("report");
    let report = out_dir.display().to_string();
    let args = [
        "eval",
        "--dataset",
        &root,
        "--sets",
        "toy",
        "--size",
        "native",
        "--threshold",
        "1000",
        "--report",
        &report,
        "--power",
        "rtl",
        "--power-engine",
        "rtl",
        "--json",
    ];
    let out = harris(&args);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    // The power columns are those `power` gives for img1 on its own.
    let img1 = dir.path().join("toy/img1.png").display().to_string();
    let alone = rtl_power_json(&img1, &[]);
    let (set, power) = (&v["power"][0][0], &v["power"][0][1]);
    assert_eq!(set, "toy");
    assert_eq!(power, &alone["results"]);
    assert!(power[1]["rtl_reduction_percent"].is_number());
    // The report and its plots.
    let md = std::fs::read_to_string(out_dir.join("report.md")).unwrap();
    for needle in [
        "Table I",
        "Table II",
        "Table IV",
        "pruned (paper)",
        "0.00485",
        "--power rtl",
    ] {
        assert!(md.contains(needle), "{needle} in the report");
    }
    for png in [
        "repeatability-t1000.png",
        "pruning-toy.png",
        "power.png",
        "power-stages-toy.png",
    ] {
        assert!(md.contains(png), "{png} linked");
        image::open(out_dir.join(png)).unwrap();
    }
    // The pruning map tints exactly the pruned centres.
    let map = image::open(out_dir.join("pruning-toy.png"))
        .unwrap()
        .to_rgb8();
    assert_eq!(map.dimensions(), (40, 30));
    let tinted: Vec<(usize, usize)> = map
        .enumerate_pixels()
        .filter(|(_, _, p)| p[2] != p[0])
        .map(|(x, y, _)| (x as usize, y as usize))
        .collect();
    let img1 = harris_hdl::io::load_gray(&dir.path().join("toy/img1.png")).unwrap();
    let frames = harris_hdl::model::proposed::detect_stream(
        &[&img1, &img1],
        1000,
        harris_hdl::design::Mode::Paper,
        harris_hdl::design::Fraction::default(),
    );
    let pruned: Vec<(usize, usize)> = (2..28)
        .flat_map(|y| (2..38).map(move |x| (x, y)))
        .filter(|&(x, y)| frames[1].nc.at(x, y))
        .collect();
    assert!(!pruned.is_empty());
    assert_eq!(tinted, pruned);
    // A second run does not replace the report without --force.
    let before = std::fs::read(out_dir.join("power.png")).unwrap();
    let again = harris(&args);
    let err = String::from_utf8_lossy(&again.stderr);
    assert!(
        !again.status.success() && err.lines().count() == 1 && err.contains("--force"),
        "{err}"
    );
    assert_eq!(std::fs::read(out_dir.join("power.png")).unwrap(), before);
    // With --force it is replaced.
    std::fs::write(out_dir.join("power.png"), b"stale").unwrap();
    let mut forced = args.to_vec();
    forced.push("--force");
    assert!(harris(&forced).status.success());
    assert_eq!(std::fs::read(out_dir.join("power.png")).unwrap(), before);
}

#[test]
fn prune_fraction_sweep_agrees_with_single_runs() {
    let dir = tempfile::tempdir().unwrap();
    write_squares(dir.path(), "squares", 1);
    let root = dir.path().display().to_string();
    let report = dir.path().join("report");
    let base = [
        "--dataset",
        &root,
        "--sets",
        "squares",
        "--size",
        "native",
        "--threshold",
        "1000",
    ];
    let mut args = base.to_vec();
    args.extend([
        "--prune-fractions",
        "0.05,0.5",
        "--power",
        "rtl",
        "--power-engine",
        "rtl",
        "--report",
    ]);
    let r = report.display().to_string();
    args.push(&r);
    let v = eval_json(&args);
    let sweep = v["sweep"].as_array().unwrap();
    assert_eq!(sweep.len(), 2);
    let img1 = dir.path().join("squares/img1.png").display().to_string();
    for (point, (f, num)) in sweep.iter().zip([("0.05", 205), ("0.5", 2048)]) {
        assert_eq!(point["set"], "squares");
        assert_eq!(point["fraction_num"], num);
        assert_eq!(point["power_level"], "rtl");
        // The same figures as a run at that fraction alone.
        let mut single = base.to_vec();
        single.extend(["--no-power", "--prune-fraction", f]);
        let alone = &eval_json(&single)["results"][0];
        assert_eq!(point["pruned_percent"], alone["pruned_percent"], "F = {f}");
        assert_eq!(point["delta_max"], alone["delta_proposed"][0], "F = {f}");
        assert_eq!(point["delta_mean"], alone["delta_proposed"][2], "F = {f}");
        let power = rtl_power_json(&img1, &["--prune-fraction", f]);
        for a in 0..3 {
            assert_eq!(
                point["saving_percent"][a],
                power["results"][a + 1]["rtl_reduction_percent"],
                "F = {f}"
            );
        }
    }
    // A larger fraction prunes at least as much.
    assert!(sweep[1]["pruned_percent"].as_f64() >= sweep[0]["pruned_percent"].as_f64());
    let md = std::fs::read_to_string(report.join("report.md")).unwrap();
    assert!(md.contains("prune-fraction sweep") && md.contains("fraction-sweep.png"));
    let plot = image::open(report.join("fraction-sweep.png")).unwrap();
    assert_eq!(plot.width(), 1500);
}
