//! An assignment: tasks taken from the lab sheets, each with the evidence that completes it. It
//! is a TOML file that an instructor copies and edits (`policylab serve --assignment FILE`);
//! the lecture's own, `labs/assignments/lecture.toml`, ships inside the binary. Everything a
//! task names (its lab, the kind of run, parameters, scalars, maps, the exact computation and
//! where its answer sits) is checked when the file is loaded, so a typo is an error at start
//! that names the task and the field, not a task nobody can complete.

use crate::runs::catalogue::{RunRequest, with_params};
use crate::runs::registry::{self, Environment, ExactLab, LabSpec};
use labs::env::gridworld::{GridLayout, GridMap};
use labs::env::maps;
use labs::irl::lab::FeatureSet;
use serde::{Deserialize, Serialize};
use serde_json::Value;
use std::collections::BTreeMap;

/// The assignment that ships with the lecture.
pub const LECTURE: &str = include_str!("../../labs/assignments/lecture.toml");

#[derive(Debug, Clone, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct Assignment {
    pub title: String,
    #[serde(rename = "task")]
    pub tasks: Vec<Task>,
}

#[derive(Debug, Clone, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct Task {
    pub id: String,
    /// The lab whose page shows the task (a registry name: ppo, is, gae, bc, ...).
    pub lab: String,
    pub points: u32,
    /// The question as the student reads it.
    pub question: String,
    pub check: Check,
}

/// The evidence that completes a task, checked by the server on the student's own work.
#[derive(Debug, Clone, Deserialize, Serialize)]
#[serde(tag = "evidence", rename_all = "snake_case")]
pub enum Check {
    Run(RunCheck),
    Demonstrations(DemonstrationCheck),
    Dagger(DaggerCheck),
    Answer(AnswerCheck),
}

/// Runs of the student's whose recorded metrics reach a threshold, on `seeds` seeds; with
/// `slower_than_defaults`, runs with one parameter changed that need that many times the
/// steps the defaults need on the same seed.
#[derive(Debug, Clone, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct RunCheck {
    pub algo: String,
    pub env: String,
    /// A shipped map the run must be on (gridworld); none: any.
    #[serde(default)]
    pub map: Option<String>,
    /// Values the run's parameters must start with.
    #[serde(default)]
    pub params: BTreeMap<String, Bound>,
    /// The run learns from the student's own saved demonstrations, not the scripted expert.
    #[serde(default)]
    pub own_demonstrations: bool,
    /// A run that was stopped before its end counts (its metrics up to the stop).
    #[serde(default)]
    pub allow_stopped: bool,
    /// A run whose parameters were changed while it trained counts.
    #[serde(default)]
    pub allow_changes: bool,
    pub reach: Threshold,
    #[serde(default = "one")]
    pub seeds: usize,
    #[serde(default)]
    pub slower_than_defaults: Option<Slowdown>,
}

fn one() -> usize {
    1
}

/// A parameter's required start value: a number, or a range.
#[derive(Debug, Clone, Deserialize, Serialize)]
#[serde(untagged)]
pub enum Bound {
    Equal(f64),
    Range {
        #[serde(default)]
        at_least: Option<f64>,
        #[serde(default)]
        at_most: Option<f64>,
    },
}

impl Bound {
    pub fn admits(&self, value: f64) -> bool {
        match *self {
            Bound::Equal(wanted) => (value - wanted).abs() <= 1e-12 * wanted.abs().max(1.0),
            Bound::Range { at_least, at_most } => {
                at_least.is_none_or(|low| value >= low) && at_most.is_none_or(|high| value <= high)
            }
        }
    }

    pub fn describe(&self, name: &str) -> String {
        match *self {
            Bound::Equal(wanted) => format!("{name} = {wanted}"),
            Bound::Range { at_least, at_most } => match (at_least, at_most) {
                (Some(low), Some(high)) => format!("{name} from {low} to {high}"),
                (Some(low), None) => format!("{name} >= {low}"),
                (None, Some(high)) => format!("{name} <= {high}"),
                (None, None) => format!("any {name}"),
            },
        }
    }
}

