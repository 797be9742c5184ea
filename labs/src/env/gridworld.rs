//! Gridworlds drawn as text, one character a cell:
//! `.` floor, `#` wall, `S` start (uniform over all of them), `G` goal (terminal), `X` pit
//! (terminal). Actions are up, right, down, left; with slip probability p the action is replaced
//! by one drawn uniformly from all four, so the intended move happens with 1 - p + p/4. Moving
//! into a wall or off the edge stays put. Every step pays `step_reward` plus the reward of the
//! cell it enters (goal and pit rewards, or a per-cell override).
//!
//! Options come before or after the grid as `key = value` lines, and `//` starts a comment line
//! (`#` is a wall):
//! `step_reward`, `goal_reward`, `pit_reward`, `slip`, `time_limit`, and `reward ROW,COL = v`.

use super::{Env, EnvError, StepOutcome, check_action};
use crate::Rng;
use crate::tabular::mdp::{SparseTransitions, TabularMdp};
use nalgebra::{DMatrix, DVector};
use rand::Rng as _;
use std::sync::Arc;

pub const ACTION_NAMES: [&str; 4] = ["up", "right", "down", "left"];
/// Row and column change of each action.
const MOVES: [(isize, isize); 4] = [(-1, 0), (0, 1), (1, 0), (0, -1)];
/// A gridworld's actions: up, right, down, left.
pub const GRID_ACTIONS: usize = MOVES.len();
const DEFAULT_TIME_LIMIT: u32 = 100;

#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Cell {
    Floor,
    Wall,
    Start,
    Goal,
    Pit,
}

impl Cell {
    fn from_char(c: char) -> Option<Cell> {
        Some(match c {
            '.' => Cell::Floor,
            '#' => Cell::Wall,
            'S' => Cell::Start,
            'G' => Cell::Goal,
            'X' => Cell::Pit,
            _ => return None,
        })
    }

    pub fn to_char(self) -> char {
        match self {
            Cell::Floor => '.',
            Cell::Wall => '#',
            Cell::Start => 'S',
            Cell::Goal => 'G',
            Cell::Pit => 'X',
        }
    }

    pub fn is_terminal(self) -> bool {
        matches!(self, Cell::Goal | Cell::Pit)
    }
}

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("map line {line}, column {column}: {message}")]
pub struct MapError {
    pub line: usize,
    pub column: usize,
    pub message: String,
}

fn map_error(line: usize, column: usize, message: impl Into<String>) -> MapError {
    MapError {
        line,
        column,
        message: message.into(),
    }
}

/// A parsed map: the layout and the reward and dynamics options.
#[derive(Debug, Clone, PartialEq)]
pub struct GridMap {
    pub height: usize,
    pub width: usize,
    /// Row-major, `height * width`.
    pub cells: Vec<Cell>,
    pub step_reward: f64,
    pub goal_reward: f64,
    pub pit_reward: f64,
    pub slip: f64,
    pub time_limit: u32,
    /// Per-cell reward overrides as (row, column, reward).
    pub reward_overrides: Vec<(usize, usize, f64)>,
}

