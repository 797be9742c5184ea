//! Every run as one Rerun recording: application `policylab`, recording id = the run id, teed
//! to `<data dir>/recordings/<id>.rrd` and, when the server hosts one, to its gRPC proxy.
//!
//! Entities (stable, for graders' scripts), all named by what the job declares:
//! `train/<scalar>` for every declared scalar, on the `step` (the job's progress) and `update`
//! timelines; `log/params` text entries for live parameter changes, the job's log lines and
//! the run's end; `<view>` for each declared view: a CartPole as `<view>/cart` and
//! `<view>/pole`, a gridworld's layers as `<view>/value`, `<view>/visits`, `<view>/reward`
//! tensors and `<view>/policy` arrows, the animated agent as `<view>/agent`. Animation frames
//! are on the `frame` timeline and also at the latest update.
//! Logging happens on the run's own threads; the recording stream's time is per thread.

mod blueprint;

use labs::env::gridworld::GridMap;
use labs::job::JobOutline;
use labs::job::{GridLayers, ScalarSpec, StepReport, View, named_scalars};
use rerun::{RecordingStream, RecordingStreamBuilder};
use serde_json::Value;
use std::path::{Path, PathBuf};

pub const APPLICATION_ID: &str = "policylab";

/// Series colours, cycled over the scalars.
const PALETTE: [[u8; 3]; 5] = [
    [11, 98, 164],
    [209, 73, 91],
    [46, 147, 60],
    [237, 174, 73],
    [106, 76, 147],
];

/// Where recordings go and whether a live proxy takes them too.
#[derive(Debug, Clone)]
pub struct RecordingTarget {
    pub directory: PathBuf,
    /// `rerun+http://HOST:PORT/proxy`, or None when no proxy is hosted.
    pub proxy_url: Option<String>,
}

/// Why a recording could not be opened: the server's side, never the run's.
#[derive(Debug, thiserror::Error)]
pub enum RecordingError {
    #[error("cannot create {path}: {source}")]
    Directory {
        path: String,
        source: std::io::Error,
    },
    #[error("recording file {path}: {reason}")]
    File { path: String, reason: String },
    #[error("proxy address {url}: {reason}")]
    ProxyAddress { url: String, reason: String },
    #[error("recording: {0}")]
    Stream(String),
}

impl RecordingTarget {
    pub fn path_of(&self, run_id: &str) -> PathBuf {
        self.directory.join(format!("{run_id}.rrd"))
    }

    pub fn start(&self, run: &RunDescription) -> Result<Recorder, RecordingError> {
        std::fs::create_dir_all(&self.directory).map_err(|source| RecordingError::Directory {
            path: self.directory.display().to_string(),
            source,
        })?;
        let sinks = Sinks {
            path: &self.path_of(run.id),
            proxy_url: self.proxy_url.as_deref(),
        };
        Recorder::start(sinks, run)
    }
}

/// What a recording says about its run: the id, the name viewers show, the configuration,
/// what its job reports, and the map a gridworld's views are drawn on.
pub struct RunDescription<'a> {
    pub id: &'a str,
    pub name: &'a str,
    pub config: &'a Value,
    pub outline: &'a JobOutline,
    pub grid: Option<&'a GridMap>,
}

/// Where one recording goes: a file and, if given, a gRPC proxy.
pub struct Sinks<'a> {
    pub path: &'a Path,
    pub proxy_url: Option<&'a str>,
}

/// Rows and columns of a gridworld, and the cell of each state.
#[derive(Clone)]
struct GridGeometry {
    rows: usize,
    cols: usize,
    positions: Vec<(usize, usize)>,
}

#[derive(Clone)]
pub struct Recorder {
    stream: RecordingStream,
    grid: Option<GridGeometry>,
}

