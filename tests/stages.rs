//! Each pipeline stage alone, simulated natively against its model kernel.
// The loops drive arrays of signals in step with arrays of values.
#![allow(clippy::needless_range_loop)]

mod common;

use common::twos;
use harris_hdl::model;
use harris_hdl::sim::Rng;
use harris_hdl::stages::arith::sign_extend;
use harris_hdl::stages::tag::{
    Flags, Recount, Slim, Tag, TagCount, flags_of, tag, tag_ends, untag,
};
use harris_hdl::stages::{gradient, nms, product, response, smoothing, window};
use rust_hdl::prelude::*;

#[test]
fn row_window_holds_the_5x3_neighbourhood_of_each_pixel() {
    let (w, h) = (12, 9);
    let mut rng = Rng::new(1);
    let img = model::Image::from_fn(w, h, |x, y| ((x * 37 + y * 91 + x * y) % 256) as u8);
    let mut uut = window::RowWindow::new(w);
    uut.connect_all();
    let mut sent = Vec::new(); // tag presented at each clock
    let mut checked = 0;
    // Two frames, so the second reads row buffers written by the first.
    let order: Vec<(usize, usize)> = (0..2 * h)
        .flat_map(|y| (0..w).map(move |x| (x, y % h)))
        .collect();
    let mut next = 0;
    let mut flush = window::LATENCY;
    // NCDZP's flush shift: the clock a row's last pixel is on the output
    // (the window moves on, and the next row's windows are unchanged).
    let mut flush_shifts = 0;
    while flush > 0 {
        if next == order.len() {
            flush -= 1;
        }
        let (t, p) = if next < order.len() && rng.chance(0.7) {
            let (x, y) = order[next];
            next += 1;
            (tag(true, x, y), img.at(x, y))
        } else {
            (tag(false, 0, 0), rng.next_u64() as u8)
        };
        uut.pixel.next = (p as u64).into();
        uut.tag_in.next = t;
        uut.flush.next = flush_shifts > 0;
        let before: Vec<u64> = uut.window.iter().map(|p| p.val().to_u64()).collect();
        sent.push(t);
        tick!(uut);
        if flush_shifts > 0 {
            flush_shifts -= 1;
            for r in 0..5 {
                for c in 0..2 {
                    assert_eq!(
                        uut.window[r * 3 + c].val().to_u64(),
                        before[r * 3 + c + 1],
                        "a flush shifts the window"
                    );
                }
            }
        }
        let out = uut.tag_out.val();
        let k = sent.len();
        // Read after the edge: a stage of latency L shows the input of L - 1 clocks ago.
        let expected = if k >= window::LATENCY {
            sent[k - window::LATENCY]
        } else {
            tag(false, 0, 0)
        };
        assert_eq!(out, expected, "tag latency");
        let (v, x, y) = untag(out);
        if v && x + 1 == w {
            flush_shifts = 1;
        }
        if v && x >= 2 && y >= 4 {
            for r in 0..5 {
                for c in 0..3 {
                    assert_eq!(
                        uut.window[r * 3 + c].val().index() as u8,
                        img.at(x - 2 + c, y - 4 + r),
                        "window row {r} col {c} at trigger ({x}, {y})"
                    );
                }
            }
            checked += 1;
        }
    }
    assert_eq!(
        checked,
        2 * (w - 2) * (h - 4),
        "every window with x >= 2, y >= 4"
    );
}

/// A tag made flags and counted back into a tag.
#[derive(LogicBlock)]
struct SlimCount {
    clock: Signal<In, Clock>,
    reset: Signal<In, bool>,
    tag_in: Signal<In, Tag>,
    tag_out: Signal<Out, Tag>,
    slim: Slim,
    count: TagCount,
}

impl Logic for SlimCount {
    #[hdl_gen]
    fn update(&mut self) {
        self.slim.tag.next = self.tag_in.val();
        self.count.clock.next = self.clock.val();
        self.count.reset.next = self.reset.val();
        self.count.flags.next = self.slim.flags.val();
        self.tag_out.next = self.count.tag.val();
    }
}

