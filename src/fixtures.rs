//! The synthetic test images of `fixtures/`, made by code so that tests can
//! check the files and anyone can regenerate them
//! (`cargo run --example make_fixtures`).

use crate::model::Image;

/// Name and image of every synthetic fixture.
pub fn synthetic() -> Vec<(&'static str, Image)> {
    let mut noise_state = 0x2545_f491_4f6c_dd1du64;
    let noise: Vec<u8> = (0..37 * 23)
        .map(|_| {
            noise_state ^= noise_state << 13;
            noise_state ^= noise_state >> 7;
            noise_state ^= noise_state << 17;
            (noise_state >> 24) as u8
        })
        .collect();
    vec![
        ("flat", Image::from_fn(32, 24, |_, _| 128)),
        (
            "step",
            Image::from_fn(32, 24, |x, _| if x < 16 { 0 } else { 255 }),
        ),
        (
            "square",
            Image::from_fn(32, 24, |x, y| {
                if (11..21).contains(&x) && (8..16).contains(&y) {
                    230
                } else {
                    20
                }
            }),
        ),
        (
            "checker",
            Image::from_fn(
                32,
                24,
                |x, y| {
                    if (x / 4 + y / 4) % 2 == 0 { 0 } else { 255 }
                },
            ),
        ),
        (
            "dot",
            Image::from_fn(15, 15, |x, y| if (x, y) == (7, 7) { 255 } else { 0 }),
        ),
        ("noise", Image::new(37, 23, noise).expect("size")),
        (
            "smallest",
            Image::from_fn(7, 7, |x, y| if x >= 3 && y >= 3 { 255 } else { 0 }),
        ),
    ]
}
