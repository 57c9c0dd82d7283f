//! Every command's JSON output (and the export's stimulus and expected
//! events) against outputs stored in `tests/golden/`, taken with the crate
//! before its restructuring: a refactoring that changes any of them fails.
//!
//! `HARRIS_HDL_BLESS=1 cargo test --release --test golden` rewrites the
//! stored outputs; do that only when a change of output is intended, and
//! say why in the commit.

mod common;

use std::path::{Path, PathBuf};
use std::process::Command;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn golden_dir() -> PathBuf {
    root().join("tests").join("golden")
}

fn oxford() -> PathBuf {
    root().join("../shared/data/oxford-affine")
}

/// Runs the command line (in the crate's folder, where `cargo test` runs
/// the tests) and returns its stdout.
fn run(args: &[String]) -> String {
    common::harris_stdout(&args.iter().map(String::as_str).collect::<Vec<_>>())
}

/// Compares `text` with the stored output `name`, or stores it when blessing.
fn check(name: &str, text: &str) {
    let path = golden_dir().join(name);
    if std::env::var_os("HARRIS_HDL_BLESS").is_some() {
        std::fs::create_dir_all(golden_dir()).unwrap();
        std::fs::write(&path, text).unwrap();
        return;
    }
    let want = std::fs::read_to_string(&path)
        .unwrap_or_else(|e| panic!("{}: {e} (bless to create it)", path.display()));
    assert!(
        want == text,
        "{name} differs from the stored output:\n want {}\n  got {}",
        &want[..want.len().min(400)],
        &text[..text.len().min(400)]
    );
}

fn args(list: &[&str]) -> Vec<String> {
    list.iter().map(|s| s.to_string()).collect()
}

const ARCHS: [&str; 3] = ["conventional", "proposed", "proposed-exact"];

#[test]
fn detect_json_on_every_fixture() {
    for (name, _) in common::all_fixtures() {
        let path = format!("fixtures/{name}");
        let stem = name.trim_end_matches(".png");
        for arch in ARCHS {
            let mut out = run(&args(&["detect", &path, "--arch", arch, "--json"]));
            if arch != "conventional" {
                out += &run(&args(&[
                    "detect", &path, "--arch", arch, "--json", "--cold",
                ]));
            }
            out += &run(&args(&[
                "detect",
                &path,
                "--arch",
                arch,
                "--json",
                "--threshold",
                "0",
            ]));
            check(&format!("detect-{stem}-{arch}.json"), &out);
        }
    }
}

#[test]
fn eval_json_on_the_oxford_sets() {
    let dataset = oxford().display().to_string();
    check(
        "eval-oxford-640x480.json",
        &run(&args(&["eval", "--dataset", &dataset, "--json"])),
    );
    check(
        "eval-oxford-320x240.json",
        &run(&args(&[
            "eval",
            "--dataset",
            &dataset,
            "--json",
            "--size",
            "320x240",
            "--threshold",
            "500000",
            "--epsilon",
            "1.5",
        ])),
    );
}

#[test]
fn power_json_native_rtl() {
    check(
        "power-checker-rtl.json",
        &run(&args(&[
            "power",
            "fixtures/checker.png",
            "--all",
            "--engine",
            "rtl",
            "--level",
            "rtl",
            "--json",
        ])),
    );
}

/// The export's testbench data (the Verilog itself may change its inner
/// structure; its behaviour is checked by `tests/cosim.rs`).
#[test]
fn export_testbench_data() {
    for arch in ARCHS {
        let dir = tempfile::tempdir().unwrap();
        let out = dir.path().display().to_string();
        run(&args(&[
            "export",
            "--arch",
            arch,
            "--max-size",
            "24x16",
            "--image",
            "fixtures/noise.png",
            "--gaps",
            "0.3",
            "--frames",
            "3",
            "--out",
            &out,
        ]));
        let data = |stem: &str| -> String {
            let found: Vec<PathBuf> = std::fs::read_dir(dir.path())
                .unwrap()
                .map(|e| e.unwrap().path())
                .filter(|p| {
                    p.file_name()
                        .and_then(|n| n.to_str())
                        .is_some_and(|n| n.starts_with(stem) && n.ends_with(".hex"))
                })
                .collect();
            assert_eq!(found.len(), 1, "one {stem} file in {found:?}");
            hex_body(&found[0])
        };
        check(&format!("export-{arch}-stimulus.hex"), &data("stimulus"));
        check(&format!("export-{arch}-expected.hex"), &data("expected"));
    }
}

/// A hex file without its first line (the generator's mark, which names
/// the export).
fn hex_body(path: &Path) -> String {
    let text = std::fs::read_to_string(path).unwrap();
    text.split_once('\n')
        .map_or(text.clone(), |(_, b)| b.to_string())
}

#[test]
fn area_json() {
    if Command::new("yosys").arg("-V").output().is_err() {
        panic!("yosys is not installed: scripts/test.sh installs it");
    }
    check(
        "area-32x24.json",
        &run(&args(&["area", "--all", "--max-size", "32x24", "--json"])),
    );
}
