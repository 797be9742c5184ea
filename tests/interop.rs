//! Demonstrations travel to and from the imitation library: an npz policylab writes loads as
//! imitation 1.0's `serialize.load` reads it (`tests/interop/imitation_load.py`, with numpy), and
//! an npz numpy writes in imitation's layout (`tests/interop/imitation_save.py`) trains exactly as
//! the same demonstrations in JSON do, on the command line and through the page's API.

mod common;

use common::{Server, policylab};
use serde_json::{Value, json};
use std::path::Path;
use std::process::Command;

/// Runs one of the Python scripts of `tests/interop/` and returns what it printed.
fn python(script: &str, args: &[&Path]) -> String {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/interop")
        .join(script);
    let output = Command::new("python3")
        .arg(path)
        .args(args)
        .output()
        .expect("python3 runs (scripts/test.sh installs numpy for it)");
    assert!(
        output.status.success(),
        "{script}: {}",
        String::from_utf8_lossy(&output.stderr)
    );
    String::from_utf8(output.stdout).unwrap()
}

/// `policylab ARGS`, which must succeed; its standard output.
fn succeed(args: &[&str]) -> String {
    let output = policylab(args);
    assert!(
        output.status.success(),
        "policylab {args:?}: {}",
        String::from_utf8_lossy(&output.stderr)
    );
    String::from_utf8(output.stdout).unwrap()
}

/// The fields imitation's trajectories have, of each trajectory of a policylab file.
fn as_imitation(trajectories: &Value, gridworld: bool) -> Vec<Value> {
    trajectories
        .as_array()
        .unwrap()
        .iter()
        .map(|t| {
            let obs = if gridworld {
                json!(
                    t["obs"]
                        .as_array()
                        .unwrap()
                        .iter()
                        .map(|o| o[0].as_f64().unwrap() as i64)
                        .collect::<Vec<_>>()
                )
            } else {
                t["obs"].clone()
            };
            json!({ "obs": obs, "acts": t["acts"], "rews": t["rews"], "terminal": t["terminal"] })
        })
        .collect()
}

#[test]
fn demonstrations_written_as_npz_load_as_the_imitation_library_reads_them() {
    let scratch = common::scratch("interop");
    for (env, map, obs_dtype) in [("gridworld", "small", "int64"), ("cartpole", "", "float32")] {
        let mut args = vec![
            "demonstrate",
            "--env",
            env,
            "--demonstrations",
            "3",
            "--seed",
            "4",
        ];
        if !map.is_empty() {
            args.extend(["--map", map, "--expert-noise", "0.2"]);
        }
        let json_file: Value = serde_json::from_str(&succeed(&args)).unwrap();
        let npz = scratch.path().join(format!("{env}.npz"));
        args.extend(["--out", npz.to_str().unwrap()]);
        let said: Value = serde_json::from_str(&succeed(&args)).unwrap();
        assert_eq!(said["trajectories"], 3, "{said}");
        let loaded: Value = serde_json::from_str(&python("imitation_load.py", &[&npz])).unwrap();
        assert_eq!(
            loaded["trajectories"].as_array().unwrap(),
            &as_imitation(&json_file["trajectories"], env == "gridworld"),
            "{env}"
        );
        let dtypes = &loaded["dtypes"];
        let steps: usize = json_file["trajectories"]
            .as_array()
            .unwrap()
            .iter()
            .map(|t| t["acts"].as_array().unwrap().len())
            .sum();
        let obs_shape = if env == "gridworld" {
            json!([steps + 3])
        } else {
            json!([steps + 3, 4])
        };
        assert_eq!(
            dtypes["obs"],
            json!([obs_dtype, obs_shape]),
            "{env}: {dtypes}"
        );
        assert_eq!(dtypes["acts"], json!(["int64", [steps]]), "{env}: {dtypes}");
        assert_eq!(dtypes["terminal"], json!(["bool", [3]]), "{env}: {dtypes}");
        assert_eq!(dtypes["indices"][1], json!([2]), "{env}: {dtypes}");
    }
}

