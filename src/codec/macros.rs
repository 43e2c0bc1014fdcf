//! `code_enum!`: a spec enum as a bounded newtype over its wire code.
//!
//! Every code a field of `BITS` bits can hold is representable (unassigned
//! codes are kept, so a decoded message re-encodes unchanged), and nothing
//! wider can be built: the value is checked once, in `new`.

macro_rules! code_enum {
    (
        $(#[$meta:meta])*
        pub struct $name:ident : $bits:literal bits, field $field:literal {
            $( $(#[$vmeta:meta])* $code:literal => $const:ident = $text:literal, )*
        }
    ) => {
        $(#[$meta])*
        #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Default)]
        pub struct $name(u8);

        #[allow(missing_docs)]
        impl $name {
            $( $(#[$vmeta])* pub const $const: Self = Self($code); )*

            /// Width of the field on the wire, in bits.
            pub const BITS: u32 = $bits;
            /// Largest code the field can hold.
            pub const MAX: u8 = ((1u16 << $bits) - 1) as u8;
            /// Name of the field in JSON and in error messages.
            pub const FIELD: &'static str = $field;

            /// Builds the value from its code, refusing codes wider than the field.
            pub const fn new(code: u8) -> Result<Self, $crate::error::EncodeError> {
                if code > Self::MAX {
                    return Err($crate::error::EncodeError::OutOfRange {
                        field: $field,
                        value: code as f64,
                        min: 0.0,
                        max: Self::MAX as f64,
                        unknown: None,
                    });
                }
                Ok(Self(code))
            }

            /// Builds the value from any integer (JSON, C `int` fields).
            pub fn try_from_i64(code: i64) -> Result<Self, $crate::error::EncodeError> {
                if !(0..=Self::MAX as i64).contains(&code) {
                    return Err($crate::error::EncodeError::OutOfRange {
                        field: $field,
                        value: code as f64,
                        min: 0.0,
                        max: Self::MAX as f64,
                        unknown: None,
                    });
                }
                Ok(Self(code as u8))
            }

            /// Takes the low `BITS` bits of a wire byte: every value is valid.
            #[inline(always)]
            pub(crate) const fn from_wire(bits: u8) -> Self {
                Self(bits & Self::MAX)
            }

            /// The wire code.
            #[inline(always)]
            pub const fn code(self) -> u8 {
                self.0
            }

            /// The reference constant's name, lowercase and without its
            /// prefix (`ODID_UATYPE_AEROPLANE` → `"aeroplane"`), or `None` for
            /// an unassigned code.
            pub const fn name(self) -> Option<&'static str> {
                match self.0 {
                    $( $code => Some($text), )*
                    _ => None,
                }
            }

            /// The value whose `name()` is `text`.
            pub fn from_name(text: &str) -> Option<Self> {
                match text {
                    $( $text => Some(Self($code)), )*
                    _ => None,
                }
            }

            /// Every assigned code.
            pub const ASSIGNED: &'static [Self] = &[$(Self($code)),*];
        }

        impl core::fmt::Display for $name {
            fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
                match self.name() {
                    Some(text) => f.write_str(text),
                    None => write!(f, "{}", self.0),
                }
            }
        }

    };
}

/// Getter, setter and builder of one field of a message held as its wire
/// image (`struct M(Bytes)`): `$get(&self)` reads the field from the bytes,
/// `$set(&mut self, value)` writes only that field's bits, `$with(self, value)`
/// is the builder form. Every value of the field's type is valid, so neither
/// can fail: ranges are checked when the value is built.
macro_rules! wire_field {
    (
        $(#[$meta:meta])*
        $get:ident / $set:ident / $with:ident : $ty:ty,
        read |$b:ident| $read:expr,
        write |$bw:ident, $v:ident| $write:expr
    ) => {
        $(#[$meta])*
        #[inline(always)]
        pub const fn $get(&self) -> $ty {
            let $b = &self.0;
            $read
        }

        #[doc = concat!("Sets [`Self::", stringify!($get), "`], leaving every other bit unchanged.")]
        #[inline(always)]
        pub fn $set(&mut self, $v: $ty) {
            let $bw = &mut self.0;
            $write
        }

        #[doc = concat!("This message with [`Self::", stringify!($get), "`] set.")]
        #[inline(always)]
        #[must_use]
        pub fn $with(mut self, value: $ty) -> Self {
            self.$set(value);
            self
        }
    };
}

/// `wire_field!` for a `code_enum!` field of a few bits.
macro_rules! code_field {
    ($(#[$meta:meta])* $get:ident / $set:ident / $with:ident : $ty:ty = $field:expr) => {
        wire_field! {
            $(#[$meta])*
            $get / $set / $with : $ty,
            read |b| <$ty>::from_wire($crate::wire::get_bits(b, $field)),
            write |b, v| $crate::wire::put_bits(b, $field, v.code())
        }
    };
}

/// The protocol version accessors every message shares.
macro_rules! protocol_version_field {
    () => {
        wire_field! {
            /// Protocol version nibble (byte 0, bits 0–3).
            protocol_version / set_protocol_version / with_protocol_version : $crate::ProtocolVersion,
            read |b| $crate::ProtocolVersion::from_wire(b[0]),
            write |b, v| $crate::wire::put_bits(b, $crate::wire::PROTOCOL_VERSION, v.code())
        }
    };
}

/// Test support: `$set` given the value `$get` reads from `$donor` turns
/// `$base` into `$base` with exactly the bits of `$fields` taken from
/// `$donor`, and `$get` then reads that value.
#[cfg(test)]
macro_rules! assert_setter {
    ($base:expr, $donor:expr, $get:ident / $set:ident, [$($field:expr),+ $(,)?]) => {{
        let (base, donor) = ($base, $donor);
        let mut m = base;
        m.$set(donor.$get());
        let mut expected = base.encode();
        $( $crate::wire::copy_field(&mut expected, &donor.encode(), $field); )+
        assert_eq!(m.encode(), expected, "{} writes only {:?}", stringify!($set), [$($field.name),+]);
        assert_eq!(m.$get(), donor.$get(), "{} reads back", stringify!($get));
    }};
}

/// `wire_field!` for a latitude or longitude (i32, 1e-7°).
macro_rules! angle_field {
    ($(#[$meta:meta])* $get:ident / $set:ident / $with:ident = $field:expr) => {
        wire_field! {
            $(#[$meta])*
            $get / $set / $with : $crate::Angle,
            read |b| $crate::Angle::from_raw($crate::wire::get_u32(b, $field) as i32),
            write |b, v| $crate::wire::put_u32(b, $field, v.raw() as u32)
        }
    };
}

/// `wire_field!` for an altitude (u16, (m + 1000) / 0.5).
macro_rules! altitude_field {
    ($(#[$meta:meta])* $get:ident / $set:ident / $with:ident = $field:expr) => {
        wire_field! {
            $(#[$meta])*
            $get / $set / $with : $crate::Altitude,
            read |b| $crate::Altitude::from_raw($crate::wire::get_u16(b, $field)),
            write |b, v| $crate::wire::put_u16(b, $field, v.raw())
        }
    };
}

/// What every message held as its wire image has: `encode`, `as_bytes` and
/// the protocol version accessors; with `checked by type`, also `EMPTY`,
/// `Default` and a `decode` that checks only the type nibble (the
/// reference's rule for every message but Authentication).
macro_rules! wire_image {
    ($ty:ident) => {
        impl $ty {
            /// Encodes the message: its bytes.
            #[inline(always)]
            pub const fn encode(&self) -> $crate::wire::Bytes {
                self.0
            }

            /// The wire image.
            #[inline(always)]
            pub const fn as_bytes(&self) -> &$crate::wire::Bytes {
                &self.0
            }

            protocol_version_field!();

            /// The value of bytes already checked (by [`crate::message::Kind::of`]).
            #[inline(always)]
            pub(crate) const fn from_checked(b: &$crate::wire::Bytes) -> Self {
                Self(*b)
            }
        }
    };
    ($ty:ident, checked by type $message_type:expr) => {
        wire_image!($ty);

        impl Default for $ty {
            /// Protocol version 2, every field zero on the wire.
            fn default() -> Self {
                Self::EMPTY
            }
        }

        impl $ty {
            /// Protocol version 2, every other byte zero.
            pub const EMPTY: Self = {
                let mut b = [0u8; $crate::MESSAGE_SIZE];
                b[0] = $crate::wire::header($message_type, $crate::ProtocolVersion::F3411_22);
                Self(b)
            };

            /// Decodes the message. Only the type nibble is checked (as the
            /// reference does): every value of every field is kept.
            #[inline]
            pub fn decode(bytes: &$crate::wire::Bytes) -> Result<Self, $crate::DecodeError> {
                $crate::wire::expect_type(bytes, $message_type)?;
                Ok(Self(*bytes))
            }
        }
    };
}
