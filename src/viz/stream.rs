//! Where a recording goes: an `.rrd` file, a viewer spawned or connected to
//! over gRPC, or (feature `web`) the Rerun web viewer served from this
//! binary with the run streamed to it. [`open`] checks each sink before a
//! run starts, so that a bad one fails at once and says what to do.

use rerun::RecordingStream;
use rerun::sink::{FileSink, GrpcSink, LogSink};
use std::net::{TcpStream, ToSocketAddrs};
use std::path::PathBuf;
use std::time::{Duration, Instant};

/// Rerun's default gRPC address, as `--connect` without a URL uses it.
pub const DEFAULT_CONNECT_URL: &str = "rerun+http://127.0.0.1:9876/proxy";
/// How long `--connect` waits for a viewer to answer.
pub const CONNECT_TIMEOUT: Duration = Duration::from_secs(5);
/// How long the end of a run waits for a streaming viewer to take what is buffered.
const FLUSH_TIMEOUT: Duration = Duration::from_secs(10);
/// How long a spawned viewer must stay up for `--spawn` to count it started.
const SPAWN_GRACE: Duration = Duration::from_millis(1500);

/// Why a sink could not be opened.
#[derive(Debug, thiserror::Error)]
pub enum StreamError {
    /// The recording could not be created.
    #[error("cannot write the recording {path}: {reason}")]
    Save {
        /// The file.
        path: PathBuf,
        /// Why.
        reason: String,
    },
    /// No viewer answered at the URL.
    #[error("no Rerun viewer answers at {url} ({reason})")]
    Connect {
        /// The URL.
        url: String,
        /// Why.
        reason: String,
    },
    /// The viewer could not be started.
    #[error("cannot start the Rerun viewer: {0}")]
    Spawn(String),
    /// The spawned viewer died at once.
    #[error("the spawned Rerun viewer exited at once{0}")]
    SpawnDied(String),
    /// The web viewer could not be served.
    #[error("cannot serve the web viewer on {address}: {reason}")]
    Web {
        /// The address.
        address: String,
        /// Why.
        reason: String,
        /// Which of the two ports could not be had, if that was the reason.
        port: Option<WebPort>,
    },
    /// Rerun refused the sinks.
    #[error("rerun: {0}")]
    Rerun(#[from] rerun::RecordingStreamError),
}

/// The two ports the web viewer serves on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum WebPort {
    /// The page (the viewer's wasm and HTML).
    Page,
    /// The gRPC stream the page connects to.
    Stream,
}

/// Serving the web viewer: the page's address and the gRPC stream's.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct WebOptions {
    /// Address both servers bind to (127.0.0.1 unless told otherwise).
    pub bind: String,
    /// Port of the page (the viewer's wasm and HTML).
    pub port: u16,
    /// Port of the gRPC stream the page connects to.
    pub grpc_port: u16,
}

/// Where the recording goes (any combination).
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct Sinks {
    /// Write an `.rrd` file.
    pub save: Option<PathBuf>,
    /// Start a viewer and stream to it.
    pub spawn: bool,
    /// Stream to a viewer at this URL.
    pub connect: Option<String>,
    /// Serve the web viewer and stream to it.
    pub web: Option<WebOptions>,
}

impl Sinks {
    /// Whether anything is to be logged.
    pub fn any(&self) -> bool {
        self.save.is_some() || self.spawn || self.connect.is_some() || self.web.is_some()
    }
    /// Whether a viewer watches the run as it happens.
    pub fn live(&self) -> bool {
        self.spawn || self.connect.is_some() || self.web.is_some()
    }
}

/// An open recording: the stream, and what keeps its viewers up.
pub struct Stream {
    /// The recording stream, writing to every sink.
    pub rec: RecordingStream,
    /// The page to open, with `--web`.
    pub web_url: Option<String>,
    /// The viewer `--spawn` started (its process id), to notice when it goes away.
    pub spawned: Option<u32>,
    /// The web server (it stops when dropped).
    #[cfg(feature = "web")]
    _web: Option<re_web_viewer_server::WebViewerServer>,
}

impl Stream {
    /// Whether the viewer `--spawn` started has gone away.
    pub fn spawned_viewer_gone(&self) -> bool {
        self.spawned.is_some_and(|pid| !alive(pid))
    }
}

/// Whether process `pid` runs (not gone, not a zombie waiting for us).
fn alive(pid: u32) -> bool {
    match std::fs::read_to_string(format!("/proc/{pid}/stat")) {
        // The state follows the parenthesised command name.
        Ok(stat) => stat
            .rsplit_once(')')
            .and_then(|(_, rest)| rest.split_whitespace().next())
            .is_some_and(|state| state != "Z" && state != "X"),
        // Without /proc (not Linux), assume it runs.
        Err(_) => !std::path::Path::new("/proc/self/stat").exists(),
    }
}

/// Checks within [`CONNECT_TIMEOUT`] that something listens at a `rerun+http://host:port/...` URL.
/// (Rerun's gRPC sink would otherwise retry forever.)
pub fn probe_viewer(url: &str) -> Result<(), StreamError> {
    let err = |reason: String| StreamError::Connect {
        url: url.into(),
        reason,
    };
    let rest = url.split_once("://").map_or(url, |(_, r)| r);
    let hostport = rest.split('/').next().unwrap_or(rest);
    let addrs: Vec<_> = hostport
        .to_socket_addrs()
        .map_err(|e| err(format!("cannot resolve `{hostport}`: {e}")))?
        .collect();
    let addr = addrs
        .first()
        .ok_or_else(|| err(format!("`{hostport}` has no address")))?;
    TcpStream::connect_timeout(addr, CONNECT_TIMEOUT)
        .map(drop)
        .map_err(|e| err(e.to_string()))
}