#[test]
fn slimmed_tags_count_back_to_their_positions() {
    // Rows from column x0 (0: every pixel; 2: NCDZP's columns), frames of
    // changing sizes back to back, gaps with garbage in the invalid tags,
    // frames cut short (the next starts at (x0, 0) without an end) and
    // resets between frames.
    for x0 in [0, 2] {
        let mut uut = SlimCount {
            clock: Default::default(),
            reset: Default::default(),
            tag_in: Default::default(),
            tag_out: Default::default(),
            slim: Slim::new(x0),
            count: TagCount::new(x0),
        };
        uut.connect_all();
        let mut rng = Rng::new(11 + x0 as u64);
        // The software count (tests and probes) beside the hardware's.
        let mut soft = Recount::new(x0);
        let (mut checked, mut cut, mut resets) = (0, 0, 0);
        for frame in 0..40 {
            let (w, h) = (
                7 + rng.next_u64() as usize % 6,
                7 + rng.next_u64() as usize % 5,
            );
            let stop = if frame % 5 == 3 {
                cut += 1;
                1 + rng.next_u64() as usize % ((w - x0) * h - 1)
            } else {
                (w - x0) * h
            };
            let reset = frame % 7 == 5;
            if reset {
                resets += 1;
            }
            for n in 0..stop + usize::from(reset) {
                if n == stop {
                    // A reset after the frame (or its cut).
                    uut.reset.next = true;
                    uut.tag_in.next = tag(false, 0, 0);
                    tick!(uut);
                    uut.reset.next = false;
                    soft = Recount::new(x0);
                    assert!(!untag(uut.tag_out.val()).0);
                    break;
                }
                while rng.chance(0.3) {
                    let garbage = rng.next_u64() & !1 & ((1 << 27) - 1);
                    uut.tag_in.next = garbage.into();
                    assert!(simulate(&mut uut, 1000));
                    assert!(!soft.step(uut.slim.flags.val()).0);
                    tick!(uut);
                    assert!(!untag(uut.tag_out.val()).0, "an invalid slot stays one");
                }
                let (x, y) = (x0 + n % (w - x0), n / (w - x0));
                let t = tag_ends(true, x, y, x == w - 1, x == w - 1 && y == h - 1);
                uut.tag_in.next = t;
                // The count is combinational: read it before the edge.
                assert!(simulate(&mut uut, 1000));
                assert_eq!(uut.tag_out.val(), t, "x0 {x0}, frame {frame}, ({x}, {y})");
                assert_eq!(soft.step(uut.slim.flags.val()), (true, x, y));
                tick!(uut);
                checked += 1;
            }
        }
        assert!(checked > 2000 && cut > 5 && resets > 3);
    }
}

#[test]
fn gradient_matches_model_on_random_and_extreme_windows() {
    let mut uut = gradient::Gradient::default();
    uut.connect_all();
    let mut rng = Rng::new(2);
    for n in 0..400 {
        let win: [u8; 15] = std::array::from_fn(|_| match n % 4 {
            0 => [0u8, 255][rng.next_u64() as usize % 2],
            _ => rng.next_u64() as u8,
        });
        for i in 0..15 {
            uut.window[i].next = (win[i] as u64).into();
        }
        uut.tag_in.next = flags_of(0, n % 7, n % 5, false, false);
        tick!(uut);
        {
            let p = win;
            for k in 0..3 {
                let r = k + 1;
                let (ix, iy) = model::gradient(
                    p[r * 3],
                    p[r * 3 + 2],
                    p[(r - 1) * 3 + 1],
                    p[(r + 1) * 3 + 1],
                );
                assert_eq!(uut.ix[k].val().to_u64(), twos(ix as i64, 9), "ix[{k}]");
                assert_eq!(uut.iy[k].val().to_u64(), twos(iy as i64, 9), "iy[{k}]");
            }
        }
    }
    // Full range reached: +255 and -255.
    let mut win = [0u8; 15];
    win[5] = 255; // row 1, col 2
    win[7] = 255; // row 2, col 1 (up of row 3)
    for i in 0..15 {
        uut.window[i].next = (win[i] as u64).into();
    }
    tick!(uut);
    assert_eq!(sign_extend(uut.ix[0].val().to_u64(), 9), 255);
    assert_eq!(sign_extend(uut.iy[2].val().to_u64(), 9), -255);
}