impl GridMap {
    pub fn parse(text: &str) -> Result<GridMap, MapError> {
        let mut rows: Vec<(usize, Vec<Cell>)> = Vec::new();
        let mut options = Vec::new();
        for (index, raw) in text.lines().enumerate() {
            let line_no = index + 1;
            let line = raw.trim_end();
            if line.trim().is_empty() || line.trim_start().starts_with("//") {
                continue;
            }
            if line.contains('=') {
                options.push((line_no, line));
                continue;
            }
            let mut row = Vec::with_capacity(line.len());
            for (col, c) in line.chars().enumerate() {
                let cell = Cell::from_char(c).ok_or_else(|| {
                    map_error(
                        line_no,
                        col + 1,
                        format!("unknown cell '{c}' (use . # S G X)"),
                    )
                })?;
                row.push(cell);
            }
            if let Some((first_line, first)) = rows.first()
                && row.len() != first.len()
            {
                return Err(map_error(
                    line_no,
                    row.len().min(first.len()) + 1,
                    format!(
                        "ragged row: {} cells, but line {first_line} has {}",
                        row.len(),
                        first.len()
                    ),
                ));
            }
            rows.push((line_no, row));
        }
        let Some((_, first)) = rows.first() else {
            return Err(map_error(1, 1, "the map has no grid rows"));
        };
        let (height, width) = (rows.len(), first.len());
        let cells: Vec<Cell> = rows.into_iter().flat_map(|(_, r)| r).collect();
        let mut map = GridMap {
            height,
            width,
            cells,
            step_reward: 0.0,
            goal_reward: 1.0,
            pit_reward: -1.0,
            slip: 0.0,
            time_limit: DEFAULT_TIME_LIMIT,
            reward_overrides: Vec::new(),
        };
        for (line_no, line) in options {
            map.apply_option(line_no, line)?;
        }
        if !map.cells.contains(&Cell::Start) {
            return Err(map_error(1, 1, "the map has no start cell 'S'"));
        }
        Ok(map)
    }

    fn apply_option(&mut self, line_no: usize, line: &str) -> Result<(), MapError> {
        let (key, value) = line.split_once('=').expect("option lines contain '='");
        let (key, value_text) = (key.trim(), value.trim());
        let value_column = line.find('=').unwrap() + 2;
        let value: f64 = value_text
            .parse()
            .ok()
            .filter(|v: &f64| v.is_finite())
            .ok_or_else(|| {
                map_error(
                    line_no,
                    value_column,
                    format!("'{value_text}' is not a finite number"),
                )
            })?;
        match key {
            "step_reward" => self.step_reward = value,
            "goal_reward" => self.goal_reward = value,
            "pit_reward" => self.pit_reward = value,
            "slip" if (0.0..=1.0).contains(&value) => self.slip = value,
            "slip" => return Err(map_error(line_no, value_column, "slip must be in [0, 1]")),
            "time_limit" if value >= 1.0 && value.fract() == 0.0 && value <= 1e6 => {
                self.time_limit = value as u32
            }
            "time_limit" => {
                return Err(map_error(
                    line_no,
                    value_column,
                    "time_limit must be a whole number from 1 to 1000000",
                ));
            }
            _ => {
                let (row, col) = parse_override_cell(key)
                    .ok_or_else(|| map_error(line_no, 1, format!("unknown option '{key}' (options: step_reward, goal_reward, pit_reward, slip, time_limit, reward ROW,COL)")))?;
                if row >= self.height || col >= self.width {
                    return Err(map_error(
                        line_no,
                        1,
                        format!(
                            "cell {row},{col} is outside the {}x{} grid",
                            self.height, self.width
                        ),
                    ));
                }
                if self.cells[row * self.width + col] == Cell::Wall {
                    return Err(map_error(
                        line_no,
                        1,
                        format!("cell {row},{col} is a wall and cannot have a reward"),
                    ));
                }
                self.reward_overrides.push((row, col, value));
            }
        }
        Ok(())
    }

    pub fn cell(&self, row: usize, col: usize) -> Cell {
        self.cells[row * self.width + col]
    }

    /// The map as text, in the format `parse` reads.
    pub fn to_text(&self) -> String {
        let mut text = format!(
            "step_reward = {}\ngoal_reward = {}\npit_reward = {}\nslip = {}\ntime_limit = {}\n",
            self.step_reward, self.goal_reward, self.pit_reward, self.slip, self.time_limit
        );
        for &(row, col, reward) in &self.reward_overrides {
            text.push_str(&format!("reward {row},{col} = {reward}\n"));
        }
        for row in self.rows() {
            text.push_str(&row);
            text.push('\n');
        }
        text
    }

