//! `policylab serve` starts, prints its URL and serves every page and asset.

mod common;

#[tokio::test]
async fn serve_prints_its_url_and_serves_pages_and_embedded_assets() {
    let server = common::Server::start();
    for (path, needle) in [
        ("/", "Generalized advantage estimation"),
        ("/lab/ppo", "Lab sheet"),
        ("/lab/gae", "Lab sheet"),
        ("/static/js/ppo_lab.js", "createRunSession"),
        ("/static/js/run_session.js", "connectRun"),
        ("/static/vendor/uplot-1.6.32/uPlot.esm.js", "uPlot"),
        ("/static/vendor/katex-0.19.1/katex.min.js", "katex"),
        ("/favicon.ico", "<svg"),
    ] {
        let page = reqwest::get(server.url(path)).await.unwrap();
        assert_eq!(page.status(), 200, "{path}");
        assert!(
            page.text().await.unwrap().contains(needle),
            "{path} should contain {needle}"
        );
    }
    assert_eq!(
        reqwest::get(server.url("/static/nothing.js"))
            .await
            .unwrap()
            .status(),
        404
    );
}

/// An asset comes with its content's hash as a validator, and asked again with it, the server
/// answers 304 with no body; a vendored library's versioned address is kept without asking; a
/// script travels gzipped to a browser that accepts it.
#[tokio::test]
async fn assets_revalidate_to_304_and_vendored_ones_are_immutable() {
    let server = common::Server::start();
    let client = reqwest::Client::new();
    let script = server.url("/static/js/run_session.js");
    let first = client.get(&script).send().await.unwrap();
    let etag = first.headers()["etag"].to_str().unwrap().to_string();
    assert_eq!(first.headers()["cache-control"], "no-cache");
    let again = client
        .get(&script)
        .header("if-none-match", &etag)
        .send()
        .await
        .unwrap();
    assert_eq!(again.status(), 304);
    assert!(again.bytes().await.unwrap().is_empty());
    let other = client
        .get(&script)
        .header("if-none-match", "\"another\"")
        .send()
        .await
        .unwrap();
    assert_eq!(other.status(), 200);
    let vendored = client
        .get(server.url("/static/vendor/uplot-1.6.32/uPlot.esm.js"))
        .header("accept-encoding", "gzip")
        .send()
        .await
        .unwrap();
    assert_eq!(
        vendored.headers()["cache-control"],
        "public, max-age=31536000, immutable"
    );
    assert_eq!(vendored.headers()["content-encoding"], "gzip");
    let sent = vendored.bytes().await.unwrap().len();
    assert!(sent < 145_423 / 2, "uPlot, 145,423 bytes, went as {sent}");
}

/// Bound to every interface, the server says that it is open to the network; on loopback,
/// that only this machine reaches it and how to open it.
#[test]
fn the_start_message_says_who_can_reach_the_server() {
    use std::io::{BufRead, BufReader};
    let scratch = common::scratch("host");
    let data = scratch.path().join("data");
    for (host, expected) in [
        ("0.0.0.0", "Open to the network"),
        ("127.0.0.1", "--host 0.0.0.0 opens it to a classroom"),
    ] {
        let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_policylab"))
            .args([
                "serve",
                "--host",
                host,
                "--port",
                "0",
                "--no-rerun",
                "--data-dir",
            ])
            .arg(&data)
            .stdout(std::process::Stdio::piped())
            .spawn()
            .unwrap();
        let mut lines = BufReader::new(child.stdout.take().unwrap()).lines();
        let first = lines.next().unwrap().unwrap();
        let second = lines.next().unwrap().unwrap();
        child.kill().unwrap();
        child.wait().unwrap();
        assert!(
            first.starts_with("policylab is serving on http://"),
            "{first}"
        );
        assert!(second.contains(expected), "{host}: {second}");
    }
}

/// This machine's address on its network, as another machine in the room would reach it
/// (None when it has only loopback).
fn address_on_the_network() -> Option<std::net::IpAddr> {
    let probe = std::net::UdpSocket::bind("0.0.0.0:0").ok()?;
    // Connecting a UDP socket sends nothing; it only picks the interface a packet to a
    // machine elsewhere would leave from.
    probe.connect("10.255.255.1:9").ok()?;
    let ip = probe.local_addr().ok()?.ip();
    (!ip.is_loopback() && !ip.is_unspecified()).then_some(ip)
}

