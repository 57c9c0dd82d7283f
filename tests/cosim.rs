//! The exported Verilog in other tools: Icarus runs the self-checking
//! testbench, Verilator lints it and runs it against the model, tclsh
//! evaluates the Quartus files, and bad export options are refused.
//! `scripts/test.sh` installs iverilog, verilator and tclsh when missing.

mod common;

use harris_hdl::design::{Arch, Design, Interface};
use harris_hdl::export::testbench::{Expected, model_events, stream_inputs};
use harris_hdl::export::verilog::{ports, verilog};
use harris_hdl::model::Image;
use std::path::Path;
use std::process::{Command, Output};

fn harris(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_harris-hdl"))
        .args(args)
        .output()
        .expect("run harris-hdl")
}

fn tool(name: &str) -> Command {
    assert!(
        Command::new(name).arg("--version").output().is_ok()
            || Command::new(name).arg("-V").output().is_ok(),
        "{name} is missing: run the tests through scripts/test.sh, which installs it"
    );
    Command::new(name)
}

fn fixture(name: &str) -> String {
    common::fixtures_dir().join(name).display().to_string()
}

fn run_ok(cmd: &mut Command) -> String {
    let out = cmd.output().expect("run");
    let text = format!(
        "{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(out.status.success(), "{cmd:?} failed:\n{text}");
    text
}

/// Exports `arch` behind `interface` for the noise fixture into `dir`.
fn export_noise(arch: Arch, interface: Interface, dir: &Path, gaps: &str) {
    let out = harris(&[
        "export",
        "--arch",
        arch.name(),
        "--interface",
        interface.name(),
        "--max-size",
        "37x23",
        "--image",
        &fixture("noise.png"),
        "--gaps",
        gaps,
        "--backpressure",
        "0.5",
        "--out",
        &dir.display().to_string(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

/// Every top: each architecture behind each interface.
fn every_top() -> Vec<Design> {
    let mut v = Vec::new();
    for interface in Interface::ALL {
        for arch in Arch::ALL {
            v.push(
                Design::with_size(arch, 37, 23)
                    .unwrap()
                    .with_interface(interface),
            );
        }
    }
    v
}

#[test]
fn icarus_runs_every_exported_testbench_to_pass() {
    // All twelve tops share one folder: each keeps its own data files.
    let dir = tempfile::tempdir().unwrap();
    for d in every_top() {
        export_noise(d.arch(), d.interface(), dir.path(), "0.3");
    }
    for d in every_top() {
        let (arch, top) = (d.label(), d.module_name());
        let log = run_ok(
            tool("iverilog")
                .current_dir(dir.path())
                .args(["-Wall", "-o", "tb.vvp"])
                .arg(format!("tb_{top}.v"))
                .arg(format!("{top}.v")),
        );
        assert!(!log.contains("warning"), "{arch}: iverilog -Wall: {log}");
        let out = run_ok(tool("vvp").current_dir(dir.path()).args(["-n", "tb.vvp"]));
        assert!(out.contains("PASS: "), "{arch}: {out}");
    }
    for d in every_top() {
        // The testbench can fail: one wrong expected score is caught.
        let (arch, top) = (d.label(), d.module_name());
        let expected = dir.path().join(format!("expected_{top}.hex"));
        let text = std::fs::read_to_string(&expected).unwrap();
        let mut lines: Vec<String> = text.lines().map(String::from).collect();
        // A corner: kind 1 (raw) or bit 95 clear (wrapped).
        let corner = lines
            .iter_mut()
            .find(|l| {
                l.starts_with(if d.interface() == Interface::Raw {
                    "01"
                } else {
                    "0"
                })
            })
            .expect("a corner event");
        let flipped = if corner.ends_with('0') { '1' } else { '0' };
        corner.pop();
        corner.push(flipped);
        std::fs::write(&expected, lines.join("\n") + "\n").unwrap();
        run_ok(
            tool("iverilog")
                .current_dir(dir.path())
                .args(["-o", "tb.vvp"])
                .arg(format!("tb_{top}.v"))
                .arg(format!("{top}.v")),
        );
        let out = run_ok(tool("vvp").current_dir(dir.path()).args(["-n", "tb.vvp"]));
        assert!(
            out.contains("FAIL") && !out.contains("PASS"),
            "{arch}: {out}"
        );
    }
}

#[test]
fn verilator_lints_every_top_with_only_the_stated_waivers() {
    let waivers = Path::new(env!("CARGO_MANIFEST_DIR")).join("synth/verilator.vlt");
    for d in every_top() {
        let (arch, top) = (d.label(), d.module_name());
        let dir = tempfile::tempdir().unwrap();
        let v = dir.path().join(format!("{top}.v"));
        std::fs::write(&v, verilog(&d)).unwrap();
        let log = run_ok(
            tool("verilator")
                .args(["--lint-only", "-Wall", "--top-module", top])
                .arg(&waivers)
                .arg(&v),
        );
        assert!(!log.contains("%Warning"), "{arch}:\n{log}");
    }
}

#[test]
fn verilator_matches_the_model_with_gaps_and_two_frames() {
    let noise = common::fixture("noise.png");
    let camera = common::fixture("camera-160x120.png");
    for img in [&noise, &camera] {
        for arch in Arch::ALL {
            let design = Design::with_size(arch, img.width, img.height).unwrap();
            let binary = harris_hdl::verilator::build(&design).unwrap();
            let frames: Vec<&Image> = vec![img, img];
            let inputs = stream_inputs(&design, &frames, 1_000_000, 0.25, 7);
            let got = harris_hdl::verilator::run(&binary, &design, &inputs, 1_000_000).unwrap();
            assert_eq!(got.clocks as usize, inputs.len() + design.drain_clocks());
            let mut events = Vec::new();
            for f in got.frames {
                events.extend(f.corners.into_iter().map(Expected::Corner));
                events.push(Expected::FrameDone(f.pruning));
            }
            assert_eq!(
                events,
                model_events(&design, &frames, 1_000_000),
                "{arch:?} {} x {}",
                img.width,
                img.height
            );
        }
    }
}

#[test]
fn quartus_files_evaluate_in_tclsh() {
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/tcl/check_project.tcl");
    for arch in Arch::ALL {
        let dir = tempfile::tempdir().unwrap();
        let d = dir.path().display().to_string();
        let out = harris(&[
            "export",
            "--arch",
            arch.name(),
            "--max-size",
            "37x23",
            "--clock-mhz",
            "80",
            "--out",
            &d,
        ]);
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let top = arch.module_name();
        let v = std::fs::read_to_string(dir.path().join(format!("{top}.v"))).unwrap();
        let ports = ports(&v, top);
        let names: Vec<&str> = ports.iter().map(|p| p.name.as_str()).collect();
        assert!(
            names.starts_with(&[
                "clock",
                "reset",
                "pixel",
                "pixel_valid",
                "sof",
                "threshold",
                "width",
                "height",
                "prune_num",
                "event_ready",
                "pixel_ready",
                "event_valid",
                "event_eof"
            ]),
            "{names:?}"
        );
        assert!(names.contains(&"event_pruned"));
        let bits: Vec<String> = ports.iter().flat_map(|p| p.bits()).collect();
        let mut cmd = tool("tclsh");
        cmd.arg(&script)
            .arg(dir.path().join(format!("{top}.qsf")))
            .arg(dir.path().join(format!("{top}.sdc")))
            .arg(top)
            .arg("12.5")
            .args(&bits);
        let log = run_ok(&mut cmd);
        assert!(log.contains("OK: "), "{log}");
        // Board mode: a complete pin map gives locations to every bit.
        let pins = dir.path().join("board.toml");
        let mut map = String::from("io_standard = \"3.3-V LVTTL\"\n[pins]\n");
        for (i, b) in bits.iter().enumerate() {
            map.push_str(&format!(
                "\"{b}\" = \"PIN_{}{}\"\n",
                ["A", "B", "C", "D"][i % 4],
                i + 1
            ));
        }
        std::fs::write(&pins, map).unwrap();
        let board = dir.path().join("board");
        let out = harris(&[
            "export",
            "--arch",
            arch.name(),
            "--max-size",
            "37x23",
            "--pins",
            &pins.display().to_string(),
            "--out",
            &board.display().to_string(),
        ]);
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let qsf = std::fs::read_to_string(board.join(format!("{top}.qsf"))).unwrap();
        assert!(
            !qsf.contains("VIRTUAL_PIN")
                && qsf.contains("set_location_assignment PIN_A1 -to clock")
        );
        let mut cmd = tool("tclsh");
        cmd.arg(&script)
            .arg(board.join(format!("{top}.qsf")))
            .arg(board.join(format!("{top}.sdc")))
            .arg(top)
            .arg("15.385")
            .args(&bits);
        run_ok(&mut cmd);
    }
}

fn assert_clean_failure(out: &Output, needle: &str) {
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success(), "should fail: {err}");
    assert_eq!(err.lines().count(), 1, "one line: {err:?}");
    assert!(err.contains(needle), "{err:?} should mention {needle:?}");
    assert!(!err.contains("panicked"));
}

/// `harris-hdl export --max-size 37x23 ARGS...`
fn export37(args: &[&str]) -> Output {
    let mut all = vec!["export", "--max-size", "37x23"];
    all.extend_from_slice(args);
    harris(&all)
}

#[test]
fn bad_export_options_get_one_line() {
    let dir = tempfile::tempdir().unwrap();
    let d = |n: &str| dir.path().join(n).display().to_string();
    assert_clean_failure(&harris(&["export", "--arch", "fancy"]), "possible values");
    assert_clean_failure(
        &harris(&["export", "--max-size", "5000x100", "--out", &d("a")]),
        "at most 4096",
    );
    assert_clean_failure(
        &harris(&["export", "--max-size", "100x5", "--out", &d("a")]),
        "at least 7 x 7",
    );
    std::fs::write(d("missing.toml"), "[pins]\nclock = \"PIN_M9\"\n").unwrap();
    assert_clean_failure(
        &export37(&["--pins", &d("missing.toml"), "--out", &d("b")]),
        "no location for reset",
    );
    std::fs::write(
        d("unknown.toml"),
        "[pins]\nclock = \"PIN_M9\"\nled = \"PIN_A1\"\n",
    )
    .unwrap();
    assert_clean_failure(
        &export37(&["--pins", &d("unknown.toml"), "--out", &d("c")]),
        "'led' is not a port",
    );
    std::fs::write(d("broken.toml"), "[pins\n").unwrap();
    assert_clean_failure(
        &export37(&["--pins", &d("broken.toml"), "--out", &d("c")]),
        "not a pin map",
    );
    std::fs::write(d("file"), "x").unwrap();
    assert_clean_failure(&export37(&["--out", &d("file/sub")]), "cannot");
    assert_clean_failure(&export37(&["--clock-mhz=-3", "--out", &d("e")]), "clock");
    // A file of the user's in the output folder is not replaced.
    std::fs::create_dir_all(d("mine")).unwrap();
    std::fs::write(d("mine/harris_conventional.v"), "my own work\n").unwrap();
    assert_clean_failure(&export37(&["--out", &d("mine")]), "--force");
    assert_eq!(
        std::fs::read_to_string(d("mine/harris_conventional.v")).unwrap(),
        "my own work\n"
    );
    // An earlier export is replaced.
    assert!(export37(&["--out", &d("again")]).status.success());
    assert!(export37(&["--out", &d("again")]).status.success());
}

#[test]
fn the_platform_designer_component_evaluates_in_tclsh_and_names_every_port() {
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/tcl/check_hw.tcl");
    for arch in Arch::ALL {
        let dir = tempfile::tempdir().unwrap();
        export_noise(arch, Interface::Avalon, dir.path(), "0");
        let d = Design::with_size(arch, 37, 23)
            .unwrap()
            .with_interface(Interface::Avalon);
        let top = d.module_name();
        let v = std::fs::read_to_string(dir.path().join(format!("{top}.v"))).unwrap();
        let ports: Vec<String> = ports(&v, top)
            .iter()
            .map(|p| {
                let dir = if p.input { "Input" } else { "Output" };
                format!("{}:{dir}:{}", p.name, p.width)
            })
            .collect();
        assert_eq!(ports.len(), 18, "{ports:?}");
        let mut cmd = tool("tclsh");
        cmd.arg(&script)
            .arg(dir.path().join(format!("{top}_hw.tcl")))
            .arg(top)
            .args(&ports);
        let log = run_ok(&mut cmd);
        assert!(log.contains("OK: 18 ports in 6 interfaces"), "{log}");
    }
}
