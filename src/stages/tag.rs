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
//!
//! Between Gradient Computation and Non-Maximal Suppression no stage needs
//! the position: Product and Smoothing read the valid bit, Response the
//! valid and frame-end bits and whether the centre is in its domain. So
//! those stages carry five [`Flags`] (valid, `eol`, `eof`, `start`, the
//! frame's first slot, and `domain`, `x >= 4` and `y >= 4`), which
//! [`Slim`] makes of a tag, and [`TagCount`] counts the position again
//! for Non-Maximal Suppression, from the slots' order (every valid slot is
//! the next column of its row, from a first column `x0`, in raster
//! order): 5 bits in the registers of those stages instead of 27, and the
//! column no longer counting in each of them.

use super::reg::ClearDff;
use crate::params::{COORD_BITS, SIZE_BITS, TAG_BITS, TAG_EOF, TAG_EOL};
use rust_hdl::prelude::*;

pub use flags::Flags;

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

/// The flags of a slot (`LogicStruct` writes undocumented methods).
#[allow(missing_docs)]
mod flags {
    use rust_hdl::prelude::*;

    /// What the stages between Gradient Computation and Non-Maximal
    /// Suppression know of a slot, bit 0 first.
    #[derive(Clone, Copy, Debug, Eq, Default, LogicStruct)]
    pub struct Flags {
        /// The slot holds a pixel (a column, a centre).
        pub valid: bool,
        /// Valid, and its trigger is its row's last pixel.
        pub eol: bool,
        /// Valid, and its trigger is its frame's last pixel.
        pub eof: bool,
        /// Valid, and the frame's first slot (its trigger `(x0, 0)`).
        pub start: bool,
        /// Valid, and its centre `(x-2, y-2)` is in the centre domain
        /// (`x >= 4` and `y >= 4`).
        pub domain: bool,
    }
    crate::stages::fields_eq!(Flags: valid, eol, eof, start, domain);
}

/// The flags of a valid slot with trigger `(x, y)`, in a stream whose rows
/// start at column `x0`.
pub fn flags_of(x0: usize, x: usize, y: usize, eol: bool, eof: bool) -> Flags {
    Flags {
        valid: true,
        eol,
        eof,
        start: (x, y) == (x0, 0),
        domain: x >= 4 && y >= 4,
    }
}

/// `L` registers of tags (or of any value, as [`Flags`]): `taps[i]` is the
/// input delayed by `i + 1` clocks.
#[derive(LogicBlock)]
pub struct TagPipe<const L: usize, T: Synth = Tag> {
    /// The clock.
    pub clock: Signal<In, Clock>,
    /// Synchronous: clears every tag in flight.
    pub reset: Signal<In, bool>,
    /// Tag of the slot entering the stage.
    pub tag_in: Signal<In, T>,
    /// The tag delayed by 1 ..= L clocks.
    pub taps: [Signal<Out, T>; L],
    regs: [ClearDff<T>; L],
}

/// `L` registers of [`Flags`].
pub type FlagPipe<const L: usize> = TagPipe<L, Flags>;

