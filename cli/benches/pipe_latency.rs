//! Latency of `ridx capture -` on a pipe: from the moment the last byte of a
//! pcap record has been written into the child's standard input to the
//! moment that record's JSON line has been read from its standard output.
//! One record in flight at a time (the next is written after the line came
//! back), so each measurement is one record's whole path: the pipe, the
//! reader, the transport parser, the JSON line, the flush, the pipe back.
//!
//! Criterion reports the mean per record; the p50 and p99 of every
//! measured record are printed after the run (goal: p99 ≤ 10 ms).
//!
//! `cargo bench -p ridx-cli --bench pipe_latency`

#[path = "../tests/support/mod.rs"]
mod support;

use std::io::{BufRead, BufReader, Write};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use criterion::{Criterion, criterion_group, criterion_main};
use ridx::{Location, Message};
use support::{LINKTYPE_BLE_LL, ble_record, pcap_header};

fn pipe_record_to_line(c: &mut Criterion) {
    let mut child = Command::new(env!("CARGO_BIN_EXE_ridx"))
        .args(["capture", "-"])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .expect("run ridx");
    let mut stdin = child.stdin.take().expect("stdin");
    let mut stdout = BufReader::new(child.stdout.take().expect("stdout"));
    stdin.write_all(&pcap_header(LINKTYPE_BLE_LL)).expect("header");
    stdin.flush().expect("flush");
    let message = Message::from(Location::default()).encode();
    let mut counter = 0u8;
    let mut line = String::new();
    let mut samples: Vec<Duration> = Vec::new();
    c.bench_function("capture_pipe_record_last_byte_to_json_line", |b| {
        b.iter_custom(|iterations| {
            let mut total = Duration::ZERO;
            for _ in 0..iterations {
                counter = counter.wrapping_add(1);
                let record = ble_record(1_700_000_000.0, [0xC0, 1, 2, 3, 4, 5], counter, &message);
                stdin.write_all(&record).expect("record");
                stdin.flush().expect("flush");
                let written = Instant::now();
                line.clear();
                stdout.read_line(&mut line).expect("line");
                let latency = written.elapsed();
                assert!(line.contains("\"frame\":"), "{line}");
                samples.push(latency);
                total += latency;
            }
            total
        })
    });
    drop(stdin);
    let _ = child.wait();
    samples.sort();
    let at = |q: f64| samples.get(((samples.len() as f64 - 1.0) * q).round() as usize).copied().unwrap_or_default();
    eprintln!(
        "capture_pipe_record_last_byte_to_json_line: {} records: p50 {:.3} ms, p99 {:.3} ms, max {:.3} ms",
        samples.len(),
        at(0.5).as_secs_f64() * 1e3,
        at(0.99).as_secs_f64() * 1e3,
        at(1.0).as_secs_f64() * 1e3
    );
}

criterion_group! {
    name = benches;
    config = Criterion::default().measurement_time(Duration::from_secs(5)).sample_size(50);
    targets = pipe_record_to_line
}
criterion_main!(benches);
