//! Many sensors, one broker (feature `mqtt`): `ridx capture … --publish
//! mqtt://HOST:PORT/TOPIC` publishes every Remote ID frame a sensor hears;
//! `ridx fuse mqtt://HOST:PORT/TOPIC/#` subscribes to every sensor, merges
//! the receptions of one frame by several sensors into one observation and
//! runs the live receiver over the union.
//!
//! A frame is published on `TOPIC/SENSOR` as one JSON object ([`FrameMessage`]),
//! QoS 1. The publisher keeps a bounded queue of frames not yet acknowledged
//! by the broker ([`Publisher::new`]'s `queue`): while the broker is away
//! (restart, network) frames wait there and are resent on reconnect
//! (retries back off from 100 ms to 5 s); a frame that finds the queue full
//! is dropped and counted ([`PublishStats::lost`]).

use std::collections::{BTreeMap, VecDeque};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::time::{Duration, Instant};

use rumqttc::{Client, Event, MqttOptions, Packet, QoS};
use serde::{Deserialize, Serialize};

/// A broker address and topic from `mqtt://HOST:PORT/TOPIC`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct BrokerUrl {
    /// Host name or address.
    pub host: String,
    /// TCP port (1883 when not given).
    pub port: u16,
    /// The topic (or filter), without the leading `/`.
    pub topic: String,
}

impl BrokerUrl {
    /// Parses `mqtt://HOST[:PORT]/TOPIC`.
    pub fn parse(url: &str) -> Result<Self, String> {
        let rest = url.strip_prefix("mqtt://").ok_or_else(|| format!("{url:?}: expected mqtt://HOST:PORT/TOPIC"))?;
        let (authority, topic) = rest.split_once('/').ok_or_else(|| format!("{url:?}: no topic after the host"))?;
        if topic.is_empty() {
            return Err(format!("{url:?}: empty topic"));
        }
        let (host, port) = match authority.rsplit_once(':') {
            Some((host, port)) => {
                (host, port.parse::<u16>().map_err(|_| format!("{url:?}: port {port:?} is not 0-65535"))?)
            }
            None => (authority, 1883),
        };
        if host.is_empty() {
            return Err(format!("{url:?}: empty host"));
        }
        Ok(BrokerUrl { host: host.into(), port, topic: topic.into() })
    }
}

/// One frame as a sensor publishes it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FrameMessage {
    /// The sensor's ID.
    pub sensor: String,
    /// The sensor's sequence number of this frame (from 0).
    pub seq: u64,
    /// Capture time at the sensor (s since the Unix epoch).
    pub time: f64,
    /// `ble_legacy`, `ble_extended`, `wifi_beacon` or `wifi_nan`.
    pub transport: String,
    /// Transmitter address `aa:bb:cc:dd:ee:ff`.
    pub address: String,
    /// The message counter.
    pub counter: u8,
    /// The CRC / FCS verdict, when the frame had one.
    pub crc_ok: Option<bool>,
    /// The Remote ID payload (a message or a pack), hex.
    pub hex: String,
    /// The sensor's position `[latitude, longitude]` (degrees), when known.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sensor_position: Option<[f64; 2]>,
}

fn parse_address(text: &str) -> Option<[u8; 6]> {
    let mut out = [0u8; 6];
    let mut parts = text.split(':');
    for byte in &mut out {
        *byte = u8::from_str_radix(parts.next()?, 16).ok()?;
    }
    parts.next().is_none().then_some(out)
}

fn transport_of(name: &str) -> Option<ridx::transport::Transport> {
    use ridx::transport::Transport;
    [Transport::BleLegacy, Transport::BleExtended, Transport::WifiBeacon, Transport::WifiNan]
        .into_iter()
        .find(|t| t.as_str() == name)
}

impl FrameMessage {
    /// The message of a frame heard by `sensor`.
    pub fn of(sensor: &str, seq: u64, time: f64, frame: &ridx::transport::RemoteIdFrame<'_>) -> Self {
        FrameMessage {
            sensor: sensor.into(),
            seq,
            time,
            transport: frame.transport.as_str().into(),
            address: crate::address_text(&frame.address),
            counter: frame.counter,
            crc_ok: frame.crc_ok,
            hex: ridx::json::hex(frame.payload),
            sensor_position: None,
        }
    }

    /// The transport, address and payload bytes, or why not.
    fn parts(&self) -> Result<(ridx::transport::Transport, [u8; 6], Vec<u8>), String> {
        let transport = transport_of(&self.transport).ok_or_else(|| format!("transport {:?}", self.transport))?;
        let address = parse_address(&self.address).ok_or_else(|| format!("address {:?}", self.address))?;
        let payload = ridx::json::parse_hex(&self.hex).ok_or_else(|| format!("hex {:?} is not hex", self.hex))?;
        if payload.len() > 1024 {
            return Err(format!("hex: {} bytes, more than the 1024 any Remote ID payload has", payload.len()));
        }
        if !self.time.is_finite() {
            return Err(format!("time {}", self.time));
        }
        Ok((transport, address, payload))
    }
}

