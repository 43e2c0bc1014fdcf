// Why one file of ~1070 lines: the clap tree of every subcommand, and each subcommand's driver beside
// it (capture, live, serve, fuse, simulate); the logic they drive lives in the CLI's library and ridx.
//! `ridx`: decode and encode Remote ID messages from the command line.
//!
//! Every subcommand that takes inputs reads them from its arguments, or, with
//! none, one per line from standard input; it writes exactly one line per
//! input, in order, and exits with status 1 if any input failed.

use std::io::Write;
use std::process::ExitCode;

use clap::{Parser, Subcommand};
use ridx_cli as cli;

#[derive(Parser)]
#[command(name = "ridx", version, about = "Remote ID (ASTM F3411-22a / ASD-STAN EN 4709-002) codec and tools")]
struct Args {
    #[command(subcommand)]
    command: Option<Command>,
}

#[derive(Subcommand)]
enum Command {
    /// Decode hex messages or packs to JSON, one line each.
    Decode {
        /// Hex of a 25-byte message or of a pack; read from stdin, one per line, if none.
        hex: Vec<String>,
        /// Apply the reference decoder's pack rules exactly (default: lenient).
        #[arg(long)]
        strict: bool,
    },
    /// Encode JSON messages or packs to hex, one line each.
    Encode {
        /// JSON of a message or a pack; read from stdin, one per line, if none.
        json: Vec<String>,
        /// Refuse packs the reference encoder refuses (default: lenient).
        #[arg(long)]
        strict: bool,
    },
    /// Bytes, frames and air time per transport for standard Remote ID and Candidates 1-3.
    Sizes {
        /// Location interval Δt in seconds (repeatable).
        #[arg(long = "interval", default_values_t = [1.0, 0.1, 0.02])]
        intervals: Vec<f64>,
        /// Print JSON instead of a table.
        #[arg(long)]
        json: bool,
    },
    /// The uNMAC radius of two aircraft per profile, from their messages.
    Unmac {
        /// Aircraft A: hex of a pack, hex messages separated by commas, a JSON file of decoded messages,
        /// or `-` for either on standard input (hex lines, or the JSON lines `ridx decode` prints).
        a: String,
        /// Aircraft B, as A.
        b: String,
        /// Δt (s) for an aircraft that broadcasts no interval (default 1 s, the standard's minimum rate).
        #[arg(long)]
        interval: Option<f64>,
        /// Print JSON instead of a table.
        #[arg(long)]
        json: bool,
        /// Compute the radii under a receiver policy (conservative: only authenticated
        /// claims shrink a radius; cooperative: plausible ones too), with each aircraft's
        /// trust level and overridden inputs.
        #[arg(long)]
        policy: Option<String>,
        /// Key file of trusted DRIP keys (lines `DET-hex public-key-hex`); implies --policy conservative.
        #[arg(long)]
        trusted_keys: Option<std::path::PathBuf>,
    },
    /// Read a pcap / pcapng capture: one JSON line per Remote ID frame found,
    /// or one summary per aircraft with --aircraft.
    Capture {
        /// The capture file (pcap or pcapng: radiotap/802.11, nRF Sniffer, BLE LL, HCI; or btsnoop: Android's HCI snoop log, `btmon -w`); `-` reads standard input.
        /// A pipe or FIFO is read as it arrives: each record's line is printed once the record is complete.
        // Without the pcap feature there is no --interface to stand in for the file
        // (naming it anyway trips clap's debug assertions: every debug `ridx capture` panicked).
        #[cfg_attr(feature = "pcap", arg(required_unless_present = "interface"))]
        #[cfg_attr(not(feature = "pcap"), arg(required = true))]
        file: Option<std::path::PathBuf>,
        /// Capture live from this network interface through libpcap (an 802.11 interface in
        /// monitor mode: only beacons, probe responses and action frames are kept).
        #[cfg(feature = "pcap")]
        #[arg(long, conflicts_with_all = ["file", "follow"])]
        interface: Option<String>,
        /// Follow a growing file like `tail -f`: at its end, wait for more records instead of stopping.
        #[arg(long)]
        follow: bool,
        /// Print one summary per aircraft (tracker) instead of the frames.
        #[arg(long)]
        aircraft: bool,
        /// With --aircraft: JSON lines instead of a table.
        #[arg(long, requires = "aircraft")]
        json: bool,
        /// With --aircraft: the policy whose overrides of each aircraft's claims are shown.
        #[arg(long, requires = "aircraft", default_value = "conservative")]
        policy: String,
        /// With --aircraft: key file of trusted DRIP keys (lines `DET-hex public-key-hex`).
        #[arg(long, requires = "aircraft")]
        trusted_keys: Option<std::path::PathBuf>,
        /// With --aircraft: evaluate every pair of aircraft and print an alert when a pair's
        /// distance falls below its uNMAC radius (and when it clears). Prints events as they happen.
        #[arg(long, requires = "aircraft")]
        conflicts: bool,
        /// With --conflicts: the uNMAC profile of the radius (mac, remote_id, remote_id_accuracy,
        /// candidate_1, candidate_2, candidate_3).
        #[arg(long, requires = "conflicts", default_value = "remote_id")]
        profile: String,
        /// Publish every Remote ID frame to an MQTT broker, on TOPIC/SENSOR (QoS 1).
        #[cfg(feature = "mqtt")]
        #[arg(long, value_name = "mqtt://HOST:PORT/TOPIC")]
        publish: Option<String>,
        /// With --publish: this sensor's ID.
        #[cfg(feature = "mqtt")]
        #[arg(long, requires = "publish", default_value = "sensor")]
        sensor: String,
        /// With --publish: this sensor's position, LAT,LON in degrees.
        #[cfg(feature = "mqtt")]
        #[arg(long, requires = "publish", value_delimiter = ',', num_args = 2)]
        sensor_position: Option<Vec<f64>>,
        /// With --publish: most frames waiting for the broker's acknowledgement (more are dropped and counted).
        #[cfg(feature = "mqtt")]
        #[arg(long, requires = "publish", default_value_t = 100_000)]
        queue: usize,
    },
    /// Subscribe to every sensor under an MQTT topic filter, merge the frames several
    /// sensors heard, and print the observations (or, with --aircraft, the live events).
    #[cfg(feature = "mqtt")]
    Fuse(Box<FuseArgs>),
    /// Decode DJI DroneID OcuSync payloads (91 bytes, hex, one per line, as the
    /// NDSS 2023 receiver demodulates them): one JSON line each; a bad CRC is
    /// reported and its record left out.
    Dji {
        /// The file of hex payloads (`-` reads standard input), or one payload's hex.
        file: std::path::PathBuf,
    },
    /// Serve the web page on a local address and push the live view of a capture
    /// stream to it (aircraft, verdicts, conflicts) as Server-Sent Events.
    #[cfg(feature = "serve")]
    Serve {
        /// The capture (as `ridx capture` reads it); `-` (the default) reads standard input as it arrives.
        #[arg(default_value = "-")]
        file: std::path::PathBuf,
        /// Follow a growing file like `tail -f`.
        #[arg(long)]
        follow: bool,
        /// Where to listen; 127.0.0.1 (this machine only) unless you choose otherwise; port 0 picks a free one.
        #[arg(long, default_value = "127.0.0.1:8421")]
        bind: std::net::SocketAddr,
        /// The page's folder (built with web/build.sh).
        #[arg(long, default_value = concat!(env!("CARGO_MANIFEST_DIR"), "/../web/dist"))]
        dist: std::path::PathBuf,
        /// The policy of the radii and overrides.
        #[arg(long, default_value = "conservative")]
        policy: String,
        /// The uNMAC profile of the live conflict alerts.
        #[arg(long, default_value = "remote_id")]
        profile: String,
        /// Key file of trusted DRIP keys (lines `DET-hex public-key-hex`).
        #[arg(long)]
        trusted_keys: Option<std::path::PathBuf>,
        /// Event streams (browser tabs) served at once.
        #[arg(long, default_value_t = 16)]
        max_clients: usize,
    },
    /// The paper's flight study: conflicts and collisions per flight hour per
    /// profile, density and Δt (spec/study.md). No arguments: the built-in run.
    Simulate(Box<SimulateArgs>),
    /// Combine `simulate --shard` outputs (directories or shard-*.json files)
    /// into the unsharded result.
    Merge {
        /// Directories holding shard-*.json, or the files themselves.
        #[arg(required = true)]
        paths: Vec<std::path::PathBuf>,
        /// Print JSON instead of a table.
        #[arg(long)]
        json: bool,
        /// Write results.json and results.csv here.
        #[arg(long, default_value = "ridx-study")]
        out: std::path::PathBuf,
    },
    /// Decode the built-in example messages (what `ridx` does with no subcommand).
    Demo,
    /// Print a shell completion script: `ridx completions bash > ~/.local/share/bash-completion/completions/ridx`.
    Completions {
        /// The shell.
        shell: clap_complete::Shell,
    },
    /// Print the man page (roff): `ridx man > ~/.local/share/man/man1/ridx.1`.
    Man,
}

