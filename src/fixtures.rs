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
        ("scene-1920x1080", scene(1920, 1080)),
    ]
}

/// A `width x height` scene for full-HD runs: a shaded background, a
/// checkerboard calibration target, rows of blocks and triangles of many
/// contrasts (corners), discs (edges, no corners), and a noisy patch
/// (many weak responses); deterministic, own work (CC0).
pub fn scene(width: usize, height: usize) -> Image {
    let mut state = 0x9e37_79b9_7f4a_7c15u64;
    let mut next = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        state
    };
    // Blocks: (x, y, w, h, value); triangles: (x, y, size, value).
    let blocks: Vec<[usize; 5]> = (0..60)
        .map(|i| {
            let r = next();
            [
                40 + (i % 12) * 150 + (r % 40) as usize,
                560 + (i / 12) * 95 + (r >> 8) as usize % 20,
                30 + (r >> 16) as usize % 80,
                20 + (r >> 24) as usize % 60,
                (r >> 32) as usize % 256,
            ]
        })
        .collect();
    let triangles: Vec<[usize; 4]> = (0..24)
        .map(|i| {
            let r = next();
            [
                1000 + (i % 8) * 110,
                60 + (i / 8) * 150,
                40 + (r % 60) as usize,
                (r >> 8) as usize % 256,
            ]
        })
        .collect();
    // Noise as a hash of the position (SplitMix64's finaliser).
    let noise = |x: usize, y: usize| {
        let mut z = (y * width + x) as u64 ^ 0xbf58_476d_1ce4_e5b9;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    };
    Image::from_fn(width, height, |x, y| {
        let mut v = 60 + (x * 100 / width) as i64 + (y * 40 / height) as i64;
        // Checkerboard target, 8 x 6 squares of 50 pixels.
        if (100..500).contains(&x) && (80..380).contains(&y) {
            v = if ((x - 100) / 50 + (y - 80) / 50) % 2 == 0 {
                30
            } else {
                220
            };
        }
        for &[bx, by, bw, bh, bv] in &blocks {
            if (bx..bx + bw).contains(&x) && (by..by + bh).contains(&y) {
                v = bv as i64;
            }
        }
        for &[tx, ty, size, tv] in &triangles {
            if x >= tx && y >= ty && (x - tx) + (y - ty) < size {
                v = tv as i64;
            }
        }
        for (cx, cy, r, cv) in [(1500i64, 900i64, 120i64, 200i64), (300, 900, 80, 20)] {
            let (dx, dy) = (x as i64 - cx, y as i64 - cy);
            if dx * dx + dy * dy < r * r {
                v = cv;
            }
        }
        if (1700..1900).contains(&x) && (60..260).contains(&y) {
            v = 128 + (noise(x, y) % 64) as i64 - 32;
        }
        v.clamp(0, 255) as u8
    })
}
