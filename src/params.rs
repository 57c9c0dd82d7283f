//! Every width and limit of the design, in one place, with its derivation.
//!
//! All values travel through the hardware as plain `Bits` (two's complement
//! where a value is signed), because rust-hdl simulates `Bits<N>` with
//! `N <= 32` as native integers while `Signed<N>` goes through BigInt. The
//! derivations below are checked at compile time at the bottom of this file
//! and by the worst-case tests in `tests/widths.rs`.
//!
//! | quantity | range | bits |
//! |---|---|---|
//! | pixel `p` | 0 ..= 255 | 8 unsigned |
//! | `Ix`, `Iy` = difference of two pixels | -255 ..= 255 | 9 signed |
//! | `Ix^2`, `Iy^2` | 0 ..= 65 025 | 16 unsigned |
//! | `Ix*Iy` | -65 025 ..= 65 025 | 17 signed |
//! | weighted sums (weights add to 16) of squares | 0 ..= 1 040 400 | 20 unsigned |
//! | weighted sum of `Ix*Iy` | -1 040 400 ..= 1 040 400 | 21 signed |
//! | `a`, `c` = sum >> 4 | 0 ..= 65 025 | 16 unsigned |
//! | `b` = sum >> 4 (floor) | -65 025 ..= 65 025 | 17 signed |
//! | `a*c`, `b*b` | 0 ..= 4 228 250 625 | 32 unsigned |
//! | `a+c` | 0 ..= 130 050 | 17 unsigned |
//! | `(a+c)^2 >> 4` | 0 ..= 1 057 062 656 | 30 unsigned |
//! | `R = a*c - b*b - ((a+c)^2 >> 4)` | -5 285 313 281 ..= 4 228 250 625 | 34 signed |
//! | `S` (0 or `R > T >= 0`), `T` | 0 ..= 2^32 - 1 | 32 unsigned |
//!
//! `R`'s upper bound is loose (`a*c - (a+c)^2/16 <= 3/4 * 65 025^2` in fact),
//! but already below 2^32, so a positive `R` and hence every score fits an
//! unsigned 32-bit value and the threshold `T` is a 32-bit unsigned port.

/// Bits of a gray pixel.
pub const PIXEL_BITS: usize = 8;
/// Bits of a gradient `Ix`, `Iy` (signed).
pub const GRAD_BITS: usize = PIXEL_BITS + 1;
/// Bits of `Ix^2` and `Iy^2` (unsigned; `255^2 = 65 025 < 2^16`).
pub const SQ_BITS: usize = 16;
/// Bits of `Ix*Iy` (signed; `|Ix*Iy| <= 65 025 < 2^16`).
pub const CROSS_BITS: usize = 17;
/// Bits of a column's `[1, 2, 1]` sum of squares (unsigned; `4 * 65 025 < 2^18`).
pub const COL_SQ_BITS: usize = SQ_BITS + 2;
/// Bits of a column's `[1, 2, 1]` sum of `Ix*Iy` (signed).
pub const COL_CROSS_BITS: usize = CROSS_BITS + 2;
/// Bits of the Gaussian-weighted sum of squares (unsigned; `16 * 65 025 < 2^20`).
pub const SUM_SQ_BITS: usize = SQ_BITS + 4;
/// Bits of the Gaussian-weighted sum of `Ix*Iy` (signed).
pub const SUM_CROSS_BITS: usize = CROSS_BITS + 4;
/// Right shift that normalises the Gaussian sums (weights add up to 16).
pub const GAUSS_SHIFT: usize = 4;
/// Bits of the smoothed `a` and `c` (unsigned).
pub const AC_BITS: usize = SUM_SQ_BITS - GAUSS_SHIFT;
/// Bits of the smoothed `b` (signed).
pub const B_BITS: usize = SUM_CROSS_BITS - GAUSS_SHIFT;
/// Bits of `a*c` and `b*b` (unsigned).
pub const PROD_BITS: usize = 2 * AC_BITS;
/// Bits of `a + c` (unsigned).
pub const TRACE_BITS: usize = AC_BITS + 1;
/// `k = 1/16` is this right shift of `(a+c)^2`.
pub const K_SHIFT: usize = 4;
/// Bits of `(a+c)^2 >> 4` (unsigned).
pub const KTERM_BITS: usize = 2 * TRACE_BITS - K_SHIFT;
/// Bits of the corner response `R` (signed).
pub const R_BITS: usize = 34;
/// Bits of a thresholded score `S` and of the threshold `T` (unsigned).
pub const SCORE_BITS: usize = 32;

/// Bits of a pixel coordinate (`x`, `y`) in the stream, the corner events
/// and the `width`/`height` ports: frames of up to `2^COORD_BITS` a side.
/// It is fixed by the largest size a core may be built for, [`MAX_SIDE`]:
/// a coordinate width that followed each build's `--max-size` would make
/// every stage generic over it, for two bits of each tag register.
pub const COORD_BITS: usize = 12;
/// Bits of the `width` and `height` ports (7 ..= 4096 needs one more bit
/// than a coordinate).
pub const SIZE_BITS: usize = COORD_BITS + 1;
/// Address bits of a row buffer (its depth is the build's maximum width).
pub const ADDR_BITS: usize = COORD_BITS;
/// Bit of a tag that marks a row's last pixel (`x == W-1`).
pub const TAG_EOL: usize = 1 + 2 * COORD_BITS;
/// Bit of a tag that marks a frame's last pixel (`(W-1, H-1)`).
pub const TAG_EOF: usize = TAG_EOL + 1;
/// A stream tag: `valid` in bit 0, `x` in bits 1..=12, `y` in bits
/// 13..=24, end of row in bit 25, end of frame in bit 26.
pub const TAG_BITS: usize = TAG_EOF + 1;

