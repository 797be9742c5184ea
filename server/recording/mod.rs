//! Every run as one Rerun recording: application `policylab`, recording id = the run id, teed
//! to `<data dir>/recordings/<id>.rrd` and, when the server hosts one, to its gRPC proxy.
//!
//! Entities (stable, for graders' scripts), all named by what the job declares:
//! `train/<scalar>` for every declared scalar, on the `step` (the job's progress) and `update`
//! timelines; `log/params` text entries for live parameter changes, the job's log lines and
//! the run's end; `<view>` for each declared view: a CartPole as `<view>/cart` and
//! `<view>/pole` (a clone's replays on the `replay` timeline, the moment one leaves the
//! demonstrated states in `log/<view>`); a gridworld as `<view>/map` and `<view>/landmarks`
//! (start, goals, pits), its heatmap layers as `<view>/value`, `<view>/visits`,
//! `<view>/reward` tensors with their colour-mapped `<view>/<layer>/image`, `<view>/policy`
//! arrows, framed states as `<view>/<what they are>` (`labelled`, `undemonstrated`), the
//! animated agent as `<view>/agent`. Animation frames are on the `frame` timeline and also at
//! the latest update.
//! Logging happens on the run's own threads; the recording stream's time is per thread.

mod blueprint;
mod cartpole;
mod colormap;
mod grid;

use grid::GridPicture;
use labs::env::gridworld::GridMap;
use labs::job::JobOutline;
use labs::job::{GridLayers, ScalarSpec, StepReport, View, ViewKind, ViewSpec, named_scalars};
use re_sdk::{RecordingStream, RecordingStreamBuilder};
use re_sdk_types::archetypes::{Scalars, SeriesLines, TextDocument, TextLog};
use re_sdk_types::components::{Color, MediaType, TextLogLevel};
use serde_json::Value;
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::Mutex;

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

#[derive(Clone)]
pub struct Recorder {
    stream: RecordingStream,
    grid: Option<GridPicture>,
    views: Vec<ViewSpec>,
}

