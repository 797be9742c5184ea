//! The gridworld maps that ship with policylab.

use super::gridworld::GridMap;

pub const NAMES: [&str; 6] = ["small", "cliff", "maze", "two_goals", "station", "road"];

const SMALL: &str = "\
// A 5x5 room: reach the goal, avoid the pit beside it.
S....
.#.#.
.#...
...#X
.#..G
";

/// Sutton & Barto's cliff walk (Example 6.6), with the fall ending the episode.
const CLIFF: &str = "\
step_reward = -1
goal_reward = 0
pit_reward = -100
time_limit = 200
............
............
............
SXXXXXXXXXXG
";

/// One route, 26 steps, with dead ends: a policy that finds the goal has found the best way.
const MAZE: &str = "\
time_limit = 200
S.##......#..
#.#.#####.#.#
..#.#...#...#
.##.#.#.###.#
....#.#.#...#
.####.#####.#
......#...#..
.######.#.##.
........#...G
";

/// The near goal is worth less than the far one: gamma decides which the optimal policy takes.
const TWO_GOALS: &str = "\
reward 2,2 = 0.3
time_limit = 60
.........
.........
..G.S....
.........
........G
";

/// Keep station: every step at the centre earns 0.1, and the slip keeps pushing the agent off.
/// The expert steps straight back; a tabular clone pushed where no demonstration went wanders,
/// and wanders back (the starts are the centre and its neighbours, so a clone is tested from
/// the first step on the states the expert keeps to). The compounding experiment's own map is
/// `road`.
const STATION: &str = "\
slip = 0.1
time_limit = 200
reward 4,5 = 0.1
...........
...........
...........
.....S.....
....SSS....
.....S.....
...........
...........
...........
";

/// A straight road west, 63 steps long, in an open field: the expert drives along the middle
/// row, and from a lane beside it steers straight back (the first of up, right, down, left
/// among equally short ways is the one towards the road). Built for the compounding-error
/// experiment: a clone that leaves the road and keeps driving west errs at every step.
const ROAD: &str = "\
time_limit = 80
................................................................
................................................................
................................................................
G..............................................................S
................................................................
................................................................
................................................................
";

/// A shipped map by name.
pub fn named(name: &str) -> Option<GridMap> {
    let text = match name {
        "small" => SMALL,
        "cliff" => CLIFF,
        "maze" => MAZE,
        "two_goals" => TWO_GOALS,
        "station" => STATION,
        "road" => ROAD,
        _ => return None,
    };
    Some(GridMap::parse(text).expect("shipped maps parse"))
}
