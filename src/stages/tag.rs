//! Stream tags: which pixel a pipeline slot belongs to.
//!
//! A tag is `Bits<TAG_BITS>`: bit 0 `valid`, bits 1..=12 the column `x`,
//! bits 13..=24 the row `y` of the *trigger* pixel, the input pixel whose
//! arrival produced the slot, bit 25 `eol` (it is its row's last pixel) and
//! bit 26 `eof` (it is its frame's last pixel). Only the position counter
//! knows the frame's size; every other stage finds the ends of rows and
//! frames in the tags. Each stage delays the tag by its latency, so a stage
//! output always says whose result it is; `reset` clears the tags in flight,
//! so nothing of an interrupted frame comes out after it.

use super::reg::ClearDff;
use crate::params::{COORD_BITS, SIZE_BITS, TAG_BITS, TAG_EOF, TAG_EOL};
use rust_hdl::prelude::*;

/// A stream tag.
pub type Tag = Bits<TAG_BITS>;
/// A pixel coordinate.
pub type Coord = Bits<COORD_BITS>;
/// A frame width or height (`width` and `height` ports).
pub type Size = Bits<SIZE_BITS>;

/// Packs a tag of a pixel that ends neither its row nor its frame.
pub fn tag(valid: bool, x: usize, y: usize) -> Tag {
    tag_ends(valid, x, y, false, false)
}

/// Packs a tag with its end-of-row and end-of-frame bits.
pub fn tag_ends(valid: bool, x: usize, y: usize, eol: bool, eof: bool) -> Tag {
    ((eof as u64) << TAG_EOF
        | (eol as u64) << TAG_EOL
        | (y as u64) << (1 + COORD_BITS)
        | (x as u64) << 1
        | valid as u64)
        .into()
}

/// The end-of-row and end-of-frame bits of a tag.
pub fn ends(t: Tag) -> (bool, bool) {
    let v = t.to_u64();
    ((v >> TAG_EOL) & 1 == 1, (v >> TAG_EOF) & 1 == 1)
}

/// Unpacks a tag into `(valid, x, y)`.
pub fn untag(t: Tag) -> (bool, usize, usize) {
    let v = t.to_u64();
    let m = (1u64 << COORD_BITS) - 1;
    (
        v & 1 == 1,
        ((v >> 1) & m) as usize,
        ((v >> (1 + COORD_BITS)) & m) as usize,
    )
}

/// `L` registers of tags: `taps[i]` is the input delayed by `i + 1` clocks.
#[derive(LogicBlock)]
pub struct TagPipe<const L: usize> {
    /// The clock.
    pub clock: Signal<In, Clock>,
    /// Synchronous: clears every tag in flight.
    pub reset: Signal<In, bool>,
    /// Tag of the slot entering the stage.
    pub tag_in: Signal<In, Tag>,
    /// The tag delayed by 1 ..= L clocks.
    pub taps: [Signal<Out, Tag>; L],
    regs: [ClearDff<Tag>; L],
}

impl<const L: usize> Default for TagPipe<L> {
    fn default() -> Self {
        Self {
            clock: Default::default(),
            reset: Default::default(),
            tag_in: Default::default(),
            taps: std::array::from_fn(|_| Default::default()),
            regs: std::array::from_fn(|_| Default::default()),
        }
    }
}

impl<const L: usize> Logic for TagPipe<L> {
    #[hdl_gen]
    fn update(&mut self) {
        for i in 0..L {
            self.regs[i].clock.next = self.clock.val();
            self.regs[i].clear.next = self.reset.val();
        }
        self.regs[0].d.next = self.tag_in.val();
        for i in 1..L {
            self.regs[i].d.next = self.regs[i - 1].q.val();
        }
        for i in 0..L {
            self.taps[i].next = self.regs[i].q.val();
        }
    }
}

/// The fields of a tag (wiring; native simulation without the BigUint
/// shifts of rust-hdl's `get_bits`).
#[derive(LogicBlock, Default)]
pub struct TagFields {
    /// A tag.
    pub tag: Signal<In, Tag>,
    /// Its column.
    pub x: Signal<Out, Coord>,
    /// Its row.
    pub y: Signal<Out, Coord>,
    /// It is valid and its row's last pixel.
    pub eol: Signal<Out, bool>,
    /// It is valid and its frame's last pixel.
    pub eof: Signal<Out, bool>,
}

impl Logic for TagFields {
    fn update(&mut self) {
        let t = self.tag.val();
        let (valid, x, y) = untag(t);
        let (eol, eof) = ends(t);
        self.x.next = (x as u64).into();
        self.y.next = (y as u64).into();
        self.eol.next = valid & eol;
        self.eof.next = valid & eof;
    }
    fn connect(&mut self) {
        self.x.connect();
        self.y.connect();
        self.eol.connect();
        self.eof.connect();
    }
    fn hdl(&self) -> Verilog {
        Verilog::Custom(format!(
            "always @(*) begin x = tag[{COORD_BITS}:1]; y = tag[{}:{}]; eol = tag[0] & tag[{TAG_EOL}]; eof = tag[0] & tag[{TAG_EOF}]; end",
            2 * COORD_BITS,
            COORD_BITS + 1
        ))
    }
}

/// A tag from its fields (wiring).
#[derive(LogicBlock, Default)]
pub struct TagJoin {
    /// The slot holds a pixel.
    pub valid: Signal<In, bool>,
    /// Its column.
    pub x: Signal<In, Coord>,
    /// Its row.
    pub y: Signal<In, Coord>,
    /// It is its row's last pixel.
    pub eol: Signal<In, bool>,
    /// It is its frame's last pixel.
    pub eof: Signal<In, bool>,
    /// The tag.
    pub tag: Signal<Out, Tag>,
}

impl Logic for TagJoin {
    fn update(&mut self) {
        let (x, y) = (self.x.val().to_u64(), self.y.val().to_u64());
        self.tag.next = tag_ends(
            self.valid.val(),
            x as usize,
            y as usize,
            self.eol.val(),
            self.eof.val(),
        );
    }
    fn connect(&mut self) {
        self.tag.connect();
    }
    fn hdl(&self) -> Verilog {
        Verilog::Custom("always @(*) tag = {eof, eol, y, x, valid};".into())
    }
}