#[test]
fn product_matches_model_including_full_range_gradients() {
    let mut uut = product::Product::default();
    uut.connect_all();
    let mut rng = Rng::new(3);
    let extremes = [-255i32, 255, 0, -1, 1];
    let mut sent = Vec::new();
    for n in 0..300 {
        let pick = |rng: &mut Rng| {
            if n % 3 == 0 {
                extremes[rng.next_u64() as usize % extremes.len()]
            } else {
                (rng.next_u64() % 511) as i32 - 255
            }
        };
        let g: [(i32, i32); 3] = std::array::from_fn(|_| (pick(&mut rng), pick(&mut rng)));
        for k in 0..3 {
            uut.ix[k].next = twos(g[k].0 as i64, 9).into();
            uut.iy[k].next = twos(g[k].1 as i64, 9).into();
        }
        sent.push(g);
        tick!(uut);
        if sent.len() < product::LATENCY {
            continue;
        }
        let g = sent[sent.len() - product::LATENCY];
        for k in 0..3 {
            let (xx, yy, xy) = model::product(g[k].0, g[k].1);
            assert_eq!(uut.xx[k].val().to_u64(), xx as u64);
            assert_eq!(uut.yy[k].val().to_u64(), yy as u64);
            assert_eq!(
                sign_extend(uut.xy[k].val().to_u64(), 17),
                xy as i64,
                "{:?}",
                g[k]
            );
        }
    }
}

#[test]
fn smoothing_matches_model_with_gaps_and_negative_b() {
    let mut uut = smoothing::Smoothing::default();
    uut.connect_all();
    let mut rng = Rng::new(4);
    let mut cols: Vec<[(i32, i32, i32); 3]> = Vec::new(); // valid columns so far
    let mut sent: Vec<(bool, usize)> = Vec::new(); // (valid, columns so far)
    let mut checked = 0;
    for n in 0..600 {
        let valid = rng.chance(0.75);
        let col: [(i32, i32, i32); 3] = std::array::from_fn(|_| match n / 100 {
            // Extremes: all maximal, all most negative b.
            0 => (65025, 65025, 65025),
            1 => (65025, 65025, -65025),
            _ => {
                let (ix, iy) = (
                    (rng.next_u64() % 511) as i32 - 255,
                    (rng.next_u64() % 511) as i32 - 255,
                );
                model::product(ix, iy)
            }
        });
        for k in 0..3 {
            uut.xx[k].next = (col[k].0 as u64).into();
            uut.yy[k].next = (col[k].1 as u64).into();
            uut.xy[k].next = twos(col[k].2 as i64, 17).into();
        }
        uut.tag_in.next = Flags {
            valid,
            ..Default::default()
        };
        if valid {
            cols.push(col);
        }
        sent.push((valid, cols.len()));
        tick!(uut);
        if sent.len() >= smoothing::LATENCY {
            let (v, count) = sent[sent.len() - smoothing::LATENCY];
            assert_eq!(uut.tag_out.val().valid, v);
            if v && count >= 3 {
                let last = &cols[count - 3..count];
                let window = |f: fn(&(i32, i32, i32)) -> i32| -> [[i32; 3]; 3] {
                    std::array::from_fn(|r| std::array::from_fn(|c| f(&last[c][r])))
                };
                let a = model::smooth(&window(|p| p.0));
                let c = model::smooth(&window(|p| p.1));
                let b = model::smooth(&window(|p| p.2));
                assert_eq!(uut.a.val().to_u64(), a as u64);
                assert_eq!(uut.c.val().to_u64(), c as u64);
                assert_eq!(sign_extend(uut.b.val().to_u64(), 17), b as i64);
                checked += 1;
            }
        }
    }
    assert!(checked > 400);
}

