//! `tankdyn reference`: write the cross-check reference results of
//! TankSlosh and TankVehicle to `<out>/<Model>/` from the library (see `tankdyn::reference`).
#![forbid(unsafe_code)]
#![deny(missing_docs)]

use std::path::PathBuf;

#[derive(clap::Args)]
pub struct ReferenceArgs {
    /// Output directory (the shipped copies live in reference/)
    #[arg(long, default_value = "reference")]
    pub out: PathBuf,
}

pub fn run(a: ReferenceArgs) -> Result<(), Box<dyn std::error::Error>> {
    for path in tankdyn::reference::write_all(&a.out)? {
        println!("wrote {}", path.display());
    }
    Ok(())
}
