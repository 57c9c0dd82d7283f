//! `stages::reg::ClearDff`: `q <= clear ? 0 : d` at the rising edge.

use super::harness::{check, vectors};
use harris_hdl::params::TAG_BITS;
use harris_hdl::stages::reg::ClearDff;
use rust_hdl::prelude::*;

#[test]
fn clear_and_load_of_a_tag_register() {
    check(
        ClearDff::<Bits<TAG_BITS>>::default(),
        &["d", "clear"],
        &["q"],
        Some(|u: &mut ClearDff<Bits<TAG_BITS>>, high| u.clock.next = Clock { clk: high }),
        &vectors(&[TAG_BITS, 1], 300, 41),
        |u, v| {
            u.d.next = v[0].into();
            u.clear.next = v[1] != 0;
        },
        |u| vec![u.q.val().to_u64()],
    );
}
