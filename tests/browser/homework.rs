//! Homework in the browser: a lab page's task answered with the keyboard alone, judged by the
//! server (wrong, then done) and shown so; another session's page still shows it to do; and
//! the instructor's grade sheet shows the points the server gave.

use super::*;

const TASK: &str = "importance-weight-variance";

/// The task's status word and sentence as the page shows it.
async fn shown_status(client: &Client) -> String {
    text_of(client, Locator::Css(&format!("#task-{TASK} .task-status"))).await
}

async fn wait_for_status(client: &Client, word: &str) {
    wait_for(
        client,
        &format!(
            "const s = document.querySelector('#task-{TASK} .task-status'); return !!s && s.textContent.startsWith('{word}');"
        ),
        &format!("the task to show {word}"),
    )
    .await;
}

/// Types `text` into the answer field, reached with Tab from the page's top, and presses Enter.
async fn answer_with_the_keyboard(client: &Client, text: &str) {
    let field = format!("answer-{TASK}");
    eval(
        client,
        "document.activeElement?.blur(); window.scrollTo(0, 0); return true;",
    )
    .await;
    let mut tabs = 0;
    while eval(client, "return document.activeElement?.id ?? '';").await != json!(field) {
        client
            .active_element()
            .await
            .unwrap()
            .send_keys("\u{E004}")
            .await
            .unwrap();
        tabs += 1;
        assert!(tabs < 200, "the answer field is not reachable with Tab");
    }
    let active = client.active_element().await.unwrap();
    active.send_keys(&format!("{text}\u{E007}")).await.unwrap();
}

#[tokio::test]
async fn a_task_answered_on_its_lab_page_is_checked_by_the_server_and_only_this_session_sees_it_done()
 {
    let session = session().await;
    let (client, server) = (&session.client, &session.server);
    server.go_by("Ada").await;
    client.goto(&server.url("/lab/theory/is")).await.unwrap();
    wait_for_status(client, "To do").await;
    // The field is named for a screen reader by its label.
    let label = eval(
        client,
        &format!(
            "return document.querySelector('label[for=\"answer-{TASK}\"]')?.textContent ?? '';"
        ),
    )
    .await;
    assert!(label.as_str().unwrap().contains("Your answer"), "{label}");

    let figures = compute_api(
        server,
        "/api/theory/is",
        json!({"map": "small", "params": {"mix": 0.3, "gamma": 0.9, "horizon": 20}}),
    )
    .await;
    let exact = figures["horizons"][19]["exact_variance"].as_f64().unwrap();
    answer_with_the_keyboard(client, &format!("{}", exact * 2.0)).await;
    wait_for_status(client, "Wrong answer").await;
    let wrong = shown_status(client).await;
    assert!(
        wrong.contains("the exact variance of w at T = 20") && wrong.contains("within 2%"),
        "{wrong}"
    );
    let announced = text_of(client, Locator::Css("#homework-panel [role=status]")).await;
    assert!(announced.starts_with("Wrong answer"), "{announced}");

    answer_with_the_keyboard(client, &format!("{exact:.4}")).await;
    wait_for_status(client, "Done").await;
    let server_side = server.get_json("/api/homework").await;
    let task = server_side["tasks"]
        .as_array()
        .unwrap()
        .iter()
        .find(|t| t["id"] == TASK)
        .unwrap()
        .clone();
    assert_eq!(task["status"], "done");
    let evidence = text_of(
        client,
        Locator::Css(&format!("#task-{TASK} .task-evidence")),
    )
    .await;
    assert_eq!(evidence, task["evidence"][0]["label"].as_str().unwrap());
    clean_screenshot(client, "homework-lab-panel").await;

    // The homework page lists every task with its points, this one done.
    client.goto(&server.url("/homework")).await.unwrap();
    wait_for_status(client, "Done").await;
    let listed = eval(
        client,
        "return document.querySelectorAll('#homework .task').length;",
    )
    .await;
    assert_eq!(
        listed,
        json!(server_side["tasks"].as_array().unwrap().len())
    );
    let points = text_of(client, Locator::Css("#homework .task-summary")).await;
    assert!(
        points.starts_with(&format!(
            "{} of {} points",
            server_side["points"], server_side["total"]
        )),
        "{points}"
    );

    // The instructor's sheet shows Ada's points for it, as the server gave them.
    client
        .goto(&server.url(&format!("/instructor?token={}", server.instructor_token)))
        .await
        .unwrap();
    wait_for(
        client,
        &format!("return !!document.querySelector('#gradebook td[data-task=\"{TASK}\"]');"),
        "the grade sheet",
    )
    .await;
    let cell = eval(
        client,
        &format!(
            "const row = [...document.querySelectorAll('#gradebook tr')].find((r) => r.cells[0].textContent === 'Ada');
             return row.querySelector('td[data-task=\"{TASK}\"]').textContent;"
        ),
    )
    .await;
    assert!(cell.as_str().unwrap().starts_with("5"), "{cell}");
    clean_screenshot(client, "homework-grade-sheet").await;

    // A new session (the cookie gone) has it still to do, and no submission until it saves a
    // name on the homework page, which the instructor's sheet then shows.
    client.delete_all_cookies().await.unwrap();
    client.goto(&server.url("/lab/theory/is")).await.unwrap();
    wait_for_status(client, "To do").await;
    client.goto(&server.url("/homework")).await.unwrap();
    wait_for_status(client, "To do").await;
    let hand_in = text_of(client, Locator::Css("#homework .task-submission")).await;
    assert!(hand_in.starts_with("Save your name"), "{hand_in}");
    client
        .find(Locator::Css("#student-name"))
        .await
        .unwrap()
        .send_keys("Cy\u{E007}")
        .await
        .unwrap();
    wait_for(
        client,
        "return !!document.querySelector('#homework .task-submission a');",
        "the submission's link",
    )
    .await;
    let link = text_of(client, Locator::Css("#homework .task-submission a")).await;
    assert_eq!(link, "Download Cy's submission");
    let sheet = reqwest::Client::new()
        .get(server.url("/api/instructor/gradebook"))
        .header("x-instructor-token", &server.instructor_token)
        .send()
        .await
        .unwrap()
        .json::<Value>()
        .await
        .unwrap();
    let named: Vec<&str> = sheet["students"]
        .as_array()
        .unwrap()
        .iter()
        .filter_map(|s| s["name"].as_str())
        .collect();
    assert!(named.contains(&"Cy"), "{sheet}");
    session.client.clone().close().await.unwrap();
}
