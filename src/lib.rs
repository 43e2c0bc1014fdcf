//! # ridx — Remote ID, exact
//!
//! Bit-exact encoders and decoders for the standard Remote ID broadcast
//! messages (ASTM F3411-22a, ASD-STAN EN 4709-002, "Open Drone ID").
//!
//! A receiver's API in two lines:
//!
//! ```
//! let bytes = [0x02u8, 0x12, b'S', b'N', b'1', 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0];
//! let message = ridx::Message::decode(&bytes).unwrap();
//! assert_eq!(message.encode(), bytes);
//! ```
//!
//! The normative description of every wire format is in `spec/`; the
//! field tables there are checked against the constants in this crate by
//! the tests.
#![cfg_attr(not(any(test, feature = "std")), no_std)]
// docs.rs (`--cfg docsrs`, see `[package.metadata.docs.rs]`) marks each
// feature-gated item with the feature it needs.
#![cfg_attr(docsrs, feature(doc_cfg))]
#![forbid(unsafe_code)]
#![warn(missing_docs)]

#[cfg(feature = "alloc")]
extern crate alloc;

pub mod codec;
#[cfg(feature = "unmac")]
#[cfg_attr(docsrs, doc(cfg(feature = "unmac")))]
pub mod evaluation;
/// The JSON lines every front end prints and reads (feature `json-lines`),
/// on top of every layer: it renders what each one gives.
#[cfg(feature = "json-lines")]
#[cfg_attr(docsrs, doc(cfg(feature = "json-lines")))]
pub mod json_lines;
pub mod receiving;
#[cfg(feature = "study")]
pub mod study;
pub mod transport;
#[cfg(feature = "trust")]
pub mod trust;

// The codec's modules at the crate root, where they have always been.
#[cfg(feature = "serde")]
#[cfg_attr(docsrs, doc(cfg(feature = "serde")))]
pub use codec::json;
pub use codec::{
    auth, basic_id, dji, enums, error, extension, french, location, message, operator_id, pack, self_id, system, units,
    wire,
};
/// The uNMAC evaluator under its earlier name; [`evaluation`] is the same module.
#[cfg(feature = "unmac")]
#[cfg_attr(docsrs, doc(cfg(feature = "unmac")))]
pub use evaluation as unmac;
#[cfg(feature = "capture")]
#[cfg_attr(docsrs, doc(cfg(feature = "capture")))]
pub use receiving::btsnoop;
#[cfg(feature = "capture")]
#[cfg_attr(docsrs, doc(cfg(feature = "capture")))]
pub use receiving::capture;
#[cfg(feature = "alloc")]
#[cfg_attr(docsrs, doc(cfg(feature = "alloc")))]
pub use receiving::tracker;
pub use transport::sizes;

pub use auth::{AuthPage, Authentication, FirstPageHeader};
pub use basic_id::{BasicId, UasId};
pub use enums::*;
pub use error::{DecodeError, EncodeError, ExtensionRule, PackError};
pub use location::{Location, LocationReserved, LocationValues};
pub use message::{Message, MessageType, Payload, ReservedMessage, decode};
pub use operator_id::OperatorId;
pub use pack::{MessagePack, PackMode, PackNotice, PackView};
pub use self_id::SelfId;
pub use system::{System, SystemReserved};
pub use units::*;

/// Size of every Remote ID message on the wire, in bytes.
pub const MESSAGE_SIZE: usize = 25;

/// The README's Rust examples, compiled and run as doctests.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeDoctests;

/// The Rust examples of the user guide (`docs/`, an mdBook), compiled and run
/// as doctests, each page under the features its examples need.
#[cfg(doctest)]
mod guide {
    #[doc = include_str!("../docs/codec.md")]
    #[cfg(feature = "serde")]
    struct Codec;
    #[doc = include_str!("../docs/extension.md")]
    struct Extension;
    #[doc = include_str!("../docs/unmac.md")]
    #[cfg(feature = "unmac")]
    struct Unmac;
    #[doc = include_str!("../docs/receiving.md")]
    #[cfg(feature = "alloc")]
    struct Receiving;
    #[doc = include_str!("../docs/trust.md")]
    #[cfg(feature = "trust")]
    struct Trust;
    #[doc = include_str!("../docs/firmware.md")]
    struct Firmware;
}
