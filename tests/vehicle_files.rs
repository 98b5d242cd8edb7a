//! The shipped data files agree with the code: data/vehicle_dynamic.toml is the default
//! parameter set, data/maneuvers/*.csv are the maneuvers' FMPy input files.
use tankdyn::simulation::maneuver::{by_name, names};
use tankdyn::vehicle::params::VehicleParams;

#[test]
fn vehicle_toml_is_the_default_parameter_set() {
    let p = VehicleParams::from_toml_file(std::path::Path::new("data/vehicle_dynamic.toml")).unwrap();
    assert_eq!(p, VehicleParams::default());
}

#[test]
fn maneuver_input_files_match_the_maneuvers() {
    for n in names() {
        let m = by_name(n).unwrap();
        let text = std::fs::read_to_string(format!("data/maneuvers/{n}.csv")).unwrap();
        assert_eq!(text, m.input_csv(0.01), "{n}: regenerate with `cargo test --test vehicle_files -- --ignored`");
    }
}

#[test]
#[ignore = "writes the data files"]
fn regenerate_data_files() {
    let header = "# Default parameters of the dynamic tractor-tank-semitrailer model (tankdyn::vehicle::params).\n# Sources of every value: src/vehicle/params.rs (cited at each value) and docs/vehicle-model.md.\n";
    std::fs::write("data/vehicle_dynamic.toml", format!("{header}{}", toml::to_string(&VehicleParams::default()).unwrap())).unwrap();
    for n in names() {
        std::fs::write(format!("data/maneuvers/{n}.csv"), by_name(n).unwrap().input_csv(0.01)).unwrap();
    }
}
