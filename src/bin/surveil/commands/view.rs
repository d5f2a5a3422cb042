//! `surveil view`: any recording served to the web viewer in this binary.

use crate::cli::ViewArgs;
use crate::output::Stop;
use anyhow::Result;
use std::time::Duration;
use surveil::viz::serve::serve_file;
use surveil::viz::stream::WebOptions;

/// `surveil view`.
pub fn view(args: &ViewArgs, stop: &Stop) -> Result<i32> {
    let w = WebOptions {
        bind: args.web_bind.clone(),
        port: args.web_port,
        grpc_port: args.web_grpc_port,
    };
    let served = serve_file(&args.file, &w)?;
    eprintln!(
        "serving {} ({} messages): open {} (Ctrl-C ends)",
        args.file.display(),
        served.messages,
        served.url
    );
    while !stop.any() {
        std::thread::sleep(Duration::from_millis(100));
    }
    Ok(stop.code())
}
