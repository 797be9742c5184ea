//! The web server: axum on tokio, pages rendered with askama, assets embedded in the binary.

use crate::runs::RunManager;

pub mod api;
pub mod instructor;
mod origin;
mod play;
pub mod rate;
pub mod session;
mod ws;

use crate::runs::catalogue::{Environment, Lab};
use askama::Template;
use axum::Extension;
use axum::Router;
use axum::extract::{Path, State};
use axum::http::{StatusCode, header};
use axum::response::{Html, IntoResponse, Response};
use axum::routing::{get, post};
use labs::imitation::lab::ImitationLab;
use labs::pg::schema::Algorithm;
use labs::theory::TheoryLab;
use session::Session;
use std::sync::Arc;

/// How the server is set up: where it listens, where it keeps data, the Rerun ports.
#[derive(Debug, Clone)]
pub struct ServerOptions {
    pub host: String,
    pub port: u16,
    pub data_dir: std::path::PathBuf,
    pub rerun_port: u16,
    pub viewer_port: u16,
    pub rerun_memory_mb: u64,
    pub no_rerun: bool,
    pub max_concurrent_runs: usize,
    pub max_runs_per_session: usize,
    pub max_run_seconds: u64,
    pub max_request_kb: usize,
    pub forget_runs_after_seconds: u64,
    pub max_requests_per_second: f64,
    pub max_recording_kb: u64,
}

#[derive(Clone)]
pub struct AppState {
    pub runs: Arc<RunManager>,
    pub store: Arc<crate::store::Store>,
    /// The hosted Rerun proxy and viewer, unless `--no-rerun`.
    pub rerun: Option<RerunLinks>,
    /// Each session's ration of API requests.
    pub rate: Arc<rate::RateLimit>,
    /// The instructor's token (printed at start) and the run shown to the class.
    pub classroom: Arc<instructor::Classroom>,
}

#[derive(rust_embed::Embed)]
#[folder = "static/"]
struct Assets;

#[derive(rust_embed::Embed)]
#[folder = "labs/sheets/"]
struct Sheets;

/// A lab on the home page: where it is, what it is called, the idea it shows.
pub struct LabLink {
    pub href: &'static str,
    pub title: &'static str,
    pub idea: &'static str,
}

pub const LABS: [LabLink; 14] = [
    LabLink {
        href: "/lab/ppo",
        title: "Trust regions: VPG, PPO and TRPO",
        idea: "Train CartPole or a gridworld and move epsilon, beta and lambda while it learns: the clip and the KL keep each new policy near the old one.",
    },
    LabLink {
        href: "/lab/gae",
        title: "Generalized advantage estimation",
        idea: "Edit rewards and values and watch lambda slide the advantage from the one-step TD residual to the Monte Carlo return.",
    },
    LabLink {
        href: "/lab/theory/is",
        title: "Importance sampling over long horizons",
        idea: "Reuse samples of one policy to judge another, and watch the weight's variance explode with the horizon while its mean stays 1.",
    },
    LabLink {
        href: "/lab/theory/surrogate",
        title: "The surrogate objective and the improvement bound",
        idea: "Exactly on a map: the surrogate predicts the improvement only near the old policy, and L - C sqrt(KL) guarantees it.",
    },
    LabLink {
        href: "/lab/theory/clip",
        title: "The clipped objective",
        idea: "Where the clip makes the gradient vanish, and how far real PPO updates move the probability ratios.",
    },
    LabLink {
        href: "/lab/demonstrate",
        title: "Record demonstrations",
        idea: "Be the expert: play the gridworld or balance CartPole with the keyboard, and keep the episodes a clone will learn from.",
    },
    LabLink {
        href: "/lab/bc",
        title: "Behavioral cloning",
        idea: "Train a clone on your own demonstrations or the expert's, and see where it goes that nobody showed it the way.",
    },
    LabLink {
        href: "/lab/dagger",
        title: "DAgger",
        idea: "Let the learner drive, ask the expert what it should have done, and retrain: round by round beside cloning on as many labels.",
    },
    LabLink {
        href: "/lab/irl",
        title: "MaxEnt inverse RL",
        idea: "Recover the reward behind demonstrations, yours included: the reward map, the visits it explains, and a policy that follows it where the map changed.",
    },
    LabLink {
        href: "/lab/gail",
        title: "GAIL",
        idea: "Imitate without a reward: PPO learns from a discriminator that tells your pairs from the expert's, and the sign of its reward decides whether ending an episode pays.",
    },
    LabLink {
        href: "/lab/apprenticeship",
        title: "Feature matching and apprenticeship learning",
        idea: "Match the expert's feature expectations with a mixture of policies, and see why that bounds the return gap under every small reward.",
    },
    LabLink {
        href: "/lab/compounding",
        title: "Compounding errors",
        idea: "Exactly on a map: a clone that errs rarely on the expert's states drifts where no demonstration went, and DAgger, labelling the clone's own states, does not.",
    },
    LabLink {
        href: "/lab/compare",
        title: "Compare configurations over seeds",
        idea: "Race two to four settings, each on several seeds, and see whether the difference survives the noise.",
    },
    LabLink {
        href: "/lab/editor",
        title: "Gridworld editor",
        idea: "Paint walls, goals, pits and starts, set the slip, save the map and train on it.",
    },
];

