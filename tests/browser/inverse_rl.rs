//! MaxEnt IRL, apprenticeship learning and GAIL, each drawn from the server's numbers.

use super::*;
use std::collections::BTreeSet;

/// A number with four significant digits, as JavaScript's `+x.toPrecision(4)` writes it.
fn four_digits(value: f64) -> String {
    let digits = 3 - value.abs().log10().floor() as i32;
    let rounded = format!("{:.*}", digits.max(0) as usize, value);
    if rounded.contains('.') {
        rounded
            .trim_end_matches('0')
            .trim_end_matches('.')
            .to_string()
    } else {
        rounded
    }
}

#[tokio::test]
async fn irl_lab_draws_the_recovered_reward_and_both_visits_with_the_servers_numbers() {
    let session = session().await;
    let (server, client) = (&session.server, session.client.clone());
    let page = "/lab/irl?map=small&features=coords,celltype&horizon=20&episodes=10&seed=2&transfer=two_goals";
    client.goto(&server.url(page)).await.unwrap();
    let id = run_the_imitation_page(&client).await;
    let run = server.get_json(&format!("/api/runs/{id}")).await;
    assert_eq!(run["config"]["features"], "coords,celltype");
    let metrics = run_metrics(server, &id).await;
    let column = |name: &str| -> Vec<Option<f64>> {
        metrics
            .iter()
            .map(|m| m["scalars"][name].as_f64())
            .collect()
    };
    assert_plotted(&client, "feature gap", 1, &column("gradient_norm")).await;
    assert_plotted(&client, "visit gap", 1, &column("visitation_gap")).await;
    let last = &metrics.last().unwrap()["report"];
    for key in ["visitation_gap", "gradient_norm", "log_likelihood"] {
        assert_summary(&client, key, &last[key]).await;
    }
    assert_summary(&client, "iterations", &last["summary"]["iterations"]).await;
    assert_summary(
        &client,
        "gap_to_exact_expert",
        &last["summary"]["gap_to_exact_expert"],
    )
    .await;
    let moved = &last["summary"]["transfer"];
    for key in ["irl_return", "clone_return", "expert_return"] {
        assert_summary(&client, key, &moved[key]).await;
    }
    // The recovered reward, the true one, both visits, and the changed map.
    let canvases = eval(
        &client,
        "return document.querySelectorAll('#irl-maps figure > canvas').length;",
    )
    .await;
    assert_eq!(canvases, 5, "the four maps and the changed one");
    // The recovered reward's legend spans the server's rewards, symmetric about a white 0.
    let extent = last["summary"]["reward_map"]
        .as_array()
        .unwrap()
        .iter()
        .flat_map(|row| row.as_array().unwrap().iter().filter_map(Value::as_f64))
        .fold(0.0f64, |m, r| m.max(r.abs()));
    let legend = eval(
        &client,
        "const legend = document.querySelector('#irl-maps figure .legend');
         const bar = legend.querySelector('canvas');
         const middle = [...bar.getContext('2d').getImageData(bar.width / 2, 5, 1, 1).data.slice(0, 3)];
         return { ticks: [...legend.querySelectorAll('.ticks span')].map((t) => +t.textContent), middle };",
    )
    .await;
    let ticks = numbers(&legend["ticks"]);
    let close = |a: f64, b: f64| (a - b).abs() <= 5e-3 * b.abs().max(1e-9);
    assert!(
        close(ticks[0], -extent) && ticks[2] == 0.0 && close(ticks[4], extent),
        "legend {ticks:?} for rewards within {extent}"
    );
    let white = legend["middle"]
        .as_array()
        .unwrap()
        .iter()
        .all(|c| c.as_u64().unwrap() >= 240);
    assert!(white, "the legend's 0 is white: {legend}");
    // The ambiguity: each candidate reward's caption carries the server's likelihood.
    let captions = eval(
        &client,
        "return [...document.querySelectorAll('#irl-ambiguity figcaption')].map((c) => c.textContent);",
    )
    .await;
    let candidates = last["summary"]["ambiguity"].as_array().unwrap();
    assert_eq!(captions.as_array().unwrap().len(), candidates.len());
    for (caption, candidate) in captions.as_array().unwrap().iter().zip(candidates) {
        let likelihood = candidate["log_likelihood"].as_f64().unwrap();
        let shown = format!("log-likelihood {}", four_digits(likelihood));
        assert!(
            caption.as_str().unwrap().contains(&shown),
            "{caption} lacks {shown}"
        );
    }
    eval(
        &client,
        "document.getElementById('irl-maps').scrollIntoView(); return true;",
    )
    .await;
    finish(client, "irl").await;
}

