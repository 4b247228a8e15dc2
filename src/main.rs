//! The `fibernet` command line (INTERFACE.md). Thin: parsing and formatting only; every number
//! comes from the library.

mod cli;

fn main() {
    std::process::exit(cli::run());
}
