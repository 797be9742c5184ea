//! The home page and the navigation list every lab; every page is light on a classroom's network.

use super::*;

/// The bytes the page in `client` moved over the network once it settled (no new request for a
/// second): its document and everything it fetched, by the performance timeline's transfer
/// sizes, which count headers and compressed bodies and are 0 for what came from the cache.
async fn bytes_on_the_wire(client: &Client) -> f64 {
    settled(client, Duration::from_secs(1)).await;
    eval(
        client,
        "return [...performance.getEntriesByType('navigation'), ...performance.getEntriesByType('resource')].reduce((sum, e) => sum + e.transferSize, 0);",
    )
    .await
    .as_f64()
    .unwrap()
}

/// The home page lists every lab of the registry, grouped in the lecture's order, and every
/// page's navigation reaches every lab in one click.
#[tokio::test]
async fn home_page_and_every_pages_navigation_link_every_lab_in_the_lectures_order() {
    let (_turn, server, _driver, client) = session().await.parts();
    let every_lab: Vec<&str> = registry::LABS.iter().map(|lab| lab.path).collect();
    client.goto(&server.url("/")).await.unwrap();
    let listed = eval(
        &client,
        "return [...document.querySelectorAll('.lab-list a')].map((a) => a.getAttribute('href'));",
    )
    .await;
    assert_eq!(listed, json!(every_lab));
    let groups = eval(
        &client,
        "return [...document.querySelectorAll('main h2')].map((h) => h.textContent);",
    )
    .await;
    let lecture: Vec<&str> = registry::Group::ALL.iter().map(|g| g.title()).collect();
    assert_eq!(groups, json!(lecture));
    for path in &every_lab {
        let page = reqwest::get(server.url(path)).await.unwrap();
        assert_eq!(page.status(), 200, "{path}");
        let html = page.text().await.unwrap();
        let nav = html
            .split("<nav")
            .nth(1)
            .and_then(|n| n.split("</nav>").next());
        let nav = nav.unwrap_or_else(|| panic!("{path} has no navigation"));
        for other in &every_lab {
            assert!(
                nav.contains(&format!("href=\"{other}\"")),
                "{path}'s navigation lacks {other}"
            );
        }
    }
    finish(client, "home").await;
}

/// Each page the home page links to, in a browser with an empty cache, then reloaded: a
/// classroom of 200 on one Wi-Fi loads each page once and reloads it often.
#[tokio::test]
async fn every_lab_page_loads_in_300_kb_and_reloads_in_30() {
    let _turn = one_at_a_time().await;
    let server = Server::start();
    let home = reqwest::get(server.url("/"))
        .await
        .unwrap()
        .text()
        .await
        .unwrap();
    let pages: Vec<&str> = home
        .split("href=\"")
        .skip(1)
        .filter_map(|rest| rest.split('"').next())
        .filter(|href| href.starts_with("/lab/"))
        .collect::<std::collections::BTreeSet<_>>()
        .into_iter()
        .collect();
    assert_eq!(
        pages.len(),
        registry::LABS
            .iter()
            .filter(|lab| lab.path.starts_with("/lab/"))
            .count(),
        "{pages:?}"
    );
    let mut weights = Vec::new();
    for page in pages {
        let (_driver, client) = browser().await;
        client.goto(&server.url(page)).await.unwrap();
        let first = bytes_on_the_wire(&client).await;
        eval(&client, "location.reload(); return true;").await;
        tokio::time::sleep(Duration::from_millis(300)).await;
        let reload = bytes_on_the_wire(&client).await;
        client.close().await.unwrap();
        weights.push((page, first, reload));
    }
    for &(page, first, reload) in &weights {
        eprintln!("{page}: {first} bytes on the first load, {reload} on a reload");
        assert!(
            first <= 300_000.0 && reload <= 30_000.0,
            "{page}: {first} bytes on the first load, {reload} on a reload; all: {weights:?}"
        );
    }
}
