//! The exact theory labs of trust regions: importance sampling, the surrogate and its bound, the clipped objective.

use super::*;

#[tokio::test]
async fn importance_sampling_lab_plots_the_engines_weights() {
    let title = "log variance of the weight";
    let body = json!({"map": "small", "params": {"mix": 0.5, "gamma": 0.9, "horizon": 8, "samples": 500}, "seed": 3});
    let path = "/lab/theory/is?map=small&mix=0.5&horizon=8&samples=500&seed=3";
    let (session, engine) = theory_page("/api/theory/is", path, (title, 8), body).await;
    let (server, client) = (&session.server, session.client.clone());
    let horizons = &engine["horizons"];
    assert_plotted(
        &client,
        title,
        1,
        &column(horizons, &["trajectory", "log_variance"]),
    )
    .await;
    let exact: Vec<Option<f64>> = column(horizons, &["exact_variance"])
        .into_iter()
        .map(|v| v.map(f64::ln))
        .collect();
    assert_plotted(&client, title, 2, &exact).await;
    assert_plotted(
        &client,
        "effective sample size",
        1,
        &column(horizons, &["trajectory", "effective_sample_size"]),
    )
    .await;
    assert_plotted(
        &client,
        "standard error of the estimates",
        2,
        &column(horizons, &["per_decision_estimate", "standard_error"]),
    )
    .await;
    // The lecture's claim, as the page draws it: the exact variance grows with every step.
    assert!(exact.windows(2).all(|w| w[1] > w[0]), "{exact:?}");
    // The longest horizon to its end (200): the page recomputes, and draws the engine's numbers.
    slide_to_the_end(&client, "horizon").await;
    wait_for_points(&client, title, 200).await;
    let engine = compute_api(
        server,
        "/api/theory/is",
        json!({"map": "small", "params": {"mix": 0.5, "horizon": 200, "samples": 500}, "seed": 3}),
    )
    .await;
    assert_plotted(
        &client,
        "mean of the weight",
        1,
        &column(&engine["horizons"], &["trajectory", "mean"]),
    )
    .await;
    let query = eval(&client, "return location.search;").await;
    assert!(query.as_str().unwrap().contains("horizon=200"), "{query}");
    finish(client, "theory-is").await;
}

#[tokio::test]
async fn surrogate_lab_draws_the_exact_path_the_bound_and_the_trainers_steps() {
    let title = "improvement, surrogate and bound";
    let body = json!({"map": "small", "params": {"gamma": 0.9, "ppo_updates": 3, "trpo_updates": 2}, "seed": 0});
    let path = "/lab/theory/surrogate?map=small&gamma=0.9&ppo_updates=3&trpo_updates=2";
    let (session, engine) = theory_page("/api/theory/surrogate", path, (title, 22), body).await;
    let client = session.client.clone();
    for (series, field) in [(1, "improvement"), (2, "surrogate"), (3, "bound")] {
        assert_plotted(&client, title, series, &column(&engine["curve"], &[field])).await;
    }
    let ppo = column(&engine["trainer_steps"]["ppo-clip"], &["improvement"]);
    let mut trpo = column(&engine["trainer_steps"]["trpo"], &["bound"]);
    trpo.push(None);
    assert_plotted(&client, "trainer updates", 1, &ppo).await;
    assert_plotted(&client, "trainer updates", 4, &trpo).await;
    // The equation shows the candidate on the map, alpha = 0.1, with the engine's numbers.
    let equation = text_of(&client, Locator::Css("#theory-lab .equation .katex-html")).await;
    let candidate = &engine["candidates"][1];
    assert_eq!(candidate["alpha"], 0.1);
    for field in ["improvement", "surrogate", "bound"] {
        let shown = three_digits(candidate[field].as_f64().unwrap());
        assert!(
            equation.contains(&shown),
            "{field} {shown} not in {equation}"
        );
    }
    finish(client, "theory-surrogate").await;
}

/// "record this" records the answer the page shows, with the page's parameters, and links to it
/// in the Rerun web viewer the server hosts.
#[tokio::test]
async fn record_this_links_the_pages_answer_in_the_hosted_viewer() {
    let session = session().await;
    let (server, client) = (&session.server, session.client.clone());
    let page = "/lab/theory/surrogate?map=small&gamma=0.9&seed=3";
    client.goto(&server.url(page)).await.unwrap();
    let answered = "return !!document.getElementById('theory-lab').dataset.request;";
    wait_for(&client, answered, "the page's answer").await;
    press(&client, Locator::Css("#theory-lab .record-this")).await;
    let linked = "return !document.querySelector('#theory-lab .recording-link').hidden;";
    wait_for(&client, linked, "the recording's link").await;
    let link = client
        .find(Locator::Css("#theory-lab .recording-link"))
        .await
        .unwrap();
    let id = link.attr("data-recording-id").await.unwrap().unwrap();
    let href = link.attr("href").await.unwrap().unwrap();
    let recordings = server.get_json("/api/recordings").await;
    let entry = recordings["recordings"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| &r["recording"])
        .find(|r| r["id"] == id.as_str())
        .unwrap_or_else(|| panic!("{id} is not listed: {recordings}"));
    let config: Value = serde_json::from_str(entry["config"].as_str().unwrap()).unwrap();
    assert_eq!(
        (&config["map"], &config["params"]["gamma"], &config["seed"]),
        (&json!("small"), &json!(0.9), &json!(3)),
        "{config}"
    );
    let viewer = server
        .rerun
        .as_ref()
        .unwrap()
        .0
        .trim_end_matches('/')
        .to_string();
    let file = server.url(&format!(
        "/recordings/{id}.rrd?key={}",
        entry["key"].as_str().unwrap()
    ));
    let expected = reqwest::Url::parse_with_params(&format!("{viewer}/"), [("url", file)]).unwrap();
    assert_eq!(
        reqwest::Url::parse(&href)
            .unwrap()
            .query_pairs()
            .collect::<Vec<_>>(),
        expected.query_pairs().collect::<Vec<_>>(),
        "{href}"
    );
    assert!(href.starts_with(&viewer), "{href}");
    finish(client, "theory-surrogate-recorded").await;
}

