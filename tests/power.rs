//! The power estimate: toggle counting on a circuit whose toggles are
//! known, and the floor an all-zero image gives.

mod common;

use harris_hdl::design::{Arch, Design, Fraction, Mode, RowBuffers};
use harris_hdl::model::{self, Image};
use harris_hdl::power::gate::{self, E_DSP_PIN, E_PIN, E_WIRE};
use harris_hdl::power::{self, E_CLOCK, E_DSP, E_NET, E_RAM, Engine, parse_coverage};

fn point(hier: &str, name: &str, count: u64) -> String {
    format!(
        "C '\u{1}f\u{2}t.v\u{1}l\u{2}1\u{1}page\u{2}v_toggle/m\u{1}o\u{2}{name}\u{1}h\u{2}{hier}' {count}\n"
    )
}

#[test]
fn toggles_of_a_known_circuit() {
    // A top with a stage `product` holding one multiplier and one DFF, and
    // a stage `window` holding a row buffer, as Verilator names them.
    let text = [
        point("TOP.t", "clock", 200),
        point("TOP.t", "pixel[0]", 7),
        point("TOP.t", "product__024xx__0240[0]", 5), // a stub: the child's port again
        point("TOP.t.product", "xx__0240[0]", 5),
        point("TOP.t.product", "clock", 200),
        point("TOP.t.product.mul_xx__0240", "a[0]", 3),
        point("TOP.t.product.mul_xx__0240", "p[1]", 2),
        point("TOP.t.product.xx_r__0240", "q[0]", 4),
        point("TOP.t.product.xx_r__0240", "q[1]", 0),
        point("TOP.t.window.rows__0240", "read_address[0]", 9),
        point("TOP.t.window.rows__0240", "read_clock", 200),
        "C '\u{1}page\u{2}v_line/m\u{1}o\u{2}x\u{1}h\u{2}TOP.t' 99\n".to_string(),
    ]
    .concat();
    let points = parse_coverage(&text);
    assert_eq!(points.len(), 11, "line coverage is not toggle coverage");
    assert_eq!(points[2].name, "product$xx$0[0]");
    let clocks = 100;
    let a = power::activity(Arch::Conventional, &points, clocks, 50.0).unwrap();
    let p = &a["product"];
    // 5 (the port) + 4 + 0 (the DFF's q); the stub and the clocks are not nets.
    assert_eq!(
        (p.net_toggles, p.dsp_toggles, p.ram_toggles, p.flip_flops),
        (9, 5, 0, 2)
    );
    assert_eq!(p.control_toggles, 0);
    let w = &a["row buffers and window"];
    assert_eq!((w.net_toggles, w.ram_toggles, w.flip_flops), (0, 9, 0));
    assert_eq!(a["ports"].net_toggles, 7);
    // P = E / t with t = 100 clocks at 50 MHz = 2 us.
    let e = 9.0 * E_NET + 5.0 * E_DSP + 2.0 * 100.0 * E_CLOCK;
    assert!((p.mw - e / 2e-6 * 1e3).abs() < 1e-12);
    assert!((w.mw - 9.0 * E_RAM / 2e-6 * 1e3).abs() < 1e-12);
}

#[test]
fn an_all_zero_image_is_the_floor() {
    let zero = Image::from_fn(16, 12, |_, _| 0);
    let square = common::fixture("square.png");
    let square = Image::from_fn(16, 12, |x, y| square.at(x + 8, y + 4));
    let floor = power::estimate(
        &zero,
        &Design::with_size(Arch::Conventional, 16, 12).unwrap(),
        1_000_000,
        65.0,
        Engine::Verilator,
        None,
    )
    .unwrap();
    let busy = power::estimate(
        &square,
        &Design::with_size(Arch::Conventional, 16, 12).unwrap(),
        1_000_000,
        65.0,
        Engine::Verilator,
        None,
    )
    .unwrap();
    // No pixel changes: the arithmetic stages see no data toggle at all,
    // and what is left is their clock and the stream tags they carry.
    for stage in ["gradient", "product", "smoothing", "response"] {
        let a = &floor.stages[stage];
        assert_eq!(
            (a.net_toggles, a.dsp_toggles, a.ram_toggles),
            (0, 0, 0),
            "{stage}"
        );
        assert!(a.control_toggles > 0, "{stage}");
        let seconds = floor.clocks as f64 / 65e6;
        let floor_mw = (a.flip_flops as f64 * floor.clocks as f64 * E_CLOCK
            + a.control_toggles as f64 * E_NET)
            / seconds
            * 1e3;
        assert!((a.mw - floor_mw).abs() < 1e-9, "{stage}");
        assert!(busy.stages[stage].mw > a.mw, "{stage}");
    }
    assert!(busy.total_mw > floor.total_mw);
    assert_eq!(floor.clocks, busy.clocks);
}