fn grpc(url: &str) -> Result<Box<dyn LogSink>, StreamError> {
    let uri = url.parse().map_err(|e| StreamError::Connect {
        url: url.into(),
        reason: format!("{e}"),
    })?;
    Ok(Box::new(GrpcSink::new(uri)))
}

/// Starts a viewer; fails when it cannot start or dies within [`SPAWN_GRACE`].
fn spawn_viewer() -> Result<(u16, Option<u32>), StreamError> {
    let info = rerun::spawn(&rerun::SpawnOptions::default())
        .map_err(|e| StreamError::Spawn(e.to_string()))?;
    if let Some(pid) = info.child_pid {
        let since = Instant::now();
        while since.elapsed() < SPAWN_GRACE {
            if !alive(pid) {
                let why = if std::env::var_os("DISPLAY").is_none()
                    && std::env::var_os("WAYLAND_DISPLAY").is_none()
                {
                    " (this machine has no display: neither DISPLAY nor WAYLAND_DISPLAY is set)"
                } else {
                    ""
                };
                return Err(StreamError::SpawnDied(why.into()));
            }
            std::thread::sleep(Duration::from_millis(100));
        }
    }
    Ok((info.port, info.child_pid))
}

/// Opens a recording stream writing to every sink in `sinks`.
pub fn open(app: &'static str, sinks: &Sinks) -> Result<Stream, StreamError> {
    let mut out: Vec<Box<dyn LogSink>> = Vec::new();
    if let Some(path) = &sinks.save {
        let sink = FileSink::new(path.clone()).map_err(|e| StreamError::Save {
            path: path.clone(),
            reason: e.to_string(),
        })?;
        out.push(Box::new(sink));
    }
    let mut spawned = None;
    if sinks.spawn {
        let (port, pid) = spawn_viewer()?;
        spawned = pid;
        out.push(grpc(&format!("rerun+http://127.0.0.1:{port}/proxy"))?);
    }
    if let Some(url) = &sinks.connect {
        probe_viewer(url)?;
        out.push(grpc(url)?);
    }
    #[cfg(feature = "web")]
    let (web_url, web) = match &sinks.web {
        Some(w) => {
            let (sink, server, url) = web::serve(w)?;
            out.push(sink);
            (Some(url), Some(server))
        }
        None => (None, None),
    };
    #[cfg(not(feature = "web"))]
    let web_url = match &sinks.web {
        Some(_) => {
            return Err(StreamError::Web {
                address: String::new(),
                reason: "this surveil was built without the `web` feature".into(),
                port: None,
            });
        }
        None => None,
    };
    let rec = rerun::RecordingStreamBuilder::new(app).set_sinks(out)?;
    Ok(Stream {
        rec,
        web_url,
        spawned,
        #[cfg(feature = "web")]
        _web: web,
    })
}

/// Finalises every sink of `rec`: flushes what is buffered (for at most
/// 10 s) and writes a file's footer; streaming and memory sinks stay open.
pub fn finish(rec: &RecordingStream) {
    rec.flush_with_timeout(FLUSH_TIMEOUT).ok();
    rec.finalize_deferred_sinks();
}

#[cfg(feature = "web")]
pub(crate) mod web {
    //! The web viewer from the binary: its page (wasm and HTML from the
    //! `re_web_viewer_server` crate, nothing downloaded at run time) and a
    //! gRPC server the page connects to, buffering the whole run so that a
    //! browser opened late still gets it.

    use super::{StreamError, WebOptions, WebPort};
    use re_web_viewer_server::{WebViewerServer, WebViewerServerPort};
    use rerun::sink::LogSink;

    /// The gRPC server's sink, the page's server, and the page's URL with
    /// the stream's address in its `?url=` (so it connects by itself).
    pub(crate) fn serve(
        w: &WebOptions,
    ) -> Result<(Box<dyn LogSink>, WebViewerServer, String), StreamError> {
        let grpc_addr = format!("{}:{}", w.bind, w.grpc_port);
        // The gRPC server binds on its own thread and only logs a failure: try the port first.
        std::net::TcpListener::bind(&grpc_addr).map_err(|e| StreamError::Web {
            address: grpc_addr.clone(),
            reason: e.to_string(),
            port: Some(WebPort::Stream),
        })?;
        let options = rerun::ServerOptions {
            memory_limit: rerun::MemoryLimit::from_fraction_of_total(0.25),
            ..Default::default()
        };
        let sink = rerun::grpc_server::GrpcServerSink::new(&w.bind, w.grpc_port, options).map_err(
            |e| StreamError::Web {
                address: grpc_addr.clone(),
                reason: e.to_string(),
                port: None,
            },
        )?;
        let page = WebViewerServer::new(&w.bind, WebViewerServerPort(w.port)).map_err(|e| {
            StreamError::Web {
                address: format!("{}:{}", w.bind, w.port),
                reason: e.to_string(),
                port: Some(WebPort::Page),
            }
        })?;
        let host = if w.bind == "0.0.0.0" {
            "127.0.0.1"
        } else {
            w.bind.as_str()
        };
        let stream = format!("rerun+http://{host}:{}/proxy", w.grpc_port);
        let encoded: String = stream
            .bytes()
            .map(|b| match b {
                b'A'..=b'Z' | b'a'..=b'z' | b'0'..=b'9' | b'.' | b'-' | b'_' => {
                    (b as char).to_string()
                }
                _ => format!("%{b:02X}"),
            })
            .collect();
        let url = format!("http://{host}:{}/?url={encoded}&renderer=webgl", w.port);
        Ok((Box::new(sink), page, url))
    }
}