#[derive(Template)]
#[template(path = "index.html")]
struct HomePage {
    labs: &'static [LabLink],
}

#[derive(Template)]
#[template(path = "ppo.html")]
struct PpoPage {
    sheet: String,
    schemas: String,
    maps: String,
}

#[derive(Template)]
#[template(path = "gae.html")]
struct GaePage {
    sheet: String,
    section_id: &'static str,
    lab: &'static str,
    endpoint: String,
    schema: String,
    maps: String,
    /// The map its bias-and-variance section opens on.
    default_map: &'static str,
}

/// A behavioral-cloning or DAgger page: a run of the lab, its schema on each environment.
#[derive(Template)]
#[template(path = "imitation.html")]
struct ImitationPage {
    title: &'static str,
    sheet: String,
    script: &'static str,
    lab: &'static str,
    schemas: String,
    /// DAgger with the student as the expert: its parameters on each environment.
    student_schemas: String,
    maps: String,
    /// The map the page opens on: the one that shows the lab's point.
    default_map: &'static str,
    /// Whether the lab ships presets, shown in a bar above it.
    has_presets: bool,
}

#[derive(Template)]
#[template(path = "demonstrate.html")]
struct DemonstratePage {
    sheet: String,
    maps: String,
}

/// An exact theory lab's page; the GAE page holds the fourth (GAE bias) in the same section.
#[derive(Template)]
#[template(path = "theory.html")]
struct TheoryPage {
    title: &'static str,
    sheet: String,
    script: &'static str,
    section_id: &'static str,
    lab: &'static str,
    endpoint: String,
    schema: String,
    maps: String,
    /// The map the page opens on: the one that shows the lab's point.
    default_map: &'static str,
}

#[derive(Template)]
#[template(path = "editor.html")]
struct EditorPage {
    sheet: String,
}

#[derive(Template)]
#[template(path = "compare.html")]
struct ComparePage {
    sheet: String,
}

fn render(page: impl Template) -> Response {
    match page.render() {
        Ok(html) => Html(html).into_response(),
        Err(error) => (
            StatusCode::INTERNAL_SERVER_ERROR,
            format!("page failed to render: {error}"),
        )
            .into_response(),
    }
}

/// A lab sheet (Markdown under `labs/sheets/`) as HTML.
fn sheet(name: &str) -> String {
    let file = Sheets::get(&format!("{name}.md")).expect("every lab has a sheet");
    let text = String::from_utf8_lossy(&file.data);
    let mut html = String::new();
    pulldown_cmark::html::push_html(&mut html, pulldown_cmark::Parser::new(&text));
    html
}

async fn home() -> Response {
    render(HomePage { labs: &LABS })
}

async fn ppo_lab(
    State(state): State<AppState>,
    Extension(session): Extension<Session>,
) -> Response {
    // Per environment, per algorithm: the defaults differ between CartPole and a gridworld.
    let schemas: serde_json::Map<String, serde_json::Value> = Environment::ALL
        .iter()
        .map(|&env| {
            let by_algorithm: serde_json::Map<String, serde_json::Value> = Algorithm::ALL
                .iter()
                .map(|&a| {
                    (
                        a.name().to_string(),
                        serde_json::json!(Lab::PolicyGradient(a).schema(env)),
                    )
                })
                .collect();
            (
                env.name().to_string(),
                serde_json::Value::Object(by_algorithm),
            )
        })
        .collect();
    let maps = match map_rows(&state, &session).await {
        Ok(maps) => maps,
        Err(error) => return error,
    };
    render(PpoPage {
        sheet: sheet("ppo"),
        schemas: serde_json::Value::Object(schemas).to_string(),
        maps,
    })
}

