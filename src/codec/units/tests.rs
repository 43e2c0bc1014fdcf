use super::rounding::{
    BELOW_HALF, round_f32, round_f32_magic, round_f32_truncating, round_f64_from_bits, round_f64_magic,
    round_nonnegative_f32, round_nonnegative_f32_magic, round_nonnegative_f32_truncating, widen,
};
use super::time::tenths_to_seconds;
use super::*;
use crate::error::EncodeError;
use proptest::prelude::*;

#[test]
fn rounding_is_half_away_from_zero() {
    assert_eq!(round_f32(0.5), 1);
    assert_eq!(round_f32(-0.5), -1);
    assert_eq!(round_f32(1.4999999), 1);
    assert_eq!(round_f32(2.5), 3);
    assert_eq!(round_f32(0.49999997), 0);
    assert_eq!(round_nonnegative_f32(0.49999997), 0);
    for round in [round_nonnegative_f32_magic, round_nonnegative_f32_truncating] {
        assert_eq!(round(0.49999997), 0);
        assert_eq!(round(8_388_607.5), 8_388_608);
    }
    for round in [round_f32_magic, round_f32_truncating] {
        assert_eq!(round(-4_194_303.5), -4_194_304);
        assert_eq!(round(-2.5), -3);
        assert_eq!(round(3.5), 4);
    }
    for round in [round_f64_magic, round_f64_from_bits] {
        assert_eq!(round(0.5), 1);
        assert_eq!(round(-1.5), -2);
        assert_eq!(round(0.49999999999999994), 0);
        assert_eq!(round(-2.5), -3);
        assert_eq!(round(3.5), 4);
        assert_eq!(round(0.0), 0);
        assert_eq!(round(-0.0), 0);
        assert_eq!(round(1.8e9), 1_800_000_000);
        assert_eq!(round(-1_799_999_999.5), -1_800_000_000);
        assert_eq!(round(f64::MIN_POSITIVE), 0);
    }
}

/// The signed roundings against `round` at every half-integer of
/// magnitude below 2^20 and the two binary32 / binary64 neighbours on
/// each side (where a rounding can go wrong), both signs.
#[test]
fn signed_rounding_at_every_half_below_2_20() {
    for n in 0..1i32 << 20 {
        for sign in [1.0f32, -1.0] {
            let half = sign * (n as f32 + 0.5);
            for ulps in -2i32..=2 {
                let x = f32::from_bits((half.to_bits() as i32 + ulps) as u32);
                assert_eq!(round_f32_magic(x) as f32, x.round(), "{x:e}");
                let wide = f64::from_bits((f64::from(half).to_bits() as i64 + i64::from(ulps)) as u64);
                assert_eq!(round_f64_magic(wide) as f64, wide.round(), "{wide:e}");
            }
        }
    }
}

/// The reference's `decodeTimeStamp` division, for every raw value: the
/// table form (Arm) and `seconds` (the division itself elsewhere).
#[test]
fn tenths_are_the_division_for_every_u16() {
    for raw in 0..=u16::MAX {
        let division = raw as f32 / 10.0;
        assert_eq!(tenths_to_seconds(raw).to_bits(), division.to_bits(), "raw {raw}");
        let seconds = TenthsAfterHour::from_raw(raw).seconds();
        assert_eq!(seconds.map(f32::to_bits), (raw != 0xFFFF).then_some(division.to_bits()), "raw {raw}");
    }
}

/// Direction's `trunc(d + ½)`, but at ½ − 2⁻²⁵, is `roundf(d)`: at every
/// binary32 from ¼ to 2 (below ¼ the sum stays under ¾; from 1 up it
/// cannot cross an integer) and within three ulps of every half degree.
#[test]
fn direction_rounding_is_roundf() {
    let reference = |d: f32| match d.round() as u16 {
        360 => (0, false),
        r if r >= 180 => ((r - 180) as u8, true),
        r => (r as u8, false),
    };
    let low = (0.25f32.to_bits()..=2.0f32.to_bits()).map(f32::from_bits);
    let halves = (0..=720u32).flat_map(|n| {
        let tie = n as f32 * 0.5;
        (-3..=3).map(move |k| f32::from_bits(tie.to_bits().wrapping_add_signed(k)))
    });
    for d in low.chain(halves).filter(|d| Direction::RANGE.contains(d)) {
        let ours = Direction::from_degrees(d).unwrap();
        assert_eq!((ours.raw(), ours.west()), reference(d), "{d}");
    }
    assert_eq!(Direction::from_degrees(f32::from_bits(BELOW_HALF)).unwrap().raw(), 0);
}

