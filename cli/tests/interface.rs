//! The libpcap path of `ridx capture --interface` (feature `pcap`):
//! (a) a savefile opened through libpcap (`pcap::Capture::from_file`), with
//!     the 802.11 filter compiled and applied as on a monitor interface:
//!     beacons and NAN action frames are kept and parsed, a data frame is
//!     dropped;
//! (b) the loopback interface opened live (root or CAP_NET_RAW): a UDP
//!     datagram sent to 127.0.0.1 is captured (Ethernet link type, not
//!     filtered, no Remote ID in it).
//! Not tested here: a Wi-Fi adapter in monitor mode and a BLE sniffer's
//! interface (no such hardware on the test machine).

mod support;

use std::time::Duration;

use ridx::transport::{radiotap, wifi};
use ridx::{Location, Message, MessagePack};
use ridx_cli::interface::{PcapFrames, open_interface, open_savefile};
use support::{pcap_header, pcap_record};

fn radiotapped(ieee80211: &[u8]) -> Vec<u8> {
    let mut out = [0u8; 600];
    let n = radiotap::build(ieee80211, false, &mut out).unwrap();
    out[..n].to_vec()
}

fn pack() -> Vec<u8> {
    MessagePack::new_lenient(&[Message::from(Location::default())]).unwrap().encode().as_bytes().to_vec()
}

#[test]
fn savefile_through_libpcap_with_the_wifi_filter() {
    let mac = [0x02, 0x11, 0x22, 0x33, 0x44, 0x55];
    let mut buffer = [0u8; 600];
    let n = wifi::build_beacon(mac, b"RID-test", 7, &pack(), 1, &mut buffer).unwrap();
    let beacon = radiotapped(&buffer[..n]);
    let n = wifi::build_nan_sdf(mac, wifi::DEFAULT_CLUSTER_ID, 8, &pack(), &mut buffer).unwrap();
    let nan = radiotapped(&buffer[..n]);
    // An 802.11 data frame (type 2): frame control 0x08 0x00, then addresses.
    let mut data_frame = vec![0x08, 0x00, 0, 0];
    data_frame.extend([0xFF; 18]);
    data_frame.extend([0, 0]);
    data_frame.extend(b"payload");
    let data = radiotapped(&data_frame);
    let mut file = pcap_header(127);
    for (i, packet) in [&beacon, &data, &nan].iter().enumerate() {
        file.extend(pcap_record(100.0 + i as f64, packet));
    }
    let dir = std::env::temp_dir().join(format!("ridx-interface-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("wifi.pcap");
    std::fs::write(&path, &file).unwrap();

    let frames: Vec<_> = open_savefile(&path).unwrap().map(|f| f.unwrap()).collect();
    assert_eq!(frames.len(), 2, "the data frame is filtered out");
    let found: Vec<_> = frames
        .iter()
        .map(|f| {
            let rid = f.remote_id().expect("a Remote ID frame");
            (f.time, rid.transport.as_str(), rid.counter, rid.payload.to_vec())
        })
        .collect();
    assert_eq!(found[0], (Some(100.0), "wifi_beacon", 7, pack()));
    assert_eq!(found[1], (Some(102.0), "wifi_nan", 8, pack()));
    // Without the filter libpcap hands over all three.
    let unfiltered = PcapFrames::new(pcap::Capture::from_file(&path).unwrap(), false).unwrap();
    assert_eq!(unfiltered.count(), 3);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn loopback_interface_live() {
    let mut frames = open_interface("lo").expect("open lo (needs root or CAP_NET_RAW)");
    assert_eq!(frames.link_type(), 1, "lo is an Ethernet-type interface");
    let marker = format!("ridx-interface-test-{}", std::process::id());
    let (found_tx, found_rx) = std::sync::mpsc::channel();
    let wanted = marker.clone().into_bytes();
    std::thread::spawn(move || {
        for frame in &mut frames {
            let Ok(frame) = frame else { break };
            if frame.data.windows(wanted.len()).any(|w| w == wanted.as_slice()) {
                let _ = found_tx.send(frame);
                break;
            }
        }
    });
    let socket = std::net::UdpSocket::bind("127.0.0.1:0").unwrap();
    let target = std::net::UdpSocket::bind("127.0.0.1:0").unwrap();
    // Bounded: at most 100 datagrams, 50 ms apart.
    let mut captured = None;
    for _ in 0..100 {
        socket.send_to(marker.as_bytes(), target.local_addr().unwrap()).unwrap();
        if let Ok(frame) = found_rx.recv_timeout(Duration::from_millis(50)) {
            captured = Some(frame);
            break;
        }
    }
    let frame = captured.expect("the datagram was captured on lo");
    assert_eq!(frame.link_type, 1);
    assert!(frame.remote_id().is_none());
}