    /// The grid alone, one string a row.
    pub fn rows(&self) -> Vec<String> {
        self.cells
            .chunks(self.width)
            .map(|row| row.iter().map(|c| c.to_char()).collect())
            .collect()
    }
}

fn parse_override_cell(key: &str) -> Option<(usize, usize)> {
    let rest = key.strip_prefix("reward")?.trim();
    let (row, col) = rest.split_once(',')?;
    Some((row.trim().parse().ok()?, col.trim().parse().ok()?))
}

/// Which state features an observation (or an IRL reward) is built from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Features {
    /// One indicator per non-wall cell: a tabular representation.
    #[default]
    OneHot,
    /// One-hot row followed by one-hot column.
    Coordinates,
    /// Indicators of floor, start, goal and pit.
    CellType,
}

impl std::str::FromStr for Features {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "one_hot" => Ok(Features::OneHot),
            "coordinates" => Ok(Features::Coordinates),
            "cell_type" => Ok(Features::CellType),
            other => Err(format!(
                "unknown features '{other}' (one_hot, coordinates, cell_type)"
            )),
        }
    }
}

/// The map compiled into states: every non-wall cell is a state, numbered row-major.
#[derive(Debug, Clone, PartialEq)]
pub struct GridLayout {
    pub map: GridMap,
    /// (row, column) of each state.
    pub positions: Vec<(usize, usize)>,
    /// State index of each cell, `None` for walls.
    state_of_cell: Vec<Option<usize>>,
    /// Reward for entering each state (besides the step reward).
    enter_reward: Vec<f64>,
    starts: Vec<usize>,
}

impl GridLayout {
    pub fn new(map: GridMap) -> GridLayout {
        let mut positions = Vec::new();
        let mut state_of_cell = vec![None; map.cells.len()];
        for (index, &cell) in map.cells.iter().enumerate() {
            if cell != Cell::Wall {
                state_of_cell[index] = Some(positions.len());
                positions.push((index / map.width, index % map.width));
            }
        }
        let mut enter_reward: Vec<f64> = positions
            .iter()
            .map(|&(r, c)| match map.cell(r, c) {
                Cell::Goal => map.goal_reward,
                Cell::Pit => map.pit_reward,
                _ => 0.0,
            })
            .collect();
        for &(r, c, reward) in &map.reward_overrides {
            enter_reward[state_of_cell[r * map.width + c].expect("overrides are not on walls")] =
                reward;
        }
        let starts = (0..positions.len())
            .filter(|&s| map.cell(positions[s].0, positions[s].1) == Cell::Start)
            .collect();
        GridLayout {
            map,
            positions,
            state_of_cell,
            enter_reward,
            starts,
        }
    }

    pub fn n_states(&self) -> usize {
        self.positions.len()
    }

    /// The map's reward as a function of the state alone: what entering it pays, the step
    /// reward included. IRL's true reward, beside the one it recovers.
    pub fn state_reward(&self) -> DVector<f64> {
        DVector::from_iterator(
            self.n_states(),
            self.enter_reward.iter().map(|r| r + self.map.step_reward),
        )
    }

    pub fn state_at(&self, row: usize, col: usize) -> Option<usize> {
        self.state_of_cell
            .get(row * self.map.width + col)
            .copied()
            .flatten()
    }

    pub fn cell_of(&self, state: usize) -> Cell {
        let (r, c) = self.positions[state];
        self.map.cell(r, c)
    }

    pub fn is_terminal(&self, state: usize) -> bool {
        self.cell_of(state).is_terminal()
    }

    /// Where a deterministic move leads: walls and edges leave the agent in place.
    pub fn next_state(&self, state: usize, action: usize) -> usize {
        let (r, c) = self.positions[state];
        let (dr, dc) = MOVES[action];
        let (nr, nc) = (r as isize + dr, c as isize + dc);
        if nr < 0 || nc < 0 || nr as usize >= self.map.height || nc as usize >= self.map.width {
            return state;
        }
        self.state_at(nr as usize, nc as usize).unwrap_or(state)
    }

