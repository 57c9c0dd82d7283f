//! The proposed architecture: NCDZP alone and both proposed top levels,
//! simulated natively, against the model.
// The loops drive arrays of signals in step with arrays of values.
#![allow(clippy::needless_range_loop)]

mod common;

use common::{fixture, sim_fixtures, twos};
use harris_hdl::design::{Fraction, Mode, Pruning};
use harris_hdl::model::proposed;
use harris_hdl::model::{self, Image};
use harris_hdl::sim::{self, Driver, Rng, frame_inputs, frame_results};
use harris_hdl::stages::arith::sign_extend;
use harris_hdl::stages::ncdzp::{self, Ahead, Grads, Lookahead, Ncdzp};
use harris_hdl::stages::tag::{Recount, Tag, ends, flags_of, tag, tag_ends, untag};
use harris_hdl::top::{HarrisConventional, HarrisProposed, StreamIn};
use rust_hdl::prelude::*;

const T: u32 = 1_000_000;
const MODES: [Mode; 2] = [Mode::Paper, Mode::Exact];

fn top(img: &Image, mode: Mode) -> HarrisProposed {
    HarrisProposed::new(img.width, img.height, mode).unwrap()
}

/// The model's frames as the hardware reports them.
fn model_frames(frames: &[&Image], mode: Mode) -> Vec<(Vec<model::Corner>, Pruning)> {
    proposed::detect_stream(frames, T, mode, Fraction::default())
        .into_iter()
        .map(|f| (f.corners, f.pruning))
        .collect()
}

fn hw_frames(results: Vec<model::Frame>) -> Vec<(Vec<model::Corner>, Pruning)> {
    results
        .into_iter()
        .map(|f| (f.corners, f.pruning.expect("proposed tops report pruning")))
        .collect()
}