#[cfg(feature = "mqtt")]
#[derive(clap::Args)]
struct FuseArgs {
    /// The broker and topic filter, e.g. mqtt://127.0.0.1:1883/ridx/#.
    url: String,
    /// Print the live receiver's events (aircraft, verdicts, expiry) instead of the observations.
    #[arg(long)]
    aircraft: bool,
    /// With --aircraft: alert when a pair's distance falls below its uNMAC radius.
    #[arg(long, requires = "aircraft")]
    conflicts: bool,
    /// With --conflicts: the uNMAC profile.
    #[arg(long, default_value = "remote_id")]
    profile: String,
    /// The receiver policy.
    #[arg(long, default_value = "conservative")]
    policy: String,
    /// Key file of trusted DRIP keys.
    #[arg(long)]
    trusted_keys: Option<std::path::PathBuf>,
    /// JSON lines even on a terminal.
    #[arg(long)]
    json: bool,
    /// The MQTT client ID (the broker keeps its session across reconnects).
    #[arg(long, default_value = "ridx-fuse")]
    client_id: String,
    /// Exit after this many seconds (wall time) without a message, once one has arrived.
    #[arg(long)]
    idle_exit: Option<f64>,
    /// Receptions of one frame reaching the fusion within this many seconds (wall time) of the
    /// first are one observation.
    #[arg(long, default_value_t = 1.0)]
    window: f64,
}

