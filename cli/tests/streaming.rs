//! `ridx capture` on a stream: a capture written record by record into
//! standard input, a FIFO and a growing file (`--follow`). After each record
//! the test waits for that record's line before it writes the next: a
//! reader that waits for more data (read-ahead) or an output that is not
//! flushed per record would never produce the line, and the bounded wait
//! fails the test.

mod support;

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::Duration;

use ridx::{Location, Message};
use serde_json::Value;
use support::{LINKTYPE_BLE_LL, ble_record, lines_of, pcap_header};

/// How long one line may take (generous: the machine is shared).
const LINE_TIMEOUT: Duration = Duration::from_secs(10);

const RECORDS: u8 = 5;
const ADDRESS: [u8; 6] = [0xC0, 1, 2, 3, 4, 5];

fn message(i: u8) -> [u8; 25] {
    Message::from(Location::default().with_speed_horizontal(ridx::HorizontalSpeed::from_raw(i, false))).encode()
}

fn temp_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("ridx-streaming-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn ridx_capture(args: &[&str], stdin: Stdio) -> Child {
    Command::new(env!("CARGO_BIN_EXE_ridx"))
        .arg("capture")
        .args(args)
        .stdin(stdin)
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .expect("run ridx")
}

/// Writes the header, then each record, and after each record waits for its line.
fn record_by_record(mut sink: impl Write, child: &mut Child) {
    let lines = lines_of(child.stdout.take().unwrap());
    sink.write_all(&pcap_header(LINKTYPE_BLE_LL)).unwrap();
    sink.flush().unwrap();
    for i in 0..RECORDS {
        let time = 1_700_000_000.0 + f64::from(i) * 0.25;
        sink.write_all(&ble_record(time, ADDRESS, i, &message(i))).unwrap();
        sink.flush().unwrap();
        let line = lines.recv_timeout(LINE_TIMEOUT).unwrap_or_else(|e| panic!("record {i}: no line ({e})"));
        let v: Value = serde_json::from_str(&line).unwrap();
        assert_eq!(v["frame"], u64::from(i) + 1, "{line}");
        assert_eq!(v["counter"], i, "{line}");
        assert_eq!(v["hex"], ridx::json::hex(&message(i)), "{line}");
        assert_eq!(v["time"], time, "{line}");
    }
}

fn finish(mut child: Child) {
    let _ = child.kill();
    let _ = child.wait();
}

#[test]
fn standard_input_line_per_record() {
    let mut child = ridx_capture(&["-"], Stdio::piped());
    let stdin = child.stdin.take().unwrap();
    record_by_record(stdin, &mut child);
    // The writer closes: ridx reaches the end and exits on its own.
    let status = child.wait().unwrap();
    assert!(status.success());
}

#[cfg(unix)]
#[test]
fn fifo_line_per_record() {
    let dir = temp_dir("fifo");
    let fifo = dir.join("capture.pcap");
    let made = Command::new("mkfifo").arg(&fifo).status().expect("mkfifo");
    assert!(made.success());
    let mut child = ridx_capture(&[fifo.to_str().unwrap()], Stdio::null());
    // Opening a FIFO for writing waits for its reader: ridx, started above.
    let sink = std::fs::OpenOptions::new().write(true).open(&fifo).unwrap();
    record_by_record(sink, &mut child);
    let status = child.wait().unwrap();
    assert!(status.success());
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn follow_growing_file_line_per_record() {
    let dir = temp_dir("follow");
    let path = dir.join("capture.pcap");
    let file = std::fs::File::create(&path).unwrap();
    let mut child = ridx_capture(&["--follow", path.to_str().unwrap()], Stdio::null());
    record_by_record(&file, &mut child);
    // At the end of the file --follow waits: ridx is still running.
    std::thread::sleep(Duration::from_millis(50));
    assert!(child.try_wait().unwrap().is_none(), "--follow stopped at the end of the file");
    finish(child);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn without_follow_a_growing_file_ends_at_its_end() {
    let dir = temp_dir("nofollow");
    let path: &Path = &dir.join("capture.pcap");
    let mut bytes = pcap_header(LINKTYPE_BLE_LL);
    bytes.extend(ble_record(1.0, ADDRESS, 0, &message(0)));
    std::fs::write(path, &bytes).unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_ridx")).arg("capture").arg(path).output().unwrap();
    assert!(out.status.success());
    assert_eq!(String::from_utf8(out.stdout).unwrap().lines().count(), 1);
    let _ = std::fs::remove_dir_all(&dir);
}