/// `bc --demos` on numpy's npz gives the numbers `bc --demos` gives on the same demonstrations'
/// JSON, on a gridworld (whose map the npz cannot say: `--map`) and on CartPole.
#[test]
fn an_npz_that_numpy_wrote_in_imitations_layout_trains_bc_as_its_json_does() {
    let scratch = common::scratch("interop");
    for (env, map) in [("gridworld", "small"), ("cartpole", "")] {
        let mut args = vec![
            "demonstrate",
            "--env",
            env,
            "--demonstrations",
            "4",
            "--seed",
            "2",
        ];
        if !map.is_empty() {
            args.extend(["--map", map, "--expert-noise", "0.3"]);
        }
        let json_path = scratch.path().join(format!("numpy-{env}.json"));
        std::fs::write(&json_path, succeed(&args)).unwrap();
        let npz = scratch.path().join(format!("numpy-{env}.npz"));
        python("imitation_save.py", &[&json_path, &npz]);
        let bc = |demos: &Path| {
            let mut args = vec![
                "bc",
                "--env",
                env,
                "--demos",
                demos.to_str().unwrap(),
                "--seed",
                "1",
                "--json",
            ];
            if !map.is_empty() {
                args.extend(["--map", map]);
            }
            let mut report: Value = serde_json::from_str(&succeed(&args)).unwrap();
            report.as_object_mut().unwrap().remove("seconds");
            report
        };
        assert_eq!(bc(&npz), bc(&json_path), "{env}");
    }
    let no_map = policylab(&[
        "bc",
        "--demos",
        scratch.path().join("numpy-gridworld.npz").to_str().unwrap(),
    ]);
    let said = String::from_utf8_lossy(&no_map.stderr);
    assert_eq!(no_map.status.code(), Some(2), "{said}");
    assert!(said.contains("an npz does not say which map"), "{said}");
    let wrong_env = policylab(&[
        "bc",
        "--env",
        "gridworld",
        "--map",
        "small",
        "--demos",
        scratch.path().join("numpy-cartpole.npz").to_str().unwrap(),
    ]);
    let said = String::from_utf8_lossy(&wrong_env.stderr);
    assert_eq!(wrong_env.status.code(), Some(2), "{said}");
    assert!(
        said.contains("obs: shape") && said.contains("expected 1 number(s) per observation"),
        "{said}"
    );
}

/// The page's import takes numpy's npz on the environment and map the page has chosen, and its
/// export as npz loads in imitation's reader with the same trajectories; a file that is not an
/// npz, or not of the chosen environment, or a map that does not exist, is refused with the
/// field at fault and nothing saved.
#[tokio::test]
async fn the_page_imports_and_exports_npz_as_imitation_reads_it() {
    let scratch = common::scratch("interop");
    let server = Server::start();
    let json_path = scratch.path().join("page.json");
    std::fs::write(
        &json_path,
        succeed(&[
            "demonstrate",
            "--map",
            "small",
            "--demonstrations",
            "2",
            "--seed",
            "3",
        ]),
    )
    .unwrap();
    let npz = scratch.path().join("page.npz");
    python("imitation_save.py", &[&json_path, &npz]);
    let post = |query: &'static str, body: Vec<u8>| {
        let request = server
            .client()
            .post(server.url(&format!("/api/demonstrations/npz?{query}")))
            .body(body);
        async move {
            let response = request.send().await.unwrap();
            (
                response.status().as_u16(),
                response.json::<Value>().await.unwrap(),
            )
        }
    };
    let (status, refused) = post(
        "env=gridworld&map=small",
        std::fs::read(&json_path).unwrap(),
    )
    .await;
    assert_eq!(
        (status, refused["field"].as_str()),
        (400, Some("file.npz")),
        "{refused}"
    );
    let (status, refused) = post("env=cartpole", std::fs::read(&npz).unwrap()).await;
    assert_eq!(
        (status, refused["field"].as_str()),
        (400, Some("file.obs")),
        "{refused}"
    );
    let (status, refused) = post("env=gridworld&map=moon", std::fs::read(&npz).unwrap()).await;
    assert_eq!(
        (status, refused["field"].as_str()),
        (400, Some("map")),
        "{refused}"
    );
    assert_eq!(
        server.get_json("/api/demonstrations").await["demonstrations"],
        json!([])
    );

    let (status, saved) = post("env=gridworld&map=small", std::fs::read(&npz).unwrap()).await;
    assert_eq!(status, 200, "{saved}");
    let ids: Vec<String> = saved["saved"]
        .as_array()
        .unwrap()
        .iter()
        .map(|id| id.to_string())
        .collect();
    assert_eq!(ids.len(), 2);
    let listed = server.get_json("/api/demonstrations").await;
    assert!(
        listed["demonstrations"]
            .as_array()
            .unwrap()
            .iter()
            .all(|d| d["map_name"] == "small"),
        "{listed}"
    );
    let exported = server
        .client()
        .get(server.url(&format!(
            "/api/demonstrations/export?ids={}&format=npz",
            ids.join(",")
        )))
        .send()
        .await
        .unwrap();
    assert_eq!(exported.status(), 200);
    let back = scratch.path().join("page-export.npz");
    std::fs::write(&back, exported.bytes().await.unwrap()).unwrap();
    let loaded: Value = serde_json::from_str(&python("imitation_load.py", &[&back])).unwrap();
    let original: Value =
        serde_json::from_str(&std::fs::read_to_string(&json_path).unwrap()).unwrap();
    assert_eq!(
        loaded["trajectories"].as_array().unwrap(),
        &as_imitation(&original["trajectories"], true)
    );
}
