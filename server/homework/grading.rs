//! A task checked on a student's evidence: to do, done (by which runs, demonstrations, DAgger
//! session or answer) or, for a number, wrong, always with what was checked. Nothing here
//! takes a page's word: it reads the runs' recorded metrics, the saved items and the answer.

use super::assignment::{
    AnswerCheck, Check, DaggerCheck, DemonstrationCheck, RunCheck, Slowdown, Task, Threshold,
};
use super::evidence::{Evidence, RunResult};
use crate::runs::registry::{self, Environment};
use serde::Serialize;
use std::collections::BTreeMap;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Status {
    Todo,
    Done,
    Wrong,
}

/// An item that completed a task: a run, a demonstration, a DAgger session or an answer.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Item {
    /// run, demonstration, dagger or answer.
    pub kind: &'static str,
    pub id: String,
    pub label: String,
    /// The key that opens a run's recording.
    #[serde(skip)]
    pub recording_key: Option<String>,
}

/// A task's state on one student's evidence.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Verdict {
    pub status: Status,
    pub evidence: Vec<Item>,
    /// What the server checked, in the student's words.
    pub checked: String,
}

/// `task` on `evidence`; `exact` is the server's own value of an answer task.
pub fn grade(task: &Task, evidence: &Evidence, exact: Option<f64>) -> Verdict {
    match &task.check {
        Check::Run(check) => match &check.slower_than_defaults {
            None => runs_reaching(check, &evidence.runs),
            Some(slowdown) => runs_slower(check, slowdown, &evidence.runs),
        },
        Check::Demonstrations(check) => demonstrations(check, evidence),
        Check::Dagger(check) => dagger(check, evidence),
        Check::Answer(check) => answer(check, evidence.answers.get(&task.id).copied(), exact),
    }
}

fn run_item(run: &RunResult, note: String) -> Item {
    Item {
        kind: "run",
        id: run.id.clone(),
        label: format!(
            "{} on {}, seed {}: {note}",
            run.request.algo,
            run.request.env,
            run.seed()
        ),
        recording_key: run.recording_key.clone(),
    }
}

/// Whether `run` is of the kind the task asks for: algorithm, environment, map,
/// demonstrations, start values, and an end the task accepts.
fn eligible(check: &RunCheck, run: &RunResult) -> bool {
    let same_env = Environment::parse(&run.request.env).ok() == Environment::parse(&check.env).ok();
    let on_map = match &check.map {
        None => true,
        Some(name) => {
            let shipped = labs::env::maps::named(name).map(|map| map.to_text());
            run.map_text.as_deref().map(str::trim) == shipped.as_deref().map(str::trim)
        }
    };
    let ended_well = run.state == "finished" || (check.allow_stopped && run.state == "stopped");
    let started_right = check.params.iter().all(|(name, bound)| {
        run.started_with
            .get(name)
            .is_some_and(|&value| bound.admits(value))
    });
    run.request.algo == check.algo
        && same_env
        && on_map
        && (run.own_demonstrations || !check.own_demonstrations)
        && ended_well
        && (run.changes == 0 || check.allow_changes)
        && started_right
}

/// The runs the task asks for, described: what a run must be to count.
fn describe_runs(check: &RunCheck) -> String {
    let mut words = vec![format!("{} on {}", check.algo, check.env)];
    if let Some(map) = &check.map {
        words.push(format!("on {map}"));
    }
    if check.own_demonstrations {
        words.push("from your own demonstrations".into());
    }
    for (name, bound) in &check.params {
        words.push(format!("with {}", bound.describe(name)));
    }
    words.push(match check.allow_stopped {
        true => "finished or stopped".into(),
        false => "run to its end".into(),
    });
    if !check.allow_changes {
        words.push("no parameter changed while it trained".into());
    }
    words.join(", ")
}

fn reaches(check: &RunCheck, run: &RunResult) -> bool {
    let threshold = &check.reach;
    if threshold.at_end {
        run.last(&threshold.scalar)
            .is_some_and(|v| threshold.met_by(v))
    } else {
        run.first_progress_where(&threshold.scalar, |v| threshold.met_by(v))
            .is_some()
    }
}

