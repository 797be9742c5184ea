//! Homework: an assignment's tasks, each checked by the server on a student's own evidence
//! (their runs' recorded metrics, saved demonstrations, DAgger sessions, and answers compared
//! with the exact labs' own computation), and submissions from students' own machines,
//! verified by rerunning every run.

pub mod assignment;
pub mod evidence;
pub mod grading;
pub mod submission;

use assignment::{Assignment, AssignmentError, Check, Task};
use evidence::Evidence;
use grading::{Status, Verdict};
use serde::Serialize;
use std::collections::BTreeMap;

/// An assignment with the exact value of each of its answer tasks, computed once at load.
pub struct Homework {
    pub assignment: Assignment,
    exact: BTreeMap<String, f64>,
}

/// A task as a student or the instructor reads it, with its state.
#[derive(Debug, Clone, Serialize)]
pub struct TaskState {
    pub id: String,
    pub lab: String,
    /// The lab page that shows the task, and its title.
    pub path: &'static str,
    pub lab_title: &'static str,
    pub question: String,
    pub points: u32,
    /// Whether the page takes a number for it.
    pub answer: bool,
    #[serde(flatten)]
    pub verdict: Verdict,
}

impl TaskState {
    /// The points it earns: all of them once done.
    pub fn earned(&self) -> u32 {
        if self.verdict.status == Status::Done {
            self.points
        } else {
            0
        }
    }
}

impl Homework {
    pub fn new(assignment: Assignment) -> Result<Homework, AssignmentError> {
        let mut exact = BTreeMap::new();
        for task in &assignment.tasks {
            if let Check::Answer(check) = &task.check {
                let value = check
                    .exact()
                    .map_err(|why| AssignmentError(format!("task '{}': {why}", task.id)))?;
                exact.insert(task.id.clone(), value);
            }
        }
        Ok(Homework { assignment, exact })
    }

    /// The lecture's own assignment.
    pub fn lecture() -> Homework {
        Homework::new(Assignment::lecture()).expect("the shipped assignment computes")
    }

    /// The assignment in `path`, or the lecture's without one.
    pub fn load(path: Option<&std::path::Path>) -> Result<Homework, AssignmentError> {
        let Some(path) = path else {
            return Ok(Homework::lecture());
        };
        let text = std::fs::read_to_string(path)
            .map_err(|e| AssignmentError(format!("{}: {e}", path.display())))?;
        let assignment = Assignment::parse(&text)
            .map_err(|e| AssignmentError(format!("{}: {}", path.display(), e.0)))?;
        Homework::new(assignment)
    }

    fn state_of(&self, task: &Task, evidence: &Evidence) -> TaskState {
        let page = task.page().expect("tasks' labs are checked when loaded");
        TaskState {
            id: task.id.clone(),
            lab: task.lab.clone(),
            path: page.path,
            lab_title: page.title,
            question: task.question.clone(),
            points: task.points,
            answer: matches!(task.check, Check::Answer(_)),
            verdict: grading::grade(task, evidence, self.exact.get(&task.id).copied()),
        }
    }

    /// Every task's state on one student's evidence, in the assignment's order.
    pub fn grade(&self, evidence: &Evidence) -> Vec<TaskState> {
        self.assignment
            .tasks
            .iter()
            .map(|task| self.state_of(task, evidence))
            .collect()
    }

    /// The task that takes a number, or why `id` is not one.
    pub fn answer_task(&self, id: &str) -> Result<&Task, String> {
        let task = self
            .assignment
            .task(id)
            .ok_or_else(|| format!("the assignment has no task '{id}'"))?;
        match task.check {
            Check::Answer(_) => Ok(task),
            _ => Err(format!(
                "task '{id}' is completed by your own work, which the server checks; it takes no answer"
            )),
        }
    }
}
