//! Hostile and careless use: nothing the user has is replaced or lost,
//! every bad input gets one line and a non-zero exit, resources stay
//! bounded, and concurrent runs share the simulator cache safely. Each test
//! names the case of issue 11 it keeps fixed.

mod common;

use std::os::unix::fs::{FileTypeExt, symlink};
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_harris-hdl"))
}

fn harris(args: &[&str]) -> Output {
    bin().args(args).output().expect("run harris-hdl")
}

fn fixture(name: &str) -> String {
    common::fixtures_dir().join(name).display().to_string()
}

fn s(p: &Path) -> String {
    p.display().to_string()
}

/// A failure: non-zero exit, one line on stderr naming `needle`, no panic.
fn assert_clean_failure(out: &Output, needle: &str) {
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success(), "should fail: {err}");
    assert_eq!(err.lines().count(), 1, "one line: {err:?}");
    assert!(err.contains(needle), "{err:?} should mention {needle:?}");
    assert!(!err.contains("panicked"), "{err}");
}

fn assert_ok(out: &Output) -> String {
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).into_owned()
}

/// `harris-hdl export --max-size 16x12 EXTRA...`
fn export16(extra: &[&str]) -> Output {
    let mut args = vec!["export", "--max-size", "16x12"];
    args.extend_from_slice(extra);
    harris(&args)
}

/// Makes a FIFO at `path`.
fn mkfifo(path: &Path) {
    assert!(Command::new("mkfifo").arg(path).status().unwrap().success());
}

/// A copy of a fixture in `dir`, with a hard link and a symbolic link to it.
fn input_and_links(dir: &Path) -> [PathBuf; 3] {
    let input = dir.join("in.png");
    std::fs::copy(fixture("square.png"), &input).unwrap();
    let hard = dir.join("hard.png");
    std::fs::hard_link(&input, &hard).unwrap();
    let soft = dir.join("soft.png");
    symlink(&input, &soft).unwrap();
    [input, hard, soft]
}

/// The files in `dir`, sorted, and their contents.
fn snapshot(dir: &Path) -> Vec<(String, Vec<u8>)> {
    let mut v: Vec<(String, Vec<u8>)> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .map(|p| {
            let name = p.file_name().unwrap().to_string_lossy().into_owned();
            let bytes = if p.is_file() {
                std::fs::read(&p).unwrap()
            } else {
                Vec::new()
            };
            (name, bytes)
        })
        .collect();
    v.sort();
    v
}

// Cases 1 and 3: an output never replaces an input, through a link or
// not, with --force or not.
#[test]
fn no_output_option_replaces_an_input() {
    let dir = tempfile::tempdir().unwrap();
    let [input, hard, soft] = input_and_links(dir.path());
    let original = std::fs::read(&input).unwrap();
    let inp = s(&input);
    for target in [&input, &hard, &soft] {
        let t = s(target);
        let cases: Vec<Vec<&str>> = vec![
            vec!["detect", &inp, "--overlay", &t, "--force"],
            vec!["detect", &t, "--overlay", &inp, "--force"],
            vec!["power", &inp, "--level", "rtl", "--vcd", &t, "--force"],
            vec!["power", &t, "--level", "rtl", "--vcd", &inp, "--force"],
        ];
        for args in cases {
            assert_clean_failure(&harris(&args), "would replace the input");
            assert_eq!(std::fs::read(&input).unwrap(), original, "{args:?}");
        }
    }
    // The export's inputs: the testbench image and the pin map.
    let out = dir.path().join("out");
    std::fs::create_dir(&out).unwrap();
    let top_v = out.join("harris_conventional.v");
    symlink(&input, &top_v).unwrap();
    let export = export16(&["--image", &inp, "--out", &s(&out), "--force"]);
    assert_clean_failure(&export, "would replace the input");
    assert_eq!(std::fs::read(&input).unwrap(), original);
    assert!(std::fs::symlink_metadata(&top_v).unwrap().is_symlink());
    // Every link is still there as it was.
    assert!(std::fs::symlink_metadata(&soft).unwrap().is_symlink());
    assert_eq!(std::fs::read(&hard).unwrap(), original);
}

