//! `read_capture` (an iterator of the frames of a pcap / pcapng file, as
//! `ridx capture` prints them) and `Tracker` (the receiver's aircraft, their
//! trust verdicts and findings, as `ridx capture --aircraft --json`).

use std::io::Read;

use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyBytes, PyDict, PyString};
use ridx::capture::CaptureReader;
use ridx::evaluation::Policy;
use ridx::tracker::FrameOutcome;
use ridx::transport::{RemoteIdFrame, Transport, host};
use ridx::trust::live::{Live, LiveEvent};

use crate::codec::bytes_of;
use crate::errors::CaptureError;
use crate::json;

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(read_capture, m)?)?;
    m.add_class::<Capture>()?;
    m.add_class::<Tracker>()?;
    Ok(())
}

/// A Python binary file object read through its `read` method.
struct PythonFile(Py<PyAny>);

impl Read for PythonFile {
    fn read(&mut self, buf: &mut [u8]) -> std::io::Result<usize> {
        Python::with_gil(|py| {
            let chunk = self.0.call_method1(py, "read", (buf.len(),)).map_err(std::io::Error::other)?;
            let chunk = chunk
                .downcast_bound::<PyBytes>(py)
                .map_err(|_| std::io::Error::other("the file's read() did not return bytes (open it with 'rb')"))?;
            let bytes = chunk.as_bytes();
            let n = bytes.len().min(buf.len());
            buf[..n].copy_from_slice(&bytes[..n]);
            Ok(n)
        })
    }
}

/// Record errors kept in `Capture.errors` (all are counted in `stats`).
const ERRORS_KEPT: usize = 10;

/// The Remote ID frames of a capture, one dict per frame as `ridx capture`
/// prints them (`frame`, `time`, `transport`, `address`, `counter`,
/// `crc_ok`, `hex`, `message`). Read lazily, in bounded memory.
#[pyclass(unsendable, module = "ridx")]
pub struct Capture {
    reader: CaptureReader<Box<dyn Read>>,
    errors: Vec<String>,
}

#[pymethods]
impl Capture {
    fn __iter__(slf: PyRef<'_, Self>) -> PyRef<'_, Self> {
        slf
    }

    fn __next__(&mut self, py: Python<'_>) -> PyResult<Option<PyObject>> {
        for packet in self.reader.by_ref() {
            match packet {
                Ok(packet) => {
                    if let Some(line) = ridx_cli::capture_line(&packet) {
                        return json::text_to_python(py, &line).map(Some);
                    }
                }
                Err(e) if e.is_fatal() => return Err(CaptureError::new_err(e.to_string())),
                Err(e) => {
                    if self.errors.len() < ERRORS_KEPT {
                        self.errors.push(e.to_string());
                    }
                }
            }
        }
        Ok(None)
    }

    /// The counts so far: packets, remote_id, bad_crc, no_remote_id,
    /// malformed, record_errors, unknown_link_types ({link type: count}).
    #[getter]
    fn stats<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let s = self.reader.stats();
        let d = PyDict::new(py);
        d.set_item("packets", s.packets)?;
        d.set_item("remote_id", s.remote_id)?;
        d.set_item("bad_crc", s.bad_crc)?;
        d.set_item("no_remote_id", s.no_remote_id)?;
        d.set_item("malformed", s.malformed)?;
        d.set_item("record_errors", s.record_errors)?;
        d.set_item("unknown_link_types", s.unknown_link_types.clone())?;
        Ok(d)
    }

    /// The first records refused (skipped), as messages; `stats` counts them all.
    #[getter]
    fn errors(&self) -> Vec<String> {
        self.errors.clone()
    }

    /// "pcap" or "pcapng".
    #[getter]
    fn format(&self) -> &'static str {
        self.reader.format()
    }
}

