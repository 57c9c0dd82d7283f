//! The power estimate: toggle counting on a circuit whose toggles are
//! known, and the floor an all-zero image gives.

mod common;

use harris_hdl::detect::Arch;
use harris_hdl::model::Image;
use harris_hdl::power::{self, E_CLOCK, E_DSP, E_NET, E_RAM, parse_coverage};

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
    let a = power::activity(&points, clocks, 50.0);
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
    let floor = power::estimate(&zero, Arch::Conventional, 1_000_000, 65.0).unwrap();
    let busy = power::estimate(&square, Arch::Conventional, 1_000_000, 65.0).unwrap();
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