impl Recorder {
    /// Opens the recording of a run and logs what never changes: its configuration, the series
    /// styles and the layout built from what the job declares.
    pub fn start(sinks: Sinks, run: &RunDescription) -> Result<Recorder, RecordingError> {
        let file = rerun::sink::FileSink::new(sinks.path).map_err(|e| RecordingError::File {
            path: sinks.path.display().to_string(),
            reason: e.to_string(),
        })?;
        let mut all: Vec<Box<dyn rerun::sink::LogSink>> = vec![Box::new(file)];
        if let Some(url) = sinks.proxy_url {
            let uri: rerun::external::re_uri::ProxyUri =
                url.parse().map_err(|e: rerun::external::re_uri::Error| {
                    RecordingError::ProxyAddress {
                        url: url.to_string(),
                        reason: e.to_string(),
                    }
                })?;
            all.push(Box::new(rerun::sink::GrpcSink::new(uri)));
        }
        let stream = RecordingStreamBuilder::new(APPLICATION_ID)
            .recording_id(run.id)
            .recording_name(run.name)
            .set_sinks(all)
            .map_err(|e| RecordingError::Stream(e.to_string()))?;
        let grid = run.grid.map(|map| {
            let layout = labs::env::gridworld::GridLayout::new(map.clone());
            GridGeometry {
                rows: map.height,
                cols: map.width,
                positions: layout.positions,
            }
        });
        let recorder = Recorder { stream, grid };
        recorder
            .log_static(run.name, run.config, run.outline)
            .map_err(|e| RecordingError::Stream(e.to_string()))?;
        Ok(recorder)
    }

    fn log_static(
        &self,
        name: &str,
        config: &Value,
        outline: &JobOutline,
    ) -> rerun::RecordingStreamResult<()> {
        // With an explicit recording id the builder sends no recording info: name it here.
        self.stream.send_recording_name(name)?;
        let text = serde_json::to_string_pretty(config).expect("configurations serialise");
        self.stream.send_property(
            "configuration",
            &rerun::TextDocument::new(text).with_media_type(rerun::MediaType::markdown()),
        )?;
        self.stream.send_property(
            "version",
            &rerun::TextDocument::new(env!("CARGO_PKG_VERSION")),
        )?;
        for (i, scalar) in outline.scalars.iter().enumerate() {
            let [r, g, b] = PALETTE[i % PALETTE.len()];
            let style = rerun::SeriesLines::new()
                .with_names([scalar.label])
                .with_colors([rerun::Color::from_rgb(r, g, b)]);
            self.stream
                .log_static(format!("train/{}", scalar.name), &style)?;
        }
        blueprint::for_job(outline).send(
            &self.stream,
            rerun::blueprint::BlueprintActivation {
                make_active: true,
                make_default: true,
            },
        )
    }

    /// One step: every declared scalar at its update and progress, and the views it updated.
    pub fn log_step(&self, update: u64, step: &StepReport, scalars: &[ScalarSpec]) {
        self.stream.set_time_sequence("update", update as i64);
        self.stream.set_time_sequence("step", step.progress as i64);
        for (name, value) in named_scalars(scalars, &step.scalars) {
            let _ = self
                .stream
                .log(format!("train/{name}"), &rerun::Scalars::new([value]));
        }
        for (name, view) in &step.views {
            self.log_view(name, view);
        }
    }

    /// A text entry, on the update timeline: parameter changes and how the run ended.
    pub fn log_text(&self, update: u64, text: &str) {
        self.stream.set_time_sequence("update", update as i64);
        let _ = self.stream.log(
            "log/params",
            &rerun::TextLog::new(text).with_level(rerun::TextLogLevel::INFO),
        );
    }

    /// One animation frame, on the `frame` timeline and at the latest update, so the view
    /// shows the environment whichever timeline the viewer follows.
    pub fn log_frame(&self, frame: u64, update: u64, name: &str, view: &View) {
        self.stream.set_time_sequence("frame", frame as i64);
        self.stream.set_time_sequence("update", update as i64);
        self.log_view(name, view);
    }

    fn log_view(&self, name: &str, view: &View) {
        match view {
            View::CartPole { state } => self.log_cartpole(name, *state),
            View::Grid(layers) => self.log_grid(name, layers),
            View::Agent { state } => {
                if let Some(grid) = &self.grid {
                    let (r, c) = grid.positions[*state];
                    let agent =
                        rerun::Points2D::new([(c as f32 + 0.5, r as f32 + 0.5)]).with_radii([0.2]);
                    let _ = self.stream.log(format!("{name}/agent"), &agent);
                }
            }
            View::Histogram { counts, .. } => {
                let _ = self.stream.log(
                    format!("{name}/counts"),
                    &rerun::BarChart::new(counts.clone()),
                );
            }
            View::Table { columns, rows } => {
                let text = std::iter::once(columns.join(" | "))
                    .chain(rows.iter().map(|row| {
                        row.iter()
                            .map(f64::to_string)
                            .collect::<Vec<_>>()
                            .join(" | ")
                    }))
                    .collect::<Vec<_>>()
                    .join("\n");
                let _ = self
                    .stream
                    .log(name.to_string(), &rerun::TextDocument::new(text));
            }
        }
    }

