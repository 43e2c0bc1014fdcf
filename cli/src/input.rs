//! Line input for `ridx decode` / `ridx encode`: every line read gets exactly
//! one output line, whatever its bytes, and no line is held in memory beyond
//! [`MAX_LINE_BYTES`].
//!
//! Standard input is read in the reader's own buffer-sized chunks
//! (`BufRead::fill_buf`); a line is collected only up to the limit, and the
//! rest of an over-long line is skipped up to the next newline without being
//! kept. A line that is not UTF-8, or too long, becomes an error line naming
//! the line number and what was wrong; a read error (standard input is a
//! directory, a device failed) ends the run with status 1.

use std::io::{self, BufRead, Write};
use std::string::String;
use std::vec::Vec;

use ridx::json::ErrorJson;

/// The longest input line accepted, in bytes (64 KiB).
///
/// No valid input comes near it: the longest hex input is a 9-message pack,
/// 228 bytes, i.e. 456 digits (1,140 characters written `0x12 ` per byte),
/// and the longest JSON input, a 9-message pack whose every text byte is
/// written as a `\u00XX` escape, is under 8 KiB (`cli/tests/input.rs` builds
/// it). 64 KiB leaves room for generous whitespace and bounds what one line
/// can make `ridx` hold.
pub const MAX_LINE_BYTES: usize = 64 * 1024;

/// One line of input.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Line {
    /// A line (without its `\n`), valid UTF-8 and within the limit.
    Text(String),
    /// A line that cannot be taken as text.
    Unreadable(Unreadable),
}

/// Why a line cannot be taken as text.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Unreadable {
    /// A line that is not UTF-8: where the first bad byte is and what it is.
    NotUtf8 {
        /// 1-based byte column of the first byte that is not UTF-8.
        column: usize,
        /// That byte.
        byte: u8,
    },
    /// A line longer than the limit; only its length was counted.
    TooLong {
        /// Its length in bytes, newline excluded.
        bytes: u64,
    },
}

/// Reads lines from `R` in bounded memory (see the module documentation).
#[derive(Debug)]
pub struct LineReader<R> {
    source: R,
    max: usize,
    line: Vec<u8>,
    done: bool,
}

impl<R: BufRead> LineReader<R> {
    /// Lines of `source`, each limited to [`MAX_LINE_BYTES`].
    pub fn new(source: R) -> Self {
        Self::with_limit(source, MAX_LINE_BYTES)
    }

    /// Lines of `source`, each limited to `max` bytes.
    pub fn with_limit(source: R, max: usize) -> Self {
        Self { source, max, line: Vec::new(), done: false }
    }

    /// The memory held for the current line (for the tests: it never exceeds
    /// the limit).
    pub fn line_capacity(&self) -> usize {
        self.line.capacity()
    }

    /// Reads up to the end of the next line: Ok(None) at the end of input.
    fn read_line(&mut self) -> io::Result<Option<Line>> {
        self.line.clear();
        let mut length: u64 = 0;
        let mut seen_any = false;
        loop {
            let chunk = match self.source.fill_buf() {
                Ok(chunk) => chunk,
                Err(e) if e.kind() == io::ErrorKind::Interrupted => continue,
                Err(e) => return Err(e),
            };
            if chunk.is_empty() {
                if !seen_any {
                    return Ok(None);
                }
                break;
            }
            seen_any = true;
            let (part, ends_line) = match chunk.iter().position(|&b| b == b'\n') {
                Some(at) => (&chunk[..at], true),
                None => (chunk, false),
            };
            let room = self.max.saturating_sub(self.line.len());
            self.line.extend_from_slice(&part[..part.len().min(room)]);
            length += part.len() as u64;
            let used = part.len() + usize::from(ends_line);
            self.source.consume(used);
            if ends_line {
                break;
            }
        }
        if length > self.max as u64 {
            return Ok(Some(Line::Unreadable(Unreadable::TooLong { bytes: length })));
        }
        if self.line.last() == Some(&b'\r') {
            self.line.pop();
        }
        Ok(Some(match std::str::from_utf8(&self.line) {
            Ok(text) => Line::Text(text.into()),
            Err(e) => {
                Line::Unreadable(Unreadable::NotUtf8 { column: e.valid_up_to() + 1, byte: self.line[e.valid_up_to()] })
            }
        }))
    }
}

impl<R: BufRead> Iterator for LineReader<R> {
    type Item = io::Result<Line>;

    fn next(&mut self) -> Option<Self::Item> {
        if self.done {
            return None;
        }
        let line = self.read_line();
        if !matches!(line, Ok(Some(_))) {
            self.done = true;
        }
        line.transpose()
    }
}

/// The error line of an input line that could not be read as text.
pub fn input_error(number: u64, line: &Unreadable) -> ErrorJson {
    match *line {
        Unreadable::NotUtf8 { column, byte } => ErrorJson::other(
            "input",
            std::format!("line {number}: not UTF-8 text: byte {byte:#04x} at column {column}"),
        ),
        Unreadable::TooLong { bytes } => {
            let mut e = ErrorJson::other(
                "input",
                std::format!(
                    "line {number}: {bytes} bytes, longer than the {MAX_LINE_BYTES}-byte limit on an input line; skipped"
                ),
            );
            (e.field, e.value, e.max) = (Some("length"), Some(bytes as f64), Some(MAX_LINE_BYTES as f64));
            e
        }
    }
}

