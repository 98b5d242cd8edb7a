//! `tankdyn` command-line interface: analyses of the thesis, FMU packaging, simulations.
#![forbid(unsafe_code)]

mod cli;

fn main() {
    if let Err(e) = cli::run() {
        eprintln!("error: {e}");
        std::process::exit(1);
    }
}
