//! `harris-hdl area`: yosys synthesis of every architecture for Cyclone V.

use harris_hdl::area::parse_stat;
mod common;

#[test]
fn alm_estimate_follows_the_packing_rule() {
    let stat = "\
   Number of cells:               3184
     MISTRAL_ALUT2                 112
     MISTRAL_ALUT3                 414
     MISTRAL_ALUT4                 150
     MISTRAL_ALUT5                 244
     MISTRAL_ALUT6                  90
     MISTRAL_ALUT_ARITH            495
     MISTRAL_FF                   1554
     MISTRAL_M10K                   12
     MISTRAL_MUL18X18                3
     MISTRAL_MUL9X9                  9
";
    let a = parse_stat("conventional", stat);
    // 90 + ceil((112 + 414 + 150 + 244 + 495) / 2) = 798 > ceil(1554 / 4) = 389.
    assert_eq!(a.alm_estimate, 798);
    assert_eq!((a.luts, a.ffs, a.m10k), (1505, 1554, 12));
    // Three 9x9 per DSP block, two 18x18: 3 + 2.
    assert_eq!(a.dsp, 5);
    let ff_bound = parse_stat("x", "     MISTRAL_ALUT6 1\n     MISTRAL_FF 9\n");
    assert_eq!(ff_bound.alm_estimate, 3);
}

#[test]
fn area_of_every_architecture_as_json() {
    let text = area_stdout(&["--all", "--json", "--max-size", "640x23"]);
    assert_eq!(text.trim_end().lines().count(), 1);
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    let r = v["results"].as_array().unwrap();
    let archs: Vec<&str> = r.iter().map(|x| x["arch"].as_str().unwrap()).collect();
    assert_eq!(
        archs,
        [
            "conventional",
            "proposed",
            "proposed-exact",
            "proposed-gated"
        ]
    );
    for x in r {
        // Row buffers 640 deep became block RAM: 4 pixel rows (one M10K
        // each) and 2 score rows of 32 bits (4 M10K each); yosys folds the
        // event FIFO's output register into its memory, which then takes
        // M10K too (32 records of 57 to 136 bits: two to four).
        let m10k = x["m10k"].as_u64().unwrap();
        assert!((14..=16).contains(&m10k), "{x}");
        assert!(x["dsp"].as_u64().unwrap() >= 5, "{x}");
        assert!(x["alm_estimate"].as_u64().unwrap() > 300, "{x}");
        for key in ["luts", "ffs", "cells"] {
            assert!(x.get(key).is_some());
        }
    }
    // NCDZP and RPG cost logic.
    assert!(r[1]["luts"].as_u64() > r[0]["luts"].as_u64());
}

#[test]
fn the_register_build_puts_the_row_buffers_into_flip_flops() {
    let area = |rows: &str| -> serde_json::Value {
        let text = area_stdout(&["--json", "--max-size", "32x23", "--row-buffers", rows]);
        serde_json::from_str::<serde_json::Value>(&text).unwrap()["results"][0].clone()
    };
    let (bram, regs) = (area("bram"), area("registers"));
    let ffs = |v: &serde_json::Value| v["ffs"].as_u64().unwrap();
    // Four pixel rows of 8 bits and two score rows of 32, 32 words each.
    let bits = 32 * (4 * 8 + 2 * 32);
    assert!(ffs(&regs) >= ffs(&bram) + bits, "{bram} {regs}");
    assert!(
        regs["m10k"].as_u64() <= bram["m10k"].as_u64(),
        "{bram} {regs}"
    );
}

#[test]
fn by_stage_the_proposed_tops_add_ncdzp_and_rpg_to_the_same_stages() {
    let text = area_stdout(&["--all", "--json", "--max-size", "32x23", "--by-stage"]);
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    let r = v["results"].as_array().unwrap();
    let stages = |x: &serde_json::Value| x["stages"].as_object().unwrap().clone();
    let conv = stages(&r[0]);
    for x in r {
        let s = stages(x);
        // The top's figures are its stages' sums.
        for key in ["alm_estimate", "luts", "ffs", "m10k", "dsp"] {
            let sum: u64 = s.values().map(|st| st[key].as_u64().unwrap()).sum();
            assert_eq!(x[key].as_u64().unwrap(), sum, "{key} of {}", x["arch"]);
        }
        let proposed = x["arch"] != "conventional";
        for extra in ["ncdzp", "rpg"] {
            assert_eq!(s.contains_key(extra), proposed, "{extra} in {}", x["arch"]);
        }
        // Each stage they share is the same Verilog, synthesised on its
        // own: the same cells in every top (harris_hdl::area::synth_apart).
        for (name, c) in &conv {
            if !["control", "top"].contains(&name.as_str()) {
                assert_eq!(&s[name], c, "{name} of {}", x["arch"]);
            }
        }
    }
}

/// `harris-hdl area ARGS...`: its standard output, the run successful.
fn area_stdout(args: &[&str]) -> String {
    common::harris_stdout(&[&["area"], args].concat())
}

#[test]
fn a_stage_that_tops_share_is_synthesised_once() {
    let cache = tempfile::tempdir().unwrap();
    let run = |arch: &str| -> (serde_json::Value, usize) {
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_harris-hdl"))
            .args([
                "area",
                "--arch",
                arch,
                "--json",
                "--max-size",
                "24x20",
                "--by-stage",
            ])
            .env("HARRIS_HDL_CACHE", cache.path())
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let entries = std::fs::read_dir(cache.path())
            .unwrap()
            .filter(|e| {
                let name = e.as_ref().unwrap().file_name();
                name.to_string_lossy().starts_with("yosys-")
            })
            .count();
        (serde_json::from_slice(&out.stdout).unwrap(), entries)
    };
    let (_, conventional) = run("conventional");
    let (proposed, both) = run("proposed");
    // The proposed top's own parts: NCDZP, its lookahead and held column,
    // RPG, the holds, its frame counter, its event FIFO, its tag count and
    // the top; every other stage is the conventional top's netlist.
    assert!(both - conventional <= 9, "{conventional} then {both}");
    assert!(both < 2 * conventional, "{conventional} then {both}");
    // Again from the cache: the same figures, nothing new synthesised.
    let (again, entries) = run("proposed");
    assert_eq!((again, entries), (proposed, both));
}