/// Streams the lookahead's pixels (column `x-1`, rows `y-3 ..= y-1` with
/// trigger `(x, y)`) and gradient columns as Gradient Computation computes
/// them in the proposed tops (from the row-buffer window one shift older,
/// NCDZP's held pixel column: the window shifts on each pixel and on
/// NCDZP's `window_flush`, which this checks on every clock) for the frames
/// in order, with a reset before frame `reset_before`, and checks every
/// column NCDZP passes on and the statistics of every frame against the
/// model.
fn check_ncdzp(frames: &[&Image], mode: Mode, reset_before: usize, gaps: f64, seed: u64) {
    let mut uut = Ncdzp::new(mode);
    uut.connect_all();
    // The top's lookahead block, between the pixels and NCDZP's `sums`.
    let mut look = Lookahead::default();
    look.connect_all();
    let mut rng = Rng::new(seed);
    let mut m_prev = 0;
    let mut expected = std::collections::VecDeque::new();
    let mut checked = 0;
    // As in the top level: a slot's tag is driven one clock after it is
    // made, `sums` are those of the pixels of the column just made (through
    // the top's `Lookahead`), and the window shifts when a slot is made and
    // on NCDZP's flush shift (on the clock a row's last slot is on
    // `tag_in`). Gradient Computation takes the window `held` shifts older,
    // so the column on `col` two clocks after a shift is that of the pixels
    // made `held` shifts before (a flush shift alone makes pixels that no
    // decision reads).
    let held = 1;
    let mut shifts = std::collections::VecDeque::new();
    let mut junk = 0x9e37_79b9_7f4a_7c15u64;
    let none = (tag(false, 0, 0), [0; 11], false);
    let mut pending = [none, none];
    let mut tick = |uut: &mut Ncdzp, t, px: Look, reset: bool| {
        let ends_row = |t: Tag| untag(t).0 && ends(t).0;
        let flush = ends_row(pending[1].0);
        if untag(t).0 || flush {
            junk ^= junk << 13;
            junk ^= junk >> 7;
            junk ^= junk << 17;
            let made = if untag(t).0 {
                px
            } else {
                std::array::from_fn(|i| (junk >> (i % 8 * 8)) as u8)
            };
            shifts.push_back(made);
            if shifts.len() > held + 1 {
                shifts.pop_front();
            }
        }
        let view = if shifts.len() > held {
            shifts[shifts.len() - 1 - held]
        } else {
            [0; 11]
        };
        let [(_, on_col, _), (t_now, _, reset_now)] = pending;
        pending = [pending[1], (t, view, reset)];
        let g = look_gradients(&on_col).map(|(ix, iy)| {
            (
                Bits::<9>::from(twos(ix as i64, 9)),
                Bits::<9>::from(twos(iy as i64, 9)),
            )
        });
        uut.col.next = Grads {
            ix0: g[0].0,
            ix1: g[1].0,
            ix2: g[2].0,
            iy0: g[0].1,
            iy1: g[1].1,
            iy2: g[2].1,
        };
        let b = px.map(|p| Bits::<8>::from(p as u64));
        look.ahead.next = Ahead {
            left1: b[0],
            left2: b[1],
            left3: b[2],
            right1: b[3],
            right2: b[4],
            right3: b[5],
            mid0: b[6],
            mid1: b[7],
            mid2: b[8],
            mid3: b[9],
            mid4: b[10],
        };
        assert!(simulate(&mut look, 1000));
        uut.sums.next = look.sums.val();
        uut.tag_in.next = t_now;
        uut.prune_num.next = u64::from(Fraction::default().num()).into();
        uut.reset.next = reset_now;
        uut.clock.next = Clock { clk: false };
        assert!(simulate(uut, 1000));
        assert_eq!(uut.window_flush.val(), flush, "window_flush");
        uut.clock.next = Clock { clk: true };
        assert!(simulate(uut, 1000));
    };
    for (n, img) in frames.iter().enumerate() {
        let (w, h) = (img.width, img.height);
        if n == reset_before {
            tick(&mut uut, tag(false, 0, 0), [0; 11], true);
            m_prev = 0;
        }
        let f = proposed::detect_frame(img, T, m_prev, mode, Fraction::default());
        let (ix, iy) = model::gradients(img);
        for y in 0..h {
            for x in 0..w {
                while rng.chance(gaps) {
                    tick(&mut uut, tag(false, 0, 0), random_look(&mut rng), false);
                    check_out(&uut, &mut expected, &mut checked);
                }
                // The column at x-1 of rows y-3 ..= y-1: `Ix` from columns
                // x-2 and x, `Iy` from rows y-4 ..= y of column x-1.
                let px: Look = if x >= 2 && y >= 4 {
                    let p = |cx: usize, cy: usize| img.at(cx, cy);
                    [
                        p(x - 2, y - 3),
                        p(x - 2, y - 2),
                        p(x - 2, y - 1),
                        p(x, y - 3),
                        p(x, y - 2),
                        p(x, y - 1),
                        p(x - 1, y - 4),
                        p(x - 1, y - 3),
                        p(x - 1, y - 2),
                        p(x - 1, y - 1),
                        p(x - 1, y),
                    ]
                } else {
                    random_look(&mut rng)
                };
                let cols = look_gradients(&px);
                if x >= 2 && y >= 4 {
                    let model: [(i32, i32); 3] =
                        std::array::from_fn(|k| (ix.at(x - 1, y - 3 + k), iy.at(x - 1, y - 3 + k)));
                    assert_eq!(cols, model, "the lookahead pixels' gradients");
                }
                if x >= 2 {
                    let in_rows = y >= 4;
                    let zero = !in_rows || f.zeroed.at(x - 1, y - 2);
                    let nc = !(x >= 4 && y >= 4) || f.nc.at(x - 2, y - 2);
                    let col = if zero { [(0, 0); 3] } else { cols };
                    let row_end = (x + 1 == w, x + 1 == w && y + 1 == h);
                    expected.push_back((x, y, row_end, col, nc));
                }
                let (eol, eof) = (x + 1 == w, x + 1 == w && y + 1 == h);
                tick(&mut uut, tag_ends(true, x, y, eol, eof), px, false);
                check_out(&uut, &mut expected, &mut checked);
            }
        }
        // Two clocks to `ix`, NCDZP's stages and the row-end flush.
        for _ in 0..6 {
            tick(&mut uut, tag(false, 0, 0), [0; 11], false);
            check_out(&uut, &mut expected, &mut checked);
        }
        assert!(
            expected.is_empty(),
            "frame {n}: {} columns never came out",
            expected.len()
        );
        assert_eq!(
            uut.stat_pruned.val().to_u64(),
            f.pruning.pruned,
            "frame {n}"
        );
        assert_eq!(
            uut.stat_frame_max.val().to_u32(),
            f.pruning.frame_max,
            "frame {n}"
        );
        assert_eq!(
            uut.stat_prune_threshold.val().to_u32(),
            f.pruning.prune_threshold,
            "frame {n}"
        );
        m_prev = f.pruning.frame_max;
    }
    let columns: usize = frames.iter().map(|f| (f.width - 2) * f.height).sum();
    assert!(checked >= columns);
}

