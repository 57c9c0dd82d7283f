//! `stages::ncdzp::Lookahead`: the lookahead column's sums of absolute
//! differences, through a wrapper that gives each pixel a port of its own.

use super::harness::{check, vectors};
use harris_hdl::stages::ncdzp::Lookahead;
use harris_hdl::stages::window::Pixel;
use rust_hdl::prelude::*;

#[derive(LogicBlock, Default)]
struct Wrap {
    l1: Signal<In, Pixel>,
    l2: Signal<In, Pixel>,
    l3: Signal<In, Pixel>,
    r1: Signal<In, Pixel>,
    r2: Signal<In, Pixel>,
    r3: Signal<In, Pixel>,
    m0: Signal<In, Pixel>,
    m1: Signal<In, Pixel>,
    m2: Signal<In, Pixel>,
    m3: Signal<In, Pixel>,
    m4: Signal<In, Pixel>,
    sx: Signal<Out, Bits<10>>,
    sy: Signal<Out, Bits<10>>,
    la: Lookahead,
}

impl Logic for Wrap {
    #[hdl_gen]
    fn update(&mut self) {
        self.la.ahead.next.left1 = self.l1.val();
        self.la.ahead.next.left2 = self.l2.val();
        self.la.ahead.next.left3 = self.l3.val();
        self.la.ahead.next.right1 = self.r1.val();
        self.la.ahead.next.right2 = self.r2.val();
        self.la.ahead.next.right3 = self.r3.val();
        self.la.ahead.next.mid0 = self.m0.val();
        self.la.ahead.next.mid1 = self.m1.val();
        self.la.ahead.next.mid2 = self.m2.val();
        self.la.ahead.next.mid3 = self.m3.val();
        self.la.ahead.next.mid4 = self.m4.val();
        self.sx.next = self.la.sums.val().x;
        self.sy.next = self.la.sums.val().y;
    }
}

const NAMES: [&str; 11] = [
    "l1", "l2", "l3", "r1", "r2", "r3", "m0", "m1", "m2", "m3", "m4",
];

#[test]
fn sums_of_absolute_differences_at_every_extreme_and_at_random() {
    let vs = vectors(&[8; 11], 3000, 67);
    let out = check(
        Wrap::default(),
        &NAMES,
        &["sx", "sy"],
        None,
        &vs,
        |u, v| {
            let p = [
                &mut u.l1, &mut u.l2, &mut u.l3, &mut u.r1, &mut u.r2, &mut u.r3, &mut u.m0,
                &mut u.m1, &mut u.m2, &mut u.m3, &mut u.m4,
            ];
            for (s, &x) in p.into_iter().zip(v) {
                s.next = x.into();
            }
        },
        |u| vec![u.sx.val().to_u64(), u.sy.val().to_u64()],
    );
    // And against the formula, worked out here.
    for (v, o) in vs.iter().zip(&out) {
        let d = |a: u64, b: u64| a.abs_diff(b);
        let x = d(v[3], v[0]) + d(v[4], v[1]) + d(v[5], v[2]);
        let y = d(v[8], v[6]) + d(v[9], v[7]) + d(v[10], v[8]);
        assert_eq!(o, &vec![x, y], "pixels {v:?}");
    }
    // The largest sums are reached (every difference 255, both signs).
    assert!(out.iter().any(|o| o[0] == 765));
}