#[test]
fn vcd_of_the_measured_frame() {
    let dir = tempfile::tempdir().unwrap();
    let png = dir.path().join("sq.png");
    let sq = common::fixture("square.png");
    image::GrayImage::from_fn(16, 12, |x, y| {
        image::Luma([sq.at(x as usize + 8, y as usize + 4)])
    })
    .save(&png)
    .unwrap();
    let vcd = dir.path().join("harris_conventional.vcd");
    let run = |extra: &[&str]| {
        let mut args = vec![
            "power".to_string(),
            png.display().to_string(),
            "--vcd".into(),
            vcd.display().to_string(),
        ];
        args.extend(extra.iter().map(|s| s.to_string()));
        std::process::Command::new(env!("CARGO_BIN_EXE_harris-hdl"))
            .args(&args)
            .output()
            .unwrap()
    };
    let out = run(&[]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = std::fs::read_to_string(&vcd).unwrap();
    assert!(text.contains("$timescale") && text.contains("$enddefinitions"));
    for name in ["harris_conventional", "pixel_valid", "corner_valid", "nms"] {
        assert!(text.contains(name), "{name} in the VCD");
    }
    // 65 MHz: a clock is 15385 ps, two edges of it.
    assert!(
        text.contains("\n#7692\n") || text.contains("\n#7693\n"),
        "half a 65 MHz clock"
    );
    // An existing VCD stays unless --force.
    let again = run(&[]);
    assert!(!again.status.success());
    assert!(String::from_utf8_lossy(&again.stderr).contains("--force"));
    assert!(run(&["--force"]).status.success());
}

/// The square fixture cut to 16 x 12: corners, edges and flat parts.
fn small_square() -> Image {
    let square = common::fixture("square.png");
    Image::from_fn(16, 12, |x, y| square.at(x + 8, y + 4))
}

/// 40 x 30 of the camera fixture, with corners and pruned columns.
fn camera_crop() -> Image {
    let camera = common::fixture("camera-160x120.png");
    Image::from_fn(40, 30, |x, y| camera.at(x + 50, y + 40))
}

#[test]
fn native_toggles_equal_verilators() {
    // The native probe and Verilator's toggle coverage count the same
    // signals the same way, bit for bit, in every stage.
    let img = small_square();
    for arch in [Arch::Conventional, Arch::Proposed] {
        let d = Design::with_size(arch, img.width, img.height).unwrap();
        let native = power::estimate(&img, &d, 1_000_000, 65.0, Engine::Rtl, None).unwrap();
        let verilator =
            power::estimate(&img, &d, 1_000_000, 65.0, Engine::Verilator, None).unwrap();
        // One frame period is measured, whatever the architecture's latency.
        assert_eq!(native.clocks, (img.width * img.height) as u64, "{arch:?}");
        assert_eq!(native.clocks, verilator.clocks, "{arch:?}");
        assert_eq!(native.stages, verilator.stages, "{arch:?}");
        assert!(native.stages["gradient"].net_toggles > 0, "{arch:?}");
    }
}

#[test]
fn fanout_weighting_of_a_known_netlist() {
    // A top `t` with I/O buffers and one stage `product` holding a LUT,
    // flip-flops, a multiplier and port buffers, as yosys writes them in JSON.
    let netlist: serde_json::Value = serde_json::from_str(
        r#"{"modules": {
          "t": {
            "cells": {
              "product": {"type": "t$product", "connections": {"clock": [2], "x": [3]}},
              "ib": {"type": "MISTRAL_IB", "port_directions": {"PAD": "input", "O": "output"},
                     "connections": {"PAD": [10], "O": [3]}}
            },
            "netnames": {"clock": {"bits": [2]}, "pixel": {"bits": [10]}, "n_1": {"bits": [3]}}
          },
          "t$product": {
            "cells": {
              "lut": {"type": "MISTRAL_ALUT2",
                      "port_directions": {"A": "input", "B": "input", "Q": "output"},
                      "connections": {"A": [5], "B": [6], "Q": [7]}},
              "ff": {"type": "MISTRAL_FF",
                     "port_directions": {"DATAIN": "input", "CLK": "input", "ENA": "input", "Q": "output"},
                     "connections": {"DATAIN": [7], "CLK": [4], "ENA": ["1"], "Q": [5]}},
              "held": {"type": "MISTRAL_FF",
                     "port_directions": {"DATAIN": "input", "CLK": "input", "ENA": "input", "Q": "output"},
                     "connections": {"DATAIN": [7], "CLK": [4], "ENA": [11], "Q": [12]}},
              "mul": {"type": "MISTRAL_MUL9X9",
                      "port_directions": {"A": "input", "B": "input", "Y": "output"},
                      "connections": {"A": [5, 6], "B": [7, "0"], "Y": [8, 9]}},
              "in_buf": {"type": "MISTRAL_IB", "port_directions": {"PAD": "input", "O": "output"},
                     "connections": {"PAD": [13], "O": [5]}},
              "out_buf": {"type": "MISTRAL_OB", "port_directions": {"I": "input", "PAD": "output"},
                     "connections": {"I": [8], "PAD": [14]}}
            },
            "netnames": {"clock": {"bits": [4]}, "x$0": {"bits": [5, 6]}, "n_1": {"bits": [7]},
                         "alias": {"bits": [7]}, "y": {"bits": [8, 9]},
                         "en": {"bits": [11]}, "q2": {"bits": [12]},
                         "x_port": {"bits": [13]}, "y_port": {"bits": [14]},
                         "padded": {"bits": ["0", 12]}}
          }
        }}"#,
    )
    .unwrap();
    let text = [
        point("TOP.t", "clock", 20),
        point("TOP.t", "n_1", 9),
        point("TOP.t.product", "clock", 20),
        point("TOP.t.product", "x__0240[0]", 4), // `x$0`, escaped by Verilator
        point("TOP.t.product", "x__0240[1]", 6),
        point("TOP.t.product", "n_1", 3),
        point("TOP.t.product", "alias", 3), // the same net again
        point("TOP.t.product", "y[0]", 2),
        point("TOP.t.product", "y[1]", 1),
        point("TOP.t.product", "en", 5),
        // `q2` again, as bit 1 of a net whose bit 0 is a constant.
        point("TOP.t.product", "padded[0]", 0),
        point("TOP.t.product", "padded[1]", 2),
        point("TOP.t.product", "q2", 2),
        // The stage's own port buffers (yosys adds them when it
        // synthesises the stage apart): the same nets as `x$0[0]`, `y[0]`.
        point("TOP.t.product", "x_port", 4),
        point("TOP.t.product", "y_port", 2),
        // The flop the flow adds for the enable `en`: 3 enabled clocks.
        point("TOP.t.product", "hh_on_0", 3),
    ]
    .concat();
    let clocks = 10;
    let s = gate::weigh(
        Arch::Conventional,
        &netlist,
        "t",
        &parse_coverage(&text),
        clocks,
        50.0,
    )
    .unwrap();
    let p = &s["product"];
    // Driven nets: the LUT's 3, the flip-flops' 4 and 2, the product's 2 + 1;
    // the stage's port buffers add nothing (a stage boundary is no wire).
    assert_eq!(p.net_toggles, 12);
    // Logic load pins: LUT A (4) and B (6), the flip-flops' data (3 + 3),
    // the second one's enable (5); a constant enable never toggles.
    assert_eq!(p.pin_toggles, 21);
    // The always-enabled flip-flop's clock pin toggles with the clock (20);
    // the held one's only on its 3 enabled clocks, twice each.
    assert_eq!(p.clock_pin_toggles, 26);
    // Multiplier inputs: A is x (4 + 6), B the LUT output (3) and a constant.
    assert_eq!(p.dsp_pin_toggles, 13);
    assert_eq!((p.ram_pin_toggles, p.cells), (0, 4));
    // The top's input buffer drives the design's input net; I/O is not a cell.
    assert_eq!((s["ports"].net_toggles, s["ports"].cells), (9, 0));
    // Where it goes, in femtojoules: each net's driver (5) and load pins (3,
    // or 60 at the multiplier), each register's clock pins under its output.
    let by: Vec<(&str, u64)> = p.signals.iter().map(|s| (s.name.as_str(), s.fj)).collect();
    assert_eq!(
        by,
        [
            ("product: x$0", 12 + 18 + 20 + 600),
            ("product: n_1", 15 + 9 + 9 + 180), // the shorter of its two names
            ("product: x$0 (clock)", 60),
            ("product: q2 (clock)", 18),
            ("product: en", 15),
            ("product: y", 15),
            ("product: q2", 10),
        ]
    );
    assert_eq!(
        by.iter().map(|s| s.1).sum::<u64>(),
        12 * 5 + 47 * 3 + 13 * 60
    );
    let ports: Vec<(&str, u64)> = s["ports"]
        .signals
        .iter()
        .map(|s| (s.name.as_str(), s.fj))
        .collect();
    assert_eq!(ports, [("top: n_1", 45)]);
    let e = 12.0 * E_WIRE + 47.0 * E_PIN + 13.0 * E_DSP_PIN;
    // 10 clocks at 50 MHz = 0.2 us.
    assert!((p.mw - e / 0.2e-6 * 1e3).abs() < 1e-12);
}

