//! `tankdyn` command-line interface: analyses of the thesis, FMU packaging, simulations.
#![forbid(unsafe_code)]
#![deny(missing_docs)]

mod cli;

fn main() {
    if let Err(e) = cli::run() {
        eprintln!("error: {e}");
        std::process::exit(1);
    }
}