/// Opens a pcap / pcapng capture (a path, or a binary file object) and
/// iterates its Remote ID frames as dicts, equal to the lines of
/// `ridx capture FILE`.
///
/// Example (with a capture of your own)::
///
///     for frame in ridx.read_capture("flight.pcap"):
///         print(frame["transport"], frame["message"]["message_type"])
#[pyfunction]
fn read_capture(source: &Bound<'_, PyAny>) -> PyResult<Capture> {
    let reader: Box<dyn Read> = if source.hasattr("read")? {
        Box::new(PythonFile(source.clone().unbind()))
    } else {
        let path: std::path::PathBuf = source.extract()?;
        let file = std::fs::File::open(&path).map_err(|e| CaptureError::new_err(format!("{}: {e}", path.display())))?;
        Box::new(file)
    };
    let reader = CaptureReader::from_reader(reader).map_err(|e| CaptureError::new_err(e.to_string()))?;
    Ok(Capture { reader, errors: Vec::new() })
}

fn transport_named(name: &str) -> PyResult<Transport> {
    [Transport::BleLegacy, Transport::BleExtended, Transport::WifiBeacon, Transport::WifiNan]
        .into_iter()
        .find(|t| t.as_str() == name)
        .ok_or_else(|| {
            PyValueError::new_err(format!(
                "transport {name:?}: expected ble_legacy, ble_extended, wifi_beacon or wifi_nan"
            ))
        })
}

/// A transmitter address: 6 bytes, or text `aa:bb:cc:dd:ee:ff` (`-` also).
fn address_of(address: &Bound<'_, PyAny>) -> PyResult<[u8; 6]> {
    if let Ok(text) = address.downcast::<PyString>() {
        let text = text.to_cow()?;
        let text: &str = &text;
        let parts: Vec<&str> = text.split([':', '-']).collect();
        let bytes: Option<Vec<u8>> =
            parts.iter().map(|p| u8::from_str_radix(p, 16).ok().filter(|_| p.len() == 2)).collect();
        return bytes
            .and_then(|b| <[u8; 6]>::try_from(b).ok())
            .ok_or_else(|| PyValueError::new_err(format!("address {text:?}: expected aa:bb:cc:dd:ee:ff")));
    }
    let bytes = bytes_of(address)?;
    <[u8; 6]>::try_from(bytes.as_slice())
        .map_err(|_| PyValueError::new_err(format!("address: {} bytes, expected 6", bytes.len())))
}

fn transport_error(e: ridx::transport::TransportError) -> PyErr {
    crate::errors::DecodeError::new_err(e.to_string())
}

/// The receiver: frames in, aircraft out. Feed it the dicts of
/// `read_capture`, or what a host radio stack gives a script (bleak's
/// service data, BLE advertising data, scapy's vendor-specific element);
/// read each aircraft's summary with its trust verdict, reasons and
/// findings as `ridx capture --aircraft --json` prints them.
///
/// Example (with a capture of your own)::
///
///     tracker = ridx.Tracker()
///     for frame in ridx.read_capture("flight.pcap"):
///         tracker.receive(frame)
///     print([a["trust"]["verdict"] for a in tracker.aircraft()])
#[pyclass(unsendable, module = "ridx")]
pub struct Tracker {
    live: Live,
    policy: Policy,
    /// The last receive time (a frame without one is taken to be then, as `ridx capture` does).
    last_time: f64,
    /// Live events not yet taken by `events()`, at most `EVENTS_KEPT`.
    events: std::collections::VecDeque<LiveEvent>,
    events_dropped: u64,
    scratch: Vec<LiveEvent>,
}

/// Live events kept for `Tracker.events()`; older ones are dropped (and counted).
const EVENTS_KEPT: usize = 65_536;

impl Tracker {
    fn file(&mut self, time: Option<f64>, frame: Option<RemoteIdFrame<'_>>) -> Option<u64> {
        let frame = frame?;
        self.last_time = time.unwrap_or(self.last_time);
        self.scratch.clear();
        let outcome = self.live.receive(self.last_time, &frame, &mut self.scratch);
        for event in self.scratch.drain(..) {
            if self.events.len() == EVENTS_KEPT {
                self.events.pop_front();
                self.events_dropped += 1;
            }
            self.events.push_back(event);
        }
        match outcome {
            Some(FrameOutcome::Tracked { aircraft, .. }) => Some(aircraft.0),
            _ => None,
        }
    }
}

fn event_json(py: Python<'_>, event: &impl serde::Serialize) -> PyResult<PyObject> {
    let text = serde_json::to_string(event).map_err(|e| pyo3::exceptions::PyRuntimeError::new_err(e.to_string()))?;
    json::text_to_python(py, &text)
}