fn runs_reaching(check: &RunCheck, runs: &[RunResult]) -> Verdict {
    let mut by_seed: BTreeMap<u64, &RunResult> = BTreeMap::new();
    for run in runs
        .iter()
        .filter(|run| eligible(check, run) && reaches(check, run))
    {
        by_seed.entry(run.seed()).or_insert(run);
    }
    let checked = format!(
        "runs of {}: {}, on {} seed(s); {} found",
        describe_runs(check),
        check.reach.describe(),
        check.seeds,
        by_seed.len()
    );
    let done = by_seed.len() >= check.seeds;
    let evidence = by_seed
        .values()
        .map(|run| run_item(run, check.reach.describe()))
        .collect();
    Verdict {
        status: if done { Status::Done } else { Status::Todo },
        evidence: if done { evidence } else { Vec::new() },
        checked,
    }
}

/// The parameters other than `vary` (and the step budget) are all at their defaults.
fn at_defaults_but(run: &RunResult, defaults: &BTreeMap<String, f64>, vary: &str) -> bool {
    defaults
        .iter()
        .filter(|(name, _)| name.as_str() != vary && name.as_str() != "total_steps")
        .all(|(name, default)| {
            run.started_with
                .get(name)
                .is_some_and(|v| (v - default).abs() <= 1e-12 * default.abs().max(1.0))
        })
}

/// Whether `run` needs at least `steps` to reach the threshold: it gets there that late, or
/// not within that many, or never in a whole run (finished, not stopped) at least as long as
/// `default_run`, which got there: such a run had every step the defaults' run had, under the
/// same schedules (they anneal over a run's length), and still did not get there.
fn takes_at_least(
    run: &RunResult,
    steps: f64,
    default_run: &RunResult,
    threshold: &Threshold,
) -> bool {
    if let Some(took) = run.first_progress_where(&threshold.scalar, |v| threshold.met_by(v)) {
        return took as f64 >= steps;
    }
    let length = |run: &RunResult| run.started_with.get("total_steps").copied();
    let whole_run_as_long = run.state == "finished" && length(run) >= length(default_run);
    run.final_progress() as f64 >= steps || whole_run_as_long
}

/// Runs with only `vary` changed that need `by` times the steps the defaults need on the same
/// seed to reach the threshold (or never reach it within that many, or in a whole run as long).
fn runs_slower(check: &RunCheck, slowdown: &Slowdown, runs: &[RunResult]) -> Verdict {
    let Ok(kind) = registry::run_kind(&check.algo) else {
        unreachable!("the assignment's run kinds are checked when it is loaded")
    };
    let env = Environment::parse(&check.env).expect("checked when the assignment is loaded");
    let defaults: BTreeMap<String, f64> = kind
        .default_params(env)
        .iter()
        .map(|(name, value)| (name.to_string(), value))
        .collect();
    let threshold = &check.reach;
    let eligible: Vec<&RunResult> = runs
        .iter()
        .filter(|run| eligible(check, run) && at_defaults_but(run, &defaults, &slowdown.vary))
        .collect();
    let varied = |run: &RunResult| run.started_with.get(&slowdown.vary).copied();
    let default_value = defaults.get(&slowdown.vary).copied();
    // The defaults' steps to the threshold, per seed: the quickest run of the seed.
    let mut baseline: BTreeMap<u64, (u64, &RunResult)> = BTreeMap::new();
    for run in eligible.iter().filter(|run| varied(run) == default_value) {
        if let Some(steps) = run.first_progress_where(&threshold.scalar, |v| threshold.met_by(v)) {
            let entry = baseline.entry(run.seed()).or_insert((steps, run));
            if steps < entry.0 {
                *entry = (steps, run);
            }
        }
    }
    // Slow runs, by the value `vary` had, one per seed.
    let mut slow: BTreeMap<u64, BTreeMap<u64, &RunResult>> = BTreeMap::new();
    for run in eligible.iter().filter(|run| varied(run) != default_value) {
        let Some(&(needed, default_run)) = baseline.get(&run.seed()) else {
            continue;
        };
        if takes_at_least(run, slowdown.by * needed as f64, default_run, threshold) {
            let value = varied(run).unwrap_or_default().to_bits();
            slow.entry(value)
                .or_default()
                .entry(run.seed())
                .or_insert(run);
        }
    }
    let best = slow.values().max_by_key(|seeds| seeds.len());
    let found = best.map_or(0, BTreeMap::len);
    let checked = format!(
        "runs of {}: for each of {} seed(s), one at the defaults reaching {}, and one with only {} \
         changed (the same value on every seed) taking at least {} times its steps to get there, or \
         never getting there in a whole run as long; {} seed(s) with the defaults, {found} slowed",
        describe_runs(check),
        check.seeds,
        threshold.describe(),
        slowdown.vary,
        slowdown.by,
        baseline.len(),
    );
    let Some(seeds) = best.filter(|_| found >= check.seeds) else {
        return Verdict {
            status: Status::Todo,
            evidence: Vec::new(),
            checked,
        };
    };
    let mut evidence = Vec::new();
    for (seed, run) in seeds {
        let (steps, default_run) = baseline[seed];
        evidence.push(run_item(
            default_run,
            format!("the defaults, {steps} steps"),
        ));
        let value = varied(run).unwrap_or_default();
        let took = run.first_progress_where(&threshold.scalar, |v| threshold.met_by(v));
        let note = match took {
            Some(took) => format!("{} = {value}, {took} steps", slowdown.vary),
            None => format!(
                "{} = {value}, not within {} steps{}",
                slowdown.vary,
                run.final_progress(),
                if run.state == "finished" {
                    ", its whole run"
                } else {
                    ""
                }
            ),
        };
        evidence.push(run_item(run, note));
    }
    Verdict {
        status: Status::Done,
        evidence,
        checked,
    }
}

