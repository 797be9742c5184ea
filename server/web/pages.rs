//! The pages: the home page and one page per lab of the registry, rendered by its page kind.
//! Every page carries the navigation, grouped as the lecture is.

use super::AppState;
use super::session::Session;
use crate::runs::registry::{self, Environment, ExactLab, Group, LabSpec, Page};
use askama::Template;
use axum::http::StatusCode;
use axum::response::{Html, IntoResponse, Response};
use labs::pg::schema::Algorithm;
use serde_json::{Value, json};

/// A part of the lecture and its labs, in order, for the home page and the navigation.
pub struct NavGroup {
    pub title: &'static str,
    pub labs: Vec<&'static LabSpec>,
}

/// The registry's labs, grouped by the lecture's parts.
pub fn nav() -> Vec<NavGroup> {
    Group::ALL
        .into_iter()
        .map(|group| NavGroup {
            title: group.title(),
            labs: registry::LABS
                .iter()
                .filter(|lab| lab.group == group)
                .collect(),
        })
        .collect()
}

/// A policy-gradient algorithm as a page's chooser offers it.
pub struct AlgorithmChoice {
    pub name: &'static str,
    pub title: &'static str,
}

fn algorithm_choices() -> Vec<AlgorithmChoice> {
    Algorithm::ALL
        .into_iter()
        .map(|algorithm| AlgorithmChoice {
            name: algorithm.name(),
            title: algorithm.title(),
        })
        .collect()
}

#[derive(Template)]
#[template(path = "index.html")]
struct HomePage {
    groups: Vec<NavGroup>,
}

#[derive(Template)]
#[template(path = "ppo.html")]
struct PolicyGradientPage {
    lab: &'static LabSpec,
    sheet: String,
    schemas: String,
    maps: String,
    algorithms: Vec<AlgorithmChoice>,
}

/// The part of a page that computes one exact lab on its endpoint.
struct ExactSection {
    section_id: &'static str,
    lab: &'static str,
    endpoint: String,
    schema: String,
    maps: String,
    /// The map the section opens on: the one that shows the lab's point.
    default_map: &'static str,
    /// Whether its answer can be recorded for Rerun ("record this").
    recorded: bool,
}

#[derive(Template)]
#[template(path = "gae.html")]
struct GaePage {
    lab: &'static LabSpec,
    sheet: String,
    section: ExactSection,
}

#[derive(Template)]
#[template(path = "theory.html")]
struct ExactPage {
    lab: &'static LabSpec,
    sheet: String,
    section: ExactSection,
}

/// A page that starts runs of its lab's kind, on either environment.
#[derive(Template)]
#[template(path = "imitation.html")]
struct RunPage {
    lab: &'static LabSpec,
    sheet: String,
    schemas: String,
    /// DAgger with the student as the expert: its parameters on each environment.
    student_schemas: String,
    maps: String,
    default_map: &'static str,
}

#[derive(Template)]
#[template(path = "demonstrate.html")]
struct DemonstratePage {
    lab: &'static LabSpec,
    sheet: String,
    maps: String,
}

#[derive(Template)]
#[template(path = "compare.html")]
struct ComparePage {
    lab: &'static LabSpec,
    sheet: String,
    algorithms: Vec<AlgorithmChoice>,
}

#[derive(Template)]
#[template(path = "editor.html")]
struct EditorPage {
    lab: &'static LabSpec,
    sheet: String,
}

#[derive(Template)]
#[template(path = "recordings.html")]
struct RecordingsPage {
    lab: &'static LabSpec,
    viewer: String,
}

#[derive(Template)]
#[template(path = "follow.html")]
struct FollowPage;

#[derive(Template)]
#[template(path = "homework.html")]
struct HomeworkPage;

pub fn render(page: impl Template) -> Response {
    match page.render() {
        Ok(html) => Html(html).into_response(),
        Err(error) => (
            StatusCode::INTERNAL_SERVER_ERROR,
            format!("page failed to render: {error}"),
        )
            .into_response(),
    }
}

#[derive(rust_embed::Embed)]
#[folder = "labs/sheets/"]
struct Sheets;

/// A lab's sheet (Markdown under `labs/sheets/`) as HTML.
fn sheet(lab: &LabSpec) -> String {
    let Some(file) = lab
        .sheet
        .and_then(|name| Sheets::get(&format!("{name}.md")))
    else {
        return String::new();
    };
    let text = String::from_utf8_lossy(&file.data);
    let mut html = String::new();
    pulldown_cmark::html::push_html(&mut html, pulldown_cmark::Parser::new(&text));
    html
}

pub async fn home() -> Response {
    render(HomePage { groups: nav() })
}

/// Every homework task with its points and its state for this session (drawn by homework.js
/// from `/api/homework`).
pub async fn homework() -> Response {
    render(HomeworkPage)
}

