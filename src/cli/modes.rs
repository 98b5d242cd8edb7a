//! `tankdyn modes`: linear sloshing modes (frequency, modal mass, height of the equivalent
//! mass) of a catalogue or custom section at a fill, lateral and longitudinal.
#![forbid(unsafe_code)]
#![deny(missing_docs)]

use std::path::Path;
use tankdyn::geometry::{catalog, custom, Section};
use tankdyn::slosh::modes::{sloshing_modes, Mode, ModeOptions};

/// Arguments of `tankdyn modes`.
#[derive(clap::Args)]
pub struct ModesArgs {
    /// Catalogue name, or a custom section file (JSON/TOML)
    #[arg(long)]
    pub shape: String,
    /// Fill ratio in (0, 1)
    #[arg(long)]
    pub fill: f64,
    /// Tank (compartment) length for the longitudinal modes, m
    #[arg(long, default_value_t = 12.19)]
    pub length: f64,
    /// Elements across the liquid
    #[arg(long, default_value_t = ModeOptions::default().elements_across)]
    pub across: usize,
    /// Elements through the depth
    #[arg(long, default_value_t = ModeOptions::default().elements_deep)]
    pub deep: usize,
    /// Print JSON {"lateral": [...], "longitudinal": [...]} instead of a table
    #[arg(long)]
    pub json: bool,
}

fn section_of(shape: &str) -> Result<Section, tankdyn::geometry::GeometryError> {
    if Path::new(shape).is_file() { custom::load(shape) } else { catalog::section(shape) }
}

fn mode_json(m: &Mode) -> serde_json::Value {
    serde_json::json!({ "freq_hz": m.frequency_hz, "mass_fraction": m.mass_fraction, "height_m": m.height_m })
}

/// Run `tankdyn modes`.
pub fn run(a: ModesArgs) -> Result<(), Box<dyn std::error::Error>> {
    let section = section_of(&a.shape)?;
    let options = ModeOptions { elements_across: a.across, elements_deep: a.deep, ..ModeOptions::default() };
    let modes = sloshing_modes(&section, a.fill, a.length, &options)?;
    if a.json {
        let out = serde_json::json!({
            "shape": a.shape, "fill": modes.fill, "length_m": modes.length_m, "surface_z_m": modes.surface_z_m,
            "lateral": modes.lateral.iter().map(mode_json).collect::<Vec<_>>(),
            "longitudinal": modes.longitudinal.iter().map(mode_json).collect::<Vec<_>>(),
        });
        println!("{}", serde_json::to_string_pretty(&out)?);
        return Ok(());
    }
    println!("{} at fill {}: free surface at z = {:.4} m, width {:.4} m; tank length {} m", a.shape, modes.fill, modes.surface_z_m, modes.surface_width_m, modes.length_m);
    println!("{:<13} {:>3} {:>10} {:>10} {:>14} {:>10}", "direction", "n", "freq_hz", "period_s", "mass_fraction", "height_m");
    for (direction, list) in [("lateral", &modes.lateral), ("longitudinal", &modes.longitudinal)] {
        for (i, m) in list.iter().enumerate() {
            let height = m.height_m.map_or("-".to_string(), |h| format!("{h:.4}"));
            println!("{:<13} {:>3} {:>10.5} {:>10.4} {:>14.6} {:>10}", direction, i + 1, m.frequency_hz, 1.0 / m.frequency_hz, m.mass_fraction, height);
        }
    }
    Ok(())
}