#[derive(clap::Args)]
struct SimulateArgs {
    /// Trajectories per density (default 10^6; 10^7 with --paper).
    #[arg(long)]
    trajectories: Option<u64>,
    /// Densities λ per km², comma-separated.
    #[arg(long, value_delimiter = ',', default_values_t = [1.0, 5.0, 10.0, 20.0, 50.0, 100.0])]
    densities: Vec<f64>,
    /// Broadcast intervals Δt in seconds, comma-separated (at most 10).
    #[arg(long, value_delimiter = ',', default_values_t = [1.0, 0.1, 0.02])]
    intervals: Vec<f64>,
    /// Error reading: realised (ε = |X|, the paper's) or broadcast (k·σ, what a receiver computes).
    #[arg(long, default_value = "realised", value_parser = cli::study::parse_error)]
    error: ridx::study::ErrorModel,
    /// Take-off: sync (all at t = 0) or window:SECONDS (uniform in the window).
    #[arg(long, default_value = "sync", value_parser = cli::study::parse_takeoff)]
    takeoff: ridx::study::Takeoff,
    /// Seed: the same seed gives the same result bit for bit, whatever the thread count.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// The paper's scale: 10^7 trajectories at each density.
    #[arg(long)]
    paper: bool,
    /// Use the exact values instead of sending them over the wire.
    #[arg(long)]
    no_quantise: bool,
    /// Run slice I of N and write its partial counts (combine with `ridx merge`).
    #[arg(long, value_parser = cli::study::parse_shard)]
    shard: Option<ridx::study::Shard>,
    /// Print JSON instead of a table.
    #[arg(long)]
    json: bool,
    /// Output directory for results.json, results.csv, the figures and shard files.
    #[arg(long, default_value = "ridx-study")]
    out: std::path::PathBuf,
    /// Worker threads (default: every core).
    #[arg(long)]
    threads: Option<usize>,
}

/// The arguments, or the lines of standard input (see `ridx_cli::input`).
fn inputs(args: Vec<String>) -> Box<dyn Iterator<Item = std::io::Result<cli::input::Line>>> {
    cli::input::inputs(args, || std::io::stdin().lock())
}

/// One output line per input; status 1 if any failed or the input could not
/// be read, 0 when the reader of the output went away.
fn run_lines(
    items: impl Iterator<Item = std::io::Result<cli::input::Line>>,
    each: impl FnMut(&str) -> (String, bool),
) -> ExitCode {
    use cli::input::Outcome;
    match cli::input::run_lines(items, std::io::stdout().lock(), each) {
        Outcome::AllOk | Outcome::ClosedPipe => ExitCode::SUCCESS,
        Outcome::SomeFailed => ExitCode::FAILURE,
        Outcome::IoError(e) => {
            eprintln!("ridx: {e}");
            ExitCode::FAILURE
        }
    }
}

/// Prints `text`; a closed pipe (`ridx … | head`) ends quietly.
fn print_text(text: &str) -> ExitCode {
    let mut out = std::io::stdout().lock();
    match writeln!(out, "{}", text.trim_end()).and_then(|_| out.flush()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => ExitCode::SUCCESS,
        Err(_) => ExitCode::FAILURE,
    }
}