fn demonstrations(check: &DemonstrationCheck, evidence: &Evidence) -> Verdict {
    let good: Vec<Item> = evidence
        .demonstrations
        .iter()
        .filter(|d| {
            Environment::parse(&d.env).ok() == Environment::parse(&check.env).ok()
                && (check.map.is_none() || d.map_name == check.map)
                && check.min_return.is_none_or(|low| d.episode_return >= low)
        })
        .map(|d| Item {
            kind: "demonstration",
            id: d.id.to_string(),
            label: format!("{}: return {}", d.name, d.episode_return),
            recording_key: None,
        })
        .collect();
    let mut checked = format!("saved demonstrations on {}", check.env);
    if let Some(map) = &check.map {
        checked.push_str(&format!(" on {map}"));
    }
    if let Some(low) = check.min_return {
        checked.push_str(&format!(" with a return of at least {low}"));
    }
    checked.push_str(&format!(": {} needed, {} found", check.count, good.len()));
    let done = good.len() >= check.count;
    Verdict {
        status: if done { Status::Done } else { Status::Todo },
        evidence: if done { good } else { Vec::new() },
        checked,
    }
}

fn dagger(check: &DaggerCheck, evidence: &Evidence) -> Verdict {
    let labelled = |finished: usize| finished.saturating_sub(1);
    let best = evidence
        .dagger
        .iter()
        .filter(|s| {
            Environment::parse(&s.env).ok() == Environment::parse(&check.env).ok()
                && (check.map.is_none() || s.map_name == check.map)
        })
        .max_by_key(|s| s.finished_rounds);
    let rounds = best.map_or(0, |s| labelled(s.finished_rounds));
    let mut checked = format!("a DAgger session on {}", check.env);
    if let Some(map) = &check.map {
        checked.push_str(&format!(" on {map}"));
    }
    checked.push_str(&format!(
        " with {} rounds labelled after the first: {rounds} labelled",
        check.rounds
    ));
    match best.filter(|_| rounds >= check.rounds) {
        Some(session) => Verdict {
            status: Status::Done,
            evidence: vec![Item {
                kind: "dagger",
                id: session.id.to_string(),
                label: format!("DAgger session {}: {rounds} rounds labelled", session.id),
                recording_key: None,
            }],
            checked,
        },
        None => Verdict {
            status: Status::Todo,
            evidence: Vec::new(),
            checked,
        },
    }
}

