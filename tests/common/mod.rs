//! Starting the real binary on a free port for end-to-end tests.
#![allow(dead_code)]

use std::io::{BufRead, BufReader};
use std::process::{Child, Command, Stdio};

fn next_server() -> usize {
    static COUNT: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
    COUNT.fetch_add(1, std::sync::atomic::Ordering::Relaxed)
}

pub type Socket =
    tokio_tungstenite::WebSocketStream<tokio_tungstenite::MaybeTlsStream<tokio::net::TcpStream>>;

/// A `policylab serve` process, killed when dropped.
pub struct Server {
    child: Child,
    pub base: String,
}

impl Server {
    pub fn start() -> Server {
        let data = std::env::temp_dir().join(format!(
            "policylab-test-{}-{}",
            std::process::id(),
            next_server()
        ));
        Server::start_in(&data)
    }

    /// A server keeping its data in `data`, so a test can restart it on the same data.
    pub fn start_in(data: &std::path::Path) -> Server {
        let mut child = Command::new(env!("CARGO_BIN_EXE_policylab"))
            .args(["serve", "--port", "0", "--data-dir", data.to_str().unwrap()])
            .stdout(Stdio::piped())
            .spawn()
            .expect("the binary starts");
        let mut line = String::new();
        BufReader::new(child.stdout.take().unwrap())
            .read_line(&mut line)
            .unwrap();
        let base = line
            .split_whitespace()
            .find(|w| w.starts_with("http://"))
            .expect("the URL on the first line");
        Server {
            base: base.trim_end_matches('/').to_string(),
            child,
        }
    }

    pub fn url(&self, path: &str) -> String {
        format!("{}{path}", self.base)
    }

    pub async fn socket(&self, path: &str) -> Socket {
        let url = self.url(path).replacen("http://", "ws://", 1);
        tokio_tungstenite::connect_async(url)
            .await
            .expect("the socket opens")
            .0
    }
}

impl Drop for Server {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}