/// A scalar the run reports reaching a value: at any update, or at its last with `at_end`.
#[derive(Debug, Clone, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct Threshold {
    pub scalar: String,
    #[serde(default)]
    pub at_least: Option<f64>,
    #[serde(default)]
    pub at_most: Option<f64>,
    #[serde(default)]
    pub at_end: bool,
}

impl Threshold {
    pub fn met_by(&self, value: f64) -> bool {
        self.at_least.is_none_or(|low| value >= low)
            && self.at_most.is_none_or(|high| value <= high)
    }

    pub fn describe(&self) -> String {
        let bound = match (self.at_least, self.at_most) {
            (Some(low), _) => format!("{} >= {low}", self.scalar),
            (None, Some(high)) => format!("{} <= {high}", self.scalar),
            (None, None) => self.scalar.clone(),
        };
        if self.at_end {
            format!("{bound} at the run's end")
        } else {
            bound
        }
    }
}

/// One parameter moved away from its default, everything else at the defaults.
#[derive(Debug, Clone, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct Slowdown {
    pub vary: String,
    pub by: f64,
}

/// Saved demonstrations of the student's on a map, each with at least `min_return`.
#[derive(Debug, Clone, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct DemonstrationCheck {
    pub env: String,
    #[serde(default)]
    pub map: Option<String>,
    pub count: usize,
    #[serde(default)]
    pub min_return: Option<f64>,
}

/// A DAgger session with the student as the expert and `rounds` rounds labelled after the first
/// (the demonstrations).
#[derive(Debug, Clone, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct DaggerCheck {
    pub env: String,
    #[serde(default)]
    pub map: Option<String>,
    pub rounds: usize,
}

/// A number the student reads off an exact lab, compared with the server's own computation.
#[derive(Debug, Clone, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct AnswerCheck {
    /// The exact computation (is, surrogate, gae-bias, clip, compounding, apprenticeship).
    pub compute: String,
    #[serde(default)]
    pub map: Option<String>,
    #[serde(default)]
    pub features: Option<String>,
    #[serde(default)]
    pub params: BTreeMap<String, f64>,
    #[serde(default)]
    pub seed: u64,
    pub value: AnswerAt,
    pub tolerance: Tolerance,
    /// What the number is, in the words of the question ("the exact variance of w_20").
    pub what: String,
}

/// Where the answer sits in the computation's JSON: a JSON pointer, or the entry of a list
/// with the least of some number (`give` of the entry whose `least` is smallest).
#[derive(Debug, Clone, Deserialize, Serialize)]
#[serde(untagged)]
pub enum AnswerAt {
    Pointer(String),
    Least {
        among: String,
        least: String,
        give: String,
    },
}

impl AnswerAt {
    /// The answer in `figures`, or why it is not there.
    pub fn find(&self, figures: &Value) -> Result<f64, String> {
        let number = |value: Option<&Value>, at: &str| {
            value
                .and_then(Value::as_f64)
                .ok_or_else(|| format!("the computation has no number at {at}"))
        };
        match self {
            AnswerAt::Pointer(at) => number(figures.pointer(at), at),
            AnswerAt::Least { among, least, give } => {
                let entries = figures
                    .pointer(among)
                    .and_then(Value::as_array)
                    .ok_or_else(|| format!("the computation has no list at {among}"))?;
                let mut best: Option<(f64, f64)> = None;
                for entry in entries {
                    let key = number(entry.pointer(least), &format!("{among}[..]{least}"))?;
                    let answer = number(entry.pointer(give), &format!("{among}[..]{give}"))?;
                    if best.is_none_or(|(smallest, _)| key < smallest) {
                        best = Some((key, answer));
                    }
                }
                best.map(|(_, answer)| answer)
                    .ok_or_else(|| format!("the list at {among} is empty"))
            }
        }
    }
}

