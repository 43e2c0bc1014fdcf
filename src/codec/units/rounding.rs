//! `roundf` and the bit-level float tests the constructors' range checks use.

// `roundf` in two forms, the same function (tests hold both equal to
// `f32::round`): where a float-to-integer conversion saturates in hardware
// (Arm: one `vcvt`), truncate and look at the fraction; elsewhere (x86, where
// Rust's saturating `as` costs a compare and two selects) add a magic number.

/// `roundf` of `x` as an integer: to nearest, half away from zero, for
/// |x| < 2^22 (every caller's range check bounds it far below). Single
/// precision only, so a Cortex-M4F does it in its FPU.
#[inline(always)]
pub(crate) fn round_f32(x: f32) -> i32 {
    if cfg!(target_arch = "arm") { round_f32_truncating(x) } else { round_f32_magic(x) }
}

/// [`round_f32`] of an `x` the caller has checked is in [0, 2^23) (one
/// comparison fewer).
#[inline(always)]
pub(crate) fn round_nonnegative_f32(x: f32) -> i32 {
    if cfg!(target_arch = "arm") { round_nonnegative_f32_truncating(x) } else { round_nonnegative_f32_magic(x) }
}

/// ½ − 2⁻²⁵: the one binary32 y ≥ 0 where `trunc(y + ½)` (the sum in
/// binary32) is not `roundf(y)`: the sum rounds up to 1.
pub(crate) const BELOW_HALF: u32 = 0x3EFF_FFFF;

/// 2^23: added to a binary32 in [0, 2^23), it leaves the value rounded to an
/// integer (ties to even, the FPU's default mode) in the low significand bits.
const ROUNDING_F32: f32 = 8_388_608.0;

/// Half away from zero is the sign of `x` times the magnitude rounded half
/// up: [`round_nonnegative_f32_magic`] of |x| (|x| < 2^22 < 2^23), then the
/// sign put back with two integer operations. No float-to-integer
/// conversion, and one tie test instead of one per sign.
#[inline(always)]
pub(super) fn round_f32_magic(x: f32) -> i32 {
    let magnitude = round_nonnegative_f32_magic(x.abs());
    let negative = (x.to_bits() as i32) >> 31; // 0, or −1 for a negative x (−0 too: 0 either way)
    (magnitude ^ negative) - negative
}

/// [`round_f32_magic`] for x in [0, 2^23): a tie is rounded down to even or already up.
#[inline(always)]
pub(super) fn round_nonnegative_f32_magic(x: f32) -> i32 {
    let shifted = x + ROUNDING_F32;
    let nearest_even = shifted.to_bits() as i32 - ROUNDING_F32.to_bits() as i32;
    nearest_even + (x - (shifted - ROUNDING_F32) == 0.5) as i32
}

/// The integer part is exact, and so is the fraction `x − trunc(x)`; a
/// fraction of ½ or more moves one away from zero.
#[inline(always)]
pub(super) fn round_f32_truncating(x: f32) -> i32 {
    let truncated = x as i32;
    let fraction = x - truncated as f32;
    truncated + (fraction >= 0.5) as i32 - (fraction <= -0.5) as i32
}

/// [`round_f32_truncating`] for x ≥ 0.
#[inline(always)]
pub(super) fn round_nonnegative_f32_truncating(x: f32) -> i32 {
    let truncated = x as i32;
    truncated + (x - truncated as f32 >= 0.5) as i32
}

/// `round` (binary64, half away from zero) of `x` as an integer, for
/// |x| < 2^31 (a caller's range check ensures it). On Arm from the bits with
/// integer operations (a Cortex-M4F has no double-precision unit: no
/// soft-float add or compare is linked); elsewhere with the magic-number add
/// of [`round_f32_magic`] in binary64 (fewer instructions there). Tests hold
/// both equal to `f64::round`.
#[inline(always)]
pub(crate) fn round_f64(x: f64) -> i32 {
    if cfg!(target_arch = "arm") { round_f64_from_bits(x) } else { round_f64_magic(x) }
}

/// [`round_f32_magic`] in binary64: the magnitude rounded half up with the
/// 2^52 add (|x| < 2^31 ≪ 2^52), then the sign put back.
#[inline(always)]
pub(super) fn round_f64_magic(x: f64) -> i32 {
    const MAGIC: f64 = 4_503_599_627_370_496.0; // 2^52
    let magnitude = x.abs();
    let shifted = magnitude + MAGIC;
    let nearest_even = (shifted.to_bits() - MAGIC.to_bits()) as i32;
    let magnitude = nearest_even + (magnitude - (shifted - MAGIC) == 0.5) as i32;
    let negative = ((x.to_bits() as i64) >> 63) as i32;
    (magnitude ^ negative) - negative
}

/// [`round_f64`] from the bits alone: integer shifts and one add, no floating
/// point (a Cortex-M4F has no double-precision unit; this spares it the
/// soft-float conversion and comparison routines).
///
/// |x| = m·2^(e−52) with the 53-bit significand m; adding half of the last
/// kept bit and shifting it out is floor(|x| + ½), the magnitude rounded half
/// away from zero. |x| < 2^31 gives e ≤ 30, so the shift is ≥ 22 (a caller's
/// range check ensures it); it is capped at 63, where every |x| < ½ (zero
/// included) gives 0.
#[inline(always)]
pub(super) fn round_f64_from_bits(x: f64) -> i32 {
    const SIGNIFICAND: u64 = (1 << 52) - 1;
    let bits = x.to_bits();
    let exponent = ((bits >> 52) & 0x7FF) as i32 - 1023;
    let significand = (bits & SIGNIFICAND) | (1 << 52);
    let shift = (52 - exponent).min(63) as u32;
    let magnitude = ((significand + (1 << (shift - 1))) >> shift) as i32;
    if bits >> 63 != 0 { -magnitude } else { magnitude }
}

/// |x| ≤ `limit` (a positive finite constant) from the bits: positive
/// binary64 values order as their bit patterns, and a NaN's or an
/// infinity's magnitude bits are above every finite value's.
#[inline(always)]
pub(super) fn within_f64(x: f64, limit: f64) -> bool {
    x.to_bits() & !(1 << 63) <= limit.to_bits()
}

/// True unless `x` is NaN or infinite, from the bits (no float comparison).
pub(super) fn is_finite_f64(x: f64) -> bool {
    const EXPONENT: u64 = 0x7FF << 52;
    x.to_bits() & EXPONENT != EXPONENT
}

/// `x` as binary64, exactly (as `x as f64`), built from its bits: the
/// refusals carry f64 values, and this keeps the soft-float `__aeabi_f2d`
/// out of a Cortex-M4F image (tests hold it equal to `as f64` for every
/// exponent, subnormals included).
pub(super) fn widen(x: f32) -> f64 {
    let bits = x.to_bits();
    let sign = u64::from(bits >> 31) << 63;
    let exponent = (bits >> 23) & 0xFF;
    let fraction = u64::from(bits & 0x7F_FFFF);
    let magnitude = match exponent {
        0 if fraction == 0 => 0,
        // Subnormal: fraction·2^−149; its top bit p becomes the implicit one.
        0 => {
            let top = 63 - fraction.leading_zeros();
            let exponent = u64::from(top) + 1023 - 149;
            (exponent << 52) | ((fraction << (52 - top)) & ((1 << 52) - 1))
        }
        0xFF => (0x7FF << 52) | (fraction << 29),
        _ => ((u64::from(exponent) + 1023 - 127) << 52) | (fraction << 29),
    };
    f64::from_bits(sign | magnitude)
}
