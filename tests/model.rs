//! The model's behaviour on images whose corners are known.

mod common;

use common::fixture;
use harris_hdl::model;

#[test]
fn square_has_four_corners_at_its_corners() {
    let corners = model::detect(&fixture("square.png"), 1_000_000);
    let expected = [(11, 8), (20, 8), (11, 15), (20, 15)];
    assert_eq!(corners.len(), 4, "{corners:?}");
    for (c, (x, y)) in corners.iter().zip(expected) {
        assert!(
            c.x.abs_diff(x) <= 1 && c.y.abs_diff(y) <= 1,
            "{c:?} vs ({x}, {y})"
        );
    }
    // The square is symmetric: the four scores are equal.
    assert!(corners.iter().all(|c| c.score == corners[0].score));
}

#[test]
fn flat_and_step_have_no_corners() {
    assert!(model::detect(&fixture("flat.png"), 0).is_empty());
    assert!(model::detect(&fixture("step.png"), 1_000_000).is_empty());
    // An edge has R <= 0 along it (one strong eigenvalue).
    let t = model::trace(&fixture("step.png"), 0);
    assert!(t.r.data.iter().all(|&r| r <= 0));
}

#[test]
fn kernels_follow_the_formulas() {
    assert_eq!(model::gradient(10, 250, 255, 0), (240, -255));
    assert_eq!(model::product(-255, 255), (65025, 65025, -65025));
    // Floor, not truncation, for negative sums: -17 >> 4 = -2.
    let mut w = [[0; 3]; 3];
    w[1][1] = -17 * 4;
    assert_eq!(model::smooth(&w), -17);
    w[1][1] = -1;
    assert_eq!(model::smooth(&w), -1);
    assert_eq!(
        model::response(100, 10, 50),
        100 * 50 - 100 - ((150 * 150) >> 4)
    );
    assert_eq!(model::threshold(5, 5), 0);
    assert_eq!(model::threshold(6, 5), 6);
    assert_eq!(model::threshold(-6, 0), 0);
    // Ties: >= the earlier neighbours, > the later ones.
    let plateau = [[3, 3, 3], [3, 3, 0], [0, 0, 0]];
    assert!(model::nms(&plateau));
    let later_tie = [[0, 0, 0], [0, 3, 3], [0, 0, 0]];
    assert!(!model::nms(&later_tie));
    assert!(!model::nms(&[[0; 3]; 3]));
}
