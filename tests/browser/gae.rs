//! The GAE calculator and GAE's bias and variance on a map.

use super::*;

#[tokio::test]
async fn gae_lab_shows_the_engines_advantages() {
    let (_turn, server, _driver, client) = session().await.parts();
    client
        .goto(&server.url(
            "/lab/gae?gamma=0.5&rewards=1,1,1&values=0,0,0&ends=.,.,T&final=0,0,0&last_value=0",
        ))
        .await
        .unwrap();
    wait_for(
        &client,
        "return document.querySelectorAll('#gae-table tr').length === 4;",
        "the GAE table",
    )
    .await;
    // With lambda = 1 the first advantage is the discounted return, 1 + 0.5 + 0.25.
    let first_row = text_of(&client, Locator::Css("#gae-table tr[data-step='0']")).await;
    assert!(first_row.ends_with("1.750"), "{first_row}");
    // Every row's lambda = 1 column is the engine's answer for the same rollout.
    let rollout = json!({"rewards": [1.0, 1.0, 1.0], "values": [0.0, 0.0, 0.0], "terminated": [false, false, true],
        "truncated": [false, false, false], "final_value": [0.0, 0.0, 0.0], "last_value": 0.0, "gamma": 0.5, "lambda": 1.0});
    let engine: Value =
        common::json_of(server.client().post(server.url("/api/gae")).json(&rollout)).await;
    for (t, advantage) in engine["advantages"].as_array().unwrap().iter().enumerate() {
        let row = text_of(
            &client,
            Locator::Css(&format!("#gae-table tr[data-step='{t}']")),
        )
        .await;
        let shown = format!("{:.3}", advantage.as_f64().unwrap());
        assert!(
            row.ends_with(&shown),
            "step {t}: the page shows {row}, the engine {shown}"
        );
    }
    finish(client, "gae").await;
}

#[tokio::test]
async fn gae_bias_lab_plots_the_engines_errors_beside_the_calculator() {
    let title = "GAE(lambda): error against the exact advantage";
    let body = json!({"map": "small", "params": {"value_bias": 0.5, "rollouts": 200, "horizon": 20}, "seed": 2});
    let path =
        "/lab/gae?bias_map=small&bias_value_bias=0.5&bias_rollouts=200&bias_horizon=20&bias_seed=2";
    let (session, engine) = theory_page("/api/theory/gae-bias", path, (title, 7), body).await;
    let client = session.client.clone();
    for (series, field) in [(1, "bias_squared"), (2, "variance"), (3, "mse")] {
        assert_plotted(
            &client,
            title,
            series,
            &column(&engine["lambdas"], &["error", field]),
        )
        .await;
    }
    assert_plotted(
        &client,
        "k-step estimates: error against the exact advantage",
        3,
        &column(&engine["n_steps"], &["error", "mse"]),
    )
    .await;
    // The calculator above it still answers.
    wait_for(
        &client,
        "return document.querySelectorAll('#gae-table tr').length > 1;",
        "the GAE table",
    )
    .await;
    finish(client, "theory-gae-bias").await;
}

/// The GAE page's bias-and-variance section at its defaults (a value off by half a unit): as
/// lambda grows from 0 to 1 the squared bias falls and the variance grows, step by step.
#[tokio::test]
async fn gae_page_opens_on_lambda_trading_bias_for_variance() {
    let session = session().await;
    let title = "GAE(lambda): error against the exact advantage";
    let body = json!({"map": "small", "seed": 0});
    let lambdas = |e: &Value| e["lambdas"].as_array().unwrap().len();
    let engine = exact_page_at_its_defaults(
        &session,
        "/lab/gae",
        "/api/theory/gae-bias",
        body,
        title,
        lambdas,
    )
    .await;
    let bias = column(&engine["lambdas"], &["error", "bias_squared"]);
    let variance = column(&engine["lambdas"], &["error", "variance"]);
    assert_plotted(&session.client, title, 1, &bias).await;
    assert_plotted(&session.client, title, 2, &variance).await;
    assert!(
        bias.windows(2).all(|w| w[1] < w[0]),
        "squared bias {bias:?}"
    );
    assert!(
        variance.windows(2).all(|w| w[1] > w[0]),
        "variance {variance:?}"
    );
    finish(session.client.clone(), "gae-defaults").await;
}
