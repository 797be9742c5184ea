//! The end-to-end tests' one helper: the real binary started on ports it binds itself (port 0,
//! read back from what it prints, so no port is picked here and bound later), its HTTP client
//! and sockets of a session.
#![allow(dead_code)]

use std::io::{BufRead, BufReader};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

pub type Socket =
    tokio_tungstenite::WebSocketStream<tokio_tungstenite::MaybeTlsStream<tokio::net::TcpStream>>;

/// A `policylab serve` process, killed when dropped. It keeps its data in the directory it was
/// given, or else in one of its own that goes with it. Its requests and sockets belong to one
/// session, `session`, as a browser's would.
pub struct Server {
    child: Child,
    own_data: Option<tempfile::TempDir>,
    pub base: String,
    pub data: PathBuf,
    pub session: String,
    /// The token of the instructor's link the server printed.
    pub instructor_token: String,
    /// The hosted Rerun web viewer and live proxy, as the server printed them (None with
    /// `--no-rerun`).
    pub rerun: Option<(String, String)>,
}

/// The session of the servers on `data`: a server restarted on the same data is visited by the
/// same browser again.
fn session_of(data: &Path) -> String {
    use std::hash::{DefaultHasher, Hash, Hasher};
    let half = |salt: u8| {
        let mut hasher = DefaultHasher::new();
        (salt, data).hash(&mut hasher);
        hasher.finish()
    };
    format!("{:016x}{:016x}", half(0), half(1))
}

/// The `Cookie` header of a session.
pub fn session_cookie(session: &str) -> String {
    format!("{}={session}", policylab::web::session::COOKIE)
}

/// An HTTP client of `session`.
pub fn client_of(session: &str) -> reqwest::Client {
    let mut headers = reqwest::header::HeaderMap::new();
    headers.insert(
        reqwest::header::COOKIE,
        session_cookie(session).parse().unwrap(),
    );
    reqwest::Client::builder()
        .default_headers(headers)
        .build()
        .unwrap()
}

/// A new folder in the system's temporary directory, named after `what`, removed with
/// everything in it when dropped, so that a run of the suite leaves nothing behind.
pub fn scratch(what: &str) -> tempfile::TempDir {
    tempfile::Builder::new()
        .prefix(&format!("policylab-{what}-"))
        .tempdir()
        .expect("a folder in the temporary directory")
}

/// A response's status and JSON body (null when there is none).
pub async fn status_and_json(response: reqwest::Response) -> (u16, serde_json::Value) {
    let status = response.status().as_u16();
    (
        status,
        response.json().await.unwrap_or(serde_json::Value::Null),
    )
}

/// What the `policylab` binary prints for `args`, and how it ended.
pub fn policylab(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_policylab"))
        .args(args)
        .output()
        .expect("the binary runs")
}

/// The JSON answer to `request`.
pub async fn json_of(request: reqwest::RequestBuilder) -> serde_json::Value {
    request.send().await.unwrap().json().await.unwrap()
}

/// A new session that goes by `name`: its id, and a client of it.
pub async fn named_session(server: &Server, name: &str) -> (String, reqwest::Client) {
    let session = policylab::random_id();
    let client = client_of(&session);
    let named = client
        .put(server.url("/api/session"))
        .json(&serde_json::json!({ "display_name": name }))
        .send()
        .await
        .unwrap();
    assert_eq!(named.status(), 200);
    (session, client)
}

impl Server {
    pub fn start() -> Server {
        Server::start_with(&[])
    }

    /// A server with extra `serve` arguments.
    pub fn start_with(extra: &[&str]) -> Server {
        let data = scratch("test");
        let mut server = Server::start_in_with(data.path(), extra);
        server.own_data = Some(data);
        server
    }

    /// A server keeping its data in `data`, so a test can restart it on the same data.
    pub fn start_in(data: &Path) -> Server {
        Server::start_in_with(data, &[])
    }

