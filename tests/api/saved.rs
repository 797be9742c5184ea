//! What users save (maps, presets) outlives the server and trains.

use super::*;

#[tokio::test]
async fn saved_maps_and_presets_outlive_the_server_and_train() {
    let scratch = common::scratch("saved");
    let data = scratch.path().join("data");
    {
        let server = Server::start_in(&data);
        let (status, error) = server
            .put("/api/maps/hall", json!({"text": "S.#\n.Q.\n..G"}))
            .await;
        assert_eq!(status, 400);
        assert!(
            error["error"]
                .as_str()
                .unwrap()
                .contains("line 2, column 2"),
            "{error}"
        );
        assert_eq!(
            server
                .put("/api/maps/small", json!({"text": "S.G"}))
                .await
                .0,
            400,
            "shipped maps stay"
        );
        assert_eq!(
            server
                .put(
                    "/api/maps/hall",
                    json!({"text": "slip = 0.1\nS..\n.#.\n..G"})
                )
                .await
                .0,
            200
        );
        let (status, _) = server
            .post(
                "/api/presets/ppo",
                json!({"name": "my wide clip", "query": "?clip_eps=0.7"}),
            )
            .await;
        assert_eq!(status, 200);
        assert_eq!(
            server
                .post("/api/presets/nowhere", json!({"name": "x", "query": ""}))
                .await
                .0,
            400
        );
    }
    let server = Server::start_in(&data);
    let (_, maps) = server.get("/api/maps").await;
    let hall = maps["maps"]
        .as_array()
        .unwrap()
        .iter()
        .find(|m| m["name"] == "hall")
        .expect("the saved map is listed");
    assert_eq!(hall["rows"], json!(["S..", ".#.", "..G"]));
    let (_, presets) = server.get("/api/presets/ppo").await;
    let mine = presets["presets"]
        .as_array()
        .unwrap()
        .iter()
        .find(|p| p["name"] == "my wide clip")
        .expect("the preset is listed");
    assert_eq!(mine["query"], "clip_eps=0.7");
    assert!(
        presets["presets"]
            .as_array()
            .unwrap()
            .iter()
            .any(|p| p["builtin"] == true)
    );
    let (status, run) = server.post("/api/runs",
        json!({"env": "gridworld", "map": "hall", "algo": "trpo", "params": {"total_steps": 2048}}),
    )
    .await;
    assert_eq!(status, 201, "{run}");
    // It trains on the saved map: its 8 open cells, to the end of its steps.
    let events = server.events_until_over(run["id"].as_str().unwrap()).await;
    assert_eq!(events.last().unwrap()["state"], "finished", "{events:?}");
    let values = events
        .iter()
        .rfind(|e| e["type"] == "view")
        .expect("the value map of the saved map")["view"]["values"]
        .as_array()
        .unwrap()
        .len();
    assert_eq!(values, 8, "a value per open cell of the saved map");
    assert_eq!(
        server
            .post(
                "/api/runs",
                json!({"env": "gridworld", "map": "cellar", "algo": "trpo"})
            )
            .await
            .0,
        400
    );
}