/// Every map, shipped and saved, as {name: rows}, for a page's map chooser.
async fn map_rows(state: &AppState, session: &Session) -> Result<String, Response> {
    let (store, session) = (state.store.clone(), session.clone());
    let maps = tokio::task::spawn_blocking(move || api::maps::all_maps(&store, &session))
        .await
        .map_err(|e| e.to_string())
        .and_then(|listed| listed)
        .map_err(|error| (StatusCode::INTERNAL_SERVER_ERROR, error).into_response())?;
    let rows: serde_json::Map<String, serde_json::Value> = maps
        .into_iter()
        .map(|m| {
            (
                m["name"].as_str().unwrap_or_default().to_string(),
                m["rows"].clone(),
            )
        })
        .collect();
    Ok(serde_json::Value::Object(rows).to_string())
}

/// The schema and, for a lab on a map, the maps of a theory lab's section.
async fn theory_section(
    state: &AppState,
    session: &Session,
    lab: TheoryLab,
) -> Result<(String, String), Response> {
    let maps = if lab.needs_map() {
        map_rows(state, session).await?
    } else {
        String::new()
    };
    Ok((serde_json::json!(lab.schema()).to_string(), maps))
}

async fn gae_lab(
    State(state): State<AppState>,
    Extension(session): Extension<Session>,
) -> Response {
    let (schema, maps) = match theory_section(&state, &session, TheoryLab::GaeBias).await {
        Ok(section) => section,
        Err(error) => return error,
    };
    render(GaePage {
        sheet: sheet("gae"),
        section_id: "gae-bias-lab",
        lab: TheoryLab::GaeBias.name(),
        endpoint: format!("/api/theory/{}", TheoryLab::GaeBias.name()),
        schema,
        maps,
        default_map: "small",
    })
}

async fn demonstrate_lab(
    State(state): State<AppState>,
    Extension(session): Extension<Session>,
) -> Response {
    match map_rows(&state, &session).await {
        Ok(maps) => render(DemonstratePage {
            sheet: sheet("demonstrate"),
            maps,
        }),
        Err(error) => error,
    }
}

async fn imitation_lab(
    state: AppState,
    session: Session,
    lab: Lab,
    title: &'static str,
) -> Response {
    let schemas: serde_json::Map<String, serde_json::Value> = Environment::ALL
        .iter()
        .map(|&env| (env.name().to_string(), serde_json::json!(lab.schema(env))))
        .collect();
    let maps = match map_rows(&state, &session).await {
        Ok(maps) => maps,
        Err(error) => return error,
    };
    let student_schemas: serde_json::Map<String, serde_json::Value> = Environment::ALL
        .iter()
        .map(|&env| {
            let schema = labs::imitation::student::schema(env == Environment::Gridworld);
            (env.name().to_string(), serde_json::json!(schema))
        })
        .collect();
    let name = lab.name();
    render(ImitationPage {
        title,
        sheet: sheet(name),
        script: match lab {
            Lab::Bc => "bc_lab.js",
            Lab::Irl => "irl_lab.js",
            Lab::Gail => "gail_lab.js",
            _ => "dagger_lab.js",
        },
        lab: name,
        schemas: serde_json::Value::Object(schemas).to_string(),
        student_schemas: if lab == Lab::Dagger {
            serde_json::Value::Object(student_schemas).to_string()
        } else {
            String::new()
        },
        maps,
        default_map: lab.default_map(),
        has_presets: crate::store::presets::LABS_WITH_PRESETS.contains(&name),
    })
}

async fn bc_lab(State(state): State<AppState>, Extension(session): Extension<Session>) -> Response {
    imitation_lab(state, session, Lab::Bc, "Behavioral cloning").await
}

async fn irl_lab(
    State(state): State<AppState>,
    Extension(session): Extension<Session>,
) -> Response {
    imitation_lab(
        state,
        session,
        Lab::Irl,
        "MaxEnt inverse RL: the reward behind the demonstrations",
    )
    .await
}