#[derive(Debug, Clone, Copy, Deserialize, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Tolerance {
    Relative(f64),
    Absolute(f64),
}

impl Tolerance {
    pub fn admits(self, answer: f64, exact: f64) -> bool {
        let allowed = match self {
            Tolerance::Relative(share) => share * exact.abs(),
            Tolerance::Absolute(width) => width,
        };
        (answer - exact).abs() <= allowed + 1e-12
    }

    pub fn describe(self) -> String {
        match self {
            Tolerance::Relative(share) => format!("within {}%", share * 100.0),
            Tolerance::Absolute(width) => format!("within {width}"),
        }
    }
}

/// What is wrong with an assignment file: the task and field, and why.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{0}")]
pub struct AssignmentError(pub String);

impl Assignment {
    /// The lecture's own assignment.
    pub fn lecture() -> Assignment {
        Assignment::parse(LECTURE).expect("the shipped assignment is valid")
    }

    /// Reads and checks an assignment file's text.
    pub fn parse(text: &str) -> Result<Assignment, AssignmentError> {
        let assignment: Assignment =
            toml::from_str(text).map_err(|e| AssignmentError(e.to_string()))?;
        assignment.validate()?;
        Ok(assignment)
    }

    fn validate(&self) -> Result<(), AssignmentError> {
        if self.tasks.is_empty() {
            return Err(AssignmentError("the assignment has no [[task]]".into()));
        }
        let mut seen = std::collections::BTreeSet::new();
        for task in &self.tasks {
            let wrong = |why: String| AssignmentError(format!("task '{}': {why}", task.id));
            let usable = !task.id.is_empty()
                && task
                    .id
                    .chars()
                    .all(|c| c.is_ascii_alphanumeric() || c == '-' || c == '_');
            if !usable {
                return Err(wrong("id: use letters, digits, - and _".into()));
            }
            if !seen.insert(task.id.as_str()) {
                return Err(wrong("id: two tasks have this id".into()));
            }
            if task.points == 0 {
                return Err(wrong("points: a task is worth at least 1".into()));
            }
            task.page().ok_or_else(|| {
                let names: Vec<&str> = registry::LABS.iter().map(|lab| lab.name).collect();
                wrong(format!(
                    "lab: '{}' is not one of {}",
                    task.lab,
                    names.join(", ")
                ))
            })?;
            task.check.validate().map_err(wrong)?;
        }
        Ok(())
    }

    pub fn task(&self, id: &str) -> Option<&Task> {
        self.tasks.iter().find(|task| task.id == id)
    }

    pub fn total_points(&self) -> u32 {
        self.tasks.iter().map(|task| task.points).sum()
    }
}

impl Task {
    /// The lab whose page shows the task.
    pub fn page(&self) -> Option<&'static LabSpec> {
        registry::LABS.iter().find(|lab| lab.name == self.lab)
    }
}

/// A shipped map by name, or why not.
pub fn shipped_map(field: &str, name: &str) -> Result<GridMap, String> {
    maps::named(name).ok_or_else(|| {
        format!(
            "{field}: '{name}' is not a shipped map ({})",
            maps::NAMES.join(", ")
        )
    })
}

fn environment(env: &str) -> Result<Environment, String> {
    Environment::parse(env).map_err(|e| format!("env: {}", e.error))
}

impl Check {
    fn validate(&self) -> Result<(), String> {
        match self {
            Check::Run(run) => run.validate(),
            Check::Demonstrations(DemonstrationCheck {
                env, map, count, ..
            }) => {
                environment(env)?;
                map.as_deref().map(|m| shipped_map("map", m)).transpose()?;
                (*count > 0)
                    .then_some(())
                    .ok_or_else(|| "count: at least 1".to_string())
            }
            Check::Dagger(DaggerCheck { env, map, rounds }) => {
                environment(env)?;
                map.as_deref().map(|m| shipped_map("map", m)).transpose()?;
                (*rounds > 0)
                    .then_some(())
                    .ok_or_else(|| "rounds: at least 1".to_string())
            }
            Check::Answer(answer) => answer.exact().map(|_| ()),
        }
    }
}