/// How a run over inputs ended.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Outcome {
    /// Every input was handled and succeeded.
    AllOk,
    /// Every input was handled, some failed (each has its error line).
    SomeFailed,
    /// Whoever reads the output went away (`ridx … | head`): a quiet end.
    ClosedPipe,
    /// Reading the input or writing the output failed.
    IoError(String),
}

/// Writes one line per input to `out`, in order: `each(text)` for a text
/// line, an error line for a line that is not text. `inputs` yields the
/// arguments or the lines read; an `Err` ends the run (after what came
/// before it was written).
pub fn run_lines<W: Write>(
    inputs: impl Iterator<Item = io::Result<Line>>,
    out: W,
    mut each: impl FnMut(&str) -> (String, bool),
) -> Outcome {
    let mut out = io::BufWriter::new(out);
    let mut failed = false;
    let written = |result: io::Result<()>| match result {
        Ok(()) => None,
        Err(e) if e.kind() == io::ErrorKind::BrokenPipe => Some(Outcome::ClosedPipe),
        Err(e) => Some(Outcome::IoError(std::format!("standard output: {e}"))),
    };
    for (index, input) in inputs.enumerate() {
        let line = match input {
            Ok(line) => line,
            Err(e) => {
                if let Some(end) = written(out.flush()) {
                    return end;
                }
                return Outcome::IoError(std::format!("input line {}: {e}", index + 1));
            }
        };
        let (text, ok) = match &line {
            Line::Text(text) => each(text.trim()),
            Line::Unreadable(why) => (crate::error_line(input_error(index as u64 + 1, why)), false),
        };
        failed |= !ok;
        if let Some(end) = written(writeln!(out, "{text}")) {
            return end;
        }
    }
    if let Some(end) = written(out.flush()) {
        return end;
    }
    if failed { Outcome::SomeFailed } else { Outcome::AllOk }
}

/// What the inputs of `ridx decode` / `ridx encode` are: the arguments, or
/// with none the lines of standard input; an argument `-` stands for the
/// lines of standard input at that place.
pub fn inputs<'a, R: BufRead + 'a>(
    arguments: Vec<String>,
    stdin: impl FnOnce() -> R + 'a,
) -> Box<dyn Iterator<Item = io::Result<Line>> + 'a> {
    if arguments.is_empty() {
        return Box::new(LineReader::new(stdin()));
    }
    let mut stdin = Some(stdin);
    Box::new(arguments.into_iter().flat_map(move |argument| -> Box<dyn Iterator<Item = io::Result<Line>> + 'a> {
        if argument == "-" {
            match stdin.take() {
                Some(open) => Box::new(LineReader::new(open())),
                // Standard input is read once: a second `-` finds it at its end.
                None => Box::new(std::iter::empty()),
            }
        } else {
            Box::new(std::iter::once(Ok(Line::Text(argument))))
        }
    }))
}

/// A capture reader on the file at `path`, or on standard input for `-`.
///
/// With `follow`, a regular file is read like `tail -f`: at its end the
/// reader waits for the file to grow ([`Follow`]) instead of ending. A pipe
/// or a FIFO ends when its writer closes it, `follow` or not.
///
/// The reader asks the source for more bytes only when the record at hand
/// is incomplete (`CaptureReader`'s own buffer, no read-ahead), so on a pipe
/// every record is handed back as soon as its last byte has arrived.
pub fn open_capture(
    path: &std::path::Path,
    follow: bool,
) -> Result<ridx::capture::CaptureReader<Box<dyn io::Read>>, ridx::capture::CaptureError> {
    let source: Box<dyn io::Read> = if path == std::path::Path::new("-") {
        Box::new(io::stdin().lock())
    } else {
        let file = std::fs::File::open(path)?;
        if follow && file.metadata()?.is_file() { Box::new(Follow::new(file)) } else { Box::new(file) }
    };
    ridx::capture::CaptureReader::from_reader(source)
}

/// Where `ridx capture` gets its frames: a capture file or stream, or a
/// live interface (feature `pcap`).
pub trait FrameSource: Iterator<Item = Result<ridx::capture::CapturedFrame, ridx::capture::CaptureError>> {
    /// The summary line printed at the end.
    fn summary(&self) -> String;
    /// Bytes consumed so far (for a progress bar); 0 when unknown.
    fn bytes_read(&self) -> u64 {
        0
    }
}

impl<R: io::Read> FrameSource for ridx::capture::CaptureReader<R> {
    fn summary(&self) -> String {
        self.stats().to_string()
    }
    fn bytes_read(&self) -> u64 {
        ridx::capture::CaptureReader::bytes_read(self)
    }
}

#[cfg(feature = "pcap")]
impl<T: pcap::Activated + ?Sized> FrameSource for crate::interface::PcapFrames<T> {
    fn summary(&self) -> String {
        crate::interface::PcapFrames::summary(self)
    }
}