async fn gail_lab(
    State(state): State<AppState>,
    Extension(session): Extension<Session>,
) -> Response {
    imitation_lab(
        state,
        session,
        Lab::Gail,
        "GAIL: imitation through a learned reward",
    )
    .await
}

async fn dagger_lab(
    State(state): State<AppState>,
    Extension(session): Extension<Session>,
) -> Response {
    imitation_lab(
        state,
        session,
        Lab::Dagger,
        "DAgger: labelling the learner's own states",
    )
    .await
}

async fn apprenticeship_lab(
    State(state): State<AppState>,
    Extension(session): Extension<Session>,
) -> Response {
    let maps = match map_rows(&state, &session).await {
        Ok(maps) => maps,
        Err(error) => return error,
    };
    render(TheoryPage {
        title: "Feature matching and apprenticeship learning",
        sheet: sheet("apprenticeship"),
        script: "apprenticeship_lab.js",
        section_id: "theory-lab",
        lab: "apprenticeship",
        endpoint: "/api/irl/apprenticeship".to_string(),
        schema: serde_json::json!(labs::irl::lab::apprenticeship_schema()).to_string(),
        maps,
        default_map: labs::irl::lab::APPRENTICESHIP_OPENING.map,
    })
}

async fn compounding_lab(
    State(state): State<AppState>,
    Extension(session): Extension<Session>,
) -> Response {
    let lab = ImitationLab::Compounding;
    let maps = match map_rows(&state, &session).await {
        Ok(maps) => maps,
        Err(error) => return error,
    };
    render(TheoryPage {
        title: "Compounding errors: behavioral cloning against DAgger",
        sheet: sheet("compounding"),
        script: "compounding_lab.js",
        section_id: "theory-lab",
        lab: lab.name(),
        endpoint: format!("/api/imitation/{}", lab.name()),
        schema: serde_json::json!(lab.schema(true)).to_string(),
        maps,
        default_map: lab.default_map(),
    })
}

async fn theory_lab(
    State(state): State<AppState>,
    Extension(session): Extension<Session>,
    Path(name): Path<String>,
) -> Response {
    let (lab, title, sheet_name, script) = match name.as_str() {
        "is" => (
            TheoryLab::ImportanceSampling,
            "Importance sampling over long horizons",
            "importance_sampling",
            "theory_is.js",
        ),
        "surrogate" => (
            TheoryLab::Surrogate,
            "The surrogate objective and the improvement bound",
            "surrogate",
            "theory_surrogate.js",
        ),
        "clip" => (
            TheoryLab::Clip,
            "The clipped objective",
            "clip",
            "theory_clip.js",
        ),
        "gae-bias" => return axum::response::Redirect::to("/lab/gae#gae-bias-lab").into_response(),
        _ => {
            return (
                StatusCode::NOT_FOUND,
                format!("no theory lab '{name}' (is, surrogate, gae-bias, clip)"),
            )
                .into_response();
        }
    };
    let (schema, maps) = match theory_section(&state, &session, lab).await {
        Ok(section) => section,
        Err(error) => return error,
    };
    render(TheoryPage {
        title,
        sheet: sheet(sheet_name),
        script,
        section_id: "theory-lab",
        lab: lab.name(),
        endpoint: format!("/api/theory/{}", lab.name()),
        schema,
        maps,
        default_map: "small",
    })
}

async fn editor_lab() -> Response {
    render(EditorPage {
        sheet: sheet("editor"),
    })
}

#[derive(Template)]
#[template(path = "follow.html")]
struct FollowPage;

/// The run the instructor shows the class, followed live.
async fn follow_page() -> Response {
    render(FollowPage)
}

async fn compare_lab() -> Response {
    render(ComparePage {
        sheet: sheet("compare"),
    })
}

#[derive(Template)]
#[template(path = "recordings.html")]
struct RecordingsPage {
    viewer: String,
}

async fn recordings_page(State(state): State<AppState>) -> Response {
    render(RecordingsPage {
        viewer: state
            .rerun
            .as_ref()
            .map(|r| r.viewer.clone())
            .unwrap_or_default(),
    })
}

