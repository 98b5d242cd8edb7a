//! Subcommand dispatch. Each subcommand lives in its own file.
use clap::{Parser, Subcommand};

mod package;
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
}


pub fn run() -> Result<(), Box<dyn std::error::Error>> {
    let cli = Cli::parse();
    match cli.command {
        Command::Package(a) => package::run(a),
    }
}
