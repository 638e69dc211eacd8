//! The `seebeseen` command line: parses flags, calls the library, reports errors once.

mod cli;

fn main() -> std::process::ExitCode {
    cli::main()
}
