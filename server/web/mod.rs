//! The web server: axum on tokio, pages rendered with askama from the lab registry, assets
//! embedded in the binary, one API file per resource, and the WebSockets.

pub mod api;
mod assets;
mod gradebook;
pub mod instructor;
mod origin;
pub mod pages;
mod play;
pub mod rate;
mod rerun_host;
pub mod session;
mod start;
mod ws;

use crate::runs::RunManager;
use crate::runs::registry;
use axum::extract::State;
use axum::response::Redirect;
use axum::routing::{get, post};
use axum::{Extension, Router};
pub use rerun_host::RerunLinks;
use session::Session;
pub use start::serve;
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
    /// The homework's assignment file; None: the lecture's own.
    pub assignment: Option<std::path::PathBuf>,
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
    /// The assignment every session's work is checked against.
    pub homework: Arc<crate::homework::Homework>,
}

/// Every lab's page at the path the registry gives it.
fn lab_pages(router: Router<AppState>) -> Router<AppState> {
    registry::LABS.iter().fold(router, |router, lab| {
        router.route(
            lab.path,
            get(
                move |State(state): State<AppState>, Extension(session): Extension<Session>| {
                    pages::lab_page(lab, state, session)
                },
            ),
        )
    })
}

pub fn router(state: AppState) -> Router {
    lab_pages(Router::new())
        .route("/", get(pages::home))
        // GAE's bias and variance was a theory lab of its own before it joined the GAE page.
        .route(
            "/lab/theory/gae-bias",
            get(|| async { Redirect::to("/lab/gae#gae-bias-lab") }),
        )
        .route("/static/{*path}", get(assets::asset))
        .route("/favicon.ico", get(assets::favicon))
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
        .route("/api/theory/{lab}", post(api::exact::theory))
        .route("/api/theory/{lab}/schema", get(api::exact::theory_schema))
        .route("/api/imitation/{lab}", post(api::exact::compounding))
        .route("/api/irl/apprenticeship", post(api::exact::apprenticeship))
        .route("/api/recordings/exact/{lab}", post(api::exact::record))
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
            "/api/demonstrations/npz",
            axum::routing::post(api::demonstrations::import_npz),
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
        .route("/api/rerun", get(rerun_host::rerun_links))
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
        .route("/api/instructor/gradebook", get(gradebook::sheet))
        .route("/api/instructor/gradebook.csv", get(gradebook::csv))
        .route("/api/instructor/submissions", post(gradebook::import))
        .route(
            "/api/instructor/evidence/{kind}/{id}",
            get(gradebook::evidence),
        )
        .route("/homework", get(pages::homework))
        .route("/api/homework", get(api::homework::show))
        .route("/api/homework/{task}/answer", post(api::homework::answer))
        .route("/api/homework/submission", get(api::homework::submission))
        .route("/api/shown", get(instructor::shown))
        .route("/api/shown/ws", get(ws::shown_run_socket))
        .route("/follow", get(pages::follow))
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
        .layer(assets::compression())
        .with_state(state)
}