fn main() -> ExitCode {
    let args = Args::parse();
    match args.command.unwrap_or(Command::Demo) {
        Command::Decode { hex, strict } => run_lines(inputs(hex), |line| cli::decode_line(line, strict)),
        Command::Encode { json, strict } => run_lines(inputs(json), |line| cli::encode_line(line, strict)),
        Command::Sizes { intervals, json } => match cli::sizes(&intervals, json) {
            Ok(text) => print_text(&text),
            Err(e) => {
                eprintln!("ridx sizes: {e}");
                ExitCode::from(2)
            }
        },
        Command::Unmac { a, b, interval, json, policy, trusted_keys } => {
            let result = if policy.is_some() || trusted_keys.is_some() {
                cli::trust::policy_from_name(policy.as_deref().unwrap_or("conservative")).and_then(|policy| {
                    let trust = cli::trust::trust_from_key_file(trusted_keys.as_deref())?;
                    cli::trust::unmac_with_policy(&a, &b, interval, policy, &trust, json)
                })
            } else {
                cli::unmac(&a, &b, interval, json)
            };
            match result {
                Ok(text) => print_text(&text),
                Err(e) => {
                    eprintln!("ridx unmac: {e}");
                    ExitCode::from(2)
                }
            }
        }
        Command::Capture {
            file,
            follow,
            aircraft,
            json,
            policy,
            trusted_keys,
            conflicts,
            profile,
            #[cfg(feature = "pcap")]
            interface,
            #[cfg(feature = "mqtt")]
            publish,
            #[cfg(feature = "mqtt")]
            sensor,
            #[cfg(feature = "mqtt")]
            sensor_position,
            #[cfg(feature = "mqtt")]
            queue,
        } => {
            #[cfg(feature = "mqtt")]
            let publisher = match publish.as_deref().map(cli::mqtt::BrokerUrl::parse).transpose() {
                Ok(url) => url.map(|url| {
                    let position = sensor_position.as_deref().map(|p| [p[0], p[1]]);
                    (cli::mqtt::Publisher::new(&url, &format!("ridx-sensor-{sensor}"), queue), sensor, position)
                }),
                Err(e) => {
                    eprintln!("ridx capture: --publish {e}");
                    return ExitCode::from(2);
                }
            };
            #[cfg(feature = "mqtt")]
            let mut seq = 0u64;
            #[cfg(feature = "mqtt")]
            let mut tap = |packet: &ridx::capture::CapturedFrame| {
                if let (Some((publisher, sensor, position)), Some(frame)) = (&publisher, packet.remote_id()) {
                    let mut message = cli::mqtt::FrameMessage::of(sensor, seq, packet.time.unwrap_or(0.0), &frame);
                    message.sensor_position = *position;
                    publisher.publish(&message);
                    seq += 1;
                }
            };
            #[cfg(not(feature = "mqtt"))]
            let mut tap = |_: &ridx::capture::CapturedFrame| {};
            let trust = cli::trust::policy_from_name(&policy).and_then(|p| {
                Ok((
                    p,
                    cli::trust::trust_from_key_file(trusted_keys.as_deref())?,
                    cli::live::profile_from_name(&profile)?,
                ))
            });
            // A bad option is the answer before any input is opened (a missing file must not hide it).
            let (policy, trust, profile) = match trust {
                Ok(options) => options,
                Err(e) => {
                    eprintln!("ridx capture: {e}");
                    return ExitCode::from(2);
                }
            };
            #[cfg(feature = "pcap")]
            let opened = match &interface {
                Some(name) => cli::interface::open_interface(name)
                    .map(|s| (name.clone(), Box::new(s) as Box<dyn cli::input::FrameSource>))
                    .map_err(|e| format!("--interface {name}: {e}")),
                None => open_file(file.as_deref(), follow),
            };
            #[cfg(not(feature = "pcap"))]
            let opened = open_file(file.as_deref(), follow);
            let (name, source) = match opened {
                Ok(opened) => opened,
                Err(e) => {
                    eprintln!("ridx capture: {e}");
                    return ExitCode::FAILURE;
                }
            };
            let live_mode = aircraft && (follow || conflicts || file.is_none());
            let status = if live_mode {
                let config = cli::live::live_config(conflicts, profile, policy);
                capture_live(&name, source, json, trust, config, &mut tap)
            } else {
                let size = if follow {
                    0
                } else {
                    file.as_deref().and_then(|f| std::fs::metadata(f).ok()).map_or(0, |m| m.len())
                };
                capture(&name, source, size, aircraft, json, (&trust, policy), &mut tap)
            };
            #[cfg(feature = "mqtt")]
            if let Some((publisher, _, _)) = publisher {
                let stats = publisher.finish(std::time::Duration::from_secs(30));
                let n = |a: &std::sync::atomic::AtomicU64| a.load(std::sync::atomic::Ordering::Relaxed);
                eprintln!(
                    "ridx capture: published {} frames, {} acknowledged, {} lost (queue full), {} reconnects",
                    n(&stats.published),
                    n(&stats.acked),
                    n(&stats.lost),
                    n(&stats.reconnects)
                );
            }
            status
        }
        #[cfg(feature = "mqtt")]
        Command::Fuse(args) => fuse(&args),
        Command::Dji { file } => dji(&file),
        Command::Completions { shell } => {
            let mut script = Vec::new();
            clap_complete::generate(shell, &mut <Args as clap::CommandFactory>::command(), "ridx", &mut script);
            print_text(&String::from_utf8_lossy(&script))
        }
        Command::Man => {
            let mut page = Vec::new();
            match clap_mangen::Man::new(<Args as clap::CommandFactory>::command()).render(&mut page) {
                Ok(()) => print_text(&String::from_utf8_lossy(&page)),
                Err(e) => {
                    eprintln!("ridx man: {e}");
                    ExitCode::FAILURE
                }
            }
        }
        #[cfg(feature = "serve")]
        Command::Serve { file, follow, bind, dist, policy, profile, trusted_keys, max_clients } => {
            let settings = cli::trust::policy_from_name(&policy).and_then(|p| {
                Ok((
                    p,
                    cli::trust::trust_from_key_file(trusted_keys.as_deref())?,
                    cli::live::profile_from_name(&profile)?,
                ))
            });
            match settings {
                Ok((policy, trust, profile)) => serve(file, follow, bind, dist, policy, trust, profile, max_clients),
                Err(e) => {
                    eprintln!("ridx serve: {e}");
                    ExitCode::from(2)
                }
            }
        }
        Command::Simulate(args) => simulate(&args),
        Command::Merge { paths, json, out } => match cli::study::merge_files(&paths) {
            Ok((config, counts)) => finish_study(&config, &counts, json, &out, None),
            Err(e) => {
                eprintln!("ridx merge: {e}");
                ExitCode::from(2)
            }
        },
        Command::Demo => {
            eprintln!("# ridx: built-in example messages, decoded (see README for the other subcommands)");
            let hex = cli::examples().into_iter().map(|(_, bytes)| Ok(cli::input::Line::Text(ridx::json::hex(&bytes))));
            run_lines(hex, |line| cli::decode_line(line, false))
        }
    }
}

/// Files larger than this get a progress bar (when stderr is a terminal).
const PROGRESS_BAR_BYTES: u64 = 4 << 20;

/// Record errors printed one by one before only the summary counts them.
const ERRORS_SHOWN: u64 = 10;

/// The capture file (or standard input) as a frame source, with its name for messages.
fn open_file(
    file: Option<&std::path::Path>,
    follow: bool,
) -> Result<(String, Box<dyn cli::input::FrameSource>), String> {
    let path = file.unwrap_or(std::path::Path::new("-"));
    let name = path.display().to_string();
    match cli::input::open_capture(path, follow) {
        Ok(reader) => Ok((name, Box::new(reader))),
        Err(e) => Err(format!("{name}: {e}")),
    }
}

