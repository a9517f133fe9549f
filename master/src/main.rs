//! `mrsim`: see `mrsim --help` and the library's `cli` module.

fn main() -> std::process::ExitCode {
    mrsim::cli::main()
}