impl<const L: usize, T: Synth> Default for TagPipe<L, T> {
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

impl<const L: usize, T: Synth> Logic for TagPipe<L, T> {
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

/// The [`Flags`] of a tag (wiring), in a stream whose rows start at column
/// `x0`.
#[derive(LogicBlock)]
pub struct Slim {
    /// A tag.
    pub tag: Signal<In, Tag>,
    /// Its flags.
    pub flags: Signal<Out, Flags>,
    fields: TagFields,
    x0: Constant<Coord>,
    zero: Constant<Coord>,
    /// The bits above bit 1: `v >= 4` iff one of them is set (a bit
    /// test, where yosys maps a compare with a constant to a carry chain).
    above1: Constant<Coord>,
}

impl Slim {
    /// The flags of a stream whose rows start at column `x0`.
    pub fn new(x0: usize) -> Self {
        Self {
            tag: Default::default(),
            flags: Default::default(),
            fields: Default::default(),
            x0: Constant::new((x0 as u64).into()),
            zero: Constant::new(0.into()),
            above1: Constant::new((((1u64 << COORD_BITS) - 1) & !3).into()),
        }
    }
}

impl Logic for Slim {
    #[hdl_gen]
    fn update(&mut self) {
        self.fields.tag.next = self.tag.val();
        self.flags.next.valid = self.tag.val().get_bit(0);
        self.flags.next.eol = self.fields.eol.val();
        self.flags.next.eof = self.fields.eof.val();
        self.flags.next.start = self.tag.val().get_bit(0)
            & (self.fields.x.val() == self.x0.val())
            & (self.fields.y.val() == self.zero.val());
        self.flags.next.domain = self.tag.val().get_bit(0)
            & ((self.fields.x.val() & self.above1.val()) != self.zero.val())
            & ((self.fields.y.val() & self.above1.val()) != self.zero.val());
    }
}

/// The tag of each slot from its [`Flags`]: counts the position again, in
/// a stream whose rows start at column `x0` (wiring and a register of the
/// next position). A valid slot is at the next position, or at `(x0, 0)`
/// when it starts a frame or follows a frame's end or `reset`; the one
/// after it is the next column, or `x0` of the next row after a row's end.
/// An invalid slot's tag has the next position.
#[derive(LogicBlock)]
pub struct TagCount {
    /// The clock.
    pub clock: Signal<In, Clock>,
    /// Synchronous reset, active high: the next valid slot is `(x0, 0)`.
    pub reset: Signal<In, bool>,
    /// The slot's flags.
    pub flags: Signal<In, Flags>,
    /// Its tag.
    pub tag: Signal<Out, Tag>,
    next_x: DFF<Coord>,
    next_y: DFF<Coord>,
    /// Inside a frame: the next valid slot is at `next_x`, `next_y`.
    run: ClearDff<bool>,
    /// The slot is at `(x0, 0)`.
    restart: Signal<Local, bool>,
    x: Signal<Local, Coord>,
    y: Signal<Local, Coord>,
    tag_join: TagJoin,
    x0: Constant<Coord>,
    x1: Constant<Coord>,
    zero: Constant<Coord>,
    one: Constant<Coord>,
}

impl TagCount {
    /// The positions of a stream whose rows start at column `x0`.
    pub fn new(x0: usize) -> Self {
        Self {
            clock: Default::default(),
            reset: Default::default(),
            flags: Default::default(),
            tag: Default::default(),
            next_x: Default::default(),
            next_y: Default::default(),
            run: Default::default(),
            restart: Default::default(),
            x: Default::default(),
            y: Default::default(),
            tag_join: Default::default(),
            x0: Constant::new((x0 as u64).into()),
            x1: Constant::new((x0 as u64 + 1).into()),
            zero: Constant::new(0.into()),
            one: Constant::new(1.into()),
        }
    }
}

impl Logic for TagCount {
    #[hdl_gen]
    fn update(&mut self) {
        dff_setup!(self, clock, next_x, next_y);
        self.run.clock.next = self.clock.val();
        self.run.clear.next = self.reset.val();
        self.run.d.next = self.run.q.val();
        self.restart.next = !self.run.q.val() | self.flags.val().start;
        self.x.next = self.next_x.q.val();
        self.y.next = self.next_y.q.val();
        if self.restart.val() {
            self.x.next = self.x0.val();
            self.y.next = self.zero.val();
        }
        // The increments are of the registers, and the restart chooses
        // after them (no multiplexer in front of a carry chain).
        if self.flags.val().valid {
            self.run.d.next = !self.flags.val().eof;
            self.next_x.d.next = self.next_x.q.val() + self.one.val();
            self.next_y.d.next = self.next_y.q.val();
            if self.restart.val() {
                self.next_x.d.next = self.x1.val();
                self.next_y.d.next = self.zero.val();
            }
            if self.flags.val().eol {
                self.next_x.d.next = self.x0.val();
                self.next_y.d.next = self.next_y.q.val() + self.one.val();
                if self.restart.val() {
                    self.next_y.d.next = self.one.val();
                }
            }
        }
        self.tag_join.valid.next = self.flags.val().valid;
        self.tag_join.x.next = self.x.val();
        self.tag_join.y.next = self.y.val();
        self.tag_join.eol.next = self.flags.val().eol;
        self.tag_join.eof.next = self.flags.val().eof;
        self.tag.next = self.tag_join.tag.val();
    }
}

/// [`TagCount`] in software, for tests and probes: the position of each
/// slot of a stream of [`Flags`] whose rows start at column `x0`.
#[derive(Clone, Copy, Debug)]
pub struct Recount {
    x0: usize,
    next: Option<(usize, usize)>,
}

impl Recount {
    /// A stream whose rows start at column `x0`, after `reset`.
    pub fn new(x0: usize) -> Self {
        Self { x0, next: None }
    }

    /// The slot's `(valid, x, y)`; an invalid slot's position is the next
    /// one.
    pub fn step(&mut self, f: Flags) -> (bool, usize, usize) {
        let (x, y) = match self.next {
            Some(p) if !f.start => p,
            _ => (self.x0, 0),
        };
        if f.valid {
            self.next = if f.eof {
                None
            } else if f.eol {
                Some((self.x0, y + 1))
            } else {
                Some((x + 1, y))
            };
        }
        (f.valid, x, y)
    }
}