/// NCDZP's `ahead` pixels in the order of [`Ahead`]'s fields: the left
/// column's rows 1 to 3, the right column's, the middle column's rows 0 to 4.
type Look = [u8; 11];

/// The gradients (`Ix`, `Iy`) of the three rows of a lookahead column.
fn look_gradients(p: &Look) -> [(i32, i32); 3] {
    let d = |a: u8, b: u8| a as i32 - b as i32;
    std::array::from_fn(|k| (d(p[3 + k], p[k]), d(p[8 + k], p[6 + k])))
}

/// Pixels that no decision may read (slots outside the centre domain).
fn random_look(rng: &mut Rng) -> Look {
    std::array::from_fn(|_| rng.next_u64() as u8)
}

/// Per column: its trigger, its end-of-row and end-of-frame bits, the
/// column passed on and its centre's NC flag.
type Expected = std::collections::VecDeque<(usize, usize, (bool, bool), [(i32, i32); 3], bool)>;

fn check_out(uut: &Ncdzp, expected: &mut Expected, checked: &mut usize) {
    let flags = uut.tag_out.val();
    if !flags.valid {
        return;
    }
    let (x, y, want_ends, col, nc) = expected.pop_front().expect("a column nobody sent");
    assert_eq!(
        flags,
        flags_of(ncdzp::FIRST_COLUMN, x, y, want_ends.0, want_ends.1),
        "the flags of ({x}, {y}): the columns leave in order, with their ends"
    );
    for k in 0..3 {
        assert_eq!(
            sign_extend(uut.ix_out[k].val().to_u64(), 9) as i32,
            col[k].0,
            "ix[{k}] of ({x}, {y})"
        );
        assert_eq!(
            sign_extend(uut.iy_out[k].val().to_u64(), 9) as i32,
            col[k].1,
            "iy[{k}] of ({x}, {y})"
        );
    }
    assert_eq!(uut.nc_out.val(), nc, "nc of ({x}, {y})");
    *checked += 1;
}

#[test]
fn ncdzp_alone_matches_model_across_frames_and_reset() {
    let camera = fixture("camera-160x120.png");
    let small = Image::from_fn(40, 30, |x, y| camera.at(x + 50, y + 40));
    // Another size: the ends of rows and frames come in the tags.
    let other = Image::from_fn(37, 23, |x, y| camera.at(x + 10, y + 70));
    for mode in MODES {
        // Frames 1 and 2 use the maximum of the frame before; the reset
        // before frame 3 returns M_prev to 0.
        check_ncdzp(&[&small, &other, &small, &other, &small], mode, 3, 0.0, 11);
        check_ncdzp(&[&other, &small], mode, 9, 0.35, 12);
    }
}

#[test]
fn both_proposed_tops_equal_the_model_on_every_fixture() {
    let mut pruned_somewhere = false;
    for (name, img) in sim_fixtures() {
        for mode in MODES {
            let want = model_frames(&[&img, &img], mode);
            let got =
                hw_frames(sim::run_frames(top(&img, mode), &[&img, &img], T, |_| {}).unwrap());
            assert_eq!(got, want, "{name}, {mode:?}");
            pruned_somewhere |= want[1].1.pruned > want[1].1.centres / 2;
        }
    }
    assert!(
        pruned_somewhere,
        "some fixture prunes most centres in steady state"
    );
}

#[test]
fn random_gaps_and_different_frames_back_to_back() {
    let names = [
        "square.png",
        "checker.png",
        "flat.png",
        "step.png",
        "square.png",
    ];
    let imgs: Vec<Image> = names.iter().map(|n| fixture(n)).collect();
    let refs: Vec<&Image> = imgs.iter().collect();
    for (mode, seed, p) in [(Mode::Paper, 21, 0.3), (Mode::Exact, 22, 0.6)] {
        let mut rng = Rng::new(seed);
        let inputs = frame_inputs(&refs, T, || rng.chance(p));
        let mut driver = Driver::new(top(&imgs[0], mode));
        let events = sim::run(
            &mut driver,
            inputs,
            refs.len(),
            harris_hdl::top::latency(Some(mode)) + 1,
            |_| {},
        );
        assert_eq!(
            hw_frames(frame_results(&events)),
            model_frames(&refs, mode),
            "{mode:?}"
        );
        // ... with NCDZP and its lookahead left alone in quiet passes.
        let (ncdzp, lookahead) = driver.uut().skipped_passes();
        assert!(ncdzp > 0 && lookahead > 0, "{mode:?}: {ncdzp}, {lookahead}");
    }
    // The natural image too, with gaps.
    let camera = fixture("camera-160x120.png");
    let mut rng = Rng::new(23);
    let inputs = frame_inputs(&[&camera, &camera], T, || rng.chance(0.25));
    let mut driver = Driver::new(top(&camera, Mode::Paper));
    let events = sim::run(
        &mut driver,
        inputs,
        2,
        harris_hdl::top::latency(Some(Mode::Paper)) + 1,
        |_| {},
    );
    assert_eq!(
        hw_frames(frame_results(&events)),
        model_frames(&[&camera, &camera], Mode::Paper)
    );
}

