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