fn capture(
    path: &str,
    mut reader: Box<dyn cli::input::FrameSource>,
    size: u64,
    by_aircraft: bool,
    json: bool,
    (trust, policy): (&ridx::trust::Trust, ridx::evaluation::Policy),
    tap: &mut dyn FnMut(&ridx::capture::CapturedFrame),
) -> ExitCode {
    use std::io::IsTerminal;

    let progress = (size > PROGRESS_BAR_BYTES && std::io::stderr().is_terminal()).then(|| {
        let bar = indicatif::ProgressBar::new(size);
        if let Ok(style) = indicatif::ProgressStyle::with_template("{bar:40} {bytes}/{total_bytes} {eta}") {
            bar.set_style(style);
        }
        bar
    });
    let stdout = std::io::stdout();
    let mut out = std::io::BufWriter::new(stdout.lock());
    // A line goes out as soon as its record is complete unless the output
    // is a regular file (where only the throughput matters).
    let flush_each = !cli::input::stdout_is_regular_file();
    let mut tracker = ridx::tracker::Tracker::new();
    let mut vendor_ids = cli::vendor::VendorIdentities::default();
    let mut last_time = 0.0;
    let mut errors = 0u64;
    let mut failed = false;
    let mut n = 0u64;
    while let Some(packet) = reader.next() {
        n += 1;
        if let Some(bar) = &progress
            && n.is_multiple_of(4096)
        {
            bar.set_position(reader.bytes_read());
        }
        let packet = match packet {
            Ok(packet) => packet,
            Err(e) => {
                errors += 1;
                failed |= e.is_fatal();
                if errors <= ERRORS_SHOWN || e.is_fatal() {
                    eprintln!("ridx capture: {path}: {e}");
                }
                continue;
            }
        };
        tap(&packet);
        if by_aircraft {
            last_time = packet.time.unwrap_or(last_time);
            if let Some(frame) = packet.remote_id() {
                tracker.receive_frame(last_time, &frame);
            }
            // French and DJI vendor IEs: their aircraft beside the F3411 ones.
            vendor_ids.track(&mut tracker, last_time, &packet);
        } else {
            for line in [cli::capture_line(&packet), cli::vendor::capture_line(&packet)].into_iter().flatten() {
                if let Err(e) = writeln!(out, "{line}").and_then(|()| if flush_each { out.flush() } else { Ok(()) }) {
                    if e.kind() == std::io::ErrorKind::BrokenPipe {
                        return ExitCode::SUCCESS;
                    }
                    return ExitCode::FAILURE;
                }
            }
        }
    }
    if let Some(bar) = progress {
        bar.finish_and_clear();
    }
    let written = if !by_aircraft {
        Ok(())
    } else if json {
        tracker
            .aircraft()
            .try_for_each(|a| {
                writeln!(out, "{}", vendor_ids.annotate(a, cli::trust::aircraft_json_with_trust(a, trust, policy)))
            })
            .and_then(|()| writeln!(out, "{}", cli::trust::scene_json(&tracker, trust)))
    } else {
        write!(out, "{}", cli::aircraft_table(tracker.aircraft()))
            .and_then(|()| write!(out, "{}", cli::trust::trust_table(tracker.aircraft(), trust)))
            .and_then(|()| write!(out, "{}", cli::trust::scene_table(&tracker, trust)))
    };
    match written.and_then(|()| out.flush()) {
        Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => return ExitCode::FAILURE,
        _ => {}
    }
    eprintln!("ridx capture: {path}: {}", reader.summary());
    if by_aircraft {
        let s = tracker.stats();
        eprintln!(
            "ridx capture: {} aircraft; {} messages, {} duplicates, {} undecodable, {} bad-CRC frames ignored, {} merges, {} unattributed",
            tracker.len(),
            s.messages,
            s.duplicates,
            s.undecodable,
            s.bad_crc,
            s.merges,
            s.unattributed
        );
    }
    if failed { ExitCode::FAILURE } else { ExitCode::SUCCESS }
}

/// `ridx dji FILE`: one JSON line per hex OcuSync payload; fails when a line
/// does not decode or its CRC is bad (each is still reported).
fn dji(path: &std::path::Path) -> ExitCode {
    use std::io::Read;
    /// At most 16 MiB of hex is read (some 90 000 payloads); more is refused, not buffered.
    const LIMIT: u64 = 16 << 20;
    let hex_argument = path.to_str().filter(|p| !path.exists() && ridx::json::parse_hex(p).is_some());
    let mut source: Box<dyn Read> = if path == std::path::Path::new("-") {
        Box::new(std::io::stdin().lock())
    } else if let Some(hex) = hex_argument {
        // Not a file but hex: one payload.
        Box::new(std::io::Cursor::new(hex.as_bytes().to_vec()))
    } else {
        match std::fs::File::open(path) {
            Ok(file) => Box::new(file),
            Err(e) => {
                eprintln!("ridx dji: {}: {e}", path.display());
                return ExitCode::FAILURE;
            }
        }
    };
    let mut text = String::new();
    match Read::take(&mut source, LIMIT + 1).read_to_string(&mut text) {
        Ok(n) if n as u64 > LIMIT => {
            eprintln!("ridx dji: {}: more than {LIMIT} bytes", path.display());
            return ExitCode::FAILURE;
        }
        Ok(_) => {}
        Err(e) => {
            eprintln!("ridx dji: {}: {e}", path.display());
            return ExitCode::FAILURE;
        }
    }
    let stdout = std::io::stdout();
    let mut out = std::io::BufWriter::new(stdout.lock());
    let mut failed = false;
    for line in text.lines().map(str::trim).filter(|l| !l.is_empty() && !l.starts_with('#')) {
        let value = cli::dji::ocusync_line(line);
        failed |= value.get("error").is_some();
        if writeln!(out, "{value}").is_err() {
            return ExitCode::FAILURE;
        }
    }
    if out.flush().is_err() {
        return ExitCode::FAILURE;
    }
    if failed { ExitCode::FAILURE } else { ExitCode::SUCCESS }
}