#[test]
fn reset_returns_to_a_cold_start() {
    let img = fixture("camera-160x120.png");
    for mode in MODES {
        let mut inputs = frame_inputs(&[&img, &img], T, || false);
        // Let the second frame finish, then reset.
        inputs.extend(std::iter::repeat_n(
            StreamIn {
                threshold: T,
                ..Default::default()
            },
            harris_hdl::top::latency(Some(mode)) + 1,
        ));
        inputs.push(StreamIn {
            reset: true,
            threshold: T,
            ..Default::default()
        });
        inputs.extend(frame_inputs(&[&img], T, || false));
        let mut driver = Driver::new(top(&img, mode));
        let events = sim::run(
            &mut driver,
            inputs,
            3,
            harris_hdl::top::latency(Some(mode)) + 1,
            |_| {},
        );
        let got = hw_frames(frame_results(&events));
        let warm = model_frames(&[&img, &img], mode);
        assert_eq!(got[..2], warm[..]);
        assert_eq!(got[2], warm[0], "after reset M_prev = 0 again");
        assert_ne!(got[2].1.prune_threshold, got[1].1.prune_threshold);
    }
}

#[test]
fn exact_mode_keeps_every_candidate_corner() {
    let mut kept = 0;
    for (name, img) in sim_fixtures() {
        let conventional = model::detect(&img, T);
        let hw_conv = sim::detect_frames(
            HarrisConventional::new(img.width, img.height).unwrap(),
            &[&img],
            T,
            |_| {},
        )
        .unwrap();
        assert_eq!(hw_conv[0], conventional);
        let frames = sim::run_frames(top(&img, Mode::Exact), &[&img, &img], T, |_| {}).unwrap();
        let exact = &frames[1].corners;
        let nc = &proposed::detect_stream(&[&img, &img], T, Mode::Exact, Fraction::default())[1].nc;
        for c in &conventional {
            if !nc.at(c.x, c.y) {
                assert!(exact.contains(c), "{name}: candidate corner {c:?} lost");
                kept += 1;
            }
        }
    }
    assert!(kept > 50, "{kept} candidate corners checked");
}

#[test]
fn zeros_really_reach_the_product_stage() {
    let img = fixture("camera-160x120.png");
    for mode in MODES {
        let frames = proposed::detect_stream(&[&img, &img], T, mode, Fraction::default());
        let f = &frames[1];
        let (ix, iy) = model::gradients(&img);
        // Expected zero columns on the Product stage's input in the second
        // frame, by trigger position: the pruned ones and the ones whose
        // gradients are all zero.
        let mut predicted = std::collections::BTreeSet::new();
        for y in 4..img.height {
            for x in 2..img.width {
                let real_zero =
                    (0..3).all(|k| ix.at(x - 1, y - 3 + k) == 0 && iy.at(x - 1, y - 3 + k) == 0);
                if f.zeroed.at(x - 1, y - 2) || real_zero {
                    predicted.insert((x, y));
                }
            }
        }
        let mut driver = Driver::new(top(&img, mode));
        let mut recount = Recount::new(ncdzp::FIRST_COLUMN);
        let mut inputs = frame_inputs(&[&img, &img], T, || false);
        inputs.extend(std::iter::repeat_n(
            StreamIn {
                threshold: T,
                ..Default::default()
            },
            harris_hdl::top::latency(Some(mode)) + 1,
        ));
        let (mut zeros, mut slots, mut second) = (std::collections::BTreeSet::new(), 0, false);
        for inp in &inputs {
            driver.step(inp);
            let (valid, x, y) = recount.step(driver.uut().product_flags());
            // Second frame, centre rows 2 ..= H-3 (trigger rows 4 ..).
            if valid && second && y >= 4 {
                slots += 1;
                if driver.uut().product_inputs_zero() {
                    zeros.insert((x, y));
                }
            }
            second |= valid && (x, y) == (img.width - 1, img.height - 1);
        }
        assert_eq!(
            slots,
            (img.width - 2) * (img.height - 4),
            "every column reaches the Product stage once"
        );
        assert_eq!(
            zeros, predicted,
            "{mode:?}: zero columns on the Product input, by position"
        );
        let zero_slots = zeros.len();
        assert!(
            zero_slots > slots / 2,
            "{mode:?}: most columns are zeros ({zero_slots} of {slots})"
        );
    }
}