    /// CartPole: the cart as a box, the pole as a line, in metres.
    fn log_cartpole(&self, name: &str, state: [f64; 4]) {
        let [x, _, theta, _] = state;
        let cart = rerun::Boxes2D::from_centers_and_sizes([(x as f32, 0.0)], [(0.5, 0.3)]);
        let tip = (x + theta.sin()) as f32;
        let pole =
            rerun::LineStrips2D::new([[(x as f32, 0.15), (tip, (0.15 + theta.cos()) as f32)]]);
        let _ = self.stream.log(format!("{name}/cart"), &cart);
        let _ = self.stream.log(format!("{name}/pole"), &pole);
    }

    /// Gridworld layers as row x column tensors (walls are NaN), the policy as one arrow per
    /// cell, its mean move.
    fn log_grid(&self, name: &str, layers: &GridLayers) {
        let Some(grid) = &self.grid else { return };
        let tensor = |per_state: &[f64]| {
            let mut cells = vec![f32::NAN; grid.rows * grid.cols];
            for (&(r, c), &v) in grid.positions.iter().zip(per_state) {
                cells[r * grid.cols + c] = v as f32;
            }
            rerun::Tensor::new(rerun::datatypes::TensorData::new(
                vec![grid.rows as u64, grid.cols as u64],
                rerun::datatypes::TensorBuffer::F32(cells.into()),
            ))
        };
        let layer_names = [
            ("value", &layers.values),
            ("visits", &layers.visits),
            ("reward", &layers.reward),
        ];
        for (layer, values) in layer_names {
            if let Some(values) = values {
                let _ = self.stream.log(format!("{name}/{layer}"), &tensor(values));
            }
        }
        if let Some(policy) = &layers.policy {
            let (origins, vectors): (Vec<_>, Vec<_>) = grid
                .positions
                .iter()
                .zip(policy)
                .map(|(&(r, c), probs)| ((c as f32 + 0.5, r as f32 + 0.5), mean_move(probs)))
                .unzip();
            let arrows = rerun::Arrows2D::from_vectors(vectors).with_origins(origins);
            let _ = self.stream.log(format!("{name}/policy"), &arrows);
        }
    }

    /// Writes everything out and closes the file, so it is complete when the run is over.
    pub fn finish(self) {
        let _ = self.stream.flush_blocking();
        self.stream.disconnect();
    }
}

/// Column and row change of each action (up, right, down, left), for drawing the policy.
const ARROW_DIRECTIONS: [(f32, f32); 4] = [(0.0, -1.0), (1.0, 0.0), (0.0, 1.0), (-1.0, 0.0)];

/// The expected move of a cell's action probabilities, scaled to stay inside the cell.
fn mean_move(probs: &[f64]) -> (f32, f32) {
    probs
        .iter()
        .zip(ARROW_DIRECTIONS)
        .fold((0.0, 0.0), |(x, y), (&p, (dx, dy))| {
            (x + p as f32 * dx * 0.45, y + p as f32 * dy * 0.45)
        })
}

impl RecordingTarget {
    /// A whole recording at once, for work that happened outside a run (a DAgger session with
    /// a person as the expert, recorded when its last round is done): one step per report.
    pub fn record_all(
        &self,
        run: &RunDescription,
        steps: &[labs::job::StepReport],
    ) -> Result<(), RecordingError> {
        let recorder = self.start(run)?;
        for (index, step) in steps.iter().enumerate() {
            recorder.log_step(index as u64 + 1, step, &run.outline.scalars);
        }
        recorder.finish();
        Ok(())
    }
}

pub fn recordings_dir(data_dir: &Path) -> PathBuf {
    data_dir.join("recordings")
}