#[test]
fn gate_level_netlist_of_each_top() {
    // The netlist must find the model's corners (gate::estimate refuses a
    // figure otherwise), and an all-zero image leaves the arithmetic
    // stages' nets still while a busy one moves them. (Each netlist is
    // another test's too: the conventional one the VCD test's, the
    // exact-mode one the gated test's.)
    for (arch, busy) in [
        (Arch::Conventional, small_square()),
        (Arch::ProposedExact, camera_crop()),
    ] {
        let zero = Image::from_fn(busy.width, busy.height, |_, _| 0);
        let d = Design::with_size(arch, busy.width, busy.height).unwrap();
        let b = gate::estimate(&busy, &d, 1_000_000, 65.0, true).unwrap();
        let z = gate::estimate(&zero, &d, 1_000_000, 65.0, false).unwrap();
        assert_eq!(b.clocks, z.clocks);
        // The breakdown by signal accounts for each stage's energy exactly,
        // and names the registers of the exported Verilog.
        for (stage, s) in &b.stages {
            let fj = gate::FJ_WIRE * s.net_toggles
                + gate::FJ_PIN * (s.pin_toggles + s.clock_pin_toggles)
                + gate::FJ_DSP_PIN * s.dsp_pin_toggles
                + gate::FJ_RAM_PIN * s.ram_pin_toggles;
            assert_eq!(
                s.signals.iter().map(|p| p.fj).sum::<u64>(),
                fj,
                "{arch:?} {stage}"
            );
            assert!(z.stages[stage].signals.is_empty());
        }
        let product = &b.stages["product"].signals;
        assert!(product.windows(2).all(|w| w[0].fj >= w[1].fj));
        assert!(
            product.iter().any(|p| p.name.ends_with(".q (clock)")),
            "{product:?}"
        );
        for stage in ["gradient", "product", "smoothing", "response"] {
            assert!(
                b.stages[stage].net_toggles > z.stages[stage].net_toggles,
                "{arch:?} {stage}"
            );
            assert!(b.stages[stage].cells > 0, "{arch:?} {stage}");
            assert_eq!(
                b.stages[stage].dsp_pin_toggles > 0,
                matches!(stage, "product" | "response"),
                "{arch:?} {stage}"
            );
        }
        assert!(b.total_mw > z.total_mw, "{arch:?}");
    }
}

