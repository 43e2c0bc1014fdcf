//! `ridx serve`: the web page (web/dist) on a local address, and the live
//! receiver's view of a capture stream pushed to it as Server-Sent Events
//! (feature `serve`).
//!
//! Read only: `GET` of the page's files, `GET /api/status` and
//! `GET /api/events`; anything else is refused. At most
//! [`ServeConfig::max_clients`] event streams at once, each with a queue of
//! [`CLIENT_QUEUE`] views: a client that falls behind loses the views it
//! could not take (the next one replaces them all), never the server's memory.

use std::io::Write;
use std::net::SocketAddr;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::mpsc::{Receiver, RecvTimeoutError, SyncSender, TrySendError, sync_channel};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

/// Views queued per client.
pub const CLIENT_QUEUE: usize = 4;
/// Least wall time between two views pushed (the live stream can carry
/// thousands of frames a second; the page needs a few views).
pub const PUSH_EVERY: Duration = Duration::from_millis(200);
/// How often an idle event stream sends a comment, so that a client that
/// went away is noticed.
const KEEPALIVE: Duration = Duration::from_secs(10);

/// The server's settings.
#[derive(Debug, Clone)]
pub struct ServeConfig {
    /// Where to listen (127.0.0.1 unless asked otherwise).
    pub bind: SocketAddr,
    /// The page's folder (web/dist).
    pub dist: PathBuf,
    /// Event streams served at once.
    pub max_clients: usize,
    /// What the page shows as the stream's source.
    pub source: String,
}

/// The latest view, and the queues of the clients that stream it.
#[derive(Default)]
struct Hub {
    latest: Option<Arc<str>>,
    clients: Vec<SyncSender<Arc<str>>>,
}

/// A running server: views go in with [`Server::publish`].
pub struct Server {
    hub: Arc<Mutex<Hub>>,
    address: SocketAddr,
    http: Arc<tiny_http::Server>,
    thread: Option<std::thread::JoinHandle<()>>,
    last_push: Option<Instant>,
    pending: Option<String>,
}

impl Server {
    /// Binds `config.bind` and serves from a thread of its own.
    pub fn start(config: ServeConfig) -> Result<Server, String> {
        if !config.dist.join("index.html").is_file() {
            return Err(format!(
                "{}: no index.html (give the page's folder with --dist, and build its module with web/build.sh)",
                config.dist.display()
            ));
        }
        let http = tiny_http::Server::http(config.bind).map_err(|e| format!("{}: {e}", config.bind))?;
        let address = http.server_addr().to_ip().ok_or("not an IP address")?;
        let http = Arc::new(http);
        let hub = Arc::new(Mutex::new(Hub::default()));
        let streams = Arc::new(AtomicUsize::new(0));
        let thread = {
            let (http, hub) = (Arc::clone(&http), Arc::clone(&hub));
            std::thread::spawn(move || {
                for request in http.incoming_requests() {
                    handle(request, &config, &hub, &streams);
                }
            })
        };
        Ok(Server { hub, address, http, thread: Some(thread), last_push: None, pending: None })
    }

    /// The address it listens on.
    pub fn address(&self) -> SocketAddr {
        self.address
    }

    /// Offers a view (a JSON object); pushed now, or with the next call
    /// after [`PUSH_EVERY`], or by [`Server::flush`].
    pub fn publish(&mut self, view: String) {
        self.pending = Some(view);
        if self.last_push.is_none_or(|t| t.elapsed() >= PUSH_EVERY) {
            self.flush();
        }
    }

    /// Pushes the view held back, if any.
    pub fn flush(&mut self) {
        let Some(view) = self.pending.take() else { return };
        self.last_push = Some(Instant::now());
        let view: Arc<str> = view.into();
        let Ok(mut hub) = self.hub.lock() else { return };
        hub.latest = Some(Arc::clone(&view));
        hub.clients.retain(|client| match client.try_send(Arc::clone(&view)) {
            Ok(()) | Err(TrySendError::Full(_)) => true,
            Err(TrySendError::Disconnected(_)) => false,
        });
    }

    /// Serves until the process is stopped.
    pub fn wait(mut self) {
        self.flush();
        if let Some(thread) = self.thread.take() {
            let _ = thread.join();
        }
    }
}

impl Drop for Server {
    fn drop(&mut self) {
        self.http.unblock();
    }
}

fn header(name: &str, value: &str) -> tiny_http::Header {
    tiny_http::Header::from_bytes(name.as_bytes(), value.as_bytes()).expect("ASCII header")
}

fn respond(request: tiny_http::Request, status: u16, content_type: &str, body: Vec<u8>) {
    let response = tiny_http::Response::from_data(body)
        .with_status_code(status)
        .with_header(header("Content-Type", content_type))
        .with_header(header("Cache-Control", "no-store"))
        .with_header(header("X-Content-Type-Options", "nosniff"));
    let _ = request.respond(response);
}