/// What a publisher did.
#[derive(Debug, Default)]
pub struct PublishStats {
    /// Frames handed to the client.
    pub published: AtomicU64,
    /// Frames the broker acknowledged (QoS 1 PUBACK).
    pub acked: AtomicU64,
    /// Frames dropped because the queue was full.
    pub lost: AtomicU64,
    /// Connection errors (each followed by a reconnect).
    pub reconnects: AtomicU64,
}

/// Publishes frames to a broker (module docs).
pub struct Publisher {
    client: Client,
    topic: String,
    queue: u64,
    stats: Arc<PublishStats>,
    stop: Arc<AtomicBool>,
    thread: Option<std::thread::JoinHandle<()>>,
}

impl std::fmt::Debug for Publisher {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Publisher").field("topic", &self.topic).field("queue", &self.queue).finish()
    }
}

/// Least and most wait between two connection attempts.
const BACKOFF: (Duration, Duration) = (Duration::from_millis(100), Duration::from_secs(5));

fn drive(mut connection: rumqttc::Connection, stats: Arc<PublishStats>, stop: Arc<AtomicBool>) {
    let mut backoff = BACKOFF.0;
    for event in connection.iter() {
        match event {
            Ok(Event::Incoming(Packet::PubAck(_))) => {
                stats.acked.fetch_add(1, Ordering::Relaxed);
            }
            Ok(Event::Incoming(Packet::ConnAck(_))) => backoff = BACKOFF.0,
            Ok(_) => {}
            Err(_) => {
                if stop.load(Ordering::Relaxed) {
                    break;
                }
                stats.reconnects.fetch_add(1, Ordering::Relaxed);
                std::thread::sleep(backoff);
                backoff = (backoff * 2).min(BACKOFF.1);
            }
        }
    }
}

impl Publisher {
    /// Connects (in the background) as client `client_id`; frames go to
    /// `topic`; at most `queue` frames wait for their acknowledgement.
    pub fn new(url: &BrokerUrl, client_id: &str, queue: usize) -> Self {
        let mut options = MqttOptions::new(client_id, &url.host, url.port);
        options.set_keep_alive(Duration::from_secs(10));
        // The session survives a reconnect: unacknowledged frames are resent.
        options.set_clean_session(false);
        options.set_inflight(1000);
        options.set_max_packet_size(1 << 16, 1 << 16);
        let (client, connection) = Client::new(options, queue.max(1));
        let stats = Arc::new(PublishStats::default());
        let stop = Arc::new(AtomicBool::new(false));
        let thread = {
            let (stats, stop) = (stats.clone(), stop.clone());
            std::thread::spawn(move || drive(connection, stats, stop))
        };
        Publisher { client, topic: url.topic.clone(), queue: queue as u64, stats, stop, thread: Some(thread) }
    }

    /// The counts so far.
    pub fn stats(&self) -> &PublishStats {
        &self.stats
    }

    /// Publishes one frame on `TOPIC/SENSOR`; false (and counted lost) when the queue is full.
    pub fn publish(&self, message: &FrameMessage) -> bool {
        let waiting = self.stats.published.load(Ordering::Relaxed) - self.stats.acked.load(Ordering::Relaxed);
        let Ok(payload) = serde_json::to_vec(message) else { return false };
        let topic = format!("{}/{}", self.topic, message.sensor);
        if waiting >= self.queue || self.client.try_publish(topic, QoS::AtLeastOnce, false, payload).is_err() {
            self.stats.lost.fetch_add(1, Ordering::Relaxed);
            return false;
        }
        self.stats.published.fetch_add(1, Ordering::Relaxed);
        true
    }

    /// Waits (at most `timeout`) until every published frame is acknowledged, then disconnects.
    pub fn finish(mut self, timeout: Duration) -> Arc<PublishStats> {
        let deadline = std::time::Instant::now() + timeout;
        while self.stats.acked.load(Ordering::Relaxed) < self.stats.published.load(Ordering::Relaxed)
            && std::time::Instant::now() < deadline
        {
            std::thread::sleep(Duration::from_millis(10));
        }
        self.stop.store(true, Ordering::Relaxed);
        let _ = self.client.disconnect();
        if let Some(thread) = self.thread.take() {
            let _ = thread.join();
        }
        self.stats.clone()
    }
}