/// Altitude's `trunc(y + ½)` is `roundf(y)`: at every binary32 in
/// [−1000, −999] (y below 2, where a sum could cross 1) and within three
/// ulps of every half step of the range.
#[test]
fn altitude_rounding_is_roundf() {
    let reference = |m: f32| ((m + 1000.0) / 0.5).round() as u16;
    let near_minimum = ((-999.0f32).to_bits()..=(-1000.0f32).to_bits()).map(f32::from_bits);
    let halves = (0..=65535u32).flat_map(|n| {
        let tie = (n as f32 + 0.5) * 0.5 - 1000.0;
        (-3..=3).map(move |k| f32::from_bits(tie.to_bits().wrapping_add_signed(k)))
    });
    for m in near_minimum.chain(halves).filter(|m| Altitude::RANGE.contains(m)) {
        assert_eq!(Altitude::from_metres("height", m).unwrap().raw(), reference(m), "{m}");
    }
}

/// The reference's `(s − 63.75f) / 0.75f + 0.5f` truncated, for every
/// binary32 speed the multiplier-1 branch takes: (63.75, 254.25].
#[test]
fn speed_multiply_is_the_division_for_every_f32() {
    let (first, last) = (63.75f32.to_bits() + 1, 254.25f32.to_bits());
    for bits in first..=last {
        let speed = f32::from_bits(bits);
        let reference = ((speed - 63.75) / 0.75 + 0.5) as i32;
        let ours = HorizontalSpeed::from_metres_per_second(speed).unwrap();
        assert!(ours.multiplier());
        assert_eq!(i32::from(ours.raw()), reference.clamp(0, 255), "speed {speed}");
    }
}

#[test]
fn widen_is_as_f64() {
    for x in [0.0f32, -0.0, 1.0, -254.5, f32::MIN_POSITIVE, -1e-45, 1.1754942e-38, f32::MAX, f32::INFINITY] {
        assert_eq!(widen(x).to_bits(), (x as f64).to_bits(), "{x:e}");
    }
    assert!(widen(f32::NAN).is_nan());
    for bits in 1..0x80_0000u32 {
        let x = f32::from_bits(bits); // every positive subnormal
        assert_eq!(widen(x).to_bits(), (x as f64).to_bits(), "{x:e}");
    }
}

#[test]
fn reference_examples() {
    // Each line is an example from the reference vectors' README.
    assert_eq!(Angle::latitude("latitude", 5e-8).unwrap().raw(), 1);
    assert_eq!(Angle::latitude("latitude", -1.5e-7).unwrap().raw(), -2);
    for (metres, back) in [(100.3, 100.5), (100.2, 100.0), (-0.1, 0.0), (31767.4, 31767.5)] {
        assert_eq!(Altitude::from_metres("height", metres).unwrap().wire_metres(), back);
    }
    assert_eq!(HorizontalSpeed::from_metres_per_second(255.0).unwrap(), HorizontalSpeed::from_raw(255, true));
    assert_eq!(HorizontalSpeed::from_metres_per_second(254.25).unwrap(), HorizontalSpeed::from_raw(254, true));
    let just_above = HorizontalSpeed::from_metres_per_second(64.0).unwrap();
    assert_eq!((just_above.raw(), just_above.multiplier()), (0, true));
    assert_eq!(just_above.wire_metres_per_second(), 63.75);
    assert_eq!(VerticalSpeed::from_metres_per_second(1.3).unwrap().wire_metres_per_second(), 1.5);
    assert_eq!(VerticalSpeed::from_metres_per_second(-1.3).unwrap().wire_metres_per_second(), -1.5);
    assert_eq!(VerticalSpeed::from_metres_per_second(0.2).unwrap().wire_metres_per_second(), 0.0);
    assert_eq!(VerticalSpeed::from_metres_per_second(63.0).unwrap().raw(), 126);
    assert_eq!(Direction::from_degrees(360.0).unwrap(), Direction::from_raw(0, false));
    assert_eq!(Direction::from_degrees(359.5).unwrap(), Direction::from_raw(0, false));
    assert_eq!(Direction::from_degrees(179.5).unwrap(), Direction::from_raw(0, true));
    assert_eq!(Direction::from_degrees(361.0).unwrap(), Direction::from_raw(181, true));
    assert_eq!(Direction::from_raw(255, true).wire_degrees(), 435.0);
    assert_eq!(TenthsAfterHour::from_seconds(3599.95).unwrap().raw(), 36000);
    assert_eq!(TenthsAfterHour::from_seconds(0.05).unwrap().raw(), 1);
    assert_eq!(TenthsAfterHour::from_raw(65534).seconds(), Some(6553.4));
    assert_eq!(AreaRadius::from_metres(2549).unwrap().metres(), 2540);
}

