//! Every run as one Rerun recording: application `policylab`, recording id = the run id, teed
//! to `<data dir>/recordings/<id>.rrd` and, when the server hosts one, to its gRPC proxy.
//!
//! Entities (stable, for graders' scripts):
//! `train/<name>` for every `SCALAR_NAMES` figure, on the `step` (env steps) and `update` timelines;
//! `log/params` text entries for live parameter changes and the run's end;
//! `env/cartpole/cart` and `env/cartpole/pole` for the animated CartPole, on the `frame` timeline;
//! `env/grid/value`, `env/grid/visits` tensors and `env/grid/policy` arrows per update.
//! Logging happens on the run's own threads; the recording stream's time is per thread.

use labs::pg::trainer::{SCALAR_NAMES, UpdateReport};
use rerun::{RecordingStream, RecordingStreamBuilder};
use serde_json::Value;
use std::path::{Path, PathBuf};

pub const APPLICATION_ID: &str = "policylab";

/// Series colours, cycled over the metrics.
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

impl RecordingTarget {
    pub fn path_of(&self, run_id: &str) -> PathBuf {
        self.directory.join(format!("{run_id}.rrd"))
    }

    pub fn start(&self, run_id: &str, name: &str, config: &Value) -> Result<Recorder, String> {
        std::fs::create_dir_all(&self.directory)
            .map_err(|e| format!("cannot create {}: {e}", self.directory.display()))?;
        Recorder::start(
            &self.path_of(run_id),
            self.proxy_url.as_deref(),
            run_id,
            name,
            config,
        )
    }
}

#[derive(Clone)]
pub struct Recorder {
    stream: RecordingStream,
}

impl Recorder {
    /// Opens the recording of a run and logs what never changes: its configuration, the series
    /// styles and the default layout.
    /// Records to the file at `path` and, if given, to the gRPC proxy at `proxy_url`.
    pub fn start(
        path: &Path,
        proxy_url: Option<&str>,
        run_id: &str,
        name: &str,
        config: &Value,
    ) -> Result<Recorder, String> {
        let file = rerun::sink::FileSink::new(path)
            .map_err(|e| format!("recording file {}: {e}", path.display()))?;
        let mut sinks: Vec<Box<dyn rerun::sink::LogSink>> = vec![Box::new(file)];
        if let Some(url) = proxy_url {
            let uri = url
                .parse()
                .map_err(|e| format!("proxy address {url}: {e}"))?;
            sinks.push(Box::new(rerun::sink::GrpcSink::new(uri)));
        }
        let stream = RecordingStreamBuilder::new(APPLICATION_ID)
            .recording_id(run_id)
            .recording_name(name)
            .set_sinks(sinks)
            .map_err(|e| format!("recording: {e}"))?;
        let recorder = Recorder { stream };
        recorder
            .log_static(name, config)
            .map_err(|e| format!("recording: {e}"))?;
        Ok(recorder)
    }

    fn log_static(&self, name: &str, config: &Value) -> rerun::RecordingStreamResult<()> {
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
        for (i, name) in SCALAR_NAMES.iter().enumerate() {
            let [r, g, b] = PALETTE[i % PALETTE.len()];
            let style = rerun::SeriesLines::new()
                .with_names([*name])
                .with_colors([rerun::Color::from_rgb(r, g, b)]);
            self.stream.log_static(format!("train/{name}"), &style)?;
        }
        default_blueprint().send(
            &self.stream,
            rerun::blueprint::BlueprintActivation {
                make_active: true,
                make_default: true,
            },
        )
    }

