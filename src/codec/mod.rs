//! The codec: the wire helpers, the scaling rules and spec enums, one file per
//! message type, the message pack and the uNMAC extension; and the two
//! broadcasts that are not F3411 but that a receiver hears beside it: the
//! French beacon's TLVs ([`french`]) and DJI DroneID's records ([`dji`]).
//!
//! What lives where: one file per message (`basic_id`, `location`, `auth`,
//! `self_id`, `system`, `operator_id`), the dispatch over them (`message`),
//! the pack (`pack`), the extension (`extension/`, a folder by parts), the
//! physical newtypes (`units/`, a file per kind of value), the enumerations
//! (`enums`), the bit helpers and field tables (`wire`), the errors (`error`)
//! and the JSON views (`json`, feature `serde`).
//!
//! Every module here is also reachable at the crate root (`ridx::location`,
//! `ridx::pack`, …), and so are the types a user starts from.

#[macro_use]
mod macros;

pub mod auth;
pub mod basic_id;
pub mod dji;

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
