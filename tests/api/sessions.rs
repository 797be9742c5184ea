//! Sessions: a private cookie per browser, a name, and nothing of one session seen or touched by another; only the server's own pages may change it.

use super::*;

/// A request to `path` from a page at `origin`, as a browser would send it.
async fn from_page(
    server: &Server,
    method: Method,
    path: &str,
    origin: &str,
    body: Value,
) -> (u16, Value) {
    let response = server
        .client()
        .request(method, server.url(path))
        .header("origin", origin)
        .json(&body)
        .send()
        .await
        .unwrap();
    common::status_and_json(response).await
}

#[tokio::test]
async fn only_this_servers_own_pages_may_change_it() {
    let server = Server::start_with(&["--no-rerun"]);
    let own = server.base.trim_end_matches('/').to_string();
    let elsewhere = "http://homework-helper.example";
    let run = json!({"env": "cartpole", "algo": "ppo-clip", "params": {"total_steps": 2048}});
    let (status, error) =
        from_page(&server, Method::POST, "/api/runs", elsewhere, run.clone()).await;
    assert_eq!(status, 403, "{error}");
    assert!(
        error["error"].as_str().unwrap().contains(elsewhere),
        "{error}"
    );
    let (status, created) = from_page(&server, Method::POST, "/api/runs", &own, run).await;
    assert_eq!(status, 201, "{created}");
    let id = created["id"].as_str().unwrap();
    // Reading is open; stopping, deleting and watching over a socket are not, from elsewhere.
    let (status, _) = from_page(
        &server,
        Method::GET,
        &format!("/api/runs/{id}"),
        elsewhere,
        Value::Null,
    )
    .await;
    assert_eq!(status, 200);
    let stop = json!({"action": "stop"});
    let (status, _) = from_page(
        &server,
        Method::POST,
        &format!("/api/runs/{id}/control"),
        elsewhere,
        stop,
    )
    .await;
    assert_eq!(status, 403);
    let (status, _) = from_page(
        &server,
        Method::DELETE,
        &format!("/api/runs/{id}"),
        elsewhere,
        Value::Null,
    )
    .await;
    assert_eq!(status, 403);
    use tokio_tungstenite::tungstenite::client::IntoClientRequest;
    let url = server
        .url(&format!("/api/runs/{id}/ws"))
        .replacen("http://", "ws://", 1);
    let mut request = url.clone().into_client_request().unwrap();
    request
        .headers_mut()
        .insert("origin", elsewhere.parse().unwrap());
    let refused = tokio_tungstenite::connect_async(request).await;
    assert!(
        matches!(&refused, Err(tokio_tungstenite::tungstenite::Error::Http(r)) if r.status() == 403),
        "{refused:?}"
    );
    let mut request = url.into_client_request().unwrap();
    request.headers_mut().insert("origin", own.parse().unwrap());
    let cookie = common::session_cookie(&server.session);
    request
        .headers_mut()
        .insert("cookie", cookie.parse().unwrap());
    assert!(tokio_tungstenite::connect_async(request).await.is_ok());
    // The run is still there: nothing from elsewhere reached it.
    let (status, _) = server.get(&format!("/api/runs/{id}")).await;
    assert_eq!(status, 200);
}

/// A browser without a session is given one: a random id in an HttpOnly, SameSite=Lax cookie,
/// and a browser that has one keeps it.
#[tokio::test]
async fn a_new_browser_is_given_a_private_session_cookie() {
    let server = Server::start_with(&["--no-rerun"]);
    let response = reqwest::get(server.url("/")).await.unwrap();
    let cookie = response.headers()["set-cookie"]
        .to_str()
        .unwrap()
        .to_string();
    let value = cookie
        .strip_prefix("policylab_session=")
        .and_then(|rest| rest.split(';').next())
        .unwrap_or_else(|| panic!("{cookie}"));
    assert!(
        value.len() == 32 && value.chars().all(|c| c.is_ascii_hexdigit()),
        "{cookie}"
    );
    for attribute in ["HttpOnly", "SameSite=Lax", "Path=/"] {
        assert!(cookie.contains(attribute), "{cookie} lacks {attribute}");
    }
    let again = server.client().get(server.url("/")).send().await.unwrap();
    assert!(!again.headers().contains_key("set-cookie"));
}

