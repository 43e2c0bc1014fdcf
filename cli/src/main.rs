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
        #[arg(required_unless_present = "interface")]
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
        } => {
            let trust = cli::trust::policy_from_name(&policy).and_then(|p| {
                Ok((
                    p,
                    cli::trust::trust_from_key_file(trusted_keys.as_deref())?,
                    cli::live::profile_from_name(&profile)?,
                ))
            });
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
            match trust {
                Ok((policy, trust, profile)) if live_mode => {
                    let config = cli::live::live_config(conflicts, profile, policy);
                    capture_live(&name, source, json, trust, config)
                }
                Ok((policy, trust, _)) => {
                    let size = if follow {
                        0
                    } else {
                        file.as_deref().and_then(|f| std::fs::metadata(f).ok()).map_or(0, |m| m.len())
                    };
                    capture(&name, source, size, aircraft, json, &trust, policy)
                }
                Err(e) => {
                    eprintln!("ridx capture: {e}");
                    ExitCode::from(2)
                }
            }
        }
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
    trust: &ridx::trust::Trust,
    policy: ridx::evaluation::Policy,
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
        if by_aircraft {
            if let Some(frame) = packet.remote_id() {
                last_time = packet.time.unwrap_or(last_time);
                tracker.receive_frame(last_time, &frame);
            }
        } else if let Some(line) = cli::capture_line(&packet)
            && let Err(e) = writeln!(out, "{line}").and_then(|()| if flush_each { out.flush() } else { Ok(()) })
        {
            if e.kind() == std::io::ErrorKind::BrokenPipe {
                return ExitCode::SUCCESS;
            }
            return ExitCode::FAILURE;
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
            .try_for_each(|a| writeln!(out, "{}", cli::trust::aircraft_json_with_trust(a, trust, policy)))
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

/// `ridx capture --aircraft --follow` / `--conflicts`: the live receiver's
/// events as each record arrives.
fn capture_live(
    path: &str,
    mut reader: Box<dyn cli::input::FrameSource>,
    json: bool,
    trust: ridx::trust::Trust,
    config: ridx::receiving::LiveConfig,
) -> ExitCode {
    use std::io::IsTerminal;

    let stdout = std::io::stdout();
    let table = !json && stdout.is_terminal();
    let mut out = std::io::BufWriter::new(stdout.lock());
    let mut output = cli::live::EventOutput::new(table, !cli::input::stdout_is_regular_file());
    let mut live = ridx::receiving::Live::new(config, trust);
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
    live: ridx::receiving::Live,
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
        live: ridx::receiving::Live::new(cli::live::live_config(true, profile, policy), trust.clone()),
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