    pub fn transition_reward(&self, next: usize) -> f64 {
        self.map.step_reward + self.enter_reward[next]
    }

    /// Probability that action `taken` is executed when `intended` is chosen.
    fn executed_probability(&self, intended: usize, taken: usize) -> f64 {
        let p = self.map.slip;
        p / 4.0 + if intended == taken { 1.0 - p } else { 0.0 }
    }

    pub fn feature_dim(&self, features: Features) -> usize {
        match features {
            Features::OneHot => self.n_states(),
            Features::Coordinates => self.map.height + self.map.width,
            Features::CellType => 4,
        }
    }

    pub fn write_features(&self, state: usize, features: Features, out: &mut [f32]) {
        out.fill(0.0);
        for j in self.active_features(state, features) {
            out[j] = 1.0;
        }
    }

    /// Where `state`'s feature row is 1, in increasing order; every other entry is 0. Each set
    /// is of indicators, one or two a state, so a row is these few indices.
    pub fn active_features(&self, state: usize, features: Features) -> impl Iterator<Item = usize> {
        let (r, c) = self.positions[state];
        let (first, second) = match features {
            Features::OneHot => (state, None),
            Features::Coordinates => (r, Some(self.map.height + c)),
            Features::CellType => {
                let index = match self.cell_of(state) {
                    Cell::Floor | Cell::Wall => 0,
                    Cell::Start => 1,
                    Cell::Goal => 2,
                    Cell::Pit => 3,
                };
                (index, None)
            }
        };
        std::iter::once(first).chain(second)
    }

    /// The feature matrix, one row per state.
    pub fn feature_matrix(&self, features: Features) -> DMatrix<f64> {
        let mut matrix = DMatrix::zeros(self.n_states(), self.feature_dim(features));
        for s in 0..self.n_states() {
            for j in self.active_features(s, features) {
                matrix[(s, j)] = 1.0;
            }
        }
        matrix
    }

    /// The model's dynamics as slips: where each executed action leads from each state (a
    /// terminal state keeps its agent), and the chance that an intended action is executed as
    /// another.
    pub fn slip_dynamics(&self) -> crate::tabular::soft_value_iteration::SlipDynamics {
        let n_actions = MOVES.len();
        let next = (0..self.n_states())
            .flat_map(|s| {
                (0..n_actions).map(move |taken| {
                    if self.is_terminal(s) {
                        s
                    } else {
                        self.next_state(s, taken)
                    }
                })
            })
            .collect();
        crate::tabular::soft_value_iteration::SlipDynamics::new(next, n_actions, self.map.slip)
    }

    /// The exact model: each (state, action)'s successors, expected reward r(s, a), start
    /// distribution and terminal mask. Terminal states are absorbing with zero reward, so every
    /// (state, action)'s probabilities sum to 1.
    pub fn model(&self) -> TabularMdp {
        let (n, n_actions) = (self.n_states(), MOVES.len());
        let mut successors = vec![Vec::new(); n * n_actions];
        let mut reward = DMatrix::zeros(n, n_actions);
        for s in 0..n {
            for a in 0..n_actions {
                let list: &mut Vec<(usize, f64)> = &mut successors[a * n + s];
                if self.is_terminal(s) {
                    list.push((s, 1.0));
                    continue;
                }
                for taken in 0..n_actions {
                    let p = self.executed_probability(a, taken);
                    let next = self.next_state(s, taken);
                    match list.iter_mut().find(|(state, _)| *state == next) {
                        Some((_, total)) => *total += p,
                        None => list.push((next, p)),
                    }
                    reward[(s, a)] += p * self.transition_reward(next);
                }
            }
        }
        let terminal = (0..n).map(|s| self.is_terminal(s)).collect();
        TabularMdp {
            transition: SparseTransitions::new(n, n_actions, successors),
            reward,
            start: self.start_distribution(),
            terminal,
        }
    }

