//! The fixture files are what their generator makes, and documented.

mod common;

#[test]
fn synthetic_fixtures_match_their_generator() {
    for (name, img) in harris_hdl::fixtures::synthetic() {
        let on_disk = common::fixture(&format!("{name}.png"));
        assert_eq!(
            on_disk, img,
            "fixtures/{name}.png: regenerate with `cargo run --example make_fixtures`"
        );
    }
}

#[test]
fn every_fixture_has_its_origin_noted() {
    let readme = std::fs::read_to_string(common::fixtures_dir().join("README.md")).unwrap();
    for (name, _) in common::all_fixtures() {
        assert!(
            readme.contains(&name),
            "fixtures/README.md says nothing of {name}"
        );
    }
}