#[test]
fn every_instance_has_a_declared_stage_and_every_declared_part_exists() {
    // The stage tables are the structure's own: each top names its fields
    // (`STAGES`) and each stage its non-data parts (`PARTS`). An instance
    // missing from them is an error in `classify`; a declared part that no
    // instance has (a field renamed) fails here.
    let img = small_square();
    for arch in Arch::ALL {
        let d = Design::with_size(arch, img.width, img.height).unwrap();
        let (points, _) = power::native_toggles(&img, &d, 1_000_000).unwrap();
        let top = format!("TOP.{}", d.module_name());
        let paths: std::collections::BTreeSet<Vec<String>> = points
            .iter()
            .map(|p| {
                p.hier
                    .strip_prefix(&top)
                    .unwrap()
                    .split('.')
                    .filter(|s| !s.is_empty())
                    .map(|s| s.split('$').next().unwrap().to_string())
                    .collect()
            })
            .collect();
        for path in &paths {
            let path: Vec<&str> = path.iter().map(String::as_str).collect();
            power::classify(arch, &path).unwrap();
        }
        for m in harris_hdl::top::stages(arch) {
            assert!(
                paths
                    .iter()
                    .any(|p| p.first().is_some_and(|f| f == m.field)),
                "{arch:?}: no instance {}",
                m.field
            );
            for (part, _) in m.parts {
                assert!(
                    paths
                        .iter()
                        .any(|p| p.len() > 1 && p[0] == m.field && p[1] == *part),
                    "{arch:?}: no instance {}.{part}",
                    m.field
                );
            }
        }
    }
}