impl Recorder {
    /// Opens the recording of a run and logs what never changes: its configuration, the series
    /// styles and the layout built from what the job declares.
    pub fn start(sinks: Sinks, run: &RunDescription) -> Result<Recorder, RecordingError> {
        let file = re_sdk::sink::FileSink::new(sinks.path).map_err(|e| RecordingError::File {
            path: sinks.path.display().to_string(),
            reason: e.to_string(),
        })?;
        let mut all: Vec<Box<dyn re_sdk::sink::LogSink>> = vec![Box::new(file)];
        if let Some(url) = sinks.proxy_url {
            let uri: re_sdk::external::re_uri::ProxyUri =
                url.parse().map_err(|e: re_sdk::external::re_uri::Error| {
                    RecordingError::ProxyAddress {
                        url: url.to_string(),
                        reason: e.to_string(),
                    }
                })?;
            all.push(Box::new(re_sdk::sink::GrpcSink::new(uri)));
        }
        let stream = RecordingStreamBuilder::new(APPLICATION_ID)
            .recording_id(run.id)
            .recording_name(run.name)
            .set_sinks(all)
            .map_err(|e| RecordingError::Stream(e.to_string()))?;
        let recorder = Recorder {
            stream,
            grid: run.grid.map(GridPicture::of),
            views: run.outline.views.clone(),
        };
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
    ) -> re_sdk::RecordingStreamResult<()> {
        // With an explicit recording id the builder sends no recording info: name it here.
        self.stream.send_recording_name(name)?;
        let text = serde_json::to_string_pretty(config).expect("configurations serialise");
        self.stream.send_property(
            "configuration",
            &TextDocument::new(text).with_media_type(MediaType::markdown()),
        )?;
        self.stream
            .send_property("version", &TextDocument::new(env!("CARGO_PKG_VERSION")))?;
        for (i, scalar) in outline.scalars.iter().enumerate() {
            let [r, g, b] = PALETTE[i % PALETTE.len()];
            let style = SeriesLines::new()
                .with_names([scalar.label])
                .with_colors([Color::from_rgb(r, g, b)]);
            self.stream
                .log_static(format!("train/{}", scalar.name), &style)?;
        }
        // What is drawn before the first step is at update 0: a gridworld's agent on the
        // start, a CartPole at rest.
        self.stream.set_time_sequence("update", 0);
        self.stream.set_time_sequence("step", 0);
        for view in &outline.views {
            match (view.kind, &self.grid) {
                (ViewKind::Grid(layers), Some(grid)) => {
                    grid.log_ground(&self.stream, view.name, layers)?
                }
                (ViewKind::CartPole, _) => cartpole::log_frame(&self.stream, view.name, [0.0; 4])?,
                (ViewKind::Grid(_) | ViewKind::CartPoleReplays, _) => {}
            }
        }
        blueprint::for_job(outline).send(
            &self.stream,
            re_sdk::blueprint::BlueprintActivation {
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
                .log(format!("train/{name}"), &Scalars::new([value]));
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
            &TextLog::new(text).with_level(TextLogLevel::INFO),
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
        let logged = match (view, &self.grid) {
            (View::CartPole { state }, _) => cartpole::log_frame(&self.stream, name, *state),
            (View::CartPoleReplays { replays }, _) => {
                cartpole::log_replays(&self.stream, name, replays)
            }
            (View::Grid(layers), _) if layers.rows.is_some() => {
                self.log_on_another_map(name, layers)
            }
            (View::Grid(layers), Some(grid)) => {
                let declared = self.declared(name).map_or(&[][..], ViewSpec::grid_layers);
                grid.log_layers(&self.stream, name, declared, layers)
            }
            (View::Agent { state }, Some(grid)) => grid.log_agent(&self.stream, name, *state),
            (View::Grid(_) | View::Agent { .. }, None) => Ok(()),
        };
        // A view the recording could not take costs the recording that view, never the run.
        let _ = logged;
    }

    /// Layers on a map other than the run's (a changed map the result is taken to): that map
    /// becomes the view's ground, in place of the run's.
    fn log_on_another_map(
        &self,
        name: &str,
        layers: &GridLayers,
    ) -> re_sdk::RecordingStreamResult<()> {
        let rows = layers.rows.as_deref().unwrap_or_default().join("\n");
        let Ok(map) = GridMap::parse(&rows) else {
            return Ok(());
        };
        let picture = GridPicture::of(&map);
        let declared = self.declared(name).map_or(&[][..], ViewSpec::grid_layers);
        picture.log_ground(&self.stream, name, declared)?;
        picture.log_layers(&self.stream, name, declared, layers)
    }

    fn declared(&self, name: &str) -> Option<&ViewSpec> {
        self.views.iter().find(|v| v.name == name)
    }

    /// Writes out what has been logged, waiting at most `timeout` for it (a slow live viewer
    /// must not hold the run up), so that the file's size counts everything logged so far.
    pub fn write_out(&self, timeout: std::time::Duration) {
        let _ = self.stream.flush_with_timeout(timeout);
    }

    /// Writes everything out and closes the file, so it is complete when the run is over.
    pub fn finish(self) {
        let _ = self.stream.flush_blocking();
        self.stream.disconnect();
    }
}

/// Recordings kept open between requests, by recording id: a DAgger session with a person as
/// the expert streams one step per labelled round, as its rounds end.
#[derive(Default)]
pub struct OpenRecordings(Mutex<HashMap<String, Recorder>>);

impl OpenRecordings {
    pub fn get(&self, id: &str) -> Option<Recorder> {
        self.0
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .get(id)
            .cloned()
    }

    pub fn keep(&self, id: &str, recorder: Recorder) {
        let mut recordings = self.0.lock().unwrap_or_else(|e| e.into_inner());
        recordings.insert(id.to_string(), recorder);
    }

    /// Finishes the recording `id`, if it is open.
    pub fn finish(&self, id: &str) {
        let taken = self.0.lock().unwrap_or_else(|e| e.into_inner()).remove(id);
        if let Some(recorder) = taken {
            recorder.finish();
        }
    }

    /// Finishes every open recording, when the server stops.
    pub fn finish_all(&self) {
        let all = std::mem::take(&mut *self.0.lock().unwrap_or_else(|e| e.into_inner()));
        for recorder in all.into_values() {
            recorder.finish();
        }
    }
}

impl RecordingTarget {
    /// A whole recording at once, for work that is over when it is recorded (an exact lab's
    /// answer): one step per report, with its log lines.
    pub fn record_all(
        &self,
        run: &RunDescription,
        steps: &[StepReport],
    ) -> Result<(), RecordingError> {
        let recorder = self.start(run)?;
        for (index, step) in steps.iter().enumerate() {
            let update = index as u64 + 1;
            recorder.log_step(update, step, &run.outline.scalars);
            for line in &step.logs {
                recorder.log_text(update, line);
            }
        }
        recorder.finish();
        Ok(())
    }
}

pub fn recordings_dir(data_dir: &Path) -> PathBuf {
    data_dir.join("recordings")
}