#[tokio::test]
async fn gail_lab_charts_the_discriminator_and_ends_with_the_servers_returns() {
    let session = session().await;
    let (server, client) = (&session.server, session.client.clone());
    client
        .goto(&server.url("/lab/gail?map=small&total_steps=3072&seed=3"))
        .await
        .unwrap();
    let id = run_the_imitation_page(&client).await;
    let metrics = run_metrics(server, &id).await;
    assert_eq!(metrics.len(), 3);
    let column = |name: &str| -> Vec<Option<f64>> {
        metrics
            .iter()
            .map(|m| m["scalars"][name].as_f64())
            .collect()
    };
    assert_plotted(
        &client,
        "discriminator accuracy",
        1,
        &column("discriminator_accuracy"),
    )
    .await;
    assert_plotted(&client, "D(s, a)", 2, &column("policy_d")).await;
    assert_plotted(&client, "learned reward", 1, &column("learned_reward")).await;
    assert_plotted(&client, "logit slope", 1, &column("discriminator_slope")).await;
    let last = &metrics.last().unwrap()["report"];
    let evaluation = &last["evaluation"];
    assert_summary(&client, "greedy_return", &evaluation["greedy_return"]).await;
    assert_summary(&client, "expert_return", &evaluation["expert_return"]).await;
    assert_summary(&client, "accuracy", &last["discriminator"]["accuracy"]).await;
    assert_summary(&client, "learned_reward", &last["learned_reward"]).await;
    let canvases = eval(
        &client,
        "return document.querySelectorAll('#gail-maps figure > canvas').length;",
    )
    .await;
    assert_eq!(canvases, 1, "the learned reward under the policy");
    finish(client, "gail").await;
}

#[tokio::test]
async fn apprenticeship_lab_plots_the_margin_the_mixture_and_the_bound_from_the_server() {
    let title = "margin t = ||mu_E - mu_bar||";
    let endpoint = "/api/irl/apprenticeship";
    let path =
        "/lab/apprenticeship?map=station&features=coords&horizon=50&episodes=20&max_iterations=30";
    let body = json!({"map": "station", "features": "coords", "params": {"horizon": 50, "episodes": 20, "max_iterations": 30}, "seed": 0});
    let (session, engine) = theory_page(endpoint, path, (title, 30), body).await;
    let client = session.client.clone();
    let margins: Vec<Option<f64>> = column(&engine["steps"], &["margin"]);
    assert_plotted(&client, title, 1, &margins).await;
    let mixture: Vec<Option<f64>> = engine["mixture"]
        .as_array()
        .unwrap()
        .iter()
        .map(Value::as_f64)
        .collect();
    assert_plotted(&client, "the mixture: chance of each policy", 1, &mixture).await;
    // The random rewards' gaps, sorted, and the L1 bound beside them: the server's numbers.
    let mut gaps: Vec<Option<f64>> = column(&engine["bound_check"], &[]);
    gaps.sort_by(|a, b| a.unwrap().total_cmp(&b.unwrap()));
    assert_plotted(&client, "return gap on random rewards", 1, &gaps).await;
    let l1 = engine["l1_gap"].as_f64();
    assert_plotted(
        &client,
        "return gap on random rewards",
        2,
        &vec![l1; gaps.len()],
    )
    .await;
    let equation = text_of(&client, Locator::Css("#theory-lab .equation .katex-html")).await;
    let shown = three_digits(engine["mixture_return"].as_f64().unwrap());
    assert!(equation.contains(&shown), "{shown} not in {equation}");
    finish(client, "apprenticeship").await;
}

