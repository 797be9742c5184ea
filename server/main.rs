fn main() -> std::process::ExitCode {
    let matches = policylab::cli::command().get_matches();
    match policylab::cli::run(matches) {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(error) => {
            eprintln!("error: {error}");
            std::process::ExitCode::from(error.exit_code())
        }
    }
}