/// Where the Rerun web viewer and proxy are (null with `--no-rerun`), and whether this browser
/// can watch the live proxy: only on the server's own machine, since the proxy shows every
/// session's runs to whoever connects. Elsewhere the viewer opens a run's recording file, which
/// its key keeps private.
async fn rerun_links(
    State(state): State<AppState>,
    request: axum::extract::Request,
) -> axum::Json<serde_json::Value> {
    let Some(links) = &state.rerun else {
        return axum::Json(serde_json::Value::Null);
    };
    let peer = request
        .extensions()
        .get::<axum::extract::ConnectInfo<std::net::SocketAddr>>();
    let live = peer.is_some_and(|peer| peer.0.ip().is_loopback());
    axum::Json(serde_json::json!({ "proxy": links.proxy, "viewer": links.viewer, "live": live }))
}

/// A file of `static/`, with a validator: its content's hash as the ETag, so a reload asks
/// "still this?" and gets 304 with no body. Vendored libraries sit in folders named with their
/// version (`vendor/katex-0.19.1/`), so what such an address serves never changes: browsers keep
/// them without asking again.
async fn asset(Path(path): Path<String>, headers: axum::http::HeaderMap) -> Response {
    let Some(file) = Assets::get(&path) else {
        return (StatusCode::NOT_FOUND, format!("no asset '{path}'")).into_response();
    };
    let hash = file.metadata.sha256_hash();
    let etag = format!(
        "\"{}\"",
        hash[..16]
            .iter()
            .map(|b| format!("{b:02x}"))
            .collect::<String>()
    );
    let caching = if path.starts_with("vendor/") {
        "public, max-age=31536000, immutable"
    } else {
        "no-cache"
    };
    let validators = [
        (header::ETAG, etag.clone()),
        (header::CACHE_CONTROL, caching.to_string()),
    ];
    let unchanged = headers
        .get(header::IF_NONE_MATCH)
        .and_then(|v| v.to_str().ok())
        .is_some_and(|asked| asked.split(',').any(|tag| tag.trim() == etag));
    if unchanged {
        return (StatusCode::NOT_MODIFIED, validators).into_response();
    }
    let mime = file.metadata.mimetype().to_string();
    (validators, [(header::CONTENT_TYPE, mime)], file.data).into_response()
}

/// Pages, scripts and JSON gzipped for a classroom's shared network; zips and recordings are
/// compressed already.
fn compression()
-> tower_http::compression::CompressionLayer<impl tower_http::compression::Predicate> {
    use tower_http::compression::predicate::{NotForContentType, Predicate};
    let predicate = tower_http::compression::DefaultPredicate::new()
        .and(NotForContentType::const_new("application/zip"))
        .and(NotForContentType::const_new("application/octet-stream"));
    tower_http::compression::CompressionLayer::new().compress_when(predicate)
}

/// The icon browsers ask for at the root, the same as the pages link to.
async fn favicon(headers: axum::http::HeaderMap) -> Response {
    asset(Path("favicon.svg".to_string()), headers).await
}

