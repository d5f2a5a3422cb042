//! `surveil view`: a recording file served to the Rerun web viewer this
//! binary carries (feature `web`), so that opening one needs nothing
//! installed. The file's messages go to the same buffering gRPC server a
//! `--web` run streams to; a page opened at any time gets them all.

use super::stream::{StreamError, WebOptions};
use std::path::{Path, PathBuf};

/// Why a recording could not be served.
#[derive(Debug, thiserror::Error)]
pub enum ViewError {
    /// The file could not be opened.
    #[error("cannot read {path}: {reason}")]
    Read {
        /// The file.
        path: PathBuf,
        /// Why.
        reason: String,
    },
    /// The file is not a recording (or is cut short).
    #[error("{path} is not a Rerun recording (.rrd) this viewer reads: {reason}")]
    Decode {
        /// The file.
        path: PathBuf,
        /// Why.
        reason: String,
    },
    /// The web viewer could not be served.
    #[error(transparent)]
    Stream(#[from] StreamError),
}

/// A recording being served; the servers stop when it is dropped.
pub struct Served {
    /// The page to open.
    pub url: String,
    /// Messages read from the file and handed to the server.
    pub messages: u64,
    #[cfg(feature = "web")]
    _sink: Box<dyn rerun::sink::LogSink>,
    #[cfg(feature = "web")]
    _page: re_web_viewer_server::WebViewerServer,
}

/// Reads `path` and serves it on `w`'s ports.
#[cfg(feature = "web")]
pub fn serve_file(path: &Path, w: &WebOptions) -> Result<Served, ViewError> {
    use rerun::external::re_log_encoding::DecoderApp;
    let file = std::fs::File::open(path).map_err(|e| ViewError::Read {
        path: path.to_path_buf(),
        reason: e.to_string(),
    })?;
    let decode = |e: &dyn std::fmt::Display| ViewError::Decode {
        path: path.to_path_buf(),
        reason: e.to_string(),
    };
    let messages =
        DecoderApp::decode_eager(std::io::BufReader::new(file)).map_err(|e| decode(&e))?;
    // Every message is read before the servers start: a bad file fails at once.
    let messages: Vec<_> = messages.collect::<Result<_, _>>().map_err(|e| decode(&e))?;
    if messages.is_empty() {
        return Err(decode(&"it holds no message"));
    }
    let (sink, page, url) = super::stream::web::serve(w)?;
    let count = messages.len() as u64;
    sink.send_all(messages);
    sink.flush_blocking(std::time::Duration::from_secs(10)).ok();
    Ok(Served {
        url,
        messages: count,
        _sink: sink,
        _page: page,
    })
}

/// Without the `web` feature there is no viewer to serve.
#[cfg(not(feature = "web"))]
pub fn serve_file(path: &Path, w: &WebOptions) -> Result<Served, ViewError> {
    let _ = path;
    Err(StreamError::Web {
        address: format!("{}:{}", w.bind, w.port),
        reason: "this surveil was built without the `web` feature".into(),
        port: None,
    }
    .into())
}
