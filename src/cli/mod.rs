//! Subcommand dispatch. Each subcommand lives in its own file.
use clap::{Parser, Subcommand};

mod section;
mod simulate;
mod slosh;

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
    /// Run a maneuver of the dynamic vehicle model natively (CSV + PNG + FMPy input CSV)
    Simulate(simulate::SimulateArgs),
}

#[derive(clap::Args)]
struct PackageArgs {
    /// Output directory
    #[arg(long, default_value = "fmu")]
    out: std::path::PathBuf,
}

pub fn run() -> Result<(), Box<dyn std::error::Error>> {
    let cli = Cli::parse();
    match cli.command {
        Command::Package(_a) => Err("packaging not implemented yet".into()),
        Command::Section(a) => section::run(a),
        Command::Slosh(a) => slosh::run(a),
        Command::Simulate(a) => simulate::run(a),
    }
}