pub fn router(state: AppState) -> Router {
    Router::new()
        .route("/", get(home))
        .route("/lab/ppo", get(ppo_lab))
        .route("/lab/gae", get(gae_lab))
        .route("/lab/compare", get(compare_lab))
        .route("/lab/editor", get(editor_lab))
        .route("/lab/theory/{lab}", get(theory_lab))
        .route("/lab/demonstrate", get(demonstrate_lab))
        .route("/lab/compounding", get(compounding_lab))
        .route("/lab/bc", get(bc_lab))
        .route("/lab/dagger", get(dagger_lab))
        .route("/lab/irl", get(irl_lab))
        .route("/lab/gail", get(gail_lab))
        .route("/lab/apprenticeship", get(apprenticeship_lab))
        .route("/static/{*path}", get(asset))
        .route("/favicon.ico", get(favicon))
        .route(
            "/api/runs",
            post(api::runs::create_run).get(api::runs::list_runs),
        )
        .route(
            "/api/runs/{id}",
            get(api::runs::get_run).delete(api::runs::delete_run),
        )
        .route("/api/runs/{id}/control", post(api::runs::control_run))
        .route("/api/runs/{id}/ws", get(ws::run_socket))
        .route("/api/play/ws", get(play::play_socket))
        .route("/api/schema/{algo}", get(api::compute::schema))
        .route("/api/gae", post(api::compute::gae))
        .route("/api/theory/{lab}", post(api::theory::compute))
        .route("/api/theory/{lab}/schema", get(api::theory::schema))
        .route("/api/imitation/{lab}", post(api::imitation::compute))
        .route("/api/irl/apprenticeship", post(api::irl::compute))
        .route(
            "/api/dagger",
            get(api::dagger::list).post(api::dagger::create),
        )
        .route("/api/dagger/{id}", get(api::dagger::show))
        .route("/api/dagger/{id}/export", get(api::dagger::export))
        .route("/api/dagger/{id}/labels", post(api::dagger::label))
        .route("/api/bundle", post(api::bundle::bundle))
        .route("/api/maps", get(api::maps::list_maps))
        .route(
            "/api/demonstrations",
            get(api::demonstrations::list).post(api::demonstrations::save),
        )
        .route(
            "/api/demonstrations/export",
            get(api::demonstrations::export),
        )
        .route(
            "/api/demonstrations/{id}",
            get(api::demonstrations::get_one)
                .patch(api::demonstrations::change)
                .delete(api::demonstrations::delete),
        )
        .route("/api/recordings", get(api::recordings::list_recordings))
        .route(
            "/api/recordings/{id}",
            axum::routing::delete(api::recordings::delete_recording),
        )
        .route(
            "/recordings/{file}",
            get(api::recordings::download_recording),
        )
        .route("/recordings", get(recordings_page))
        .route("/api/rerun", get(rerun_links))
        .route("/instructor", get(instructor::enter))
        .route("/api/instructor/runs", get(instructor::class_runs))
        .route("/api/instructor/runs/{id}/stop", post(instructor::stop_run))
        .route("/api/instructor/show", post(instructor::show_run))
        .route(
            "/api/instructor/demonstrations",
            get(instructor::shared_demonstrations),
        )
        .route("/api/instructor/class-run", post(instructor::class_run))
        .route("/api/instructor/sessions", get(instructor::holdings))
        .route("/api/shown", get(instructor::shown))
        .route("/api/shown/ws", get(ws::shown_run_socket))
        .route("/follow", get(follow_page))
        .route(
            "/api/session",
            get(api::session::show).put(api::session::name),
        )
        .route("/api/session/bundle", get(api::session::bundle))
        .route("/api/maps/{name}", axum::routing::put(api::maps::save_map))
        .route(
            "/api/presets/{lab}",
            get(api::presets::list_presets).post(api::presets::save_preset),
        )
        .layer(axum::middleware::from_fn(api::json_errors))
        .layer(axum::middleware::from_fn(origin::same_origin_only))
        .layer(axum::middleware::from_fn_with_state(
            state.rate.clone(),
            rate::ration,
        ))
        .layer(axum::middleware::from_fn(session::attach))
        // Outermost, so that every layer inside sees and writes the bodies uncompressed.
        .layer(compression())
        .with_state(state)
}

/// Where the Rerun proxy and web viewer of this server are, for the pages' links.
#[derive(Debug, Clone, serde::Serialize)]
pub struct RerunLinks {
    pub proxy: String,
    pub viewer: String,
}

/// Hosts the gRPC proxy (with a memory limit) on the runtime and the web viewer on its own
/// port; both live as long as the process.
fn host_rerun(
    args: &ServerOptions,
    runtime: &tokio::runtime::Runtime,
) -> Result<RerunLinks, String> {
    use rerun::external::re_grpc_server;
    // The proxy shows every session's runs to whoever connects, so it listens on this machine
    // only, whatever --host says.
    let address = std::net::SocketAddr::from(([127, 0, 0, 1], args.rerun_port));
    let options = rerun::ServerOptions {
        memory_limit: rerun::MemoryLimit::from_bytes(args.rerun_memory_mb * 1024 * 1024),
        ..Default::default()
    };
    // Bind first, so a busy port is an error now rather than a warning later.
    std::net::TcpListener::bind(address).map_err(|e| {
        format!("cannot host the Rerun proxy on {address}: {e} (try --rerun-port or --no-rerun)")
    })?;
    runtime.spawn(async move {
        if let Err(error) =
            re_grpc_server::serve(address, options, re_grpc_server::shutdown::never()).await
        {
            eprintln!("the Rerun proxy stopped: {error}");
        }
    });
    let proxy = format!("rerun+http://{address}/proxy");
    let viewer = rerun::web_viewer::WebViewerConfig {
        bind_ip: args.host.clone(),
        web_port: args.viewer_port.into(),
        connect_to: vec![proxy.clone()],
        open_browser: false,
        ..Default::default()
    }
    .host_web_viewer()
    .map_err(|e| {
        format!(
            "cannot host the Rerun web viewer on port {}: {e} (try --viewer-port or --no-rerun)",
            args.viewer_port
        )
    })?;
    let links = RerunLinks {
        proxy,
        viewer: viewer.server_url(),
    };
    // The viewer server stops when dropped; it serves until the process ends.
    std::mem::forget(viewer);
    Ok(links)
}