#[test]
fn response_matches_model_threshold_and_centre_mask() {
    let mut uut = response::Response::default();
    uut.connect_all();
    let mut rng = Rng::new(5);
    let mut sent = Vec::new();
    let mut thresholds = Vec::new();
    let edges = [0i32, 1, 65024, 65025];
    for n in 0..800 {
        let (a, b, c) = if n % 4 == 0 {
            let e = |rng: &mut Rng| edges[rng.next_u64() as usize % 4];
            let sign = if rng.chance(0.5) { -1 } else { 1 };
            (e(&mut rng), sign * e(&mut rng), e(&mut rng))
        } else {
            let a = (rng.next_u64() % 65026) as i32;
            let c = (rng.next_u64() % 65026) as i32;
            let bmax = ((a as f64 * c as f64).sqrt() as i64 + 2000).min(65025);
            let b = (rng.next_u64() % (2 * bmax as u64 + 1)) as i64 - bmax;
            (a, b as i32, c)
        };
        let t = match n / 200 {
            0 => 0,
            1 => u32::MAX,
            _ => (rng.next_u64() % 200_000_000) as u32,
        };
        let (x, y) = ((rng.next_u64() % 8) as usize, (rng.next_u64() % 8) as usize);
        uut.a.next = (a as u64).into();
        uut.b.next = twos(b as i64, 17).into();
        uut.c.next = (c as u64).into();
        uut.threshold.next = (t as u64).into();
        // Each slot ends its own frame, so the next one takes a new T (the
        // stage holds T for the rest of a frame: tests/frame_size.rs).
        let sent_flags = flags_of(0, x, y, false, true);
        uut.tag_in.next = sent_flags;
        sent.push((a, b, c, x, y, sent_flags));
        thresholds.push(t);
        tick!(uut);
        let k = sent.len();
        if k >= response::LATENCY {
            let (a, b, c, x, y, sent_flags) = sent[k - response::LATENCY];
            // T is taken in the stage's third clock, a clock before its compare.
            let t = thresholds[k - response::LATENCY + 2];
            let want = if x >= 4 && y >= 4 {
                model::threshold(model::response(a, b, c), t)
            } else {
                0
            };
            assert_eq!(
                uut.score.val().to_u64(),
                want as u64,
                "a {a} b {b} c {c} T {t} at ({x}, {y})"
            );
            assert_eq!(uut.score_zero.val(), want == 0, "score_zero at ({x}, {y})");
            assert_eq!(uut.tag_out.val(), sent_flags);
        }
    }
}

/// The corner events an NMS stage gave, each with the clock it came in,
/// and the clocks of its frame ends.
type NmsOutput = (Vec<(usize, usize, u32, u64)>, Vec<u64>);

/// Records the NMS stage's corner event, if any, with the clock it came in,
/// and its frame end (`got.1`), and checks its zero holds: each register
/// held keeps the value it would have taken (the compares from the
/// `checked` clock on, once the window has shifted), counted by register
/// group in `held`.
fn collect(
    uut: &nms::Nms,
    cycle: u64,
    checked: u64,
    got: &mut NmsOutput,
    held: &mut std::collections::BTreeMap<&'static str, usize>,
) {
    if uut.frame_end.val() {
        got.1.push(cycle);
    }
    let got = &mut got.0;
    if uut.corner_valid.val() {
        got.push((
            uut.corner_x.val().index(),
            uut.corner_y.val().index(),
            uut.corner_score.val().to_u32(),
            cycle,
        ));
    }
    for (name, same) in uut.zero_holds() {
        if cycle < checked && matches!(name, "compares" | "score_r") {
            continue;
        }
        assert!(same, "clock {cycle}: the held {name} would have changed");
        *held.entry(name).or_default() += 1;
    }
}