#[pymethods]
impl Tracker {
    /// `policy`: "conservative" (only authenticated claims shrink a radius)
    /// or "cooperative"; `trusted_keys`: a key file of trusted DRIP keys
    /// (lines `DET-hex public-key-hex`). `conflicts`: a uNMAC profile
    /// (`"remote_id"`, …) to evaluate every pair under, with `policy`, as
    /// `ridx capture --aircraft --conflicts --profile P` does: `events()`
    /// then holds `conflict` and `cleared` alerts. `expire_after`: forget an
    /// aircraft not heard for this many capture seconds (None: never, as
    /// `ridx capture --aircraft`; the live CLI uses 30).
    #[new]
    #[pyo3(signature = (*, policy = "conservative", trusted_keys = None, conflicts = None, expire_after = None))]
    fn new(
        policy: &str,
        trusted_keys: Option<std::path::PathBuf>,
        conflicts: Option<&str>,
        expire_after: Option<f64>,
    ) -> PyResult<Self> {
        let policy = ridx_cli::trust::policy_from_name(policy).map_err(PyValueError::new_err)?;
        let trust = ridx_cli::trust::trust_from_key_file(trusted_keys.as_deref()).map_err(PyValueError::new_err)?;
        let profile = conflicts.map(ridx_cli::live::profile_from_name).transpose().map_err(PyValueError::new_err)?;
        let mut config = ridx_cli::live::live_config(
            profile.is_some(),
            profile.unwrap_or(ridx::evaluation::Profile::RemoteId),
            policy,
        );
        config.expire_after_s = match expire_after {
            Some(s) if s.is_nan() || s <= 0.0 => {
                return Err(PyValueError::new_err(format!("expire_after = {s}: must be a positive number of seconds")));
            }
            Some(s) => s,
            None => f64::INFINITY,
        };
        Ok(Self {
            live: Live::new(config, trust),
            policy,
            last_time: 0.0,
            events: Default::default(),
            events_dropped: 0,
            scratch: Vec::new(),
        })
    }

    /// The live events since the last call, as `ridx capture --aircraft
    /// --conflicts --json` prints them: `appeared`, `changed`, `verdict`,
    /// `expired`, and with `conflicts` set, `conflict` and `cleared`.
    fn events(&mut self, py: Python<'_>) -> PyResult<Vec<PyObject>> {
        self.events.drain(..).map(|e| event_json(py, &e)).collect()
    }

    /// The pairs in conflict now, each with its latest alert (aircraft,
    /// distance, radius, profile, trust levels, time to closest approach).
    fn conflicts(&self, py: Python<'_>) -> PyResult<Vec<PyObject>> {
        self.live.conflicts().map(|a| event_json(py, a)).collect()
    }