#[tokio::test]
async fn clip_lab_shows_the_flat_regions_and_the_ratios_of_real_updates() {
    let first = "ratios after the first update";
    let body = json!({"params": {"clip_eps": 0.1, "updates": 2}, "seed": 1});
    let path = "/lab/theory/clip?clip_eps=0.1&updates=2&seed=1";
    let (session, engine) = theory_page("/api/theory/clip", path, (first, 40), body).await;
    let client = session.client.clone();
    let positive = "A > 0: objective against the ratio";
    assert_plotted(
        &client,
        positive,
        1,
        &column(&engine["curves"]["positive"], &["clipped"]),
    )
    .await;
    assert_plotted(
        &client,
        "A < 0: objective against the ratio",
        1,
        &column(&engine["curves"]["negative"], &["clipped"]),
    )
    .await;
    for (title, entry) in [(first, 0), ("ratios after the last update", 1)] {
        let counts: Vec<Option<f64>> = engine["ratios"][entry]["histogram"]["counts"]
            .as_array()
            .unwrap()
            .iter()
            .map(Value::as_f64)
            .collect();
        assert_plotted(&client, title, 1, &counts).await;
        let heading = text_of(
            &client,
            Locator::Css(&format!("[data-chart=\"{title}\"] h3")),
        )
        .await;
        let inside = engine["ratios"][entry]["histogram"]["inside_band"]
            .as_f64()
            .unwrap();
        assert!(
            heading.contains(&format!(
                "{}% inside",
                three_digits(100.0 * inside).replace("\u{2212}", "-")
            )),
            "{heading}"
        );
    }
    finish(client, "theory-clip").await;
}

/// The importance-sampling, surrogate and clip pages at their defaults, each showing its claim.
#[tokio::test]
async fn theory_pages_open_on_their_point() {
    let session = session().await;
    let client = session.client.clone();

    // Importance sampling: the trajectory weight's exact variance grows with every step.
    let title = "log variance of the weight";
    let body = json!({"map": "small", "seed": 0});
    let horizons = |e: &Value| e["horizons"].as_array().unwrap().len();
    let engine = exact_page_at_its_defaults(
        &session,
        "/lab/theory/is",
        "/api/theory/is",
        body,
        title,
        horizons,
    )
    .await;
    let exact: Vec<Option<f64>> = column(&engine["horizons"], &["exact_variance"])
        .into_iter()
        .map(|v| v.map(f64::ln))
        .collect();
    assert_plotted(&client, title, 2, &exact).await;
    assert!(exact.windows(2).all(|w| w[1] > w[0]), "{exact:?}");

    // The surrogate: the bound guarantees improvement somewhere near pi, lies under the true
    // improvement everywhere, and under the loss toward the worst actions too.
    let title = "improvement, surrogate and bound";
    let body = json!({"map": "small", "seed": 0});
    let curve = |e: &Value| e["curve"].as_array().unwrap().len();
    let engine = exact_page_at_its_defaults(
        &session,
        "/lab/theory/surrogate",
        "/api/theory/surrogate",
        body,
        title,
        curve,
    )
    .await;
    let (improvement, bound) = (
        column(&engine["curve"], &["improvement"]),
        column(&engine["curve"], &["bound"]),
    );
    assert!(
        bound.iter().any(|b| b.unwrap() > 0.0),
        "a guaranteed region: {bound:?}"
    );
    assert!(
        improvement
            .iter()
            .zip(&bound)
            .all(|(i, b)| i.unwrap() >= b.unwrap() - 1e-9)
    );
    let worse = "toward the worst actions: improvement and bound";
    let (down, down_bound) = (
        column(&engine["worse_curve"], &["improvement"]),
        column(&engine["worse_curve"], &["bound"]),
    );
    assert_plotted(&client, worse, 1, &down).await;
    assert_plotted(&client, worse, 3, &down_bound).await;
    assert!(down.iter().all(|i| i.unwrap() < 0.0), "{down:?}");
    assert!(
        down.iter()
            .zip(&down_bound)
            .all(|(i, b)| i.unwrap() >= b.unwrap() - 1e-9)
    );

    // The clipped objective: a real PPO-Clip update leaves most ratios inside the clip band,
    // where the objective still pays for moving them.
    let title = "ratios after the first update";
    let bins = |e: &Value| {
        e["ratios"][0]["histogram"]["counts"]
            .as_array()
            .unwrap()
            .len()
    };
    let engine = exact_page_at_its_defaults(
        &session,
        "/lab/theory/clip",
        "/api/theory/clip",
        json!({"seed": 0}),
        title,
        bins,
    )
    .await;
    let inside = engine["ratios"][0]["histogram"]["inside_band"]
        .as_f64()
        .unwrap();
    assert!(inside > 0.5, "{inside} of the ratios inside the band");
    let counts = column(&engine["ratios"][0]["histogram"]["counts"], &[]);
    assert_plotted(&client, title, 1, &counts).await;
    finish(client, "theory-defaults").await;
}