/// `ridx capture --aircraft --follow` / `--conflicts`: the live receiver's
/// events as each record arrives.
fn capture_live(
    path: &str,
    mut reader: Box<dyn cli::input::FrameSource>,
    json: bool,
    trust: ridx::trust::Trust,
    config: ridx::trust::LiveConfig,
    tap: &mut dyn FnMut(&ridx::capture::CapturedFrame),
) -> ExitCode {
    use std::io::IsTerminal;

    let stdout = std::io::stdout();
    let table = !json && stdout.is_terminal();
    let mut out = std::io::BufWriter::new(stdout.lock());
    let mut output = cli::live::EventOutput::new(table, !cli::input::stdout_is_regular_file());
    let mut live = ridx::trust::Live::new(config, trust);
    let mut events = Vec::new();
    let mut last_time = 0.0;
    let (mut errors, mut failed) = (0u64, false);
    for packet in reader.by_ref() {
        let packet = match packet {
            Ok(packet) => packet,
            Err(e) => {
                errors += 1;
                failed |= e.is_fatal();
                if errors <= ERRORS_SHOWN || e.is_fatal() {
                    eprintln!("ridx capture: {path}: {e}");
                }
                continue;
            }
        };
        tap(&packet);
        let Some(frame) = packet.remote_id() else { continue };
        last_time = packet.time.unwrap_or(last_time);
        events.clear();
        live.receive(last_time, &frame, &mut events);
        match output.write(&mut out, &live, &events) {
            Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => return ExitCode::SUCCESS,
            Err(_) => return ExitCode::FAILURE,
            Ok(()) => {}
        }
    }
    if let Err(e) = output.finish(&mut out, &live)
        && e.kind() != std::io::ErrorKind::BrokenPipe
    {
        return ExitCode::FAILURE;
    }
    eprintln!("ridx capture: {path}: {}", reader.summary());
    if failed { ExitCode::FAILURE } else { ExitCode::SUCCESS }
}

/// What the reading thread of `ridx serve` shares with the pushing one.
#[cfg(feature = "serve")]
struct LiveState {
    live: ridx::trust::Live,
    tracks: ridx::json_lines::map::TrackLog,
    frames: std::collections::VecDeque<serde_json::Value>,
    frame_count: u64,
    changed: bool,
    ended: Option<String>,
}

/// Frames of the live view's list (the latest ones).
#[cfg(feature = "serve")]
const LIVE_FRAMES_LISTED: usize = 200;

/// `ridx serve`: one thread reads the capture into the live receiver, this
/// one pushes its view to the page's event streams at most every
/// `PUSH_EVERY`, and the server's thread answers the browsers.
#[cfg(feature = "serve")]
#[allow(clippy::too_many_arguments)]
fn serve(
    file: std::path::PathBuf,
    follow: bool,
    bind: std::net::SocketAddr,
    dist: std::path::PathBuf,
    policy: ridx::evaluation::Policy,
    trust: ridx::trust::Trust,
    profile: ridx::evaluation::Profile,
    max_clients: usize,
) -> ExitCode {
    use std::sync::{Arc, Mutex};
    let name = file.display().to_string();
    let config = cli::serve::ServeConfig { bind, dist, max_clients, source: name.clone() };
    let mut server = match cli::serve::Server::start(config) {
        Ok(server) => server,
        Err(e) => {
            eprintln!("ridx serve: {e}");
            return ExitCode::FAILURE;
        }
    };
    eprintln!("ridx serve: http://{}/ (the live view of {name})", server.address());
    let state = Arc::new(Mutex::new(LiveState {
        live: ridx::trust::Live::new(cli::live::live_config(true, profile, policy), trust.clone()),
        tracks: ridx::json_lines::map::TrackLog::new(),
        frames: std::collections::VecDeque::new(),
        frame_count: 0,
        changed: true,
        ended: None,
    }));
    {
        let state = Arc::clone(&state);
        std::thread::spawn(move || {
            let ended = match open_file(Some(&file), follow) {
                Err(e) => e,
                Ok((name, mut source)) => {
                    let (mut events, mut last_time) = (Vec::new(), 0.0);
                    for packet in source.by_ref() {
                        let Ok(packet) = packet else { continue };
                        let Some(frame) = packet.remote_id() else { continue };
                        last_time = packet.time.unwrap_or(last_time);
                        let line = cli::capture_line(&packet).and_then(|l| serde_json::from_str(&l).ok());
                        let Ok(mut s) = state.lock() else { return };
                        let s = &mut *s;
                        events.clear();
                        if let Some(outcome) = s.live.receive(last_time, &frame, &mut events) {
                            s.tracks.record(s.live.tracker(), &outcome, last_time);
                        }
                        s.frame_count += 1;
                        s.frames.extend(line);
                        if s.frames.len() > LIVE_FRAMES_LISTED {
                            s.frames.pop_front();
                        }
                        s.changed = true;
                    }
                    format!("{name}: {}", source.summary())
                }
            };
            eprintln!("ridx serve: {ended}");
            if let Ok(mut s) = state.lock() {
                s.ended = Some(ended);
                s.changed = true;
            }
        });
    }
    loop {
        std::thread::sleep(cli::serve::PUSH_EVERY);
        let Ok(mut s) = state.lock() else { break };
        if !s.changed {
            continue;
        }
        s.changed = false;
        let mut view = ridx::json_lines::map::map_view(s.live.tracker(), &trust, policy, &s.tracks);
        view.insert("format".into(), "live".into());
        view.insert("source".into(), name.clone().into());
        view.insert("frame_count".into(), s.frame_count.into());
        view.insert("frames".into(), serde_json::Value::Array(s.frames.iter().cloned().collect()));
        view.insert("alerts".into(), serde_json::to_value(s.live.conflicts().collect::<Vec<_>>()).unwrap_or_default());
        view.insert("ended".into(), s.ended.clone().into());
        drop(s);
        server.publish(serde_json::Value::Object(view).to_string());
        server.flush();
    }
    server.wait();
    ExitCode::FAILURE
}

