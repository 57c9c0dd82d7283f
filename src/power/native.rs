//! Toggle counting in the native rust-hdl simulation (`power --engine rtl`).
//!
//! After each half clock has settled, a [`Probe`] walks every port and
//! register of the design and counts the bits that changed since the last
//! visit, the way Verilator's toggle coverage counts them once per
//! evaluation. The points carry Verilator's instance paths and bit names,
//! so [`super::activity`] groups them the same way for both engines.

use super::Point;
use crate::model::Image;
use crate::sim::{self, Driver};
use crate::top::{StreamIn, StreamTop};
use anyhow::{Result, bail};
use rust_hdl::prelude::*;
use std::collections::HashMap;

/// One signal: where it is, its bits last seen, and each bit's toggles.
struct Tracked {
    hier: String,
    name: String,
    last: Bits256,
    counts: Vec<u64>,
}

/// A [`Probe`] that counts bit toggles per signal.
#[derive(Default)]
struct Counter {
    scope: Vec<String>,
    signals: HashMap<usize, Tracked>,
    counting: bool,
}

/// A value of up to 256 bits, least significant word first (NCDZP's
/// statistics register is 152 bits wide).
type Bits256 = [u128; 2];

/// Sets the bits of a value in `out` from bit `*at` up, least significant
/// first, and moves `*at` past them (bits beyond 256 are dropped). A
/// struct-valued signal's fields are laid out as its Verilog has them: the
/// first field in the lowest bits.
fn put_bits(v: &VCDValue, out: &mut Bits256, at: &mut usize) {
    let mut put = |b: &vcd::Value| {
        if *at < 256 && *b == vcd::Value::V1 {
            out[*at / 128] |= 1 << (*at % 128);
        }
        *at += 1;
    };
    match v {
        VCDValue::Single(b) => put(b),
        // Most significant bit first.
        VCDValue::Vector(bits) => bits.iter().rev().for_each(put),
        VCDValue::Composite(fields) => fields.iter().for_each(|f| put_bits(f, out, at)),
        VCDValue::String(_) => {}
    }
}

/// The first 256 bits of a value.
fn value_bits(v: &VCDValue) -> Bits256 {
    let mut w = [0u128; 2];
    put_bits(v, &mut w, &mut 0);
    w
}

impl Probe for Counter {
    fn visit_start_scope(&mut self, name: &str, _node: &dyn Block) {
        self.scope.push(name.to_string());
    }

    fn visit_end_scope(&mut self, _name: &str, _node: &dyn Block) {
        self.scope.pop();
    }

    fn visit_atom(&mut self, name: &str, signal: &dyn Atom) {
        let bits = signal.bits().min(256);
        let value = value_bits(&signal.vcd());
        let counting = self.counting;
        let t = self.signals.entry(signal.id()).or_insert_with(|| Tracked {
            hier: self.scope.join("."),
            name: name.to_string(),
            last: value,
            counts: vec![0; bits],
        });
        let last = std::mem::replace(&mut t.last, value);
        if counting {
            for (k, mut changed) in (0..2).map(|k| (k, last[k] ^ value[k])) {
                while changed != 0 {
                    let i = changed.trailing_zeros() as usize;
                    t.counts[k * 128 + i] += 1;
                    changed &= changed - 1;
                }
            }
        }
    }
}

/// Streams `frames` (the same frame twice, say) through `uut`, counting
/// toggles from the clock after the first `frame_done` to the end of the
/// drain, which is the last `frame_done` (one frame period for two frames
/// at one pixel per clock); returns the points and the clocks measured.
/// `top` names the top level as the export does.
pub fn toggles<T: StreamTop>(
    uut: T,
    top: &str,
    frames: &[&Image],
    t: u32,
    fraction: crate::design::Fraction,
) -> Result<(Vec<Point>, u64)> {
    let drain = uut.drain_clocks();
    let mut driver = Driver::new(uut);
    let mut counter = Counter::default();
    let set = crate::design::FrameSettings {
        threshold: t,
        fraction,
    };
    let frames: Vec<_> = frames.iter().map(|&f| (f, set)).collect();
    let mut inputs = sim::frame_inputs_with(&frames, || false);
    inputs.extend(std::iter::repeat_n(
        StreamIn {
            threshold: t,
            ..Default::default()
        },
        drain,
    ));
    let (mut measured, mut done) = (0u64, 0usize);
    for inp in &inputs {
        let out = driver.step_probed(inp, &mut |uut: &T| uut.accept(top, &mut counter));
        if counter.counting {
            measured += 1;
        }
        if out.frame_done {
            done += 1;
            counter.counting = true;
        }
    }
    if done != frames.len() {
        bail!("{done} of {} frames finished", frames.len());
    }
    let mut points: Vec<Point> = Vec::new();
    for s in counter.signals.into_values() {
        let hier = format!("TOP.{}", s.hier);
        if s.counts.len() == 1 {
            points.push(Point {
                hier,
                name: s.name,
                count: s.counts[0],
            });
        } else {
            for (i, &count) in s.counts.iter().enumerate() {
                points.push(Point {
                    hier: hier.clone(),
                    name: format!("{}[{i}]", s.name),
                    count,
                });
            }
        }
    }
    points.sort_by(|a, b| (&a.hier, &a.name).cmp(&(&b.hier, &b.name)));
    Ok((points, measured))
}
