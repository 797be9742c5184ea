//! A gridworld view in Rerun, drawn as the lab page draws it (static/js/grid_view.js): the map
//! with its walls, each heatmap layer as a colour-mapped image (its numbers kept beside it as a
//! tensor, for hovering in the dataframe and for graders' scripts), the policy's arrows, the
//! framed states, the start, goals and pits, and the animated agent. One cell is one unit, so
//! a cell's centre is (column + 0.5, row + 0.5) in the image's own coordinates.

use super::colormap::Scale;
use labs::env::gridworld::{Cell, GridLayout, GridMap};
use labs::job::{GridLayer, GridLayers};
use re_sdk::RecordingStream;
use re_sdk_types::archetypes::{Arrows2D, Boxes2D, Image, Points2D, Tensor};
use re_sdk_types::components::Color;
use re_sdk_types::datatypes;

const WALL: [u8; 3] = [0x33, 0x33, 0x33];
const FLOOR: [u8; 3] = [0xdd, 0xdd, 0xdd];
/// Okabe and Ito's orange and vermillion, as on the page.
const FRAME: [u8; 3] = [0xe6, 0x9f, 0x00];
const AGENT: [u8; 3] = [0xd5, 0x5e, 0x00];
const ARROW: [u8; 3] = [0xff, 0xff, 0xff];

/// Bottom to top: the map, a heatmap, the arrows, the frames, the labels, the agent.
const MAP_ORDER: f32 = 0.0;
const HEATMAP_ORDER: f32 = 1.0;
const POLICY_ORDER: f32 = 2.0;
const FRAMED_ORDER: f32 = 3.0;
const LANDMARK_ORDER: f32 = 4.0;
const AGENT_ORDER: f32 = 5.0;

/// Column and row change of each action (up, right, down, left).
const ARROW_DIRECTIONS: [(f32, f32); 4] = [(0.0, -1.0), (1.0, 0.0), (0.0, 1.0), (-1.0, 0.0)];
/// An arrow of probability 1 reaches this far from the centre: it stays inside its cell.
const ARROW_REACH: f32 = 0.45;

/// The entity under a view that a heatmap layer's numbers are logged to (`<view>/value`, ...);
/// its image is `<view>/<layer>/image`.
pub fn heatmap_entity(layer: GridLayer) -> Option<&'static str> {
    match layer {
        GridLayer::Values => Some("value"),
        GridLayer::Visits => Some("visits"),
        GridLayer::Reward => Some("reward"),
        GridLayer::Policy | GridLayer::Framed(_) | GridLayer::Agent => None,
    }
}

/// The entities under a view that a layer is drawn as, in the 2D view.
pub fn drawn_entities(layer: GridLayer) -> Vec<String> {
    match layer {
        GridLayer::Values | GridLayer::Visits | GridLayer::Reward => {
            vec![format!(
                "{}/image",
                heatmap_entity(layer).unwrap_or_default()
            )]
        }
        GridLayer::Policy => vec!["policy".into()],
        GridLayer::Framed(what) => vec![what.into()],
        GridLayer::Agent => vec!["agent".into()],
    }
}

/// What every gridworld view draws beneath its layers: the map and its landmarks.
pub const GROUND: [&str; 2] = ["map", "landmarks"];

/// A map's geometry, kept by the recorder for every view drawn on it.
#[derive(Clone)]
pub struct GridPicture {
    map: GridMap,
    positions: Vec<(usize, usize)>,
}

impl GridPicture {
    pub fn of(map: &GridMap) -> GridPicture {
        GridPicture {
            map: map.clone(),
            positions: GridLayout::new(map.clone()).positions,
        }
    }

    fn centre(&self, state: usize) -> Option<(f32, f32)> {
        let &(r, c) = self.positions.get(state)?;
        Some((c as f32 + 0.5, r as f32 + 0.5))
    }

    fn cell(&self, state: usize) -> Option<Cell> {
        let &(r, c) = self.positions.get(state)?;
        self.map.cells.get(r * self.map.width + c).copied()
    }

    /// An RGB image of the map, walls dark, with `colour_of(state)` in each state's cell.
    fn image(&self, colour_of: impl Fn(usize) -> [u8; 3]) -> Image {
        let (width, height) = (self.map.width, self.map.height);
        let mut pixels: Vec<[u8; 3]> = self
            .map
            .cells
            .iter()
            .map(|&cell| if cell == Cell::Wall { WALL } else { FLOOR })
            .collect();
        for (state, &(r, c)) in self.positions.iter().enumerate() {
            pixels[r * width + c] = colour_of(state);
        }
        Image::from_rgb24(pixels.concat(), [width as u32, height as u32])
    }

