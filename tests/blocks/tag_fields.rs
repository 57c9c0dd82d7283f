//! `stages::tag::TagFields`: the column, row and ends of a tag.

use super::harness::{check, vectors};
use harris_hdl::params::TAG_BITS;
use harris_hdl::stages::tag::TagFields;

#[test]
fn fields_of_every_kind_of_tag() {
    check(
        TagFields::default(),
        &["tag"],
        &["x", "y", "eol", "eof"],
        None,
        &vectors(&[TAG_BITS], 300, 51),
        |u, v| u.tag.next = v[0].into(),
        |u| {
            vec![
                u.x.val().to_u64(),
                u.y.val().to_u64(),
                u.eol.val().into(),
                u.eof.val().into(),
            ]
        },
    );
}