    /// mu_0: uniform over the start cells (the model's, without building the model).
    pub fn start_distribution(&self) -> DVector<f64> {
        let mut start = DVector::zeros(self.n_states());
        for &s in &self.starts {
            start[s] = 1.0 / self.starts.len() as f64;
        }
        start
    }
}

/// A gridworld episode: the agent's state, its observation features and the time limit.
#[derive(Debug, Clone)]
pub struct Gridworld {
    layout: Arc<GridLayout>,
    features: Features,
    state: usize,
    elapsed_steps: u32,
    ended: bool,
}

impl Gridworld {
    pub fn new(map: GridMap, features: Features) -> Gridworld {
        let layout = Arc::new(GridLayout::new(map));
        let state = layout.starts[0];
        Gridworld {
            layout,
            features,
            state,
            elapsed_steps: 0,
            ended: false,
        }
    }

    pub fn layout(&self) -> &GridLayout {
        &self.layout
    }

    pub fn state(&self) -> usize {
        self.state
    }

    /// The observation this environment would give in `state`.
    pub fn observe_state(&self, state: usize, out: &mut [f32]) {
        self.layout.write_features(state, self.features, out);
    }

    /// Places the agent in a given state (for hand-checked rollouts and DAgger queries).
    pub fn set_state(&mut self, state: usize) {
        assert!(state < self.layout.n_states());
        self.state = state;
        self.elapsed_steps = 0;
        self.ended = self.layout.is_terminal(state);
    }
}

/// Watched at four steps a second, slow enough to follow the agent from cell to cell.
impl crate::job::Watchable for Gridworld {
    const SECONDS_PER_STEP: f64 = 0.25;
    const VIEW: crate::job::ViewSpec = crate::job::ViewSpec {
        name: "env/grid",
        label: "gridworld",
        kind: crate::job::ViewKind::Grid(&[crate::job::GridLayer::Agent]),
    };

    fn frame(&self) -> crate::job::View {
        crate::job::View::Agent { state: self.state }
    }
}

impl Env for Gridworld {
    fn obs_dim(&self) -> usize {
        self.layout.feature_dim(self.features)
    }

    fn n_actions(&self) -> usize {
        MOVES.len()
    }

    fn reset(&mut self, rng: &mut Rng) {
        let starts = &self.layout.starts;
        self.state = starts[rng.random_range(0..starts.len())];
        self.elapsed_steps = 0;
        self.ended = false;
    }

    fn step(&mut self, action: usize, rng: &mut Rng) -> Result<StepOutcome, EnvError> {
        check_action(action, MOVES.len())?;
        if self.ended {
            return Err(EnvError::EpisodeEnded);
        }
        let slipped = self.layout.map.slip > 0.0 && rng.random::<f64>() < self.layout.map.slip;
        let taken = if slipped {
            rng.random_range(0..MOVES.len())
        } else {
            action
        };
        self.state = self.layout.next_state(self.state, taken);
        self.elapsed_steps += 1;
        let terminated = self.layout.is_terminal(self.state);
        let truncated = !terminated && self.elapsed_steps >= self.layout.map.time_limit;
        self.ended = terminated || truncated;
        Ok(StepOutcome {
            reward: self.layout.transition_reward(self.state),
            terminated,
            truncated,
        })
    }

