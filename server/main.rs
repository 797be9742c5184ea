use clap::Parser;
use policylab::cli::Cli;

fn main() -> std::process::ExitCode {
    let cli = Cli::parse();
    match policylab::cli::run(cli) {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(error) => {
            eprintln!("error: {error}");
            std::process::ExitCode::from(2)
        }
    }
}