/// `ridx fuse`: every sensor's frames from the broker, merged, through the live receiver.
#[cfg(feature = "mqtt")]
fn fuse(args: &FuseArgs) -> ExitCode {
    use std::io::{IsTerminal, Write};
    use std::time::{Duration, Instant};

    let setup = cli::mqtt::BrokerUrl::parse(&args.url).and_then(|url| {
        let policy = cli::trust::policy_from_name(&args.policy)?;
        let profile = cli::live::profile_from_name(&args.profile)?;
        let trust = cli::trust::trust_from_key_file(args.trusted_keys.as_deref())?;
        Ok((url, policy, profile, trust))
    });
    let (url, policy, profile, trust) = match setup {
        Ok(setup) => setup,
        Err(e) => {
            eprintln!("ridx fuse: {e}");
            return ExitCode::from(2);
        }
    };
    let (client, connection) = match cli::mqtt::subscribe(&url, &args.client_id) {
        Ok(subscription) => subscription,
        Err(e) => {
            eprintln!("ridx fuse: {e}");
            return ExitCode::FAILURE;
        }
    };
    // The connection runs on its own thread, its events through a bounded
    // channel (a full channel holds the socket back: TCP flow control). A
    // timed wait on the connection itself would cancel a read half done.
    let events_in = cli::mqtt::connection_thread(connection);
    let stdout = std::io::stdout();
    let table = args.aircraft && !args.json && stdout.is_terminal();
    let flush = !cli::input::stdout_is_regular_file();
    let mut out = std::io::BufWriter::new(stdout.lock());
    let mut output = cli::live::EventOutput::new(table, flush);
    let mut live = ridx::trust::Live::new(cli::live::live_config(args.conflicts, profile, policy), trust);
    let mut fusion = cli::mqtt::Fusion::new(Duration::from_secs_f64(args.window.max(0.0)));
    let (mut events, mut closed) = (Vec::new(), Vec::new());
    let started = Instant::now();
    let mut last_message: Option<Instant> = None;
    let (mut reconnects, mut errors_shown) = (0u64, 0u64);
    let idle = args.idle_exit.map(Duration::from_secs_f64);
    let written = |r: std::io::Result<()>| match r {
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Some(ExitCode::SUCCESS),
        Err(_) => Some(ExitCode::FAILURE),
        Ok(()) => None,
    };
    loop {
        if let (Some(idle), Some(last)) = (idle, last_message)
            && last.elapsed() >= idle
        {
            break;
        }
        let event = match events_in.recv_timeout(Duration::from_millis(100)) {
            Ok(event) => event,
            Err(std::sync::mpsc::RecvTimeoutError::Timeout) => continue,
            Err(std::sync::mpsc::RecvTimeoutError::Disconnected) => break,
        };
        match event {
            Ok(rumqttc::Event::Incoming(rumqttc::Packet::Publish(publish))) => {
                last_message = Some(Instant::now());
                closed.clear();
                let (fused, counter, crc_ok) = fusion.add(&publish.payload, &mut closed);
                match fused {
                    cli::mqtt::Fused::New { time, transport, address, payload } => {
                        if args.aircraft {
                            let frame = ridx::transport::RemoteIdFrame {
                                transport,
                                address,
                                counter,
                                payload: &payload,
                                phy: None,
                                crc_ok,
                            };
                            events.clear();
                            live.receive(time, &frame, &mut events);
                            if let Some(code) = written(output.write(&mut out, &live, &events)) {
                                return code;
                            }
                        }
                    }
                    cli::mqtt::Fused::Duplicate => {}
                    cli::mqtt::Fused::Refused(why) => {
                        errors_shown += 1;
                        if errors_shown <= ERRORS_SHOWN {
                            eprintln!("ridx fuse: {}: refused: {why}", publish.topic);
                        }
                    }
                }
                if !args.aircraft && !closed.is_empty() {
                    let r = closed.iter().try_for_each(|o| {
                        serde_json::to_writer(&mut out, o).map_err(std::io::Error::other)?;
                        out.write_all(b"\n")
                    });
                    let r = r.and_then(|()| if flush { out.flush() } else { Ok(()) });
                    if let Some(code) = written(r) {
                        return code;
                    }
                }
            }
            Ok(rumqttc::Event::Incoming(rumqttc::Packet::ConnAck(ack))) => {
                // A broker that lost the session (no persistence) forgot the subscription.
                if !ack.session_present
                    && let Err(e) = client.try_subscribe(url.topic.clone(), rumqttc::QoS::AtLeastOnce)
                {
                    eprintln!("ridx fuse: subscribe again: {e}");
                }
            }
            Ok(_) => {}
            Err(e) => {
                reconnects += 1;
                if reconnects <= ERRORS_SHOWN {
                    eprintln!("ridx fuse: {e}; reconnecting");
                }
            }
        }
    }
    closed.clear();
    fusion.close(None, &mut closed);
    let r = if args.aircraft {
        output.finish(&mut out, &live)
    } else {
        closed
            .iter()
            .try_for_each(|o| {
                serde_json::to_writer(&mut out, o).map_err(std::io::Error::other)?;
                out.write_all(b"\n")
            })
            .and_then(|()| out.flush())
    };
    if let Some(code) = written(r) {
        return code;
    }
    let seconds = last_message.map_or(0.0, |l| (l - started).as_secs_f64());
    eprintln!(
        "ridx fuse: {} receptions, {} observations, {} refused, {} redelivered, {} reconnects; {:.0} receptions/s; peak RSS {} kB",
        fusion.receptions,
        fusion.observations,
        fusion.refused,
        fusion.redelivered,
        reconnects,
        fusion.receptions as f64 / seconds.max(1e-9),
        cli::mqtt::peak_rss_kb().map_or("?".into(), |k| k.to_string())
    );
    ExitCode::SUCCESS
}

