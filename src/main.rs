//! `mobot`: run a scenario (built-in or a file), replay and verify a recording, draw one.
//! API.md's "Command line" section is the contract; [`cli`] has one file per command.

mod cli;

fn main() -> std::process::ExitCode {
    cli::main()
}