#[tokio::test]
async fn gail_page_opens_on_a_policy_that_earns_the_experts_return() {
    let session = session().await;
    let last = imitation_page_at_its_defaults(&session, "/lab/gail").await;
    let evaluation = &last["evaluation"];
    let (greedy, expert) = (
        evaluation["greedy_return"].as_f64().unwrap(),
        evaluation["expert_return"].as_f64().unwrap(),
    );
    assert!(
        (greedy - expert).abs() <= 0.1 * expert.abs(),
        "greedy {greedy} against the demonstrations' {expert}"
    );
    assert_summary(
        &session.client,
        "greedy_return",
        &evaluation["greedy_return"],
    )
    .await;
    finish(session.client.clone(), "gail-defaults").await;
}

#[tokio::test]
async fn apprenticeship_page_opens_on_a_margin_that_falls_for_many_iterations() {
    let title = "margin t = ||mu_E - mu_bar||";
    let session = session().await;
    let engine = compute_api(
        &session.server,
        "/api/irl/apprenticeship",
        json!({"map": "station", "features": "coords", "seed": 0}),
    )
    .await;
    let steps = engine["steps"].as_array().unwrap().len();
    assert!(steps >= 5, "{steps} iterations at the defaults");
    session
        .client
        .goto(&session.server.url("/lab/apprenticeship"))
        .await
        .unwrap();
    wait_for_points(&session.client, title, steps).await;
    let margins = column(&engine["steps"], &["margin"]);
    assert_plotted(&session.client, title, 1, &margins).await;
    finish(session.client.clone(), "apprenticeship-defaults").await;
}

#[tokio::test]
async fn irl_page_opens_on_a_reward_whose_visits_match_the_demonstrations() {
    let session = session().await;
    let last = imitation_page_at_its_defaults(&session, "/lab/irl").await;
    assert_eq!(last["summary"]["converged"], true, "{last}");
    let shown = text_of(
        &session.client,
        Locator::Css("#summary [data-key=\"converged\"]"),
    )
    .await;
    assert_eq!(shown, "yes");
    // The goal, which every demonstration ends in, is recovered as the best cell of the map.
    let rewards = last["summary"]["reward_map"].as_array().unwrap();
    let cell = |r: usize, c: usize| rewards[r][c].as_f64().unwrap();
    let best = rewards
        .iter()
        .flat_map(|row| row.as_array().unwrap().iter().filter_map(Value::as_f64))
        .fold(f64::MIN, f64::max);
    assert_eq!(
        cell(4, 4),
        best,
        "small's goal at row 4, column 4: {rewards:?}"
    );
    finish(session.client.clone(), "irl-defaults").await;
}

/// The pixels of a PNG screenshot, as RGB.
fn rgb_pixels(png_bytes: &[u8]) -> Vec<[u8; 3]> {
    let mut reader = png::Decoder::new(std::io::Cursor::new(png_bytes))
        .read_info()
        .expect("a PNG screenshot");
    let mut buffer = vec![0; reader.output_buffer_size().expect("a screenshot's size")];
    let info = reader.next_frame(&mut buffer).unwrap();
    let channels = info.color_type.samples();
    buffer[..info.buffer_size()]
        .chunks(channels)
        .map(|p| [p[0], p[1], p[2]])
        .collect()
}