/// Every column on the Product stage's input is the model's gradient
/// column or, where the model prunes it, zeros, with the gaps that move the
/// row-end flush shift of the window against the next row's pixels: a
/// row's first pixel right after the row before, then a gap (so the flush
/// shift is that pixel's), and random gaps.
#[test]
fn product_inputs_are_the_model_columns_whatever_the_gaps() {
    let camera = fixture("camera-160x120.png");
    let img = Image::from_fn(40, 30, |x, y| camera.at(x + 50, y + 40));
    let (ix, iy) = model::gradients(&img);
    let w = img.width;
    for mode in MODES {
        let frames = proposed::detect_stream(&[&img, &img], T, mode, Fraction::default());
        let mut rng = Rng::new(5);
        let (mut made, mut gapped) = (0, false);
        let mut inputs = frame_inputs(&[&img, &img], T, || {
            let random = made >= w * img.height;
            if !gapped && (made % w == 1 || (random && rng.chance(0.3))) {
                gapped = true;
                return true;
            }
            gapped = false;
            made += 1;
            false
        });
        inputs.extend(std::iter::repeat_n(
            StreamIn {
                threshold: T,
                ..Default::default()
            },
            harris_hdl::top::latency(Some(mode)) + 1,
        ));
        let mut driver = Driver::new(top(&img, mode));
        let mut recount = Recount::new(ncdzp::FIRST_COLUMN);
        let (mut frame, mut checked) = (0, 0);
        for inp in &inputs {
            driver.step(inp);
            let (valid, x, y) = recount.step(driver.uut().product_flags());
            if !valid {
                continue;
            }
            if y >= 4 {
                let zero = frames[frame].zeroed.at(x - 1, y - 2);
                for k in 0..3 {
                    let got = |s: &Signal<In, harris_hdl::stages::gradient::Grad>| {
                        sign_extend(s.val().to_u64(), 9) as i32
                    };
                    let (gx, gy) = (
                        got(&driver.uut().product.ix[k]),
                        got(&driver.uut().product.iy[k]),
                    );
                    let want = if zero {
                        (0, 0)
                    } else {
                        (ix.at(x - 1, y - 3 + k), iy.at(x - 1, y - 3 + k))
                    };
                    assert_eq!(
                        (gx, gy),
                        want,
                        "{mode:?}: row {k} of the column of ({x}, {y}), frame {frame}"
                    );
                }
                checked += 1;
            }
            if (x, y) == (w - 1, img.height - 1) {
                frame += 1;
            }
        }
        assert_eq!(
            checked,
            2 * (w - 2) * (img.height - 4),
            "{mode:?}: every column"
        );
    }
}

/// The inputs of two frames of `img` and a drain of `mode`'s latency.
fn two_frames(img: &Image, mode: Mode) -> Vec<StreamIn> {
    let mut inputs = frame_inputs(&[img, img], T, || false);
    inputs.extend(std::iter::repeat_n(
        StreamIn {
            threshold: T,
            ..Default::default()
        },
        harris_hdl::top::latency(Some(mode)) + 1,
    ));
    inputs
}

/// The inputs of the held stages: Product's, Smoothing's, Response's.
type Seen = (Vec<u64>, Vec<u64>, Vec<u64>);

fn seen(t: &HarrisProposed) -> Seen {
    let p = &t.product;
    let s = &t.smoothing;
    let r = &t.response;
    (
        p.ix.iter().chain(&p.iy).map(|v| v.val().to_u64()).collect(),
        s.xx.iter()
            .chain(&s.yy)
            .map(|v| v.val().to_u64())
            .chain(s.xy.iter().map(|v| v.val().to_u64()))
            .collect(),
        vec![r.a.val().to_u64(), r.b.val().to_u64(), r.c.val().to_u64()],
    )
}

