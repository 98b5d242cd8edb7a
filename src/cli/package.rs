//! `tankdyn package`: write the FMUs (fmu/*.fmu) and check or refresh the golden copies of
//! their modelDescription.xml.
#![forbid(unsafe_code)]

use std::path::PathBuf;

#[derive(clap::Args)]
pub struct PackageArgs {
    /// Output directory
    #[arg(long, default_value = "fmu")]
    pub out: PathBuf,
    /// The cdylib to ship (default: libtankdyn.so next to this executable)
    #[arg(long)]
    pub library: Option<PathBuf>,
    /// Rewrite modelDescription/<model>.xml from the code instead of packaging
    #[arg(long)]
    pub update_golden: bool,
}

pub fn run(args: PackageArgs) -> Result<(), Box<dyn std::error::Error>> {
    let root = PathBuf::from(".");
    for info in tankdyn::fmi::product_models() {
        if args.update_golden {
            let path = tankdyn::packaging::update_golden(&root, info)?;
            println!("wrote {}", path.display());
            continue;
        }
        let library = args.library.clone().unwrap_or_else(tankdyn::packaging::default_library_path);
        let path = tankdyn::packaging::write_fmu(info, &library, &args.out)?;
        println!("wrote {} ({} {})", path.display(), info.model_identifier, info.guid);
    }
    Ok(())
}