    fn start_in_with(data: &Path, extra: &[&str]) -> Server {
        let mut args = vec!["serve", "--port", "0", "--data-dir", data.to_str().unwrap()];
        args.extend(["--rerun-port", "0", "--viewer-port", "0"]);
        args.extend(extra);
        let mut child = Command::new(env!("CARGO_BIN_EXE_policylab"))
            .args(&args)
            .stdout(Stdio::piped())
            .spawn()
            .expect("the binary starts");
        let mut stdout = BufReader::new(child.stdout.take().unwrap());
        let mut said = Vec::new();
        let instructor_token = loop {
            let mut line = String::new();
            assert!(
                stdout.read_line(&mut line).unwrap() > 0,
                "the server stopped before printing its instructor link: {said:?}"
            );
            if let Some(token) = line.split("token=").nth(1) {
                break token.trim().to_string();
            }
            said.push(line);
        };
        // Keep reading, so the server never writes into a closed pipe.
        std::thread::spawn(move || std::io::copy(&mut stdout, &mut std::io::sink()));
        let base = said[0]
            .split_whitespace()
            .find(|w| w.starts_with("http://"))
            .expect("the URL on the first line");
        let rerun = said
            .iter()
            .find(|l| l.starts_with("Rerun: web viewer"))
            .map(|line| {
                let words: Vec<&str> = line.split_whitespace().collect();
                let after = |word: &str| words[words.iter().position(|w| *w == word).unwrap() + 1];
                (after("viewer").to_string(), after("proxy").to_string())
            });
        Server {
            base: base.trim_end_matches('/').to_string(),
            child,
            own_data: None,
            data: data.to_path_buf(),
            session: session_of(data),
            instructor_token,
            rerun,
        }
    }

    /// An HTTP client of the server's session.
    pub fn client(&self) -> reqwest::Client {
        client_of(&self.session)
    }

    pub fn url(&self, path: &str) -> String {
        format!("{}{path}", self.base)
    }

    /// The status and JSON body (null when there is none) of a request of the server's
    /// session, with `body` as JSON when given.
    pub async fn request(
        &self,
        method: reqwest::Method,
        path: &str,
        body: Option<serde_json::Value>,
    ) -> (u16, serde_json::Value) {
        let mut request = self.client().request(method, self.url(path));
        if let Some(body) = body {
            request = request.json(&body);
        }
        status_and_json(request.send().await.unwrap()).await
    }

    pub async fn get(&self, path: &str) -> (u16, serde_json::Value) {
        self.request(reqwest::Method::GET, path, None).await
    }

    pub async fn post(&self, path: &str, body: serde_json::Value) -> (u16, serde_json::Value) {
        self.request(reqwest::Method::POST, path, Some(body)).await
    }

    pub async fn put(&self, path: &str, body: serde_json::Value) -> (u16, serde_json::Value) {
        self.request(reqwest::Method::PUT, path, Some(body)).await
    }

    pub async fn patch(&self, path: &str, body: serde_json::Value) -> (u16, serde_json::Value) {
        self.request(reqwest::Method::PATCH, path, Some(body)).await
    }

    pub async fn delete(&self, path: &str) -> (u16, serde_json::Value) {
        self.request(reqwest::Method::DELETE, path, None).await
    }

    /// Names the server's session `name`, as a student does on a page.
    pub async fn go_by(&self, name: &str) {
        let body = serde_json::json!({ "display_name": name });
        let (status, answer) = self.put("/api/session", body).await;
        assert_eq!(status, 200, "{answer}");
    }

    /// Stops the run `id`, which must be the session's.
    pub async fn stop_run(&self, id: &str) {
        let stop = serde_json::json!({ "action": "stop" });
        let (status, answer) = self.post(&format!("/api/runs/{id}/control"), stop).await;
        assert_eq!(status, 200, "{answer}");
    }

    /// The JSON body of a GET, whatever its status.
    pub async fn get_json(&self, path: &str) -> serde_json::Value {
        let response = self.client().get(self.url(path)).send().await.unwrap();
        response.json().await.unwrap()
    }

    /// The JSON body of a POST of `body`, whatever its status.
    pub async fn post_json(&self, path: &str, body: &serde_json::Value) -> serde_json::Value {
        let response = self
            .client()
            .post(self.url(path))
            .json(body)
            .send()
            .await
            .unwrap();
        response.json().await.unwrap()
    }

    pub async fn socket(&self, path: &str) -> Socket {
        self.socket_of(&self.session, path)
            .await
            .expect("the socket opens")
    }

    /// A socket of `session`, or the status of the refusal.
    pub async fn socket_of(&self, session: &str, path: &str) -> Result<Socket, u16> {
        use tokio_tungstenite::tungstenite::client::IntoClientRequest;
        let mut request = self
            .url(path)
            .replacen("http://", "ws://", 1)
            .into_client_request()
            .unwrap();
        request
            .headers_mut()
            .insert("cookie", session_cookie(session).parse().unwrap());
        match tokio_tungstenite::connect_async(request).await {
            Ok((socket, _)) => Ok(socket),
            Err(tokio_tungstenite::tungstenite::Error::Http(response)) => {
                Err(response.status().as_u16())
            }
            Err(other) => panic!("the socket failed: {other}"),
        }
    }