/// How long [`Follow`] sleeps at the end of the file before it looks again.
pub const FOLLOW_POLL: std::time::Duration = std::time::Duration::from_millis(2);

/// A growing file read like `tail -f`: a read at the end of the file waits
/// ([`FOLLOW_POLL`] at a time) until the file has more bytes, so it never
/// returns 0. It ends only with an I/O error (or the process).
#[derive(Debug)]
pub struct Follow<R> {
    inner: R,
    poll: std::time::Duration,
}

impl<R> Follow<R> {
    /// Follows `inner`, polling every [`FOLLOW_POLL`].
    pub fn new(inner: R) -> Self {
        Follow { inner, poll: FOLLOW_POLL }
    }
}

impl<R: io::Read> io::Read for Follow<R> {
    fn read(&mut self, buf: &mut [u8]) -> io::Result<usize> {
        if buf.is_empty() {
            return Ok(0);
        }
        loop {
            match self.inner.read(buf) {
                Ok(0) => std::thread::sleep(self.poll),
                other => return other,
            }
        }
    }
}

/// Whether standard output is a regular file: output to anything else (a
/// terminal, a pipe, a FIFO, a socket) is flushed after every record.
pub fn stdout_is_regular_file() -> bool {
    #[cfg(unix)]
    {
        use std::os::fd::AsFd;
        let Ok(fd) = io::stdout().as_fd().try_clone_to_owned() else { return false };
        std::fs::File::from(fd).metadata().map(|m| m.is_file()).unwrap_or(false)
    }
    #[cfg(not(unix))]
    {
        false
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::io::Read;

    /// `n` bytes of `x` then a newline and `ok`, produced lazily.
    struct Endless {
        left: u64,
        tail: &'static [u8],
    }

    impl Read for Endless {
        fn read(&mut self, buf: &mut [u8]) -> io::Result<usize> {
            if self.left > 0 {
                let n = (buf.len() as u64).min(self.left) as usize;
                buf[..n].fill(b'x');
                self.left -= n as u64;
                return Ok(n);
            }
            let n = self.tail.len().min(buf.len());
            buf[..n].copy_from_slice(&self.tail[..n]);
            self.tail = &self.tail[n..];
            Ok(n)
        }
    }

    fn lines(bytes: &[u8], max: usize) -> Vec<Line> {
        LineReader::with_limit(bytes, max).map(Result::unwrap).collect()
    }

    #[test]
    fn every_line_comes_out_whatever_its_bytes() {
        let got = lines(b"ab\n\xff\xfe\nc\xc3\xa9\xc3\r\n\nlast", 100);
        assert_eq!(
            got,
            [
                Line::Text("ab".into()),
                Line::Unreadable(Unreadable::NotUtf8 { column: 1, byte: 0xff }),
                Line::Unreadable(Unreadable::NotUtf8 { column: 4, byte: 0xc3 }),
                Line::Text(String::new()),
                Line::Text("last".into()),
            ]
        );
        assert_eq!(lines(b"", 100), []);
        assert_eq!(lines(b"\n", 100), [Line::Text(String::new())]);
    }

    #[test]
    fn the_limit_is_exact() {
        assert_eq!(
            lines(b"12345\n123456\n", 5),
            [Line::Text("12345".into()), Line::Unreadable(Unreadable::TooLong { bytes: 6 })]
        );
    }

    /// A 1 GiB line is counted, not kept: the line buffer never grows past
    /// the limit, and the next line is read normally.
    #[test]
    fn an_endless_line_is_skipped_in_bounded_memory() {
        let source = io::BufReader::with_capacity(8192, Endless { left: 1 << 30, tail: b"\nok\n" });
        let mut reader = LineReader::new(source);
        assert_eq!(reader.next().unwrap().unwrap(), Line::Unreadable(Unreadable::TooLong { bytes: 1 << 30 }));
        assert!(reader.line_capacity() <= 2 * MAX_LINE_BYTES, "{}", reader.line_capacity());
        assert_eq!(reader.next().unwrap().unwrap(), Line::Text("ok".into()));
        assert!(reader.next().is_none());
    }

    struct Failing;
    impl Read for Failing {
        fn read(&mut self, _: &mut [u8]) -> io::Result<usize> {
            Err(io::Error::from_raw_os_error(21)) // EISDIR
        }
    }

    #[test]
    fn a_read_error_ends_the_run_and_says_so() {
        let inputs = LineReader::new(io::BufReader::new(Failing));
        let mut out = Vec::new();
        let outcome = run_lines(inputs, &mut out, |l| (l.into(), true));
        assert!(matches!(outcome, Outcome::IoError(ref e) if e.starts_with("input line 1:")), "{outcome:?}");
    }

    #[test]
    fn dash_reads_standard_input_in_place() {
        let args = ["a", "-", "b", "-"].map(String::from).to_vec();
        let got: Vec<Line> = inputs(args, || &b"x\ny\n"[..]).map(Result::unwrap).collect();
        let text = |s: &str| Line::Text(s.into());
        assert_eq!(got, [text("a"), text("x"), text("y"), text("b")]);
    }
}