async fn shutdown_signal() {
    let terminate = async {
        match tokio::signal::unix::signal(tokio::signal::unix::SignalKind::terminate()) {
            Ok(mut signal) => {
                signal.recv().await;
            }
            Err(_) => std::future::pending::<()>().await,
        }
    };
    tokio::select! {
        _ = tokio::signal::ctrl_c() => {}
        _ = terminate => {}
    }
}

pub fn serve(args: ServerOptions) -> Result<(), String> {
    crate::runs::pool::a_heap_per_thread();
    let runtime = tokio::runtime::Runtime::new()
        .map_err(|e| format!("cannot start the async runtime: {e}"))?;
    let rerun = if args.no_rerun {
        None
    } else {
        Some(host_rerun(&args, &runtime)?)
    };
    let target = crate::recording::RecordingTarget {
        directory: crate::recording::recordings_dir(&args.data_dir),
        proxy_url: rerun.as_ref().map(|links| links.proxy.clone()),
    };
    let store = Arc::new(crate::store::Store::open(&args.data_dir)?);
    let interrupted = store.mark_interrupted()?;
    if interrupted > 0 {
        eprintln!(
            "{interrupted} run(s) were live when the server last stopped: marked interrupted"
        );
    }
    let recording = crate::runs::Recording {
        target,
        store: Some(store.clone()),
    };
    let state = AppState {
        runs: Arc::new(
            RunManager::new(args.max_concurrent_runs, Some(recording))
                .with_session_cap(args.max_runs_per_session)
                .with_training_cap(std::time::Duration::from_secs(args.max_run_seconds))
                .with_recording_cap(args.max_recording_kb * 1024)
                .forgetting_after(std::time::Duration::from_secs(
                    args.forget_runs_after_seconds,
                )),
        ),
        store,
        rerun,
        rate: rate::RateLimit::per_second(args.max_requests_per_second),
        classroom: Arc::new(instructor::Classroom::with_instructor(crate::random_id())),
    };
    let runs = state.runs.clone();
    runtime.block_on(async move {
        let address = format!("{}:{}", args.host, args.port);
        let listener = tokio::net::TcpListener::bind(&address)
            .await
            .map_err(|e| format!("cannot listen on {address}: {e} (try --port)"))?;
        let local = listener.local_addr().map_err(|e| e.to_string())?;
        println!("policylab is serving on http://{local}/");
        if local.ip().is_loopback() {
            println!("Only this machine can reach it; --host 0.0.0.0 opens it to a classroom.");
        } else {
            println!(
                "Open to the network: every machine that can reach this one on port {} may use the labs (each browser gets a private session).",
                local.port()
            );
        }
        if let Some(links) = &state.rerun {
            println!(
                "Rerun: web viewer {} , live proxy {} (this machine only: it shows every session's runs; other machines open their own recordings)",
                links.viewer, links.proxy
            );
        }
        if let Some(token) = state.classroom.token() {
            println!("Instructor (keep this link to yourself): http://{local}/instructor?token={token}");
        }
        let limit = args.max_request_kb * 1024;
        let app = router(state)
            .layer(axum::extract::DefaultBodyLimit::max(limit))
            .layer(axum::middleware::from_fn_with_state(
                limit,
                api::refuse_large_bodies,
            ));
        axum::serve(
            listener,
            app.into_make_service_with_connect_info::<std::net::SocketAddr>(),
        )
            .with_graceful_shutdown(shutdown_signal())
            .await
            .map_err(|e| format!("the server stopped: {e}"))
    })?;
    // Every open recording is finished before the process ends.
    runs.shutdown(std::time::Duration::from_secs(10));
    Ok(())
}