    /// Files a frame dict of `read_capture` (its `transport`, `address`,
    /// `counter`, `hex`, `crc_ok` and `time`). Returns the aircraft number
    /// its messages were filed under, or None when the frame was not used.
    fn receive(&mut self, frame: &Bound<'_, PyDict>) -> PyResult<Option<u64>> {
        let get = |key: &str| -> PyResult<Bound<'_, PyAny>> {
            frame.get_item(key)?.ok_or_else(|| PyTypeError::new_err(format!("the frame has no {key:?}")))
        };
        let transport = transport_named(&get("transport")?.extract::<String>()?)?;
        let address = address_of(&get("address")?)?;
        let counter: u8 = get("counter")?.extract()?;
        let payload = ridx::json::parse_hex(&get("hex")?.extract::<String>()?)
            .ok_or_else(|| PyValueError::new_err("the frame's hex is not hex"))?;
        let crc_ok: Option<bool> = get("crc_ok")?.extract()?;
        let time: Option<f64> = frame.get_item("time")?.map(|t| t.extract()).transpose()?;
        let remote_id = RemoteIdFrame { transport, address, counter, payload: &payload, phy: None, crc_ok };
        Ok(self.file(time, Some(remote_id)))
    }

    /// Files BLE advertising data (the AD structures of an advertising
    /// report) from `address` (6 bytes or `aa:bb:…`), received at `time`
    /// (seconds). Returns the aircraft number, or None when it carried no
    /// Remote ID or was not used.
    #[pyo3(signature = (adv_data, address, time))]
    fn receive_ble_advertising_data(
        &mut self,
        adv_data: &Bound<'_, PyAny>,
        address: &Bound<'_, PyAny>,
        time: f64,
    ) -> PyResult<Option<u64>> {
        let (bytes, address) = (bytes_of(adv_data)?, address_of(address)?);
        let frame = host::ble_advertising_data(address, &bytes).map_err(transport_error)?;
        Ok(self.file(Some(time), frame))
    }

    /// Files the service data of UUID 0xFFFA (bleak:
    /// `advertisement_data.service_data["0000fffa-0000-1000-8000-00805f9b34fb"]`).
    #[pyo3(signature = (service_data, address, time))]
    fn receive_ble_service_data(
        &mut self,
        service_data: &Bound<'_, PyAny>,
        address: &Bound<'_, PyAny>,
        time: f64,
    ) -> PyResult<Option<u64>> {
        let (bytes, address) = (bytes_of(service_data)?, address_of(address)?);
        let frame = host::ble_service_data(address, &bytes).map_err(transport_error)?;
        Ok(self.file(Some(time), frame))
    }

    /// Files an 802.11 vendor-specific element, whole (`DD len …`) or its
    /// body (scapy: `bytes(elt)` or `elt.info` of a `Dot11Elt` with ID 221),
    /// from the transmitter `address` (the frame's addr2).
    #[pyo3(signature = (element, address, time))]
    fn receive_wifi_element(
        &mut self,
        element: &Bound<'_, PyAny>,
        address: &Bound<'_, PyAny>,
        time: f64,
    ) -> PyResult<Option<u64>> {
        let (bytes, address) = (bytes_of(element)?, address_of(address)?);
        let frame = host::wifi_vendor_element(address, &bytes).map_err(transport_error)?;
        Ok(self.file(Some(time), frame))
    }

    /// Forgets aircraft not heard for `max_age` seconds before `now`; returns how many.
    /// Moves the capture clock to `now` without a frame (when the radio goes
    /// quiet), expiring the aircraft not heard for `expire_after`.
    fn advance(&mut self, now: f64) {
        self.scratch.clear();
        self.live.advance(now, &mut self.scratch);
        self.events.extend(self.scratch.drain(..));
        while self.events.len() > EVENTS_KEPT {
            self.events.pop_front();
            self.events_dropped += 1;
        }
    }

    /// One dict per aircraft, as `ridx capture --aircraft --json` prints:
    /// identity, transmitters, position, counts, intervals, extension,
    /// authentication, and `trust` (verdict, reasons, findings, each
    /// transmitter's verdict, the policy's overrides).
    fn aircraft(&self, py: Python<'_>) -> PyResult<Vec<PyObject>> {
        let trust = self.live.trust();
        self.live
            .tracker()
            .aircraft()
            .map(|a| json::text_to_python(py, &ridx_cli::trust::aircraft_json_with_trust(a, trust, self.policy)))
            .collect()
    }

    /// The judgement of the whole scene, as the last line of `ridx capture
    /// --aircraft --json`: alarms (floods, shared operator positions,
    /// transmitters appearing together), the aircraft judged plausible, the
    /// transmitters shared by several identities, the unattributed Locations.
    fn scene(&self, py: Python<'_>) -> PyResult<PyObject> {
        json::text_to_python(py, &ridx_cli::trust::scene_json(self.live.tracker(), self.live.trust()))
    }

    /// Counts over everything received: frames, bad_crc, bad_payload,
    /// messages, duplicates, undecodable, merges, aircraft.
    fn stats<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let s = self.live.tracker().stats();
        let d = PyDict::new(py);
        d.set_item("frames", s.frames)?;
        d.set_item("bad_crc", s.bad_crc)?;
        d.set_item("bad_payload", s.bad_payload)?;
        d.set_item("messages", s.messages)?;
        d.set_item("duplicates", s.duplicates)?;
        d.set_item("undecodable", s.undecodable)?;
        d.set_item("merges", s.merges)?;
        d.set_item("aircraft", self.live.tracker().len())?;
        d.set_item("events_dropped", self.events_dropped)?;
        Ok(d)
    }

    fn __len__(&self) -> usize {
        self.live.tracker().len()
    }
}