fn answer(check: &AnswerCheck, given: Option<f64>, exact: Option<f64>) -> Verdict {
    let against = format!(
        "{}, as {} computes it, {}",
        check.what,
        check.setting(),
        check.tolerance.describe()
    );
    let verdict = |status, evidence, checked| Verdict {
        status,
        evidence,
        checked,
    };
    let (Some(given), Some(exact)) = (given, exact) else {
        return verdict(
            Status::Todo,
            Vec::new(),
            format!("your answer against {against}"),
        );
    };
    if !check.tolerance.admits(given, exact) {
        let checked = format!("your answer {given} against {against}: it is not within");
        return verdict(Status::Wrong, Vec::new(), checked);
    }
    let item = Item {
        kind: "answer",
        id: given.to_string(),
        label: format!("answered {given}"),
        recording_key: None,
    };
    verdict(
        Status::Done,
        vec![item],
        format!("your answer {given} against {against}"),
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::homework::evidence::MetricRow;
    use crate::store::homework::{DaggerFacts, DemonstrationFacts};

    fn check(text: &str) -> Task {
        let file = format!(
            "title = \"t\"\n[[task]]\nid = \"t\"\nlab = \"ppo\"\npoints = 1\nquestion = \"q\"\n[task.check]\n{text}\n"
        );
        super::super::assignment::Assignment::parse(&file)
            .unwrap()
            .tasks
            .remove(0)
    }

    /// A PPO-Clip run on CartPole at the defaults but `changed`, whose return first reaches 475
    /// at `solved` steps (never: None) of `steps`.
    fn ppo_run(seed: u64, changed: &[(&str, f64)], solved: Option<u64>, steps: u64) -> RunResult {
        let kind = registry::run_kind("ppo-clip").unwrap();
        let mut started_with: BTreeMap<String, f64> = kind
            .default_params(Environment::CartPole)
            .iter()
            .map(|(n, v)| (n.to_string(), v))
            .collect();
        for (name, value) in changed {
            started_with.insert(name.to_string(), *value);
        }
        let rows = (1..=steps / 2048)
            .map(|update| {
                let progress = update * 2048;
                let reached = solved.is_some_and(|at| progress >= at);
                let value = if reached { 500.0 } else { 100.0 };
                MetricRow {
                    update,
                    progress,
                    scalars: [("return".to_string(), value)].into(),
                }
            })
            .collect();
        let request = serde_json::from_value(
            serde_json::json!({"env": "cartpole", "algo": "ppo-clip", "seed": seed}),
        )
        .unwrap();
        RunResult {
            id: format!("run-{seed}-{}", changed.len()),
            request,
            started_with,
            changes: 0,
            state: "finished".into(),
            rows,
            map_text: None,
            own_demonstrations: false,
            recording_key: None,
        }
    }

    const SLOWDOWN: &str = "evidence = \"run\"\nalgo = \"ppo-clip\"\nenv = \"cartpole\"\nseeds = 3\nreach = { scalar = \"return\", at_least = 475 }\nslower_than_defaults = { vary = \"clip_eps\", by = 2 }";

    fn graded(task: &Task, runs: Vec<RunResult>) -> Verdict {
        let evidence = Evidence {
            runs,
            ..Evidence::default()
        };
        grade(task, &evidence, None)
    }

    #[test]
    fn a_slowdown_needs_the_defaults_and_one_changed_value_on_every_seed() {
        let task = check(SLOWDOWN);
        let defaults = |seed, at| ppo_run(seed, &[], Some(at), 100_352);
        let narrow = |seed| ppo_run(seed, &[("clip_eps", 0.001)], None, 100_352);
        let mut runs = vec![
            defaults(0, 40_960),
            defaults(1, 30_720),
            defaults(2, 30_720),
        ];
        runs.extend([narrow(0), narrow(1)]);
        assert_eq!(
            graded(&task, runs.clone()).status,
            Status::Todo,
            "two seeds of three"
        );
        // The third seed slowed by a different clip range does not make three of one value.
        runs.push(ppo_run(2, &[("clip_eps", 0.002)], None, 100_352));
        assert_eq!(graded(&task, runs.clone()).status, Status::Todo);
        runs.push(narrow(2));
        let verdict = graded(&task, runs.clone());
        assert_eq!(verdict.status, Status::Done, "{}", verdict.checked);
        assert_eq!(
            verdict.evidence.len(),
            6,
            "each seed's defaults and its slowed run"
        );
        // A run that solves in less than twice the defaults' steps is not slowed.
        let mut quick = runs[..5].to_vec();
        quick.push(ppo_run(2, &[("clip_eps", 0.001)], Some(40_960), 100_352));
        assert_eq!(graded(&task, quick).status, Status::Todo);
        // Nor one with a second parameter changed.
        let mut two_changed = runs[..5].to_vec();
        two_changed.push(ppo_run(
            2,
            &[("clip_eps", 0.001), ("gamma", 0.9)],
            None,
            100_352,
        ));
        assert_eq!(graded(&task, two_changed).status, Status::Todo);
    }

    #[test]
    fn a_run_that_never_gets_there_in_a_whole_run_as_long_as_the_defaults_is_slowed() {
        let task = check(&format!("{SLOWDOWN}\nallow_stopped = true"));
        // Seed 2's defaults need 60k steps: a whole 100k run cannot show twice that.
        let mut runs: Vec<RunResult> = [(0, 40_960), (1, 30_720), (2, 61_440)]
            .into_iter()
            .map(|(seed, at)| ppo_run(seed, &[], Some(at), 100_352))
            .collect();
        runs.extend((0..2).map(|seed| ppo_run(seed, &[("clip_eps", 0.001)], None, 100_352)));
        let whole = ppo_run(2, &[("clip_eps", 0.001)], None, 100_352);
        let mut stopped = whole.clone();
        stopped.state = "stopped".into();
        let shorter = ppo_run(
            2,
            &[("clip_eps", 0.001), ("total_steps", 40_960.0)],
            None,
            40_960,
        );
        for (third, slowed) in [(whole, true), (stopped, false), (shorter, false)] {
            let state = third.state.clone();
            let mut evidence = runs.clone();
            evidence.push(third);
            let verdict = graded(&task, evidence);
            let expected = if slowed { Status::Done } else { Status::Todo };
            assert_eq!(verdict.status, expected, "{state}: {}", verdict.checked);
        }
    }

    #[test]
    fn a_stopped_or_changed_run_counts_only_where_the_task_allows_it() {
        let strict = check(
            "evidence = \"run\"\nalgo = \"ppo-clip\"\nenv = \"cartpole\"\nreach = { scalar = \"return\", at_least = 475 }",
        );
        let lenient = check(
            "evidence = \"run\"\nalgo = \"ppo-clip\"\nenv = \"cartpole\"\nallow_stopped = true\nallow_changes = true\nreach = { scalar = \"return\", at_least = 475 }",
        );
        let mut stopped = ppo_run(0, &[], Some(20_480), 40_960);
        stopped.state = "stopped".into();
        let mut changed = ppo_run(1, &[], Some(20_480), 40_960);
        changed.changes = 1;
        let mut failed = ppo_run(2, &[], Some(20_480), 40_960);
        failed.state = "failed".into();
        for run in [stopped, changed] {
            assert_eq!(graded(&strict, vec![run.clone()]).status, Status::Todo);
            assert_eq!(graded(&lenient, vec![run]).status, Status::Done);
        }
        assert_eq!(graded(&lenient, vec![failed]).status, Status::Todo);
        let unsolved = ppo_run(3, &[], None, 40_960);
        assert_eq!(graded(&lenient, vec![unsolved]).status, Status::Todo);
    }

    #[test]
    fn demonstrations_and_dagger_rounds_are_counted_on_the_tasks_map() {
        let demonstrations = check(
            "evidence = \"demonstrations\"\nenv = \"gridworld\"\nmap = \"small\"\ncount = 2\nmin_return = 1",
        );
        let saved = |id, map: &str, episode_return| DemonstrationFacts {
            id,
            name: format!("d{id}"),
            env: "gridworld".into(),
            map_name: Some(map.into()),
            episode_return,
        };
        let mut evidence = Evidence {
            demonstrations: vec![
                saved(1, "small", 1.0),
                saved(2, "maze", 1.0),
                saved(3, "small", 0.0),
            ],
            ..Evidence::default()
        };
        assert_eq!(grade(&demonstrations, &evidence, None).status, Status::Todo);
        evidence.demonstrations.push(saved(4, "small", 1.0));
        let verdict = grade(&demonstrations, &evidence, None);
        assert_eq!(verdict.status, Status::Done);
        let ids: Vec<&str> = verdict.evidence.iter().map(|i| i.id.as_str()).collect();
        assert_eq!(ids, ["1", "4"]);

        let dagger =
            check("evidence = \"dagger\"\nenv = \"gridworld\"\nmap = \"small\"\nrounds = 3");
        let session = |finished_rounds| DaggerFacts {
            id: 7,
            env: "gridworld".into(),
            map_name: Some("small".into()),
            finished_rounds,
        };
        evidence.dagger = vec![session(3)];
        assert_eq!(
            grade(&dagger, &evidence, None).status,
            Status::Todo,
            "round 1 is cloning"
        );
        evidence.dagger = vec![session(4)];
        assert_eq!(grade(&dagger, &evidence, None).status, Status::Done);
    }
}