impl RunCheck {
    /// The run's request with the task's start values, as the lab would be asked for it.
    fn request(&self) -> RunRequest {
        RunRequest {
            env: self.env.clone(),
            map: self.map.clone(),
            map_text: None,
            algo: self.algo.clone(),
            params: BTreeMap::new(),
            seed: 0,
            demonstrations: None,
            features: None,
            transfer_map: None,
            train_delay_ms: None,
        }
    }

    fn validate(&self) -> Result<(), String> {
        let kind = registry::run_kind(&self.algo).map_err(|e| format!("algo: {}", e.error))?;
        let env = environment(&self.env)?;
        if let Some(map) = &self.map {
            shipped_map("map", map)?;
        }
        let no_saved_maps = |_: &str| Err("a saved map (an assignment names shipped maps)".into());
        let config = self
            .request()
            .validate(&no_saved_maps)
            .map_err(|e| format!("{}: {}", e.field, e.error))?;
        let schema = kind.schema(env);
        let named = |name: &str| schema.iter().any(|spec| spec.name == name);
        for name in self.params.keys() {
            if !named(name) {
                return Err(format!(
                    "params.{name}: {} has no such parameter",
                    kind.name
                ));
            }
        }
        if let Some(slowdown) = &self.slower_than_defaults {
            if !named(&slowdown.vary) {
                return Err(format!(
                    "slower_than_defaults.vary: {} has no parameter '{}'",
                    kind.name, slowdown.vary
                ));
            }
            if slowdown.by.is_nan() || slowdown.by <= 1.0 {
                return Err(format!(
                    "slower_than_defaults.by: {} is not more than 1",
                    slowdown.by
                ));
            }
        }
        if self.reach.at_least.is_some() == self.reach.at_most.is_some() {
            return Err("reach: give one of at_least and at_most".into());
        }
        let job = config
            .job()
            .map_err(|e| format!("the run cannot be built: {e}"))?;
        let outline = labs::job::JobOutline::of(job.as_ref());
        if !outline.scalars.iter().any(|s| s.name == self.reach.scalar) {
            let names: Vec<&str> = outline.scalars.iter().map(|s| s.name).collect();
            return Err(format!(
                "reach.scalar: {} on {} reports {}, not '{}'",
                kind.name,
                self.env,
                names.join(", "),
                self.reach.scalar
            ));
        }
        if self.seeds == 0 {
            return Err("seeds: at least 1".into());
        }
        Ok(())
    }
}

impl AnswerCheck {
    pub fn lab(&self) -> Result<ExactLab, String> {
        ExactLab::named(&self.compute)
            .ok_or_else(|| format!("compute: '{}' is not an exact lab", self.compute))
    }

    /// The exact number the answer is compared with, computed as the lab computes it.
    pub fn exact(&self) -> Result<f64, String> {
        let lab = self.lab()?;
        let params = with_params(lab.schema(), &self.params)
            .map_err(|e| format!("{}: {}", e.field, e.error))?;
        let map = lab
            .needs_map()
            .then(|| shipped_map("map", self.map.as_deref().unwrap_or(lab.default_map())))
            .transpose()?;
        let features = FeatureSet::parse(
            self.features
                .as_deref()
                .unwrap_or(labs::irl::lab::APPRENTICESHIP_OPENING.features),
        )
        .map_err(|e| format!("features: {e}"))?;
        let layout = map.map(GridLayout::new);
        let figures = lab
            .compute(layout.as_ref(), features, &params, self.seed)
            .map_err(|e| format!("the computation is refused: {e}"))?;
        self.value.find(&figures).map_err(|e| format!("value: {e}"))
    }

