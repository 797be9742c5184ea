//! `policylab homework check SUBMISSION.zip`: a student's submission verified on this machine
//! (every run rerun from its recorded command and seed, its metrics compared with the ones
//! handed in) and graded against the assignment.

use super::CliError;
use crate::homework::Homework;
use crate::homework::submission::{Submission, Verification, verify};
use std::path::PathBuf;

#[derive(Debug, clap::Subcommand)]
pub enum HomeworkCommand {
    /// Verify and grade a submission; exits with 1 when it does not reproduce.
    Check(CheckArgs),
}

#[derive(Debug, clap::Args)]
pub struct CheckArgs {
    /// The zip a student downloaded from their homework page.
    pub submission: PathBuf,
    /// The assignment to grade against [default: the lecture's own].
    #[arg(long, value_name = "FILE")]
    pub assignment: Option<PathBuf>,
    /// Print the whole verification as JSON.
    #[arg(long)]
    pub json: bool,
}

pub fn run(command: &HomeworkCommand) -> Result<(), CliError> {
    let HomeworkCommand::Check(args) = command;
    let homework =
        Homework::load(args.assignment.as_deref()).map_err(|e| format!("--assignment: {e}"))?;
    let bytes = std::fs::read(&args.submission)
        .map_err(|e| format!("{}: {e}", args.submission.display()))?;
    let submission = Submission::from_zip(&bytes)
        .map_err(|e| format!("{} is not a submission: {e}", args.submission.display()))?;
    let policylab = std::env::current_exe()
        .map_err(|e| CliError::Failed(format!("cannot find this binary to rerun runs: {e}")))?;
    let verification = verify(&submission, &homework, &policylab);
    if args.json {
        let text = serde_json::to_string_pretty(&verification).expect("reports serialise");
        println!("{text}");
    } else {
        print_report(&verification);
    }
    if verification.verified {
        Ok(())
    } else {
        Err(CliError::Failed(format!(
            "the submission is refused: {}",
            verification.refused.join("; ")
        )))
    }
}

fn print_report(verification: &Verification) {
    println!(
        "{}: {} of {} points{}",
        verification.student,
        verification.points,
        verification.total,
        if verification.judged_on_rerun {
            " (made on another processor kind: judged on this machine's reruns)"
        } else {
            ""
        }
    );
    for task in &verification.tasks {
        let status = serde_json::to_value(task.verdict.status).expect("states serialise");
        println!(
            "  {:<28} {:>3}/{:<3} {}  ({})",
            task.id,
            task.earned(),
            task.points,
            status.as_str().unwrap_or_default(),
            task.verdict.checked
        );
    }
    for run in &verification.runs {
        println!("  run {}: {}", run.id, run.note);
    }
}