/// A run is its session's: to another session it does not exist, over HTTP and over the
/// WebSocket, and its id, a random one, cannot be found by counting.
#[tokio::test]
async fn another_session_is_told_a_run_does_not_exist_and_cannot_touch_it() {
    let server = Server::start_with(&["--no-rerun"]);
    let body = long_run();
    let (id, other) = (
        server.create_run(&body).await,
        server.create_run(&body).await,
    );
    for run in [&id, &other] {
        let random = run.strip_prefix("run-").unwrap();
        assert!(
            random.len() == 32 && random.chars().all(|c| c.is_ascii_hexdigit()),
            "{run}"
        );
    }
    let stranger = common::client_of(&policylab::random_id());
    let attempts = [
        (Method::GET, format!("/api/runs/{id}"), None),
        (
            Method::POST,
            format!("/api/runs/{id}/control"),
            Some(json!({"action": "stop"})),
        ),
        (Method::DELETE, format!("/api/runs/{id}"), None),
        (
            Method::POST,
            "/api/bundle".to_string(),
            Some(json!({"runs": [id]})),
        ),
    ];
    for (method, path, body) in attempts {
        let mut request = stranger.request(method.clone(), server.url(&path));
        if let Some(body) = body {
            request = request.json(&body);
        }
        let (status, answer) = common::status_and_json(request.send().await.unwrap()).await;
        assert_eq!(status, 404, "{method} {path}: {answer}");
        assert_eq!(answer["error"], format!("no run '{id}'"), "{method} {path}");
    }
    let listed = stranger.get(server.url("/api/runs")).send().await.unwrap();
    assert_eq!(listed.json::<Value>().await.unwrap()["runs"], json!([]));
    let stranger_session = policylab::random_id();
    let socket = server
        .socket_of(&stranger_session, &format!("/api/runs/{id}/ws"))
        .await;
    assert_eq!(socket.err(), Some(404), "the stranger's socket is refused");
    // Untouched: the owner still sees both runs going, and stops them.
    let (_, mine) = server.get("/api/runs").await;
    assert_eq!(mine["runs"].as_array().unwrap().len(), 2);
    let (_, run) = server.get(&format!("/api/runs/{id}")).await;
    assert!(
        ["queued", "running"].contains(&run["state"].as_str().unwrap()),
        "{run}"
    );
    for run in [&id, &other] {
        let deleted = server
            .client()
            .delete(server.url(&format!("/api/runs/{run}")))
            .send()
            .await
            .unwrap();
        assert_eq!(deleted.status(), 204);
    }
}