// Case 3: no writing option replaces a special file, even with --force.
#[test]
fn no_output_option_replaces_a_special_file() {
    let dir = tempfile::tempdir().unwrap();
    let fifo = dir.path().join("fifo");
    mkfifo(&fifo);
    let null = dir.path().join("null");
    symlink("/dev/null", &null).unwrap();
    let sub = dir.path().join("sub");
    std::fs::create_dir(&sub).unwrap();
    let img = fixture("square.png");
    for special in [&fifo, &null, &sub] {
        let t = s(special);
        for args in [
            vec!["detect", &img, "--overlay", &t, "--force"],
            vec!["power", &img, "--level", "rtl", "--vcd", &t, "--force"],
            vec![
                "bench",
                "--size",
                "16x16",
                "--frames",
                "1",
                "--save-image",
                &t,
                "--force",
            ],
        ] {
            assert_clean_failure(&harris(&args), "not a regular file");
        }
    }
    assert!(std::fs::metadata(&fifo).unwrap().file_type().is_fifo());
    assert!(std::fs::symlink_metadata(&null).unwrap().is_symlink());
    assert!(sub.is_dir());
    // A FIFO where the export or the report writes a file.
    let out = dir.path().join("out");
    std::fs::create_dir(&out).unwrap();
    let qsf = out.join("harris_conventional.qsf");
    mkfifo(&qsf);
    let export = export16(&["--out", &s(&out), "--force"]);
    assert_clean_failure(&export, "not a regular file");
    assert!(std::fs::metadata(&qsf).unwrap().file_type().is_fifo());
    assert_eq!(
        std::fs::read_dir(&out).unwrap().count(),
        1,
        "nothing written"
    );
    let data = toy_dataset(dir.path());
    let report = dir.path().join("report");
    std::fs::create_dir(&report).unwrap();
    let md = report.join("report.md");
    mkfifo(&md);
    let eval = eval_toy(&data, &["--report", &s(&report), "--force"]);
    assert_clean_failure(&eval, "not a regular file");
    assert_eq!(
        std::fs::read_dir(&report).unwrap().count(),
        1,
        "nothing written"
    );
}

// Case 2, and the --force tests: a file is replaced only with --force, and
// then it really changes.
#[test]
fn every_writing_option_needs_force_and_force_replaces() {
    let dir = tempfile::tempdir().unwrap();
    let img = fixture("square.png");
    let existing = |name: &str| {
        let p = dir.path().join(name);
        std::fs::write(&p, b"the user's file").unwrap();
        p
    };
    let png = existing("bench.png");
    let overlay = existing("overlay.png");
    let vcd = existing("power.vcd");
    let cases: Vec<(Vec<String>, &PathBuf)> = vec![
        (
            [
                "bench",
                "--size",
                "16x16",
                "--frames",
                "1",
                "--save-image",
                &s(&png),
            ]
            .map(String::from)
            .to_vec(),
            &png,
        ),
        (
            ["detect", &img, "--overlay", &s(&overlay)]
                .map(String::from)
                .to_vec(),
            &overlay,
        ),
        (
            // At 16 x 12: the VCD test's simulator (tests/power.rs), one build.
            [
                "power",
                &img,
                "--size",
                "16x12",
                "--level",
                "rtl",
                "--vcd",
                &s(&vcd),
            ]
            .map(String::from)
            .to_vec(),
            &vcd,
        ),
    ];
    for (args, path) in cases {
        let a: Vec<&str> = args.iter().map(String::as_str).collect();
        assert_clean_failure(&harris(&a), "--force");
        assert_eq!(std::fs::read(path).unwrap(), b"the user's file", "{a:?}");
        let mut forced = a.clone();
        forced.push("--force");
        assert_ok(&harris(&forced));
        let after = std::fs::read(path).unwrap();
        assert_ne!(after, b"the user's file", "{a:?}");
        assert!(!after.is_empty());
    }
    assert_eq!(&std::fs::read(&png).unwrap()[1..4], b"PNG");
    assert!(
        std::fs::read_to_string(&vcd)
            .unwrap()
            .contains("$enddefinitions")
    );
}

