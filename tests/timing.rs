//! `harris-hdl timing`: the open ECP5 flow end to end at a small size
//! (yosys, nextpnr with two seeds, ecppack). The full-size run is the
//! README's timing table, not a test.

mod common;

#[test]
fn open_flow_routes_every_seed_and_packs_bitstreams() {
    let dir = std::env::temp_dir().join(format!("harris-hdl-timing-test-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let bits = dir.join("bits");
    let bits_arg = bits.to_str().unwrap();
    let args = [
        "timing",
        "--arch",
        "proposed-gated",
        "--max-size",
        "24x20",
        "--seeds",
        "2",
        "--json",
        "--bitstream",
        bits_arg,
    ];
    let text = common::harris_stdout(&args);
    assert_eq!(text.trim_end().lines().count(), 1, "{text}");
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    assert_eq!(
        v["tools"],
        serde_json::json!(harris_hdl::timing::PACKAGES),
        "the pinned tools"
    );
    assert_eq!(
        v["placer_timing_weight"],
        harris_hdl::timing::PLACER_TIMING_WEIGHT,
        "the placer's setting"
    );
    let r = &v["results"].as_array().unwrap()[..];
    assert_eq!(r.len(), 1);
    let r = &r[0];
    assert_eq!(r["arch"], "proposed-gated");
    assert_eq!(r["max_size"], "24x20");
    let mhz: Vec<f64> = r["seeds_mhz"]
        .as_array()
        .unwrap()
        .iter()
        .map(|m| m.as_f64().unwrap())
        .collect();
    assert_eq!(mhz.len(), 2);
    assert!(mhz.iter().all(|&m| m > 0.0), "{mhz:?}");
    assert_eq!(r["median_mhz"].as_f64().unwrap(), (mhz[0] + mhz[1]) / 2.0);
    let path = r["critical_path"].as_str().unwrap();
    assert!(path.contains(" -> ") && path.contains("ns logic"), "{path}");
    // One bitstream per seed, each an ECP5 bitstream for the part routed.
    for seed in [1, 2] {
        let bit = bits.join(format!("harris_proposed_gated-24x20-seed{seed}.bit"));
        let bytes = std::fs::read(&bit).expect("bitstream written");
        let header = String::from_utf8_lossy(&bytes[..40]);
        assert!(header.contains("LFE5U-85F-6CABGA381"), "{header}");
        assert!(bytes.len() > 1 << 20);
    }
    // A second run does not replace them: one line, a failure, the files as they were.
    std::fs::write(bits.join("harris_proposed_gated-24x20-seed1.bit"), b"mine").unwrap();
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_harris-hdl"))
        .args(args)
        .output()
        .unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(err.trim_end().lines().count(), 1, "{err}");
    assert!(err.contains("exists (--force replaces it)"), "{err}");
    assert_eq!(
        std::fs::read(bits.join("harris_proposed_gated-24x20-seed1.bit")).unwrap(),
        b"mine"
    );
    let _ = std::fs::remove_dir_all(&dir);
}