/// What one session saved (a map, a preset, demonstrations, a DAgger session, a recording) is
/// not another's: its lists leave them out, and asking for any of them by id or name is a 404
/// (over HTTP, and for the play socket of a saved map). A recording's key, which the owner's
/// list gives, opens its file without the cookie, as the Rerun viewer needs.
#[tokio::test]
async fn another_session_cannot_see_or_touch_what_a_session_saved() {
    let server = Server::start_with(&["--no-rerun"]);
    let (status, _) = server
        .put("/api/maps/mine", json!({"text": "S..\n..G\n"}))
        .await;
    assert_eq!(status, 200);
    let (status, _) = server
        .post(
            "/api/presets/ppo",
            json!({"name": "mine", "query": "clip_eps=0.3"}),
        )
        .await;
    assert_eq!(status, 200);
    let file = common::scripted_demonstrations("small", 2);
    let (status, saved) = server.post("/api/demonstrations", file).await;
    assert_eq!(status, 200, "{saved}");
    let demo = saved["saved"][0].as_i64().unwrap();
    let (status, dagger) = server
        .post("/api/dagger", json!({"demonstrations": [demo]}))
        .await;
    assert_eq!(status, 200, "{dagger}");
    let session = dagger["id"].as_i64().unwrap();
    let events = server
        .run_to_its_end(&json!({"env": "gridworld", "map": "mine", "algo": "value-iteration"}))
        .await;
    let run = events[0]["run"]["id"].as_str().unwrap().to_string();
    let (_, listed) = server.get("/api/recordings").await;
    let recording = listed["recordings"]
        .as_array()
        .unwrap()
        .iter()
        .find(|r| r["recording"]["id"] == json!(run))
        .expect("the run's recording is listed to its session")["recording"]
        .clone();
    let key = recording["key"].as_str().unwrap();

    let stranger = common::client_of(&policylab::random_id());
    let ask = |method: Method, path: String, body: Option<Value>| {
        let mut request = stranger.request(method, server.url(&path));
        if let Some(body) = body {
            request = request.json(&body);
        }
        async move { common::status_and_json(request.send().await.unwrap()).await }
    };
    let refused = [
        (Method::GET, format!("/api/demonstrations/{demo}"), None),
        (
            Method::GET,
            format!("/api/demonstrations/export?ids={demo}"),
            None,
        ),
        (
            Method::PATCH,
            format!("/api/demonstrations/{demo}"),
            Some(json!({"name": "taken"})),
        ),
        (Method::DELETE, format!("/api/demonstrations/{demo}"), None),
        (
            Method::POST,
            "/api/runs".into(),
            Some(
                json!({"env": "gridworld", "map": "small", "algo": "bc", "demonstrations": [demo]}),
            ),
        ),
        (
            Method::POST,
            "/api/dagger".into(),
            Some(json!({"demonstrations": [demo]})),
        ),
        (Method::GET, format!("/api/dagger/{session}"), None),
        (Method::GET, format!("/api/dagger/{session}/export"), None),
        (
            Method::POST,
            format!("/api/dagger/{session}/labels"),
            Some(json!({"round": 2, "position": 0, "action": 0})),
        ),
        (Method::GET, format!("/recordings/{run}.rrd"), None),
        (Method::DELETE, format!("/api/recordings/{run}"), None),
    ];
    for (method, path, body) in refused {
        let (status, answer) = ask(method.clone(), path.clone(), body).await;
        assert_eq!(status, 404, "{method} {path}: {answer}");
    }
    // A saved map's name means nothing to another session.
    let (status, answer) = ask(
        Method::POST,
        "/api/runs".into(),
        Some(json!({"env": "gridworld", "map": "mine", "algo": "value-iteration"})),
    )
    .await;
    assert_eq!(
        (status, answer["field"].as_str()),
        (400, Some("map")),
        "{answer}"
    );
    let play = server
        .socket_of(
            &policylab::random_id(),
            "/api/play/ws?env=gridworld&map=mine",
        )
        .await;
    assert_eq!(play.err(), Some(400), "another's saved map is not played");
    for (path, list) in [
        ("/api/demonstrations", "demonstrations"),
        ("/api/dagger", "sessions"),
        ("/api/recordings", "recordings"),
    ] {
        let (_, answer) = ask(Method::GET, path.into(), None).await;
        assert_eq!(answer[list], json!([]), "{path}");
    }
    let (_, maps) = ask(Method::GET, "/api/maps".into(), None).await;
    assert!(
        maps["maps"]
            .as_array()
            .unwrap()
            .iter()
            .all(|m| m["name"] != "mine"),
        "{maps}"
    );
    let (_, presets) = ask(Method::GET, "/api/presets/ppo".into(), None).await;
    assert!(
        presets["presets"]
            .as_array()
            .unwrap()
            .iter()
            .all(|p| p["name"] != "mine"),
        "{presets}"
    );
    // The key opens the file, as the viewer fetches it; a wrong one does not.
    let (status, _) = ask(
        Method::GET,
        format!("/recordings/{run}.rrd?key={}", "0".repeat(32)),
        None,
    )
    .await;
    assert_eq!(status, 404);
    let opened = stranger
        .get(server.url(&format!("/recordings/{run}.rrd?key={key}")))
        .send()
        .await
        .unwrap();
    assert_eq!(opened.status(), 200);
    // The owner still has everything.
    let (status, _) = server.get(&format!("/api/demonstrations/{demo}")).await;
    assert_eq!(status, 200);
    let (status, _) = server.get(&format!("/api/dagger/{session}")).await;
    assert_eq!(status, 200);
    let (_, maps) = server.get("/api/maps").await;
    assert!(
        maps["maps"]
            .as_array()
            .unwrap()
            .iter()
            .any(|m| m["name"] == "mine")
    );
}

/// A session may name itself; the name is its own, and a bad one is refused by field.
#[tokio::test]
async fn a_session_names_itself_and_keeps_the_name_to_itself() {
    let server = Server::start_with(&["--no-rerun"]);
    let (_, unnamed) = server.get("/api/session").await;
    assert_eq!(unnamed["display_name"], Value::Null);
    let (status, _) = server
        .put("/api/session", json!({"display_name": "Ada L."}))
        .await;
    assert_eq!(status, 200);
    let (_, named) = server.get("/api/session").await;
    assert_eq!(named["display_name"], "Ada L.");
    let (status, refused) = server
        .put("/api/session", json!({"display_name": "<script>"}))
        .await;
    assert_eq!(
        (status, refused["field"].as_str()),
        (400, Some("display_name")),
        "{refused}"
    );
    let stranger = common::client_of(&policylab::random_id());
    let theirs: Value = common::json_of(stranger.get(server.url("/api/session"))).await;
    assert_eq!(theirs["display_name"], Value::Null);
}
