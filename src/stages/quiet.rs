//! [`Quiet`]: a block that native simulation leaves alone in the settle
//! passes where nothing would change in it. The Verilog is untouched.
//!
//! rust-hdl settles a clock edge pass after pass until no signal changes
//! (`simulate`). In a pass, a block runs its `update`, which reads only
//! the values of its own fields (ports, local signals, its sub-blocks'
//! outputs, constants) and writes their `next`, kept from pass to pass;
//! then each field's `update_all` takes on its `next` and, for a
//! sub-block, does the same inside it. Registers load only on a clock edge
//! they see change. So when nothing in the block changed in the previous
//! pass ([`Block::has_changed`] is false) and no input port was given a
//! new value in this one ([`Inputs::pending`]), the pass would write every
//! `next` as it already is and change nothing: skipping it is exact. The
//! first pass always runs.
//!
//! Only the stages that the proposed tops add are wrapped (NCDZP and its
//! lookahead): they are the difference in native speed between the
//! proposed tops and the conventional one (`harris-hdl bench --engine rtl
//! --all`).

use rust_hdl::prelude::*;
use std::ops::{Deref, DerefMut};

/// A block's input ports, for [`Quiet`]: whether any of them has a `next`
/// that is not yet its value.
pub trait Inputs {
    /// An input port was given a new value since its last update.
    fn pending(&self) -> bool;
}

/// Whether a port's `next` differs from its value.
pub fn pending<T: Synth>(s: &Signal<In, T>) -> bool {
    s.next != s.val()
}

/// `B`, skipped in the passes where nothing would change in it (see the
/// module doc). It is `B` to its parent (through `Deref`) and to every
/// probe, so the Verilog, the toggle counts and the names are `B`'s.
#[derive(Clone, Debug)]
pub struct Quiet<B> {
    inner: B,
    ran: bool,
    skipped: u64,
}

impl<B> Quiet<B> {
    /// `inner`, wrapped.
    pub fn new(inner: B) -> Self {
        Self {
            inner,
            ran: false,
            skipped: 0,
        }
    }

    /// The passes skipped so far.
    pub fn skipped(&self) -> u64 {
        self.skipped
    }

    /// The block itself.
    pub fn into_inner(self) -> B {
        self.inner
    }
}

impl<B: Default> Default for Quiet<B> {
    fn default() -> Self {
        Self::new(B::default())
    }
}

impl<B> Deref for Quiet<B> {
    type Target = B;
    fn deref(&self) -> &B {
        &self.inner
    }
}

impl<B> DerefMut for Quiet<B> {
    fn deref_mut(&mut self) -> &mut B {
        &mut self.inner
    }
}

impl<B: Logic> Logic for Quiet<B> {
    fn update(&mut self) {
        self.inner.update();
    }
    fn connect(&mut self) {
        self.inner.connect();
    }
    fn hdl(&self) -> Verilog {
        self.inner.hdl()
    }
    fn timing(&self) -> Vec<TimingInfo> {
        self.inner.timing()
    }
}

impl<B: Block + Inputs> Block for Quiet<B> {
    fn connect_all(&mut self) {
        self.inner.connect_all();
    }
    fn update_all(&mut self) {
        if self.ran && !self.inner.pending() && !self.inner.has_changed() {
            self.skipped += 1;
            return;
        }
        self.ran = true;
        self.inner.update_all();
    }
    fn has_changed(&self) -> bool {
        self.inner.has_changed()
    }
    fn accept(&self, name: &str, probe: &mut dyn Probe) {
        self.inner.accept(name, probe);
    }
}