// Case 9: every command checks every output path before it computes.
#[test]
fn a_missing_output_folder_is_refused_before_any_work() {
    let dir = tempfile::tempdir().unwrap();
    let nodir = dir.path().join("nodir");
    let x = |ext: &str| s(&nodir.join(format!("x.{ext}")));
    let img = fixture("camera-160x120.png");
    for args in [
        vec!["detect", &img, "--engine", "rtl", "--overlay", &x("png")],
        vec!["power", &img, "--level", "rtl", "--vcd", &x("vcd")],
        vec!["bench", "--engine", "rtl", "--save-image", &x("png")],
    ] {
        let out = harris(&args);
        assert_clean_failure(&out, "no folder");
        assert!(!nodir.exists());
    }
    // Folders the command makes itself: a file in their way is refused.
    let file = dir.path().join("file");
    std::fs::write(&file, b"x").unwrap();
    assert_clean_failure(&export16(&["--out", &s(&file)]), "not a folder");
    let data = toy_dataset(dir.path());
    assert_clean_failure(&eval_toy(&data, &["--report", &s(&file)]), "not a folder");
    assert_eq!(std::fs::read(&file).unwrap(), b"x");
}

// Case 8: a failed write (here: the file size limit) leaves nothing behind.
#[test]
fn a_failed_write_leaves_no_temporary_file() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("overlay.png");
    // SIGXFSZ ignored: a write beyond `ulimit -f` fails with EFBIG.
    let run = Command::new("bash")
        .arg("-c")
        .arg(format!(
            "trap '' XFSZ; ulimit -f 4; exec '{}' detect '{}' --overlay '{}'",
            env!("CARGO_BIN_EXE_harris-hdl"),
            fixture("camera-160x120.png"),
            out.display()
        ))
        .output()
        .unwrap();
    assert_clean_failure(&run, "cannot write");
    assert!(
        snapshot(dir.path()).is_empty(),
        "{:?}",
        snapshot(dir.path())
    );
}

/// A PNG whose header declares `w x h` 8-bit gray pixels, with one tiny
/// (and short) IDAT.
fn png_claiming(w: u32, h: u32) -> Vec<u8> {
    fn crc(bytes: &[u8]) -> u32 {
        let mut c = !0u32;
        for &b in bytes {
            c ^= u32::from(b);
            for _ in 0..8 {
                c = if c & 1 != 0 {
                    0xedb8_8320 ^ (c >> 1)
                } else {
                    c >> 1
                };
            }
        }
        !c
    }
    fn chunk(out: &mut Vec<u8>, kind: &[u8], data: &[u8]) {
        out.extend((data.len() as u32).to_be_bytes());
        let mut body = kind.to_vec();
        body.extend(data);
        out.extend(&body);
        out.extend(crc(&body).to_be_bytes());
    }
    let mut png = b"\x89PNG\r\n\x1a\n".to_vec();
    let mut ihdr = Vec::new();
    ihdr.extend(w.to_be_bytes());
    ihdr.extend(h.to_be_bytes());
    ihdr.extend([8, 0, 0, 0, 0]);
    chunk(&mut png, b"IHDR", &ihdr);
    chunk(
        &mut png,
        b"IDAT",
        &[0x78, 0x9c, 0x63, 0x00, 0x00, 0x00, 0x01, 0x00, 0x01],
    );
    chunk(&mut png, b"IEND", &[]);
    png
}

/// `harris-hdl args` with at most `mib` MiB of address space.
fn harris_limited(mib: u64, args: &[&str]) -> Output {
    let quoted: Vec<String> = args.iter().map(|a| format!("'{a}'")).collect();
    Command::new("bash")
        .arg("-c")
        .arg(format!(
            "ulimit -v {}; exec '{}' {}",
            mib * 1024,
            env!("CARGO_BIN_EXE_harris-hdl"),
            quoted.join(" ")
        ))
        .output()
        .unwrap()
}

