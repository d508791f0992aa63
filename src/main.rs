use std::process::ExitCode;

fn main() -> ExitCode {
    beamplan::cli::main()
}
