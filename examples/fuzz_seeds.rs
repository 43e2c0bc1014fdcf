//! Writes seed inputs for the transport and capture fuzz targets
//! (`fuzz/fuzz_targets/transport_*.rs`, `capture_reader.rs`), built with the
//! crate's own frame builders: BLE legacy and extended advertisements on
//! every PHY, Wi-Fi beacons and NAN frames, radiotap around them, each
//! sniffer pseudo-header, and pcap / pcapng files of them; plus, for each
//! capture file named on the command line that exists, the file itself and
//! its frames. `fuzz/seed.sh` runs it; nothing it writes is committed.
//!
//! ```text
//! cargo run -p ridx --example fuzz_seeds --features capture -- fuzz/corpus [capture.pcap ...]
//! ```

#[path = "support/capture_file.rs"]
mod capture_file;
#[path = "support/sample.rs"]
mod sample;

use ridx::capture::CaptureReader;
use ridx::transport::ble::{self, ExtendedHeaderFields};
use ridx::transport::sniffer::LinkType;
use ridx::transport::{BlePhy, radiotap, wifi};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// Seeds per target, by file name.
#[derive(Default)]
struct Corpus(BTreeMap<&'static str, BTreeMap<String, Vec<u8>>>);

impl Corpus {
    fn add(&mut self, target: &'static str, name: impl Into<String>, bytes: Vec<u8>) {
        self.0.entry(target).or_default().insert(name.into(), bytes);
    }

    fn write(&self, root: &Path) -> std::io::Result<()> {
        for (target, seeds) in &self.0 {
            let dir = root.join(target);
            std::fs::create_dir_all(&dir)?;
            for (name, bytes) in seeds {
                std::fs::write(dir.join(name), bytes)?;
            }
            println!("{}: {} seed inputs", dir.display(), seeds.len());
        }
        Ok(())
    }
}

/// `transport_sniffer` picks the link type from its first byte, in this order.
const SNIFFER_LINK_TYPES: [u32; 5] = [105, 127, 251, 256, 272];

fn sniffer_seed(link_type: u32, frame: &[u8]) -> Vec<u8> {
    let selector = SNIFFER_LINK_TYPES.iter().position(|&t| t == link_type).expect("a link type the target reads");
    let mut seed = vec![selector as u8];
    seed.extend_from_slice(frame);
    seed
}

/// `capture_reader` puts a magic in front unless its first byte is 3 mod 4.
fn capture_seed(file: &[u8]) -> Vec<u8> {
    let mut seed = vec![3];
    seed.extend_from_slice(file);
    seed
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args_os().skip(1);
    let root = PathBuf::from(args.next().ok_or("usage: fuzz_seeds <corpus dir> [capture file ...]")?);
    let captures: Vec<PathBuf> = args.map(PathBuf::from).collect();
    let mut corpus = Corpus::default();

    let fleet = [
        sample::Aircraft::new(b"1581F5FKD229400B", 52.0116, 4.3571, 91.0, 12.5, 612.3)?,
        sample::Aircraft::new(b"1596F3A7C2D84E0B", 52.0119, 4.3580, 271.0, 64.0, 612.8)?,
    ];
    let address = |i: usize| [0xC0, 0x01, 0x02, 0x03, 0x04, i as u8];
    let mut out = [0u8; 512];

    // BLE link-layer packets, from the Access Address on.
    let mut ble_frames: Vec<(String, BlePhy, Vec<u8>)> = Vec::new();
    for (i, aircraft) in fleet.iter().enumerate() {
        for (j, message) in aircraft.messages().iter().enumerate() {
            let n = ble::build_legacy(address(i), j as u8, &message.encode(), &mut out)?;
            ble_frames.push((format!("legacy-{i}-{j}"), BlePhy::Le1M, out[..n].to_vec()));
        }
        let pack = aircraft.pack()?.encode();
        let everything = ExtendedHeaderFields {
            target_address: Some([0xFF; 6]),
            cte_info: Some(0x14),
            aux_ptr: Some([0x01, 0x02, 0x03]),
            sync_info: Some([0x5A; 18]),
            tx_power: Some(-4),
            acad: &[0x02, 0x01, 0x06],
        };
        for phy in [BlePhy::Le1M, BlePhy::Le2M, BlePhy::Coded] {
            for (fields_name, fields) in [("plain", ExtendedHeaderFields::default()), ("fields", everything)] {
                let n = ble::build_extended(phy, address(i), 0x1234, &fields, 7, pack.as_bytes(), &mut out)?;
                ble_frames.push((format!("extended-{i}-{phy:?}-{fields_name}"), phy, out[..n].to_vec()));
            }
        }
    }
    for (name, phy, frame) in &ble_frames {
        // A seed that does not parse would only reach the first error path.
        let parsed = ble::parse_link_layer(frame, *phy)?.ok_or("a built BLE frame is Remote ID")?;
        assert_eq!(parsed.crc_ok, Some(true), "{name}");
        corpus.add("transport_ble", name.clone(), frame.clone());
        let phy_code = match phy {
            BlePhy::Le1M => 0,
            BlePhy::Le2M => 1,
            BlePhy::Coded => 2,
        };
        if !phy.is_coded() {
            corpus.add("transport_sniffer", format!("le_ll-{name}"), sniffer_seed(251, frame));
        }
        let phdr = capture_file::le_ll_with_phdr(phy_code as u16, frame);
        corpus.add("transport_sniffer", format!("le_ll_phdr-{name}"), sniffer_seed(256, &phdr));
        let nordic = capture_file::nordic_ble(phy_code, frame);
        corpus.add("transport_sniffer", format!("nordic-{name}"), sniffer_seed(272, &nordic));
    }

    // 802.11 frames (no FCS), then radiotap around them.
    let mut wifi_frames: Vec<(String, Vec<u8>)> = Vec::new();
    for (i, aircraft) in fleet.iter().enumerate() {
        let pack = aircraft.pack()?.encode();
        let n = wifi::build_beacon(address(i), b"RID-1581F5FKD229400B", 3, pack.as_bytes(), 1_000_000, &mut out)?;
        wifi_frames.push((format!("beacon-{i}"), out[..n].to_vec()));
        let cluster = [0x50, 0x6F, 0x9A, 0x01, 0x00, i as u8];
        let n = wifi::build_nan_sdf(address(i), cluster, 4, pack.as_bytes(), &mut out)?;
        wifi_frames.push((format!("nan_sdf-{i}"), out[..n].to_vec()));
        let n = wifi::build_nan_sync_beacon(address(i), cluster, 2_000_000, &mut out)?;
        wifi_frames.push((format!("nan_sync-{i}"), out[..n].to_vec()));
    }
    let mut radiotap_frames = Vec::new();
    for (name, frame) in &wifi_frames {
        assert_eq!(wifi::parse_remote_id(frame)?.is_some(), !name.starts_with("nan_sync"), "{name}");
        corpus.add("transport_wifi", name.clone(), frame.clone());
        corpus.add("transport_sniffer", format!("ieee80211-{name}"), sniffer_seed(105, frame));
        for with_fcs in [false, true] {
            let n = radiotap::build(frame, with_fcs, &mut out)?;
            let tapped = out[..n].to_vec();
            let name = format!("{name}-fcs_{with_fcs}");
            corpus.add("transport_radiotap", name.clone(), tapped.clone());
            corpus.add("transport_sniffer", format!("radiotap-{name}"), sniffer_seed(127, &tapped));
            radiotap_frames.push(tapped);
        }
    }

    // Capture files of each link type, as pcap and as pcapng.
    let timed = |frames: Vec<Vec<u8>>| -> Vec<(f64, Vec<u8>)> {
        frames.into_iter().enumerate().map(|(i, f)| (1_700_000_000.0 + 0.25 * i as f64, f)).collect()
    };
    let uncoded: Vec<Vec<u8>> =
        ble_frames.iter().filter(|(_, p, _)| !p.is_coded()).map(|(_, _, f)| f.clone()).collect();
    let with_phdr: Vec<Vec<u8>> = ble_frames
        .iter()
        .map(|(_, phy, f)| capture_file::le_ll_with_phdr(if phy.is_coded() { 2 } else { 0 }, f))
        .collect();
    let per_link_type = [
        (LinkType::Ieee80211, timed(wifi_frames.iter().map(|(_, f)| f.clone()).collect())),
        (LinkType::Ieee80211Radiotap, timed(radiotap_frames)),
        (LinkType::BluetoothLeLl, timed(uncoded)),
        (LinkType::BluetoothLeLlWithPhdr, timed(with_phdr)),
    ];
    for (link_type, frames) in &per_link_type {
        let number = link_type.as_u32();
        for frame in &frames[..] {
            let parsed = ridx::transport::sniffer::parse_remote_id(*link_type, &frame.1)?;
            assert!(parsed.is_some() || number <= 127, "link type {number}: every BLE seed is Remote ID");
        }
        let file = capture_file::pcap(number, frames);
        assert_eq!(CaptureReader::from_reader(&file[..])?.filter(Result::is_ok).count(), frames.len());
        corpus.add("capture_reader", format!("pcap-{number}"), capture_seed(&file));
        let pcapng = capture_file::pcapng(number as u16, frames);
        assert_eq!(CaptureReader::from_reader(&pcapng[..])?.filter(Result::is_ok).count(), frames.len());
        corpus.add("capture_reader", format!("pcapng-{number}"), capture_seed(&pcapng));
    }

    // The shared capture(s), where present: the file and each of its frames.
    for path in captures.iter().filter(|p| p.is_file()) {
        let stem = path.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default();
        corpus.add("capture_reader", format!("file-{stem}"), capture_seed(&std::fs::read(path)?));
        for (i, frame) in CaptureReader::open(path)?.enumerate() {
            let Ok(frame) = frame else { continue };
            let Some(link_type) = LinkType::from_u32(frame.link_type) else { continue };
            let name = format!("{stem}-{i}");
            corpus.add("transport_sniffer", name.clone(), sniffer_seed(link_type.as_u32(), &frame.data));
            match link_type {
                LinkType::Ieee80211Radiotap => {
                    if let Ok((_, ieee80211)) = radiotap::parse(&frame.data) {
                        corpus.add("transport_wifi", name.clone(), ieee80211.to_vec());
                    }
                    corpus.add("transport_radiotap", name, frame.data);
                }
                LinkType::Ieee80211 => corpus.add("transport_wifi", name, frame.data),
                _ => corpus.add("transport_ble", name, frame.data),
            }
        }
    }
    corpus.write(&root)?;
    Ok(())
}
