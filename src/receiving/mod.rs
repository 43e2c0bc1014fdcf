//! Receiving: what a receiver keeps across frames. The tracker (feature
//! `alloc`) files every decoded message under its transmitter and aircraft;
//! the capture reader (feature `capture`) walks pcap and pcapng files.
//!
//! The live receiver (feature `trust`) turns frames into events and conflict alerts.
//!
//! Both are also reachable at the crate root (`ridx::tracker`, `ridx::capture`).

#[cfg(feature = "capture")]
#[cfg_attr(docsrs, doc(cfg(feature = "capture")))]
pub mod btsnoop;
#[cfg(feature = "capture")]
#[cfg_attr(docsrs, doc(cfg(feature = "capture")))]
pub mod capture;
#[cfg(feature = "trust")]
#[cfg_attr(docsrs, doc(cfg(feature = "trust")))]
pub mod live;
#[cfg(feature = "alloc")]
#[cfg_attr(docsrs, doc(cfg(feature = "alloc")))]
pub mod tracker;
#[cfg(feature = "trust")]
pub use live::{Live, LiveConfig, LiveEvent};