/// The run the instructor shows the class, followed live.
pub async fn follow() -> Response {
    render(FollowPage)
}

/// The page of `lab`, by its kind.
pub async fn lab_page(lab: &'static LabSpec, state: AppState, session: Session) -> Response {
    match render_lab(lab, &state, &session).await {
        Ok(page) => page,
        Err(error) => error,
    }
}

async fn render_lab(
    lab: &'static LabSpec,
    state: &AppState,
    session: &Session,
) -> Result<Response, Response> {
    let sheet = sheet(lab);
    Ok(match lab.page {
        Page::PolicyGradient => render(PolicyGradientPage {
            lab,
            sheet,
            schemas: schemas_by_environment(lab, |kind, env| json!(kind.schema(env))),
            maps: map_rows(state, session).await?,
            algorithms: algorithm_choices(),
        }),
        Page::Gae(exact) => render(GaePage {
            lab,
            sheet,
            section: exact_section(exact, "gae-bias-lab", state, session).await?,
        }),
        Page::Exact(exact) => render(ExactPage {
            lab,
            sheet,
            section: exact_section(exact, "theory-lab", state, session).await?,
        }),
        Page::Run { student_expert } => {
            let maps = map_rows(state, session).await?;
            render(run_page(lab, sheet, maps, student_expert))
        }
        Page::Demonstrate => render(DemonstratePage {
            lab,
            sheet,
            maps: map_rows(state, session).await?,
        }),
        Page::Compare => render(ComparePage {
            lab,
            sheet,
            algorithms: algorithm_choices(),
        }),
        Page::Editor => render(EditorPage { lab, sheet }),
        Page::Recordings => render(RecordingsPage {
            lab,
            viewer: state
                .rerun
                .as_ref()
                .map(|r| r.viewer.clone())
                .unwrap_or_default(),
        }),
    })
}

/// {environment: {run kind: schema}} for a page that starts several kinds, or {environment:
/// schema} for a page of one.
fn schemas_by_environment(
    lab: &LabSpec,
    schema: impl Fn(&registry::RunKind, Environment) -> Value,
) -> String {
    let by_environment: serde_json::Map<String, Value> = Environment::ALL
        .iter()
        .map(|&env| {
            let value = match lab.run_kind() {
                Some(kind) => schema(kind, env),
                None => Value::Object(
                    lab.runs
                        .iter()
                        .filter(|kind| kind.algorithm.is_some())
                        .map(|kind| (kind.name.to_string(), schema(kind, env)))
                        .collect(),
                ),
            };
            (env.name().to_string(), value)
        })
        .collect();
    Value::Object(by_environment).to_string()
}

fn run_page(lab: &'static LabSpec, sheet: String, maps: String, student_expert: bool) -> RunPage {
    let student_schemas = if student_expert {
        let by_environment: serde_json::Map<String, Value> = Environment::ALL
            .iter()
            .map(|&env| {
                let schema = labs::imitation::student::schema(env == Environment::Gridworld);
                (env.name().to_string(), json!(schema))
            })
            .collect();
        Value::Object(by_environment).to_string()
    } else {
        String::new()
    };
    RunPage {
        lab,
        sheet,
        schemas: schemas_by_environment(lab, |kind, env| json!(kind.schema(env))),
        student_schemas,
        maps,
        default_map: lab.default_map(),
    }
}

async fn exact_section(
    exact: ExactLab,
    section_id: &'static str,
    state: &AppState,
    session: &Session,
) -> Result<ExactSection, Response> {
    let maps = if exact.needs_map() {
        map_rows(state, session).await?
    } else {
        String::new()
    };
    Ok(ExactSection {
        section_id,
        lab: exact.name(),
        endpoint: exact.endpoint(),
        schema: json!(exact.schema()).to_string(),
        maps,
        default_map: exact.default_map(),
        recorded: crate::runs::exact_recording::is_recorded(exact),
    })
}

/// Every map, shipped and saved, as {name: rows}, for a page's map chooser.
async fn map_rows(state: &AppState, session: &Session) -> Result<String, Response> {
    let (store, session) = (state.store.clone(), session.clone());
    let listed = tokio::task::spawn_blocking(move || super::api::maps::all_maps(&store, &session));
    let maps = match listed.await {
        Ok(Ok(maps)) => maps,
        Ok(Err(error)) => return Err(super::api::ApiError::from(error).into_response()),
        Err(stopped) => {
            let error = format!("listing the maps stopped: {stopped}");
            return Err((StatusCode::INTERNAL_SERVER_ERROR, error).into_response());
        }
    };
    let rows: serde_json::Map<String, Value> = maps
        .into_iter()
        .map(|m| {
            (
                m["name"].as_str().unwrap_or_default().to_string(),
                m["rows"].clone(),
            )
        })
        .collect();
    Ok(Value::Object(rows).to_string())
}
