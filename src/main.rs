//! The `ikpath` command line. All of it, parsing included, lives in the library
//! (`ikpath::cli`, feature `cli`).

fn main() -> std::process::ExitCode {
    ikpath::cli::main()
}
