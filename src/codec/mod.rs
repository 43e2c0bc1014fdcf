//! The codec: the wire helpers, the scaling rules and spec enums, one file per
//! message type, the message pack and the uNMAC extension; and the two
//! broadcasts that are not F3411 but that a receiver hears beside it: the
//! French beacon's TLVs ([`french`]).
//!
//! Every module here is also reachable at the crate root (`ridx::location`,
//! `ridx::pack`, …), and so are the types a user starts from.

#[macro_use]
mod macros;

pub mod auth;
pub mod basic_id;

pub mod enums;
pub mod error;
pub mod extension;
pub mod french;
#[cfg(feature = "serde")]
#[cfg_attr(docsrs, doc(cfg(feature = "serde")))]
pub mod json;
pub mod location;
pub mod message;
pub mod operator_id;
pub mod pack;
pub mod self_id;
pub mod system;
pub mod units;
pub mod wire;