/// One frame as the fusion keeps it: heard by one or more sensors.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Observation {
    /// The earliest reception's time (s).
    pub time: f64,
    /// Transport name.
    pub transport: String,
    /// Transmitter address.
    pub address: String,
    /// Message counter.
    pub counter: u8,
    /// Payload hex.
    pub hex: String,
    /// Every sensor that heard it.
    pub receptions: Vec<Reception>,
}

/// One sensor's reception of an observation.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Reception {
    /// The sensor.
    pub sensor: String,
    /// Its capture time (s).
    pub time: f64,
    /// Its position, when it sent one.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub sensor_position: Option<[f64; 2]>,
}

/// Receptions of one frame by several sensors that reach the fusion at
/// most this long after the first (wall time: it covers the sensors'
/// network and broker delays, not the radio) are one observation.
pub const FUSE_WINDOW: Duration = Duration::from_secs(1);

/// Merges receptions into observations: the first reception of a frame
/// (transport, address, counter, payload) is new; the same frame from any
/// sensor within the window is another reception of it.
#[derive(Debug)]
pub struct Fusion {
    window: Duration,
    open: BTreeMap<(String, String, u8, String), Observation>,
    order: VecDeque<(Instant, (String, String, u8, String))>,
    /// Receptions seen.
    pub receptions: u64,
    /// Observations (distinct frames).
    pub observations: u64,
    /// Messages refused (not JSON of a frame).
    pub refused: u64,
}

/// What [`Fusion::add`] made of a message.
#[derive(Debug)]
pub enum Fused {
    /// A new frame: give it to the receiver.
    New { time: f64, transport: ridx::transport::Transport, address: [u8; 6], payload: Vec<u8> },
    /// Another reception of a frame already seen.
    Duplicate,
    /// Refused, with the reason.
    Refused(String),
}

impl Fusion {
    /// A fusion whose observations stay open for `window` after their first reception.
    pub fn new(window: Duration) -> Self {
        Fusion { window, open: BTreeMap::new(), order: VecDeque::new(), receptions: 0, observations: 0, refused: 0 }
    }

    /// Files one MQTT payload; observations whose window closed go to `closed`.
    pub fn add(&mut self, payload: &[u8], closed: &mut Vec<Observation>) -> (Fused, u8, Option<bool>) {
        let message: FrameMessage = match serde_json::from_slice(payload) {
            Ok(m) => m,
            Err(e) => {
                self.refused += 1;
                return (Fused::Refused(e.to_string()), 0, None);
            }
        };
        let (transport, address, bytes) = match message.parts() {
            Ok(parts) => parts,
            Err(e) => {
                self.refused += 1;
                return (Fused::Refused(e), 0, None);
            }
        };
        self.receptions += 1;
        let now = Instant::now();
        self.close(now.checked_sub(self.window), closed);
        let key = (message.transport.clone(), message.address.clone(), message.counter, message.hex.clone());
        let reception =
            Reception { sensor: message.sensor.clone(), time: message.time, sensor_position: message.sensor_position };
        if let Some(observation) = self.open.get_mut(&key) {
            observation.receptions.push(reception);
            return (Fused::Duplicate, message.counter, message.crc_ok);
        }
        self.observations += 1;
        self.order.push_back((now, key.clone()));
        self.open.insert(
            key,
            Observation {
                time: message.time,
                transport: message.transport,
                address: message.address,
                counter: message.counter,
                hex: message.hex,
                receptions: vec![reception],
            },
        );
        (Fused::New { time: message.time, transport, address, payload: bytes }, message.counter, message.crc_ok)
    }

    /// Closes the observations first heard before `before` (every one with `None`).
    pub fn close(&mut self, before: Option<Instant>, closed: &mut Vec<Observation>) {
        while let Some((time, _)) = self.order.front() {
            if before.is_some_and(|before| *time >= before) {
                break;
            }
            if let Some((_, key)) = self.order.pop_front()
                && let Some(observation) = self.open.remove(&key)
            {
                closed.push(observation);
            }
        }
    }
}

/// A subscription to every sensor under a topic filter.
pub fn subscribe(url: &BrokerUrl, client_id: &str) -> Result<(Client, rumqttc::Connection), String> {
    let mut options = MqttOptions::new(client_id, &url.host, url.port);
    options.set_keep_alive(Duration::from_secs(10));
    // A persistent session: across a broker restart (with persistence) the
    // broker keeps the frames published while this client was away.
    options.set_clean_session(false);
    options.set_max_packet_size(1 << 16, 1 << 16);
    options.set_inflight(1000);
    let (client, connection) = Client::new(options, 1024);
    client.subscribe(url.topic.clone(), QoS::AtLeastOnce).map_err(|e| e.to_string())?;
    Ok((client, connection))
}

/// Peak resident memory of this process (kB, Linux `VmHWM`), when known.
pub fn peak_rss_kb() -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    line.split_whitespace().nth(1)?.parse().ok()
}
