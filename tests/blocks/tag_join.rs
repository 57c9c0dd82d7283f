//! `stages::tag::TagJoin`: a tag from its fields.

use super::harness::{check, vectors};
use harris_hdl::params::COORD_BITS;
use harris_hdl::stages::tag::TagJoin;

#[test]
fn tags_from_every_kind_of_field() {
    check(
        TagJoin::default(),
        &["valid", "x", "y", "eol", "eof"],
        &["tag"],
        None,
        &vectors(&[1, COORD_BITS, COORD_BITS, 1, 1], 300, 61),
        |u, v| {
            u.valid.next = v[0] != 0;
            u.x.next = v[1].into();
            u.y.next = v[2].into();
            u.eol.next = v[3] != 0;
            u.eof.next = v[4] != 0;
        },
        |u| vec![u.tag.val().to_u64()],
    );
}