// Cases 4 and 12: sizes come from the header, before decoding; the
// hardware's limit applies to the size that is simulated.
#[test]
fn image_sizes_are_checked_from_the_header_and_on_the_simulated_size() {
    let dir = tempfile::tempdir().unwrap();
    let huge = dir.path().join("huge.png");
    std::fs::write(&huge, png_claiming(20000, 20000)).unwrap();
    let h = s(&huge);
    // 400 MiB of address space would not hold the 400 MB frame.
    let detect = harris_limited(400, &["detect", &h]);
    assert_clean_failure(&detect, "at most 4096");
    let power = harris_limited(400, &["power", &h, "--size", "16x12", "--level", "rtl"]);
    assert_clean_failure(&power, "at most 8192 pixels a side");
    let export = harris_limited(
        400,
        &[
            "export",
            "--max-size",
            "16x12",
            "--image",
            &h,
            "--out",
            &s(dir.path()),
        ],
    );
    assert_clean_failure(&export, "at most 8192 pixels a side");
    // A source wider than the hardware is fine when it is resized first.
    let wide = dir.path().join("wide.png");
    image::GrayImage::from_fn(5000, 20, |x, y| {
        image::Luma([((x * 7 + y * 13) % 256) as u8])
    })
    .save(&wide)
    .unwrap();
    let out = dir.path().join("tb");
    assert_ok(&export16(&["--image", &s(&wide), "--out", &s(&out)]));
    let text = assert_ok(&harris(&[
        "power",
        &s(&wide),
        "--size",
        "16x12",
        "--level",
        "rtl",
        "--engine",
        "rtl",
        "--json",
    ]));
    assert!(text.contains("\"width\":16"), "{text}");
    // ... and refused when it is simulated as it is.
    assert_clean_failure(
        &harris(&["power", &s(&wide), "--level", "rtl"]),
        "at most 4096",
    );
}

// Case 5: every unbounded input is bounded, and says its bound.
#[test]
fn gaps_and_epsilon_are_bounded() {
    let dir = tempfile::tempdir().unwrap();
    for gaps in ["0.99999", "0.91", "1", "-0.1", "nan", "inf"] {
        let out = export16(&[&format!("--gaps={gaps}"), "--out", &s(dir.path())]);
        assert_clean_failure(&out, "0 ..= 0.9");
    }
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 0);
    assert_ok(&export16(&["--gaps", "0.9", "--out", &s(dir.path())]));
    for eps in ["inf", "1e9", "16.5", "nan", "0", "-1"] {
        let out = harris(&[
            "eval",
            "--dataset",
            "/nonexistent",
            &format!("--epsilon={eps}"),
        ]);
        assert_clean_failure(&out, "0 < epsilon <= 16");
    }
}

/// `eval` of the set `toy` of `data` at its native size, without power.
fn eval_toy(data: &Path, extra: &[&str]) -> Output {
    let d = s(data);
    let mut args = vec![
        "eval",
        "--dataset",
        &d,
        "--sets",
        "toy",
        "--size",
        "native",
        "--no-power",
    ];
    args.extend_from_slice(extra);
    harris(&args)
}

/// A set `toy` of six 24 x 20 images (the noise fixture, each shifted one
/// pixel further right) with their shift homographies, in `dir/data`.
fn toy_dataset(dir: &Path) -> PathBuf {
    let data = dir.join("data");
    let set = data.join("toy");
    std::fs::create_dir_all(&set).unwrap();
    let noise = image::open(fixture("noise.png")).unwrap().to_luma8();
    for n in 1..=6u32 {
        let img = image::GrayImage::from_fn(24, 20, |x, y| {
            *noise.get_pixel((x + 6 - n) % noise.width(), y % noise.height())
        });
        img.save(set.join(format!("img{n}.png"))).unwrap();
        if n > 1 {
            std::fs::write(
                set.join(format!("H1to{n}p")),
                format!("1 0 {}\n0 1 0\n0 0 1\n", n - 1),
            )
            .unwrap();
        }
    }
    data
}