/// Against the model on random planes with ties, a plateau and a sparse
/// plane (mostly zeros, as scores are), with gaps; the zero holds keep
/// their registers' values on every clock, and on the sparse plane each
/// register group holds on more than a third of the clocks.
#[test]
fn nms_matches_model_with_ties_gaps_and_two_frames() {
    let (w, h) = (16, 12);
    let mut rng = Rng::new(6);
    let mut uut = nms::Nms::new(w);
    uut.connect_all();
    let mut cycle = 0u64;
    // The window's first shift is at most this clock's.
    let checked = 8;
    for frame in 0..4 {
        // Few distinct values make plateaus and ties; frame 2 is one 3x2
        // plateau, frame 3 sparse.
        let mut plane = vec![0u32; w * h];
        for y in 2..h - 2 {
            for x in 2..w - 2 {
                plane[y * w + x] = match frame {
                    2 => u32::from((4..7).contains(&x) && (4..6).contains(&y)) * 7,
                    3 => u32::from(rng.chance(0.05)) * (1 + rng.next_u64() as u32 % 1000),
                    _ => (rng.next_u64() % 4) as u32 * 1_000_000_007 % 4_000_000_000,
                };
            }
        }
        let plane = model::Plane {
            width: w,
            height: h,
            data: plane,
        };
        let want = model::suppress(&plane);
        let mut got = (Vec::new(), Vec::new());
        let mut held = std::collections::BTreeMap::new();
        let first = cycle;
        let mut sent: Vec<(u64, usize, usize)> = Vec::new();
        let mut pixel_cycle = std::collections::HashMap::new();
        for y in 0..h {
            for x in 0..w {
                while rng.chance(0.3) {
                    uut.tag_in.next = tag(false, 0, 0);
                    let g = rng.next_u64() as u32 % 3 * rng.next_u64() as u32;
                    uut.score.next = (g as u64).into();
                    uut.score_zero.next = g == 0;
                    tick!(uut);
                    cycle += 1;
                    collect(&uut, cycle, checked, &mut got, &mut held);
                }
                // The score of centre (x-2, y-2) arrives with trigger (x, y);
                // outside the centre domain the stage sees garbage.
                let v = if x >= 2 && y >= 2 {
                    plane.at(x - 2, y - 2)
                } else {
                    rng.next_u64() as u32
                };
                let v = if x >= 4 && y >= 4 || x < 2 || y < 2 {
                    v
                } else {
                    0
                };
                uut.tag_in.next = tag_ends(true, x, y, x == w - 1, x == w - 1 && y == h - 1);
                uut.start.next = (x, y) == (0, 0);
                uut.score.next = (v as u64).into();
                uut.score_zero.next = v == 0;
                tick!(uut);
                cycle += 1;
                pixel_cycle.insert((x, y), cycle);
                sent.push((cycle, x, y));
                collect(&uut, cycle, checked, &mut got, &mut held);
            }
        }
        for _ in 0..nms::LATENCY {
            uut.tag_in.next = tag(false, 0, 0);
            tick!(uut);
            cycle += 1;
            collect(&uut, cycle, checked, &mut got, &mut held);
        }
        let (got, ends) = got;
        assert_eq!(
            ends,
            vec![pixel_cycle[&(w - 1, h - 1)] + nms::LATENCY as u64 - 1],
            "frame {frame}: its end"
        );
        let corners: Vec<model::Corner> = got
            .iter()
            .map(|&(x, y, score, _)| model::Corner { x, y, score })
            .collect();
        assert_eq!(corners, want, "frame {frame}");
        for &(x, y, _, at) in &got {
            assert_eq!(
                at,
                pixel_cycle[&(x + 3, y + 3)] + nms::LATENCY as u64 - 1,
                "latency of ({x}, {y})"
            );
        }
        if frame == 3 {
            let clocks = (cycle - first) as usize;
            for name in [
                "score_d[0]",
                "score_d[1]",
                "window row",
                "compares",
                "score_r",
            ] {
                let n = held.get(name).copied().unwrap_or(0);
                assert!(n > clocks / 3, "{name} held on {n} of {clocks} clocks");
            }
        } else if frame == 2 {
            assert_eq!(
                want,
                vec![model::Corner {
                    x: 6,
                    y: 5,
                    score: 7
                }],
                "a plateau gives one corner"
            );
        } else {
            assert!(want.len() >= 3, "frame {frame} has corners to find");
        }
    }
}