#[test]
fn gated_and_zero_hold_netlists_hold_their_stages() {
    // The same corners (gate::estimate checks them against the model), and
    // in the gated netlist and exact mode's (its zero holds) the held
    // stages' registers are clocked on fewer clocks than the conventional
    // top's, which has no holds, and cost less.
    let img = camera_crop();
    let run = |arch| {
        let d = Design::with_size(arch, img.width, img.height).unwrap();
        gate::estimate(&img, &d, 1_000_000, 65.0, false).unwrap()
    };
    let conventional = run(Arch::Conventional);
    for arch in [Arch::ProposedExact, Arch::ProposedGated] {
        let held = run(arch);
        assert_eq!(held.clocks, conventional.clocks);
        for stage in ["product", "smoothing", "response"] {
            let (h, c) = (&held.stages[stage], &conventional.stages[stage]);
            assert!(
                h.clock_pin_toggles < c.clock_pin_toggles,
                "{arch:?} {stage}"
            );
            assert!(
                h.mw < c.mw,
                "{arch:?} {stage}: {} mW, {} conventional",
                h.mw,
                c.mw
            );
        }
        assert!(held.total_mw < conventional.total_mw, "{arch:?}");
    }
}

#[test]
fn register_build_netlist_finds_the_models_corners_without_block_ram() {
    // The register build as yosys synthesises it (its row buffers and NMS
    // score rows from flip-flops): gate::estimate checks its corners
    // against the model, and neither stage has a block-RAM pin left.
    let camera = common::fixture("camera-160x120.png");
    let img = Image::from_fn(24, 20, |x, y| camera.at(x + 60, y + 45));
    let d = Design::with_size(Arch::Proposed, img.width, img.height)
        .unwrap()
        .with_row_buffers(RowBuffers::Registers);
    // Steady state: the second frame uses the first one's maximum q.
    let first = model::proposed::detect_frame(&img, 1_000_000, 0, Mode::Paper, Fraction::default());
    let second = model::proposed::detect_frame(
        &img,
        1_000_000,
        first.pruning.frame_max,
        Mode::Paper,
        Fraction::default(),
    );
    assert!(!second.corners.is_empty() && second.pruning.pruned > 0);
    let r = gate::estimate(&img, &d, 1_000_000, 65.0, false).unwrap();
    for stage in ["row buffers and window", "nms"] {
        let s = &r.stages[stage];
        assert_eq!(s.ram_pin_toggles, 0, "{stage}");
        assert!(s.clock_pin_toggles > 0 && s.mw > 0.0, "{stage}");
    }
    // The four pixel rows alone are 4 x 24 x 8 flip-flops.
    assert!(r.stages["row buffers and window"].cells >= 4 * 24 * 8);
}