// Case 10: set names are plain and counted once; the report checks every
// file before writing any.
#[test]
fn eval_set_names_are_plain_and_the_report_writes_all_or_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let data = toy_dataset(dir.path());
    let d = s(&data);
    let report = dir.path().join("report");
    let r = s(&report);
    let base = [
        "eval",
        "--dataset",
        &d,
        "--size",
        "native",
        "--no-power",
        "--threshold",
        "1000",
    ];
    let twice: Vec<&str> = base
        .iter()
        .copied()
        .chain(["--sets", "toy,toy", "--json"])
        .collect();
    let once: Vec<&str> = base
        .iter()
        .copied()
        .chain(["--sets", "toy", "--json"])
        .collect();
    let json_twice: serde_json::Value = serde_json::from_str(&assert_ok(&harris(&twice))).unwrap();
    let json_once: serde_json::Value = serde_json::from_str(&assert_ok(&harris(&once))).unwrap();
    assert_eq!(json_twice, json_once);
    assert_eq!(json_once["results"].as_array().unwrap().len(), 1);
    for bad in ["../data/toy", "toy/", ".", "", "a b"] {
        let sets = format!("--sets={bad}");
        let args: Vec<&str> = base
            .iter()
            .copied()
            .chain([sets.as_str(), "--report", &r])
            .collect();
        assert_clean_failure(&harris(&args), "plain name");
    }
    assert!(!report.exists());
    let with_report: Vec<&str> = base
        .iter()
        .copied()
        .chain(["--sets", "toy,toy", "--report", &r])
        .collect();
    assert_ok(&harris(&with_report));
    let written = snapshot(&report);
    let names: Vec<&str> = written.iter().map(|(n, _)| n.as_str()).collect();
    assert_eq!(
        names,
        ["pruning-toy.png", "repeatability-t1000.png", "report.md"]
    );
    // One file of the report in the way: nothing at all is written.
    std::fs::remove_dir_all(&report).unwrap();
    std::fs::create_dir(&report).unwrap();
    std::fs::write(report.join("pruning-toy.png"), b"mine").unwrap();
    let before = snapshot(&report);
    assert_clean_failure(&harris(&with_report), "pruning-toy.png exists already");
    assert_eq!(snapshot(&report), before);
}

// Cases 13 and 14: pin maps with two ports on a pin, or a pin value that
// is not a pin name, are refused.
#[test]
fn pin_maps_are_checked_before_they_reach_the_tcl() {
    let dir = tempfile::tempdir().unwrap();
    let pins = dir.path().join("pins.toml");
    let out = s(&dir.path().join("out"));
    let export = |text: &str| {
        std::fs::write(&pins, text).unwrap();
        export16(&["--pins", &s(&pins), "--evaluation", "--out", &out])
    };
    assert_clean_failure(
        &export("[pins]\nclock = \"PIN_M9\"\nreset = \"PIN_M9\"\n"),
        "clock and reset are both on PIN_M9",
    );
    for bad in [
        r#"PIN_M9\nset_location_assignment PIN_A1 -to reset"#,
        "[exec rm -rf x]",
        "PIN_m9",
        "PIN_M",
        "PIN_ABC1",
        "PIN_M09",
        "M9",
        "PIN_M9 ",
    ] {
        let out = export(&format!("[pins]\nclock = \"{bad}\"\n"));
        assert_clean_failure(&out, "is not a pin name");
    }
    let out = export("io_standard = \"3.3-V LVTTL\\n[x]\"\n[pins]\nclock = \"PIN_M9\"\n");
    assert_clean_failure(&out, "is not an I/O standard name");
    assert!(!dir.path().join("out").exists());
    assert_ok(&export(
        "[pins]\nclock = \"PIN_AB22\"\nreset = \"PIN_M9\"\n",
    ));
    let qsf = std::fs::read_to_string(dir.path().join("out/harris_conventional.qsf")).unwrap();
    assert!(
        qsf.contains("set_location_assignment PIN_AB22 -to clock"),
        "{qsf}"
    );
}