/// Runs `top` on `inputs` and calls `check` after every clock but the
/// first with the top and the held stages' inputs now and a clock before.
fn each_clock(
    top: HarrisProposed,
    inputs: &[StreamIn],
    mut check: impl FnMut(&HarrisProposed, &Seen, &Seen),
) {
    let mut driver = Driver::new(top);
    let mut last: Option<Seen> = None;
    for inp in inputs {
        driver.step(inp);
        let now = seen(driver.uut());
        if let Some(before) = &last {
            check(driver.uut(), &now, before);
        }
        last = Some(now);
    }
}

/// Paper and exact mode's zero holds keep zeros only: on a clock where
/// Product or Smoothing's window holds, that stage's inputs are zeros now
/// and were a clock before; where Smoothing's sums hold, they are zeros;
/// where Response holds, its inputs are zeros (its score is 0). And each
/// holds on more than a third of the clocks of these frames, which prune
/// most centres. (That the corners are exact is every other test's
/// business.)
#[test]
fn zero_holds_keep_zeros_only() {
    let img = fixture("camera-160x120.png");
    for mode in MODES {
        let inputs = two_frames(&img, mode);
        let zero = |v: &[u64]| v.iter().all(|&x| x == 0);
        let mut held = [0usize; 4];
        each_clock(top(&img, mode), &inputs, |t, now, before| {
            if t.product.hold.val() {
                assert!(zero(&now.0) && zero(&before.0), "{mode:?}: Product");
                held[0] += 1;
            }
            if t.smoothing.hold_column.val() {
                assert!(
                    zero(&now.1) && zero(&before.1),
                    "{mode:?}: Smoothing's window"
                );
                held[1] += 1;
            }
            if t.smoothing.hold_centre.val() {
                assert!(zero(&now.2), "{mode:?}: Smoothing's sums");
                held[2] += 1;
            }
            if t.response.hold.val() {
                assert!(zero(&now.2), "{mode:?}: Response");
                held[3] += 1;
            }
        });
        for h in held {
            assert!(
                h > inputs.len() / 3,
                "{mode:?}: {held:?} of {} clocks",
                inputs.len()
            );
        }
    }
}

/// The gated variant's held stages see no input change on a held clock: the
/// Product inputs (NCDZP's output column) while a column is skipped, the
/// Smoothing inputs while the window does not shift, the Response inputs
/// at NC centres; and it holds as often as the model prunes.
#[test]
fn gated_stages_hold_their_inputs_still() {
    let img = fixture("camera-160x120.png");
    let top = HarrisProposed::gated(img.width, img.height).unwrap();
    assert!(top.is_gated());
    let inputs = two_frames(&img, Mode::Exact);
    let mut held = [0usize; 3];
    each_clock(top, &inputs, |t, now, before| {
        if t.product.hold.val() {
            assert_eq!(
                now.0, before.0,
                "Product inputs changed on a skipped column"
            );
            held[0] += 1;
        }
        if t.smoothing.hold_column.val() {
            assert_eq!(
                now.1, before.1,
                "Smoothing inputs changed on a skipped column"
            );
            held[1] += 1;
        }
        if t.response.hold.val() {
            assert_eq!(now.2, before.2, "Response inputs changed at an NC centre");
            held[2] += 1;
        }
    });
    // Every skipped column of both frames was held, once: the column of
    // each trigger (x >= 2, any row), skipped when the model zeroes it or
    // when its rows lie above the gradient domain (y < 4). Every NC centre
    // too (the flag also comes with slots that have no centre, NC as well).
    let frames = proposed::detect_stream(&[&img, &img], T, Mode::Exact, Fraction::default());
    let (w, h) = (img.width, img.height);
    let columns: usize = frames
        .iter()
        .map(|f| {
            (0..h)
                .flat_map(|y| (2..w).map(move |x| (x, y)))
                .filter(|&(x, y)| y < 4 || f.zeroed.at(x - 1, y - 2))
                .count()
        })
        .sum();
    let nc: u64 = frames.iter().map(|f| f.pruning.pruned).sum();
    assert!(columns > 10_000 && nc > 10_000, "{columns} {nc}");
    assert_eq!(
        held[..2],
        [columns, columns],
        "clocks held, of {columns} skipped columns"
    );
    assert!(held[2] as u64 >= nc, "{held:?} of {nc} centres");
}