    fn write_obs(&self, out: &mut [f32]) {
        self.layout.write_features(self.state, self.features, out);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::env::maps;
    use crate::seeded_rng;

    fn layout(text: &str) -> GridLayout {
        GridLayout::new(GridMap::parse(text).unwrap())
    }

    #[test]
    fn every_transition_row_sums_to_one_on_every_shipped_map() {
        for name in maps::NAMES {
            let mut map = maps::named(name).unwrap();
            map.slip = 0.3;
            let model = GridLayout::new(map).model();
            for a in 0..model.n_actions() {
                for s in 0..model.n_states() {
                    let successors = model.transition.successors(s, a);
                    let sum: f64 = successors.iter().map(|&(_, p)| p).sum();
                    assert!(
                        (sum - 1.0).abs() < 1e-12,
                        "{name}: state {s} action {a} sums to {sum}"
                    );
                    assert!(successors.iter().all(|&(_, p)| p > 0.0));
                }
            }
        }
    }

    #[test]
    fn slip_gives_the_intended_move_one_minus_p_plus_p_over_four() {
        // A corner: up and left stay put, right and down move.
        let grid = layout("slip = 0.4\nS..\n...\n..G");
        let model = grid.model();
        let corner = grid.state_at(0, 0).unwrap();
        let right = grid.state_at(0, 1).unwrap();
        let down = grid.state_at(1, 0).unwrap();
        let p_right = |next| model.transition.probability(corner, 1, next);
        assert!((p_right(right) - (0.6 + 0.1)).abs() < 1e-12);
        assert!((p_right(down) - 0.1).abs() < 1e-12);
        // Up and left both bump into the edge.
        assert!((p_right(corner) - 0.2).abs() < 1e-12);
        assert_eq!(model.transition.successors(corner, 1).len(), 3);
    }

    #[test]
    fn walls_and_edges_keep_the_agent_in_place_and_terminals_absorb() {
        let grid = layout("S#G\n...");
        let start = grid.state_at(0, 0).unwrap();
        assert_eq!(grid.next_state(start, 1), start, "wall to the right");
        assert_eq!(grid.next_state(start, 0), start, "edge above");
        assert_eq!(grid.next_state(start, 2), grid.state_at(1, 0).unwrap());
        let goal = grid.state_at(0, 2).unwrap();
        let model = grid.model();
        for a in 0..4 {
            assert_eq!(model.transition.successors(goal, a), [(goal, 1.0)]);
            assert_eq!(model.reward[(goal, a)], 0.0);
        }
        assert!(model.terminal[goal] && !model.terminal[start]);
    }

    #[test]
    fn rewards_combine_step_reward_goal_pit_and_overrides() {
        let grid = layout("step_reward = -0.1\nreward 1,1 = 0.5\nSGX\n...");
        let model = grid.model();
        let start = grid.state_at(0, 0).unwrap();
        assert!(
            (model.reward[(start, 1)] - 0.9).abs() < 1e-12,
            "into the goal"
        );
        assert!(
            (model.reward[(start, 0)] + 0.1).abs() < 1e-12,
            "bump into the edge"
        );
        assert!(
            (model.reward[(grid.state_at(1, 0).unwrap(), 1)] - 0.4).abs() < 1e-12,
            "override"
        );
        assert!(
            (model.reward[(grid.state_at(1, 2).unwrap(), 0)] - (-1.1)).abs() < 1e-12,
            "into the pit"
        );
    }

    #[test]
    fn start_distribution_is_uniform_over_start_cells() {
        let grid = layout("S.S\n..G");
        let model = grid.model();
        assert_eq!(model.start[grid.state_at(0, 0).unwrap()], 0.5);
        assert_eq!(model.start[grid.state_at(0, 2).unwrap()], 0.5);
        assert_eq!(model.start.sum(), 1.0);
    }

    #[test]
    fn parse_errors_name_line_and_column() {
        let err = GridMap::parse("S..\n.?.\n..G").unwrap_err();
        assert_eq!((err.line, err.column), (2, 2));
        assert!(err.to_string().contains("unknown cell '?'"), "{err}");
        let err = GridMap::parse("S..\n..\n..G").unwrap_err();
        assert_eq!(err.line, 2);
        assert!(err.to_string().contains("ragged row"), "{err}");
        let err = GridMap::parse("...\n..G").unwrap_err();
        assert!(err.to_string().contains("no start"), "{err}");
        let err = GridMap::parse("slip = 1.5\nS.G").unwrap_err();
        assert_eq!(
            (err.line, err.to_string().contains("slip must be in [0, 1]")),
            (1, true)
        );
        let err = GridMap::parse("S.G\nspeed = 3").unwrap_err();
        assert!(err.to_string().contains("unknown option 'speed'"), "{err}");
        let err = GridMap::parse("S.G\nreward 4,0 = 1").unwrap_err();
        assert!(err.to_string().contains("outside the 1x3 grid"), "{err}");
        assert!(
            GridMap::parse("")
                .unwrap_err()
                .to_string()
                .contains("no grid rows")
        );
    }

    #[test]
    fn map_text_round_trips() {
        for name in maps::NAMES {
            let map = maps::named(name).unwrap();
            assert_eq!(GridMap::parse(&map.to_text()).unwrap(), map, "{name}");
        }
    }

    #[test]
    fn features_have_the_documented_shapes() {
        let grid = layout("S#.\n.XG");
        assert_eq!(grid.n_states(), 5);
        let one_hot = grid.feature_matrix(Features::OneHot);
        assert_eq!(one_hot, DMatrix::identity(5, 5));
        let coords = grid.feature_matrix(Features::Coordinates);
        assert_eq!(coords.ncols(), 2 + 3);
        let pit = grid.state_at(1, 1).unwrap();
        assert_eq!(
            coords.row(pit).iter().copied().collect::<Vec<_>>(),
            vec![0.0, 1.0, 0.0, 1.0, 0.0]
        );
        let types = grid.feature_matrix(Features::CellType);
        assert_eq!(
            types.row(pit).iter().copied().collect::<Vec<_>>(),
            vec![0.0, 0.0, 0.0, 1.0]
        );
        assert!(types.row_iter().all(|r| r.sum() == 1.0));
    }

    #[test]
    fn stepping_follows_the_model_and_truncates_at_the_time_limit() {
        let map = GridMap::parse("time_limit = 3\nS..G").unwrap();
        let mut env = Gridworld::new(map, Features::OneHot);
        let mut rng = seeded_rng(1);
        env.reset(&mut rng);
        let left = env.step(3, &mut rng).unwrap();
        assert_eq!(
            left,
            StepOutcome {
                reward: 0.0,
                terminated: false,
                truncated: false
            }
        );
        env.step(1, &mut rng).unwrap();
        let last = env.step(1, &mut rng).unwrap();
        assert!(last.truncated && !last.terminated);
        assert_eq!(env.step(1, &mut rng), Err(EnvError::EpisodeEnded));
        env.reset(&mut rng);
        assert_eq!(
            env.step(4, &mut rng),
            Err(EnvError::ActionOutOfRange {
                action: 4,
                n_actions: 4
            })
        );
    }

    #[test]
    fn sampled_slips_match_the_model_frequencies() {
        let map = GridMap::parse("slip = 0.5\n...\n.S.\n..G").unwrap();
        let mut env = Gridworld::new(map, Features::OneHot);
        let model = env.layout().model();
        let centre = env.layout().state_at(1, 1).unwrap();
        let mut rng = seeded_rng(9);
        let trials = 40_000;
        let mut counts = vec![0usize; env.layout().n_states()];
        for _ in 0..trials {
            env.set_state(centre);
            env.step(0, &mut rng).unwrap();
            counts[env.state()] += 1;
        }
        for (s, &count) in counts.iter().enumerate() {
            let p = model.transition.probability(centre, 0, s);
            let freq = count as f64 / trials as f64;
            let bound = 4.0 * (p * (1.0 - p) / trials as f64).sqrt() + 1e-9;
            assert!(
                (freq - p).abs() <= bound,
                "state {s}: sampled {freq}, model {p}"
            );
        }
    }
}
