//! `ridx capture --interface IFACE`: frames straight from a network
//! interface through libpcap (feature `pcap`).
//!
//! On an 802.11 interface in monitor mode (link type radiotap or 802.11) a
//! BPF filter ([`WIFI_FILTER`]) keeps only the frames Remote ID travels in:
//! beacons, probe responses and action frames (NAN service discovery
//! frames are public action frames). Other link types (a BLE sniffer's
//! interface) are not filtered. Packets go through the same transport
//! parsers as a capture file's ([`ridx::capture::CapturedFrame::new`]).

use ridx::capture::{CaptureError, CapturedFrame};

/// The BPF filter on 802.11 link types: beacons, probe responses and
/// action frames (Remote ID beacons and Wi-Fi NAN service discovery frames).
/// libpcap has no name for the action subtype: `wlan[0] == 0xd0` is its
/// frame control byte (type 0 management, subtype 13, no flags).
pub const WIFI_FILTER: &str = "type mgt subtype beacon or type mgt subtype probe-resp or wlan[0] == 0xd0";

/// LINKTYPE_IEEE802_11 and LINKTYPE_IEEE802_11_RADIOTAP.
const WIFI_LINK_TYPES: [i32; 2] = [105, 127];

/// How long a read waits before it returns to let the caller look around (ms).
const READ_TIMEOUT_MS: i32 = 100;

fn pcap_error(e: pcap::Error) -> CaptureError {
    CaptureError::Io(std::io::Error::other(e.to_string()))
}

/// Frames of a libpcap capture handle (live or savefile), as [`CapturedFrame`]s.
pub struct PcapFrames<T: pcap::Activated + ?Sized> {
    capture: pcap::Capture<T>,
    link_type: u32,
    frame: u64,
    remote_id: u64,
    done: bool,
}

impl<T: pcap::Activated + ?Sized> std::fmt::Debug for PcapFrames<T> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("PcapFrames").field("link_type", &self.link_type).field("frame", &self.frame).finish()
    }
}

impl<T: pcap::Activated + ?Sized> PcapFrames<T> {
    /// Reads `capture`, with [`WIFI_FILTER`] set when its link type is 802.11 and `filter` is true.
    pub fn new(mut capture: pcap::Capture<T>, filter: bool) -> Result<Self, CaptureError> {
        let link_type = capture.get_datalink().0;
        if filter && WIFI_LINK_TYPES.contains(&link_type) {
            capture.filter(WIFI_FILTER, true).map_err(pcap_error)?;
        }
        Ok(PcapFrames { capture, link_type: link_type as u32, frame: 0, remote_id: 0, done: false })
    }

    /// The link type (LINKTYPE_*).
    pub fn link_type(&self) -> u32 {
        self.link_type
    }

    /// A one-line summary for the end.
    pub fn summary(&self) -> String {
        format!("{} packets kept by the filter: {} Remote ID", self.frame, self.remote_id)
    }
}

impl<T: pcap::Activated + ?Sized> Iterator for PcapFrames<T> {
    type Item = Result<CapturedFrame, CaptureError>;

    fn next(&mut self) -> Option<Self::Item> {
        while !self.done {
            match self.capture.next_packet() {
                Ok(packet) => {
                    self.frame += 1;
                    let ts = packet.header.ts;
                    let time = ts.tv_sec as f64 + ts.tv_usec as f64 / 1e6;
                    let frame = CapturedFrame::new(
                        self.frame,
                        Some(time),
                        self.link_type,
                        packet.header.len,
                        packet.data.to_vec(),
                    );
                    self.remote_id += u64::from(frame.remote_id().is_some());
                    return Some(Ok(frame));
                }
                // A live read times out to let signals in; keep waiting.
                Err(pcap::Error::TimeoutExpired) => continue,
                Err(pcap::Error::NoMorePackets) => self.done = true,
                Err(e) => {
                    self.done = true;
                    return Some(Err(pcap_error(e)));
                }
            }
        }
        None
    }
}

/// Opens `name` for a live capture: promiscuous, immediate mode (each packet
/// handed over as it arrives, no buffering delay), the whole packet.
pub fn open_interface(name: &str) -> Result<PcapFrames<pcap::Active>, CaptureError> {
    let capture = pcap::Capture::from_device(name)
        .map_err(pcap_error)?
        .promisc(true)
        .immediate_mode(true)
        .snaplen(65535)
        .timeout(READ_TIMEOUT_MS)
        .open()
        .map_err(pcap_error)?;
    PcapFrames::new(capture, true)
}

/// Opens a savefile through libpcap (what `--interface` does on a live
/// interface, on a file: the same filter and the same frames).
pub fn open_savefile(path: &std::path::Path) -> Result<PcapFrames<pcap::Offline>, CaptureError> {
    PcapFrames::new(pcap::Capture::from_file(path).map_err(pcap_error)?, true)
}