    /// The computation, as a student sets it up on the lab's page.
    pub fn setting(&self) -> String {
        let mut words = vec![format!("the {} lab", self.compute)];
        if let Some(map) = &self.map {
            words.push(format!("on {map}"));
        }
        if let Some(features) = &self.features {
            words.push(format!("with {features} features"));
        }
        let params: Vec<String> = self
            .params
            .iter()
            .map(|(name, value)| format!("{name} = {value}"))
            .collect();
        if !params.is_empty() {
            words.push(format!("with {}", params.join(", ")));
        }
        words.push(format!("seed {}", self.seed));
        words.join(" ")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_lecture_assignment_covers_every_part_of_the_lecture_and_every_answer_computes() {
        let assignment = Assignment::lecture();
        assert!(assignment.tasks.len() >= 8);
        for group in [
            registry::Group::TrustRegions,
            registry::Group::Gae,
            registry::Group::Imitation,
            registry::Group::InverseRl,
        ] {
            assert!(
                assignment
                    .tasks
                    .iter()
                    .any(|task| task.page().unwrap().group == group),
                "no task for {}",
                group.title()
            );
        }
        for task in &assignment.tasks {
            if let Check::Answer(answer) = &task.check {
                let exact = answer.exact().unwrap();
                assert!(exact.is_finite(), "{}: {exact}", task.id);
            }
        }
    }

    #[test]
    fn a_mistake_in_an_assignment_names_the_task_and_the_field() {
        let task = |check: &str| {
            format!(
                "title = \"t\"\n[[task]]\nid = \"a\"\nlab = \"ppo\"\npoints = 1\nquestion = \"q\"\n[task.check]\n{check}\n"
            )
        };
        let error = |check: &str| Assignment::parse(&task(check)).unwrap_err().0;
        let run = "evidence = \"run\"\nalgo = \"ppo-clip\"\nenv = \"cartpole\"\n";
        assert!(
            error(&format!(
                "{run}reach = {{ scalar = \"retrun\", at_least = 475 }}"
            ))
            .contains("task 'a': reach.scalar")
        );
        assert!(
            error(&format!(
                "{run}params = {{ clip = 0.1 }}\nreach = {{ scalar = \"return\", at_least = 475 }}"
            ))
            .contains("params.clip")
        );
        for by in ["1.0", "0.5", "nan"] {
            let slowdown = error(&format!(
                "{run}slower_than_defaults = {{ vary = \"clip_eps\", by = {by} }}\nreach = {{ scalar = \"return\", at_least = 475 }}"
            ));
            assert!(
                slowdown.contains("slower_than_defaults.by: ")
                    && slowdown.contains("is not more than 1"),
                "by = {by}: {slowdown}"
            );
        }
        assert!(
            error("evidence = \"answer\"\ncompute = \"is\"\nvalue = \"/nothing\"\ntolerance = { relative = 0.01 }\nwhat = \"x\"")
                .contains("value: the computation has no number at /nothing")
        );
        assert!(
            error("evidence = \"dagger\"\nenv = \"gridworld\"\nmap = \"nowhere\"\nrounds = 3")
                .contains("map: 'nowhere'")
        );
        assert!(
            Assignment::parse(&task(&format!(
                "{run}reach = {{ scalar = \"return\", at_least = 475 }}"
            )))
            .is_ok()
        );
    }

    #[test]
    fn an_answer_can_be_the_entry_with_the_least_of_a_number() {
        let figures = serde_json::json!({"lambdas": [
            {"lambda": 0.0, "error": {"mse": 0.3}},
            {"lambda": 0.5, "error": {"mse": 0.1}},
            {"lambda": 1.0, "error": {"mse": 0.2}},
        ]});
        let least = AnswerAt::Least {
            among: "/lambdas".into(),
            least: "/error/mse".into(),
            give: "/lambda".into(),
        };
        assert_eq!(least.find(&figures), Ok(0.5));
        assert_eq!(
            AnswerAt::Pointer("/lambdas/2/lambda".into()).find(&figures),
            Ok(1.0)
        );
    }
}
