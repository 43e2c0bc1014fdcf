//! Receiving: what a receiver keeps across frames. The tracker (feature
//! `alloc`) files every decoded message under its transmitter and aircraft;
//! the capture reader (feature `capture`) walks pcap and pcapng files.
//!
//! What lives where: `tracker` (aircraft and transmitter state, their
//! history) and `capture.rs` (pcap and pcapng in, transport frames out).
//!
//! Both are also reachable at the crate root (`ridx::tracker`, `ridx::capture`).

#[cfg(feature = "capture")]
#[cfg_attr(docsrs, doc(cfg(feature = "capture")))]
pub mod capture;
#[cfg(feature = "alloc")]
#[cfg_attr(docsrs, doc(cfg(feature = "alloc")))]
pub mod tracker;