fn handle(request: tiny_http::Request, config: &ServeConfig, hub: &Arc<Mutex<Hub>>, streams: &Arc<AtomicUsize>) {
    if *request.method() != tiny_http::Method::Get && *request.method() != tiny_http::Method::Head {
        return respond(request, 405, "text/plain; charset=utf-8", b"read only: GET\n".to_vec());
    }
    let path = request.url().split(['?', '#']).next().unwrap_or("/").to_string();
    match path.as_str() {
        "/api/status" => {
            let body = serde_json::json!({"service": "ridx serve", "source": config.source, "version": env!("CARGO_PKG_VERSION")});
            respond(request, 200, "application/json", body.to_string().into_bytes())
        }
        "/api/events" => {
            if streams.fetch_add(1, Ordering::SeqCst) >= config.max_clients {
                streams.fetch_sub(1, Ordering::SeqCst);
                return respond(request, 503, "text/plain; charset=utf-8", b"too many event streams\n".to_vec());
            }
            let (sender, receiver) = sync_channel(CLIENT_QUEUE);
            let latest = hub.lock().ok().and_then(|mut h| {
                h.clients.push(sender);
                h.latest.clone()
            });
            let streams = Arc::clone(streams);
            std::thread::spawn(move || {
                stream_events(request, latest, receiver);
                streams.fetch_sub(1, Ordering::SeqCst);
            });
        }
        _ => match static_file(&config.dist, &path) {
            Some((body, content_type)) => respond(request, 200, content_type, body),
            None => respond(request, 404, "text/plain; charset=utf-8", b"not found\n".to_vec()),
        },
    }
}

/// `text/event-stream`: the latest view, then each one as it comes, as
/// `event: scene` messages.
fn stream_events(request: tiny_http::Request, latest: Option<Arc<str>>, receiver: Receiver<Arc<str>>) {
    let mut out = request.into_writer();
    let head =
        "HTTP/1.1 200 OK\r\nContent-Type: text/event-stream\r\nCache-Control: no-store\r\nConnection: close\r\n\r\n";
    if out.write_all(head.as_bytes()).and_then(|_| out.flush()).is_err() {
        return;
    }
    let send = |out: &mut Box<dyn Write + Send>, view: &str| {
        // A view is one line of JSON: one `data:` line.
        write!(out, "event: scene\ndata: {view}\n\n").and_then(|_| out.flush())
    };
    if let Some(view) = latest
        && send(&mut out, &view).is_err()
    {
        return;
    }
    loop {
        match receiver.recv_timeout(KEEPALIVE) {
            Ok(view) => {
                if send(&mut out, &view).is_err() {
                    return;
                }
            }
            Err(RecvTimeoutError::Timeout) => {
                if out.write_all(b": keepalive\n\n").and_then(|_| out.flush()).is_err() {
                    return;
                }
            }
            Err(RecvTimeoutError::Disconnected) => return,
        }
    }
}

/// A file of the page's folder: only plain names under it (no `..`, no
/// hidden files), with the content types the page uses.
fn static_file(dist: &Path, url_path: &str) -> Option<(Vec<u8>, &'static str)> {
    let relative = if url_path == "/" { "index.html" } else { url_path.strip_prefix('/')? };
    let mut path = dist.to_path_buf();
    for part in relative.split('/') {
        let plain = !part.is_empty()
            && !part.starts_with('.')
            && part.chars().all(|c| c.is_ascii_alphanumeric() || matches!(c, '-' | '_' | '.'));
        if !plain {
            return None;
        }
        path.push(part);
    }
    let content_type = match path.extension().and_then(|e| e.to_str()) {
        Some("html") => "text/html; charset=utf-8",
        Some("js") => "text/javascript; charset=utf-8",
        Some("css") => "text/css; charset=utf-8",
        Some("wasm") => "application/wasm",
        Some("png") => "image/png",
        Some("svg") => "image/svg+xml",
        _ => return None,
    };
    std::fs::read(&path).ok().map(|body| (body, content_type))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_plain_names_under_the_folder_are_served() {
        let dist = Path::new(env!("CARGO_MANIFEST_DIR")).join("../web/dist");
        assert!(static_file(&dist, "/").is_some_and(|(_, t)| t.starts_with("text/html")));
        assert!(static_file(&dist, "/app.js").is_some());
        for bad in ["/../Cargo.toml", "/pkg/../../Cargo.toml", "/.hidden", "//etc/passwd", "/index.html%00", "/x.rs"] {
            assert!(static_file(&dist, bad).is_none(), "{bad}");
        }
    }
}