/// The largest side of a frame any core may be built for.
pub const MAX_SIDE: usize = 1 << COORD_BITS;
/// Smallest image with one non-maximal-suppression decision (at (3, 3)).
pub const MIN_SIDE: usize = 7;

/// Largest pixel value.
pub const PIXEL_MAX: i64 = (1 << PIXEL_BITS) - 1;
/// The threshold `T` the command line and the THRESHOLD register start with.
pub const DEFAULT_THRESHOLD: u32 = 1_000_000;
/// Largest threshold the `threshold` port takes.
pub const THRESHOLD_MAX: u64 = (1u64 << SCORE_BITS) - 1;

/// Gaussian weights, row by row; they add up to `1 << GAUSS_SHIFT`.
pub const GAUSS: [[i64; 3]; 3] = [[1, 2, 1], [2, 4, 2], [1, 2, 1]];

/// Checks that `width x height` is a size a core may be built for, or a
/// frame a core built for the largest size can take.
pub fn check_frame_size(width: usize, height: usize) -> Result<(), String> {
    check_fits(width, height, MAX_SIDE, MAX_SIDE)
}

/// Checks that a `width x height` frame fits a core built for
/// `max_width x max_height`.
pub fn check_fits(
    width: usize,
    height: usize,
    max_width: usize,
    max_height: usize,
) -> Result<(), String> {
    if width < MIN_SIDE || height < MIN_SIDE {
        return Err(format!(
            "image is {width} x {height}; the detector needs at least {MIN_SIDE} x {MIN_SIDE}"
        ));
    }
    if width > max_width || height > max_height {
        let what = if (max_width, max_height) == (MAX_SIDE, MAX_SIDE) {
            format!("the detector takes at most {MAX_SIDE} x {MAX_SIDE}")
        } else {
            format!("the core is built for at most {max_width} x {max_height} (--max-size)")
        };
        return Err(format!("image is {width} x {height}; {what}"));
    }
    Ok(())
}

// The derivations above, checked by the compiler.
const _: () = {
    let grad_max = PIXEL_MAX;
    let sq_max = grad_max * grad_max;
    assert!(sq_max < 1 << SQ_BITS);
    assert!(sq_max < 1 << (CROSS_BITS - 1));
    let sum_max = 16 * sq_max;
    assert!(sum_max < 1 << SUM_SQ_BITS);
    assert!(sum_max < 1 << (SUM_CROSS_BITS - 1));
    let ac_max = sum_max >> GAUSS_SHIFT;
    assert!(ac_max < 1 << AC_BITS);
    assert!(ac_max < 1 << (B_BITS - 1));
    assert!(ac_max * ac_max < 1 << PROD_BITS);
    assert!(2 * ac_max < 1 << TRACE_BITS);
    let kterm_max = ((2 * ac_max) * (2 * ac_max)) >> K_SHIFT;
    assert!(kterm_max < 1 << KTERM_BITS);
    let r_max = ac_max * ac_max;
    let r_min = -(ac_max * ac_max) - kterm_max;
    assert!(r_max < 1 << (R_BITS - 1));
    assert!(r_min >= -(1 << (R_BITS - 1)));
    assert!(r_max < 1 << SCORE_BITS);
    assert!(ADDR_BITS <= COORD_BITS);
    assert!(TAG_BITS <= 32);
    // hdl_gen needs literal bit numbers: these are the ones it uses.
    assert!(TAG_EOL == 25 && TAG_EOF == 26 && COORD_BITS == 12 && SIZE_BITS == 13);
    assert!(MAX_SIDE < 1 << SIZE_BITS);
};

// ------------------------------------------------- proposed architecture

/// Bits of `|Ix|`, `|Iy|`.
pub const ABS_BITS: usize = PIXEL_BITS;
/// Bits of a column sum of three `|Ix|` (`3 * 255 = 765 < 2^10`).
pub const COLSUM_BITS: usize = 10;
/// Bits of `a'`, `c'` (`9 * 255 = 2295 < 2^12`).
pub const ABSSUM_BITS: usize = 12;
/// Bits of `q = a' * c'` (`2295^2 = 5 267 025 < 2^23`).
pub const Q_BITS: usize = 23;
/// Bits of the pruning numerator (`num < 4096`).
pub const FRAC_NUM_BITS: usize = 12;
/// The pruning fraction is `num / 2^FRAC_SHIFT`; `t = (M * num) >> FRAC_SHIFT`
/// is below `M` (`num < 2^FRAC_SHIFT`), so it fits `Q_BITS`.
pub const FRAC_SHIFT: usize = 12;
/// Bits of the `stat_prune_threshold` port (`t`, zero-extended).
pub const PRUNE_T_BITS: usize = 32;
/// Bits of the per-frame count of pruned centres (`4092^2 < 2^24`).
pub const COUNT_BITS: usize = 2 * COORD_BITS;

const _: () = {
    let colsum = 3 * PIXEL_MAX;
    assert!(colsum < 1 << COLSUM_BITS);
    let abssum = 3 * colsum;
    assert!(abssum < 1 << ABSSUM_BITS);
    assert!(abssum * abssum < 1 << Q_BITS);
    assert!(FRAC_NUM_BITS <= FRAC_SHIFT);
    assert!((((1i64 << Q_BITS) - 1) * ((1 << FRAC_NUM_BITS) - 1)) >> FRAC_SHIFT < 1 << Q_BITS);
    assert!(Q_BITS <= PRUNE_T_BITS);
    assert!(((MAX_SIDE - 4) * (MAX_SIDE - 4)) < 1 << COUNT_BITS);
};