#[test]
fn refusals_name_the_field() {
    let e = Direction::from_degrees(360.5).unwrap_err();
    assert_eq!(e.field(), Some("direction"));
    assert!(matches!(
        Altitude::from_metres("altitude_geo", f32::NAN),
        Err(EncodeError::NotFinite { field: "altitude_geo" })
    ));
    assert!(HorizontalSpeed::from_metres_per_second(254.5).is_err());
    assert!(VerticalSpeed::from_metres_per_second(62.5).is_err());
    assert!(TenthsAfterHour::from_seconds(3600.5).is_err());
    assert!(Angle::longitude("longitude", 180.000001).is_err());
    assert!(AreaRadius::from_metres(2551).is_err());
}

proptest! {
    #[test]
    fn round_f32_matches_std(x in -4.0e6f32..4.0e6) {
        prop_assert_eq!(round_f32_magic(x) as f32, x.round());
        prop_assert_eq!(round_f32_truncating(x) as f32, x.round());
        if x >= 0.0 {
            prop_assert_eq!(round_nonnegative_f32_magic(x) as f32, x.round());
            prop_assert_eq!(round_nonnegative_f32_truncating(x) as f32, x.round());
        }
    }

    #[test]
    fn round_f32_matches_std_near_halves(n in -100_000i32..100_000, ulps in -3i32..=3) {
        let half = n as f32 + 0.5;
        let x = f32::from_bits((half.to_bits() as i32 + ulps) as u32);
        prop_assert_eq!(round_f32_magic(x) as f32, x.round());
        prop_assert_eq!(round_f32_truncating(x) as f32, x.round());
        if x >= 0.0 {
            prop_assert_eq!(round_nonnegative_f32_magic(x) as f32, x.round());
            prop_assert_eq!(round_nonnegative_f32_truncating(x) as f32, x.round());
        }
    }

    #[test]
    fn round_f64_matches_std(x in -2.1e9f64..2.1e9) {
        prop_assert_eq!(round_f64_magic(x) as f64, x.round());
        prop_assert_eq!(round_f64_from_bits(x) as f64, x.round());
    }

    #[test]
    fn round_f64_matches_std_near_halves(n in -2_000_000_000i64..2_000_000_000, ulps in -3i64..=3) {
        let half = n as f64 + 0.5;
        let x = f64::from_bits((half.to_bits() as i64 + ulps) as u64);
        prop_assert_eq!(round_f64_magic(x) as f64, x.round());
        prop_assert_eq!(round_f64_from_bits(x) as f64, x.round());
    }

    #[test]
    fn widen_matches_as_f64(bits: u32) {
        let x = f32::from_bits(bits);
        prop_assume!(!x.is_nan());
        prop_assert_eq!(widen(x).to_bits(), (x as f64).to_bits());
    }

    /// Each constructor's raw value is the reference encoder's, written
    /// out as its C does it (binary32 `roundf`, binary64 `round`).
    #[test]
    fn constructors_are_the_reference_formulas(any: f32, near in -1100.0f32..3700.0, wide in -180.0f64..=180.0) {
        for x in [any, near] {
        if (-1000.0..=31767.5).contains(&x) {
            let reference = ((x + 1000.0) / 0.5).round().clamp(0.0, 65535.0) as u16;
            prop_assert_eq!(Altitude::from_metres("height", x).unwrap().raw(), reference);
        }
        if (0.0..=360.0).contains(&x) {
            let rounded = match x.round() as u16 { 360 => 0, r => r };
            let reference = if rounded < 180 { (rounded as u8, false) } else { ((rounded - 180) as u8, true) };
            let ours = Direction::from_degrees(x).unwrap();
            prop_assert_eq!((ours.raw(), ours.west()), reference);
        }
        if (0.0..=63.75).contains(&x) {
            let ours = HorizontalSpeed::from_metres_per_second(x).unwrap();
            prop_assert_eq!((ours.raw(), ours.multiplier()), ((x / 0.25 + 0.5) as u8, false));
        }
        if (-62.0..=62.0).contains(&x) {
            let reference = (x / 0.5).round().clamp(-128.0, 127.0) as i8;
            prop_assert_eq!(VerticalSpeed::from_metres_per_second(x).unwrap().raw(), reference);
        }
        if (0.0..=3600.0).contains(&x) {
            let reference = (x * 10.0).round().clamp(0.0, 36000.0) as u16;
            prop_assert_eq!(TenthsAfterHour::from_seconds(x).unwrap().raw(), reference);
        }
        }
        let reference = (wide * 1e7).round() as i64 as i32;
        prop_assert_eq!(Angle::longitude("longitude", wide).unwrap().raw(), reference);
        if (-90.0..=90.0).contains(&wide) {
            prop_assert_eq!(Angle::latitude("latitude", wide).unwrap().raw(), reference);
        }
    }

    /// Every constructor refuses exactly what the reference's checks
    /// refuse, naming NaN and infinities as such.
    #[test]
    fn refusals_match_the_checks(x: f32) {
        let direction = Direction::from_degrees(x);
        prop_assert_eq!(direction.is_ok(), (0.0..=360.0).contains(&x) || x == 361.0);
        if !x.is_finite() {
            prop_assert!(matches!(direction, Err(EncodeError::NotFinite { field: "direction" })), "NaN or infinity");
        } else if let Err(EncodeError::OutOfRange { value, .. }) = direction {
            prop_assert_eq!(value, x as f64);
        }
        prop_assert_eq!(Altitude::from_metres("height", x).is_ok(), (-1000.0..=31767.5).contains(&x));
        prop_assert_eq!(HorizontalSpeed::from_metres_per_second(x).is_ok(), (0.0..=254.25).contains(&x) || x == 255.0);
        prop_assert_eq!(VerticalSpeed::from_metres_per_second(x).is_ok(), (-62.0..=62.0).contains(&x) || x == 63.0);
        prop_assert_eq!(TenthsAfterHour::from_seconds(x).is_ok(), (0.0..=3600.0).contains(&x) || x == 65535.0);
        let latitude = Angle::latitude("latitude", x as f64);
        prop_assert_eq!(latitude.is_ok(), (-90.0..=90.0).contains(&x));
        if !x.is_finite() {
            prop_assert!(matches!(latitude, Err(EncodeError::NotFinite { field: "latitude" })), "NaN or infinity");
        }
    }

    #[test]
    fn altitude_within_half_step(m in -1000.0f32..=31767.5) {
        let a = Altitude::from_metres("altitude_geo", m).unwrap();
        prop_assert!((a.wire_metres() - m).abs() <= 0.25 + m.abs() * 1e-6);
    }

    #[test]
    fn speed_within_step(s in 0.0f32..=254.25) {
        let v = HorizontalSpeed::from_metres_per_second(s).unwrap();
        let step = if s <= 63.75 { 0.125 } else { 0.375 };
        prop_assert!((v.wire_metres_per_second() - s).abs() <= step + 1e-4);
    }
}