/// An 8 x 8 CMYK TIFF with an alpha channel (five samples a pixel, which
/// `image` does not decode), uncompressed, little-endian.
fn cmyka_tiff() -> Vec<u8> {
    let (w, h) = (8u32, 8u32);
    let entries: [(u16, u16, u32, u32); 10] = [
        (256, 4, 1, w),         // ImageWidth
        (257, 4, 1, h),         // ImageLength
        (258, 3, 5, 0),         // BitsPerSample 8 x 5 (at offset, patched)
        (259, 3, 1, 1),         // Compression none
        (262, 3, 1, 5),         // PhotometricInterpretation separated (CMYK)
        (273, 4, 1, 0),         // StripOffsets (patched)
        (277, 3, 1, 5),         // SamplesPerPixel
        (278, 4, 1, h),         // RowsPerStrip
        (279, 4, 1, w * h * 5), // StripByteCounts
        (284, 3, 1, 1),         // PlanarConfiguration chunky
    ];
    let ifd_len = 2 + entries.len() * 12 + 4;
    let bits_at = 8 + ifd_len as u32;
    let data_at = bits_at + 10;
    let mut t = b"II*\0".to_vec();
    t.extend(8u32.to_le_bytes());
    t.extend((entries.len() as u16).to_le_bytes());
    for (tag, kind, count, value) in entries {
        let value = match tag {
            258 => bits_at,
            273 => data_at,
            _ => value,
        };
        t.extend(tag.to_le_bytes());
        t.extend(kind.to_le_bytes());
        t.extend(count.to_le_bytes());
        if kind == 3 && count == 1 {
            t.extend((value as u16).to_le_bytes());
            t.extend([0, 0]);
        } else {
            t.extend(value.to_le_bytes());
        }
    }
    t.extend(0u32.to_le_bytes());
    for _ in 0..5 {
        t.extend(8u16.to_le_bytes());
    }
    t.extend((0..w * h * 5).map(|i| (i * 37 % 256) as u8));
    t
}

// Cases 15 and 16: unsupported colour types and no command at all.
#[test]
fn messages_name_the_file_and_the_usage_is_formatted() {
    let dir = tempfile::tempdir().unwrap();
    let tiff = dir.path().join("cmyka.tif");
    std::fs::write(&tiff, cmyka_tiff()).unwrap();
    let out = harris(&["detect", &s(&tiff)]);
    assert_clean_failure(&out, "colour type is not supported");
    assert!(String::from_utf8_lossy(&out.stderr).contains(&s(&tiff)));
    let none = harris(&[]);
    assert_eq!(none.status.code(), Some(2));
    let err = String::from_utf8_lossy(&none.stderr);
    assert!(err.lines().count() > 5, "formatted: {err}");
    assert!(err.contains("Usage: harris-hdl"), "{err}");
    assert!(
        err.lines().any(|l| l.trim_start().starts_with("detect")),
        "{err}"
    );
    assert!(none.stdout.is_empty());
}

/// `detect --engine verilator --json` on `img` with the cache in `cache`.
fn verilator_detect(cache: &Path, img: &str) -> std::process::Child {
    bin()
        .args(["detect", img, "--engine", "verilator", "--json"])
        .env("HARRIS_HDL_CACHE", cache)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap()
}

fn finish(child: std::process::Child) -> String {
    let out = child.wait_with_output().unwrap();
    assert_ok(&out)
}

/// The simulator binaries of a cache.
fn cached_binaries(cache: &Path) -> Vec<PathBuf> {
    std::fs::read_dir(cache)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| !p.file_name().unwrap().to_string_lossy().starts_with('.'))
        .map(|p| p.join("obj/sim"))
        .collect()
}

// Cases 6 and 7: three cold-cache runs at once all succeed alike; a cut
// cache entry is rebuilt, not trusted.
#[test]
fn concurrent_cold_cache_runs_agree_and_cut_entries_are_rebuilt() {
    let cache = tempfile::tempdir().unwrap();
    let img = fixture("square.png");
    let runs: Vec<_> = (0..3)
        .map(|_| verilator_detect(cache.path(), &img))
        .collect();
    let outs: Vec<String> = runs.into_iter().map(finish).collect();
    assert_eq!(outs[0], outs[1]);
    assert_eq!(outs[0], outs[2]);
    let model = assert_ok(&harris(&["detect", &img, "--json"]));
    assert_eq!(outs[0].replace("\"verilator\"", "\"model\""), model);
    let binaries = cached_binaries(cache.path());
    assert_eq!(binaries.len(), 1, "one entry, no leftovers: {binaries:?}");
    let sim = &binaries[0];
    let full = std::fs::read(sim).unwrap();
    // Cut short, emptied: rebuilt, with the same answer.
    for cut in [full.len() / 2, 0] {
        std::fs::write(sim, &full[..cut]).unwrap();
        assert_eq!(finish(verilator_detect(cache.path(), &img)), outs[0]);
        assert_eq!(std::fs::read(sim).unwrap().len(), full.len());
    }
    let left: Vec<String> = std::fs::read_dir(cache.path())
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.contains(".build") || n.contains(".old"))
        .collect();
    assert!(left.is_empty(), "{left:?}");
}