/// The page's diverging scale (blue below zero, white at it, red above), read from its colour
/// map module, sampled finely.
fn diverging_scale() -> Vec<(f64, [f64; 3])> {
    let module = include_str!("../../static/js/colormap.js");
    let table = module
        .split("const DIVERGING = [")
        .nth(1)
        .and_then(|rest| rest.split("];").next())
        .expect("colormap.js has its diverging table");
    let numbers: Vec<f64> = table
        .split(|c: char| !c.is_ascii_digit())
        .filter(|n| !n.is_empty())
        .map(|n| n.parse().unwrap())
        .collect();
    let stops: Vec<[f64; 3]> = numbers.chunks(3).map(|c| [c[0], c[1], c[2]]).collect();
    (0..=256)
        .map(|i| {
            let t = f64::from(i) / 256.0;
            let x = t * (stops.len() - 1) as f64;
            let k = (x.floor() as usize).min(stops.len() - 2);
            let f = x - k as f64;
            (
                t,
                std::array::from_fn(|c| stops[k][c] + (stops[k + 1][c] - stops[k][c]) * f),
            )
        })
        .collect()
}

/// Whether a pixel is one of the scale's colours away from its white middle: what a reward
/// other than about 0 is drawn in, and nothing else the viewer draws.
fn on_the_scale(scale: &[(f64, [f64; 3])], pixel: [u8; 3]) -> bool {
    let distance = |colour: &[f64; 3]| -> f64 {
        (0..3)
            .map(|c| (colour[c] - f64::from(pixel[c])).powi(2))
            .sum::<f64>()
            .sqrt()
    };
    let (t, nearest) = scale
        .iter()
        .min_by(|a, b| distance(&a.1).total_cmp(&distance(&b.1)))
        .unwrap();
    distance(nearest) <= 6.0 && (t - 0.5).abs() > 0.1
}

/// The Rerun web viewer this server hosts opens a finished MaxEnt IRL run's recording and
/// draws the recovered reward as the page does: a map in the diverging colours, not a blank
/// panel.
#[tokio::test]
async fn the_hosted_viewer_draws_an_irl_runs_recovered_reward() {
    let _turn = one_at_a_time().await;
    let server = Server::start();
    let body = json!({"env": "gridworld", "map": "maze", "algo": "irl", "params": {"max_iterations": 10}, "seed": 1});
    let id = server.create_run(&body).await;
    wait_for_state(&server, &id, &["finished"]).await;
    let recordings = server.get_json("/api/recordings").await;
    let key = recordings["recordings"]
        .as_array()
        .unwrap()
        .iter()
        .find(|r| r["recording"]["id"] == id)
        .and_then(|r| r["recording"]["key"].as_str())
        .expect("the run's recording is listed with its key")
        .to_string();
    let (viewer, _) = server.rerun.clone().expect("the server hosts the viewer");
    let file = server.url(&format!("/recordings/{id}.rrd?key={key}"));
    let (_driver, client) = webgl_browser().await;
    let page = reqwest::Url::parse_with_params(
        &format!("{}/", viewer.trim_end_matches('/')),
        [("url", file)],
    )
    .unwrap();
    client.goto(page.as_str()).await.unwrap();
    // A maze's worth of cells (at least 1/400 of the window) in the diverging colours, in at
    // least 6 shades: the reward map drawn, cell by cell, in the page's scale.
    let scale = diverging_scale();
    let deadline = Instant::now() + Duration::from_secs(120);
    loop {
        let pixels = rgb_pixels(&client.screenshot().await.unwrap());
        let coloured: Vec<[u8; 3]> = pixels
            .iter()
            .copied()
            .filter(|&p| on_the_scale(&scale, p))
            .collect();
        let shades: BTreeSet<[u8; 3]> = coloured.iter().copied().collect();
        if coloured.len() * 400 >= pixels.len() && shades.len() >= 6 {
            break;
        }
        if Instant::now() > deadline {
            screenshot(&client, "rerun-viewer-irl").await;
            panic!(
                "the viewer drew no reward map in 2 minutes: {} diverging pixels of {}, {} shades",
                coloured.len(),
                pixels.len(),
                shades.len()
            );
        }
        tokio::time::sleep(Duration::from_secs(2)).await;
    }
    screenshot(&client, "rerun-viewer-irl").await;
    client.close().await.unwrap();
}