    /// Every metric of one update, at its env step and update number.
    pub fn log_update(&self, report: &UpdateReport) {
        self.stream
            .set_time_sequence("update", report.update as i64);
        self.stream
            .set_time_sequence("step", report.env_steps as i64);
        for (name, value) in SCALAR_NAMES.iter().zip(report.scalars()) {
            if let Some(value) = value {
                let _ = self
                    .stream
                    .log(format!("train/{name}"), &rerun::Scalars::new([value]));
            }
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

    /// One animation frame of CartPole: the cart as a box, the pole as a line, in metres.
    pub fn log_cartpole_frame(&self, frame: u64, state: [f64; 4]) {
        let [x, _, theta, _] = state;
        self.stream.set_time_sequence("frame", frame as i64);
        let cart = rerun::Boxes2D::from_centers_and_sizes([(x as f32, 0.0)], [(0.5, 0.3)]);
        let tip = (x + theta.sin()) as f32;
        let pole =
            rerun::LineStrips2D::new([[(x as f32, 0.15), (tip, (0.15 + theta.cos()) as f32)]]);
        let _ = self.stream.log("env/cartpole/cart", &cart);
        let _ = self.stream.log("env/cartpole/pole", &pole);
    }

    /// The gridworld after an update: values and visit counts as row x column tensors (walls are
    /// NaN), the policy as one arrow per cell, its mean move.
    pub fn log_grid(&self, update: u64, grid: &GridPicture) {
        self.stream.set_time_sequence("update", update as i64);
        let tensor = |values: &[f32]| {
            rerun::Tensor::new(rerun::datatypes::TensorData::new(
                vec![grid.rows as u64, grid.cols as u64],
                rerun::datatypes::TensorBuffer::F32(values.to_vec().into()),
            ))
        };
        let _ = self.stream.log("env/grid/value", &tensor(&grid.values));
        let _ = self.stream.log("env/grid/visits", &tensor(&grid.visits));
        let arrows = rerun::Arrows2D::from_vectors(grid.arrows.iter().map(|a| (a.2, a.3)))
            .with_origins(grid.arrows.iter().map(|a| (a.0, a.1)));
        let _ = self.stream.log("env/grid/policy", &arrows);
    }

    /// Writes everything out and closes the file, so it is complete when the run is over.
    pub fn finish(self) {
        let _ = self.stream.flush_blocking();
        self.stream.disconnect();
    }
}

/// A gridworld as pictures: per-cell values and visit counts (NaN on walls), and per-cell
/// policy arrows as (x, y, dx, dy).
pub struct GridPicture {
    pub rows: usize,
    pub cols: usize,
    pub values: Vec<f32>,
    pub visits: Vec<f32>,
    pub arrows: Vec<(f32, f32, f32, f32)>,
}

fn default_blueprint() -> rerun::blueprint::Blueprint {
    use rerun::blueprint::{
        Blueprint, Grid, Horizontal, Spatial2DView, TensorView, TextLogView, TimeSeriesView,
        Vertical,
    };
    let series = |name: &str, metrics: &[&str]| {
        TimeSeriesView::new(name).with_contents(metrics.iter().map(|m| format!("/train/{m}")))
    };
    let charts = Grid::new(vec![
        series("return", &["return"]).into(),
        series("episode length", &["episode_length"]).into(),
        series("KL divergence", &["approx_kl", "kl"]).into(),
        series("clip fraction", &["clip_fraction"]).into(),
        series("entropy", &["entropy"]).into(),
        series("losses", &["policy_loss", "value_loss"]).into(),
        series("explained variance", &["explained_variance"]).into(),
        series(
            "coefficients",
            &["clip_eps", "beta", "step_size", "learning_rate"],
        )
        .into(),
    ]);
    let environment = Vertical::new(vec![
        Spatial2DView::new("environment").with_origin("/env").into(),
        TensorView::new("gridworld values")
            .with_origin("/env/grid/value")
            .into(),
        TextLogView::new("parameter changes")
            .with_origin("/log")
            .into(),
    ]);
    Blueprint::new(Horizontal::new(vec![charts.into(), environment.into()]))
}

pub fn recordings_dir(data_dir: &Path) -> PathBuf {
    data_dir.join("recordings")
}
