//! Subcommand dispatch. Each subcommand lives in its own file.
#![forbid(unsafe_code)]
#![deny(missing_docs)]
use clap::{Parser, Subcommand};

mod rollover;
mod package;
mod section;
mod simulate;
mod slosh;
mod modes;
mod optimize;
mod reference;
use package::PackageArgs;

#[derive(Parser)]
#[command(name = "tankdyn", version, about = "Partly-filled tank vehicle dynamics (Kang 2001) and FMI 2.0 FMUs")]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Package the FMUs into fmu/*.fmu
    Package(PackageArgs),
    /// Characteristics of a tank cross-section and a PNG with its free surface
    Section(section::SectionArgs),
    /// Roll-plane c.g. shift vs lateral acceleration (CSV + PNG of c.g. trajectories)
    Slosh(slosh::SloshArgs),
    /// Linear sloshing modes of a section at a fill: frequencies, modal masses, heights
    Modes(modes::ModesArgs),
    /// Tank cross-section shape optimisation (thesis sections 2.5-2.6)
    Optimize(optimize::OptimizeArgs),
    /// Static rollover thresholds vs fill (thesis ch. 3): CSV, PNG, gains table, histories
    Rollover(rollover::RolloverArgs),
    /// Run a maneuver of the dynamic vehicle model natively (CSV + PNG + FMPy input CSV)
    Simulate(simulate::SimulateArgs),
    /// Write the cross-check reference results (<Model>_in.csv, _ref.csv, _ref.opt) to reference/
    Reference(reference::ReferenceArgs),
}


pub fn run() -> Result<(), Box<dyn std::error::Error>> {
    let cli = Cli::parse();
    match cli.command {
        Command::Package(a) => package::run(a),
        Command::Section(a) => section::run(a),
        Command::Slosh(a) => slosh::run(a),
        Command::Modes(a) => modes::run(a),
        Command::Optimize(a) => optimize::run(a),
        Command::Rollover(a) => rollover::run(a),
        Command::Simulate(a) => simulate::run(a),
        Command::Reference(a) => reference::run(a),
    }
}
