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
        ("/static/vendor/katex-0.19.1/katex.mjs", "katex"),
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

/// Bound to every interface, the server says that it is open to the network; on loopback,
/// that only this machine reaches it and how to open it.
#[test]
fn the_start_message_says_who_can_reach_the_server() {
    use std::io::{BufRead, BufReader};
    let data = std::env::temp_dir().join(format!("policylab-host-{}", std::process::id()));
    let ports = [
        common::free_port().to_string(),
        common::free_port().to_string(),
    ];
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
            .args(["--rerun-port", &ports[0], "--viewer-port", &ports[1]])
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