/// Opened to a classroom, the server still keeps the live Rerun proxy (which shows every
/// session's runs to whoever connects) on this machine: from the network it cannot be reached,
/// and the pages there are told to open recordings by their key instead. On this machine the
/// live link stays.
#[tokio::test]
async fn opened_to_the_classroom_the_live_rerun_proxy_stays_on_this_machine() {
    let server = common::Server::start_with(&["--host", "0.0.0.0"]);
    let here: serde_json::Value = reqwest::get(server.url("/api/rerun"))
        .await
        .unwrap()
        .json()
        .await
        .unwrap();
    assert_eq!(here["live"], true, "{here}");
    let proxy = here["proxy"].as_str().unwrap();
    assert!(proxy.starts_with("rerun+http://127.0.0.1:"), "{proxy}");
    let port: u16 = proxy
        .rsplit(':')
        .next()
        .and_then(|tail| tail.split('/').next())
        .unwrap()
        .parse()
        .unwrap();
    assert!(std::net::TcpStream::connect(("127.0.0.1", port)).is_ok());
    let Some(ip) = address_on_the_network() else {
        panic!("this machine has no address but loopback: the test needs one to look from");
    };
    assert!(
        std::net::TcpStream::connect((ip, port)).is_err(),
        "the proxy answers on {ip}"
    );
    let page_port = server
        .url("/")
        .rsplit(':')
        .next()
        .unwrap()
        .trim_end_matches('/')
        .to_string();
    let there: serde_json::Value = reqwest::get(format!("http://{ip}:{page_port}/api/rerun"))
        .await
        .unwrap()
        .json()
        .await
        .unwrap();
    assert_eq!(there["live"], false, "{there}");
}

/// The `Data:` line a server started in `cwd` with `env` prints, and what it says on stderr.
fn data_dir_chosen(cwd: &std::path::Path, env: &[(&str, &std::path::Path)]) -> (String, String) {
    use std::io::{BufRead, BufReader};
    let mut command = std::process::Command::new(env!("CARGO_BIN_EXE_policylab"));
    command
        .args(["serve", "--port", "0", "--no-rerun"])
        .current_dir(cwd)
        .env_remove("XDG_DATA_HOME")
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped());
    for (name, value) in env {
        command.env(name, value);
    }
    let mut child = command.spawn().unwrap();
    let data = BufReader::new(child.stdout.take().unwrap())
        .lines()
        .map(Result::unwrap)
        .find(|line| line.starts_with("Data: "))
        .expect("the server says where its data is");
    child.kill().unwrap();
    let output = child.wait_with_output().unwrap();
    (data, String::from_utf8_lossy(&output.stderr).into_owned())
}

/// Without `--data-dir`, data goes to the platform's data directory (XDG's, or
/// ~/.local/share), not into whatever folder the server was started from; a ./data that an
/// earlier version filled there is still used, and the server says so.
#[test]
fn data_lives_in_the_platforms_data_directory_unless_an_earlier_data_folder_is_here() {
    let scratch = common::scratch("xdg");
    let root = scratch.path();
    let (home, xdg, work) = (root.join("home"), root.join("xdg"), root.join("work"));
    for dir in [&home, &xdg, &work] {
        std::fs::create_dir_all(dir).unwrap();
    }
    let (said, _) = data_dir_chosen(&work, &[("HOME", &home), ("XDG_DATA_HOME", &xdg)]);
    assert_eq!(
        said.split(' ').nth(1),
        Some(xdg.join("policylab").to_str().unwrap()),
        "{said}"
    );
    assert!(xdg.join("policylab/policylab.sqlite").exists());
    assert!(!work.join("data").exists());
    let (said, _) = data_dir_chosen(&work, &[("HOME", &home)]);
    assert_eq!(
        said.split(' ').nth(1),
        Some(home.join(".local/share/policylab").to_str().unwrap()),
        "{said}"
    );

    std::fs::create_dir_all(work.join("data")).unwrap();
    std::fs::copy(
        xdg.join("policylab/policylab.sqlite"),
        work.join("data/policylab.sqlite"),
    )
    .unwrap();
    let (said, stderr) = data_dir_chosen(&work, &[("HOME", &home), ("XDG_DATA_HOME", &xdg)]);
    assert_eq!(said.split(' ').nth(1), Some("data"), "{said}");
    assert!(
        stderr.contains("Found ./data from an earlier policylab")
            && stderr.contains(xdg.join("policylab").to_str().unwrap()),
        "{stderr}"
    );
}