    /// The map itself and its start, goals and pits, once: they never change; the agent, when
    /// the view has one, stands on the start until it moves.
    pub fn log_ground(
        &self,
        stream: &RecordingStream,
        view: &str,
        declared: &[GridLayer],
    ) -> re_sdk::RecordingStreamResult<()> {
        let map = self.image(|_| FLOOR).with_draw_order(MAP_ORDER);
        stream.log_static(format!("{view}/map"), &map)?;
        let landmarks: Vec<((f32, f32), &str)> = (0..self.positions.len())
            .filter_map(|s| {
                let label = match self.cell(s)? {
                    Cell::Start => "start",
                    Cell::Goal => "goal",
                    Cell::Pit => "pit",
                    Cell::Floor | Cell::Wall => return None,
                };
                Some((self.centre(s)?, label))
            })
            .collect();
        let (centres, labels): (Vec<_>, Vec<_>) = landmarks.into_iter().unzip();
        let points = Points2D::new(centres)
            .with_labels(labels)
            .with_radii([0.06])
            .with_colors([Color::from_rgb(255, 255, 255)])
            .with_draw_order(LANDMARK_ORDER);
        stream.log_static(format!("{view}/landmarks"), &points)?;
        let start = (0..self.positions.len()).find(|&s| self.cell(s) == Some(Cell::Start));
        match start {
            Some(start) if declared.contains(&GridLayer::Agent) => {
                self.log_agent(stream, view, start)
            }
            _ => Ok(()),
        }
    }

    /// One step's layers: what is None was not updated and keeps its last picture.
    pub fn log_layers(
        &self,
        stream: &RecordingStream,
        view: &str,
        declared: &[GridLayer],
        layers: &GridLayers,
    ) -> re_sdk::RecordingStreamResult<()> {
        let heatmaps = [
            (GridLayer::Values, &layers.values),
            (GridLayer::Visits, &layers.visits),
            (GridLayer::Reward, &layers.reward),
        ];
        for (layer, values) in heatmaps {
            if let (Some(values), Some(entity)) = (values, heatmap_entity(layer)) {
                let path = format!("{view}/{entity}");
                stream.log(path.as_str(), &self.tensor(values))?;
                let scale = Scale::of(values, layer == GridLayer::Reward);
                let image = self
                    .image(|s| values.get(s).map_or(FLOOR, |&v| scale.colour(v)))
                    .with_draw_order(HEATMAP_ORDER);
                stream.log(format!("{path}/image"), &image)?;
            }
        }
        if let Some(policy) = &layers.policy {
            stream.log(format!("{view}/policy"), &self.arrows(policy))?;
        }
        for what in declared.iter().filter_map(|layer| match layer {
            GridLayer::Framed(what) => Some(*what),
            _ => None,
        }) {
            stream.log(format!("{view}/{what}"), &self.frames(&layers.highlighted))?;
        }
        Ok(())
    }

    /// Where the animated agent stands.
    pub fn log_agent(
        &self,
        stream: &RecordingStream,
        view: &str,
        state: usize,
    ) -> re_sdk::RecordingStreamResult<()> {
        let Some(centre) = self.centre(state) else {
            return Ok(());
        };
        let [r, g, b] = AGENT;
        let agent = Points2D::new([centre])
            .with_radii([0.18])
            .with_colors([Color::from_rgb(r, g, b)])
            .with_draw_order(AGENT_ORDER);
        stream.log(format!("{view}/agent"), &agent)
    }

    /// A layer's numbers as a rows x columns tensor, NaN on the walls.
    fn tensor(&self, per_state: &[f64]) -> Tensor {
        let (rows, cols) = (self.map.height, self.map.width);
        let mut cells = vec![f32::NAN; rows * cols];
        for (&(r, c), &v) in self.positions.iter().zip(per_state) {
            cells[r * cols + c] = v as f32;
        }
        Tensor::new(datatypes::TensorData::new(
            vec![rows as u64, cols as u64],
            datatypes::TensorBuffer::F32(cells.into()),
        ))
    }

    /// An arrow per action, as long as its probability; none on a goal or a pit, where the
    /// episode is over.
    fn arrows(&self, policy: &[Vec<f64>]) -> Arrows2D {
        let (origins, vectors): (Vec<_>, Vec<_>) = policy
            .iter()
            .enumerate()
            .filter(|&(s, _)| !matches!(self.cell(s), Some(Cell::Goal | Cell::Pit)))
            .filter_map(|(s, probs)| Some((self.centre(s)?, probs)))
            .flat_map(|(centre, probs)| {
                probs
                    .iter()
                    .zip(ARROW_DIRECTIONS)
                    .filter(|&(&p, _)| p > 0.01)
                    .map(move |(&p, (dx, dy))| {
                        let reach = p as f32 * ARROW_REACH;
                        (centre, (dx * reach, dy * reach))
                    })
            })
            .unzip();
        let [r, g, b] = ARROW;
        Arrows2D::from_vectors(vectors)
            .with_origins(origins)
            .with_radii([0.05])
            .with_colors([Color::from_rgb(r, g, b)])
            .with_draw_order(POLICY_ORDER)
    }

    /// A frame inside each of `states`' cells.
    fn frames(&self, states: &[usize]) -> Boxes2D {
        let mins: Vec<(f32, f32)> = states
            .iter()
            .filter_map(|&s| self.centre(s))
            .map(|(x, y)| (x - 0.42, y - 0.42))
            .collect();
        let sizes = vec![(0.84, 0.84); mins.len()];
        let [r, g, b] = FRAME;
        Boxes2D::from_mins_and_sizes(mins, sizes)
            .with_radii([0.05])
            .with_colors([Color::from_rgb(r, g, b)])
            .with_draw_order(FRAMED_ORDER)
    }
}