    /// Starts the run `body` describes; its id.
    pub async fn create_run(&self, body: &serde_json::Value) -> String {
        let created = self.post_json("/api/runs", body).await;
        let id = created["id"]
            .as_str()
            .unwrap_or_else(|| panic!("{created}"));
        id.to_string()
    }

    /// Starts the run `body` describes and returns every event of its WebSocket until it is over.
    pub async fn run_to_its_end(&self, body: &serde_json::Value) -> Vec<serde_json::Value> {
        let id = self.create_run(body).await;
        self.events_until_over(&id).await
    }

    /// Every event of a run's WebSocket until the run is over.
    pub async fn events_until_over(&self, id: &str) -> Vec<serde_json::Value> {
        use futures_util::StreamExt;
        let mut socket = self.socket(&format!("/api/runs/{id}/ws")).await;
        let mut events = Vec::new();
        loop {
            let message = tokio::time::timeout(Duration::from_secs(60), socket.next())
                .await
                .expect("the run ends within a minute")
                .unwrap()
                .unwrap();
            let event: serde_json::Value =
                serde_json::from_str(message.to_text().unwrap()).unwrap();
            let over = event["type"] == "state"
                && ["finished", "failed", "stopped"].contains(&event["state"].as_str().unwrap());
            events.push(event);
            if over {
                return events;
            }
        }
    }

    /// The download bundle of these runs.
    pub async fn bundle(&self, ids: &[&str]) -> Bundle {
        let response = self
            .client()
            .post(self.url("/api/bundle"))
            .json(&serde_json::json!({ "runs": ids }))
            .send()
            .await
            .unwrap();
        assert_eq!(response.status(), 200, "the bundle of {ids:?}");
        Bundle::new(response.bytes().await.unwrap().to_vec())
    }

    /// Sends SIGTERM and waits for the process to exit by itself: the data directory it leaves,
    /// kept until the answer is dropped.
    pub fn terminate(mut self) -> LeftData {
        let _ = Command::new("kill")
            .args(["-TERM", &self.child.id().to_string()])
            .status();
        let deadline = Instant::now() + Duration::from_secs(30);
        while self.child.try_wait().unwrap().is_none() {
            assert!(
                Instant::now() < deadline,
                "the server did not stop on SIGTERM"
            );
            std::thread::sleep(Duration::from_millis(50));
        }
        LeftData {
            path: self.data.clone(),
            _removed_when_dropped: self.own_data.take(),
        }
    }
}

/// A stopped server's data directory: one of the server's own is removed when this is dropped.
pub struct LeftData {
    pub path: PathBuf,
    _removed_when_dropped: Option<tempfile::TempDir>,
}

impl Drop for Server {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

/// Every JSON line the `policylab` binary prints for `args`, after checking that it succeeded.
pub fn policylab_json_lines<S: AsRef<std::ffi::OsStr> + std::fmt::Debug>(
    args: &[S],
) -> Vec<serde_json::Value> {
    let output = Command::new(env!("CARGO_BIN_EXE_policylab"))
        .args(args)
        .output()
        .expect("the binary runs");
    assert!(
        output.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&output.stderr)
    );
    String::from_utf8_lossy(&output.stdout)
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect()
}

/// The scripted expert's `count` demonstrations on the shipped map `map`, as the lab's file.
pub fn scripted_demonstrations(map: &str, count: usize) -> serde_json::Value {
    let count = count.to_string();
    let args = [
        "demonstrate",
        "--map",
        map,
        "--demonstrations",
        &count,
        "--json",
    ];
    policylab_json_lines(&args).remove(0)
}

/// A zip bundle's files, read as text by name.
pub struct Bundle(zip::ZipArchive<std::io::Cursor<Vec<u8>>>);

impl Bundle {
    pub fn new(bytes: Vec<u8>) -> Bundle {
        Bundle(zip::ZipArchive::new(std::io::Cursor::new(bytes)).expect("a zip archive"))
    }

    pub fn text(&mut self, name: &str) -> String {
        let mut text = String::new();
        let mut file = self
            .0
            .by_name(name)
            .unwrap_or_else(|_| panic!("{name} in the bundle"));
        std::io::Read::read_to_string(&mut file, &mut text).unwrap();
        text
    }

    pub fn bytes(&mut self, name: &str) -> Vec<u8> {
        let mut bytes = Vec::new();
        let mut file = self
            .0
            .by_name(name)
            .unwrap_or_else(|_| panic!("{name} in the bundle"));
        std::io::Read::read_to_end(&mut file, &mut bytes).unwrap();
        bytes
    }

    pub fn has(&mut self, name: &str) -> bool {
        self.0.by_name(name).is_ok()
    }
}