fn simulate(args: &SimulateArgs) -> ExitCode {
    use ridx::study::{Shard, StudyConfig};
    use std::io::IsTerminal;
    let config = StudyConfig {
        densities_per_km2: args.densities.clone(),
        trajectories: args.trajectories.unwrap_or(if args.paper { 10_000_000 } else { 1_000_000 }),
        intervals_s: args.intervals.clone(),
        error: args.error,
        takeoff: args.takeoff,
        seed: args.seed,
        quantise: !args.no_quantise,
        ..StudyConfig::default()
    };
    let plan = match config.plan() {
        Ok(plan) => plan,
        Err(e) => {
            eprintln!("ridx simulate: {e}");
            return ExitCode::from(2);
        }
    };
    if let Some(threads) = args.threads
        && let Err(e) = rayon::ThreadPoolBuilder::new().num_threads(threads).build_global()
    {
        eprintln!("ridx simulate: --threads {threads}: {e}");
        return ExitCode::from(2);
    }
    let shard = args.shard.unwrap_or(Shard::WHOLE);
    let total: u64 = plan
        .iter()
        .map(|p| {
            let (a, b) = shard.range(p.batches);
            (b - a) * p.aircraft_per_batch as u64
        })
        .sum();
    let bar = indicatif::ProgressBar::hidden();
    if std::io::stderr().is_terminal() {
        bar.set_draw_target(indicatif::ProgressDrawTarget::stderr());
        bar.set_length(total);
        if let Ok(style) = indicatif::ProgressStyle::with_template(
            "{elapsed_precise} [{bar:40}] {human_pos}/{human_len} trajectories, ETA {eta}",
        ) {
            bar.set_style(style);
        }
    }
    let started = std::time::Instant::now();
    let counts = match ridx::study::run(&config, shard, &|n| bar.inc(n)) {
        Ok(counts) => counts,
        Err(e) => {
            bar.finish_and_clear();
            eprintln!("ridx simulate: {e}");
            return ExitCode::FAILURE;
        }
    };
    bar.finish_and_clear();
    let elapsed = started.elapsed().as_secs_f64();
    eprintln!("ridx simulate: {total} trajectories in {elapsed:.2} s ({:.3e} per second)", total as f64 / elapsed);
    if args.shard.is_some() {
        let path = args.out.join(format!("shard-{}-of-{}.json", shard.index, shard.count));
        let text = cli::study::shard_json(&config, shard, &counts).to_string();
        if let Err(e) = std::fs::create_dir_all(&args.out).and_then(|()| std::fs::write(&path, text + "\n")) {
            eprintln!("ridx simulate: {}: {e}", path.display());
            return ExitCode::FAILURE;
        }
        eprintln!(
            "ridx simulate: partial counts in {} (combine with `ridx merge {}`)",
            path.display(),
            args.out.display()
        );
        return ExitCode::SUCCESS;
    }
    finish_study(&config, &counts, args.json, &args.out, Some(&config))
}

/// Prints the results and writes them (and, for a run, the figures) into `out`.
fn finish_study(
    config: &ridx::study::StudyConfig,
    counts: &ridx::study::Counts,
    json: bool,
    out: &std::path::Path,
    figures_from: Option<&ridx::study::StudyConfig>,
) -> ExitCode {
    let rows = ridx::study::results(config, counts);
    let text = if json {
        cli::study::results_json(config, &rows).to_string()
    } else {
        cli::study::results_table(config, &rows)
    };
    let mut written = match cli::study::write_results(out, config, counts) {
        Ok(files) => files,
        Err(e) => {
            eprintln!("ridx: {e}");
            return ExitCode::FAILURE;
        }
    };
    match cli::study::write_figures(out, config, &rows, figures_from) {
        Ok(files) => written.extend(files),
        Err(e) => {
            eprintln!("ridx: figures: {e}");
            return ExitCode::FAILURE;
        }
    }
    let names: Vec<String> = written.iter().map(|p| p.display().to_string()).collect();
    if json {
        // Standard output holds the JSON document alone.
        eprintln!("ridx: wrote {}", names.join(", "));
        print_text(&text)
    } else {
        // The table, then where the files went (the numbers at full precision, and the figures).
        print_text(&format!("{text}\nwritten: {}\n", names.join(", ")))
    }
}
