//! The shipped cross-check reference files (reference/<Model>/, issue 6 item 7) equal a fresh
//! generation from the library (`tankdyn::reference`): the .opt files textually, the CSV
//! files numerically (same column names and row count, every value within 1e-9 of its
//! column's largest magnitude; the files carry 13 significant digits, so a change of the
//! model or the maneuver shows, while a last-digit difference of another libm does not).
use std::path::Path;
use tankdyn::reference::{compare_tables, file_names, generate, models, parse_csv, read_shipped, REL_TOL};

const GOLDEN_TOL: f64 = 1e-9;

fn reference_dir() -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("reference")
}

#[test]
fn shipped_reference_files_equal_a_fresh_generation() {
    for model in models() {
        let fresh = generate(model).unwrap();
        let shipped = read_shipped(&reference_dir(), model).unwrap();
        assert_eq!(shipped.len(), 3);
        for ((name, bytes), (fresh_name, text)) in shipped.iter().zip(fresh.files()) {
            assert_eq!(name, &fresh_name);
            let shipped_text = std::str::from_utf8(bytes).unwrap();
            if name.ends_with(".opt") {
                assert_eq!(shipped_text, text, "{name} differs from a fresh generation (`cargo run --release -- reference`)");
                continue;
            }
            let a = parse_csv(name, shipped_text).unwrap();
            let b = parse_csv(name, text).unwrap();
            let worst = compare_tables(name, &b, &a, GOLDEN_TOL).unwrap_or_else(|e| panic!("{e}"));
            println!("{name}: {} rows x {} columns, largest deviation {worst:.2e} of the column scale", a.rows.len(), a.columns.len());
        }
    }
}

#[test]
fn reference_files_follow_the_cross_check_layout() {
    for model in models() {
        let f = generate(model).unwrap();
        assert_eq!(file_names(model), [format!("{model}_in.csv"), format!("{model}_ref.csv"), format!("{model}_ref.opt")]);
        // quoted headers, time first, at most 10 variables
        for (name, text) in [("in", &f.input_csv), ("ref", &f.ref_csv)] {
            let header = text.lines().next().unwrap();
            assert!(header.starts_with("\"time\","), "{model} {name}: {header}");
            assert!(header.split(',').all(|c| c.starts_with('"') && c.ends_with('"')), "{model} {name}: {header}");
        }
        let r = parse_csv("ref", &f.ref_csv).unwrap();
        assert!(r.columns.len() - 1 <= 10, "{model}: {} variables", r.columns.len() - 1);
        assert_eq!(r.rows.len(), 1001);
        // time: 0, 0.01, ..., 10 s
        for (k, row) in r.rows.iter().enumerate() {
            assert!((row[0] - k as f64 * 0.01).abs() < 1e-12, "{model} row {k}: t = {}", row[0]);
        }
        assert_eq!(f.ref_opt, format!("StartTime, 0.0\nStopTime, 10.0\nStepSize, 0.01\nRelTol, {REL_TOL:e}\n"));
        // every variable named in the files is a variable of the FMU with the right causality
        let info = tankdyn::fmi::product_models().into_iter().find(|i| i.model_identifier == model).unwrap();
        let causality = |n: &str| info.variables.iter().find(|v| v.name == n).map(|v| tankdyn::fmi::model_description::causality_name(v.causality));
        for c in &r.columns[1..] {
            assert_eq!(causality(c), Some("output"), "{model}: {c}");
        }
        let i = parse_csv("in", &f.input_csv).unwrap();
        for c in &i.columns[1..] {
            assert_eq!(causality(c), Some("input"), "{model}: {c}");
        }
    }
}

/// The reference is not trivial: TankSlosh's c.g. moves forward under braking and to the
/// right in the left turn (quasi-static free surface, thesis eq. 2.1-2.3), the vehicle
/// turns left and slows down, and a changed maneuver would fail the comparison.
#[test]
fn reference_results_show_the_maneuver() {
    let col = |t: &tankdyn::reference::Table, n: &str| -> Vec<f64> {
        let j = t.columns.iter().position(|c| c == n).unwrap();
        t.rows.iter().map(|r| r[j]).collect()
    };
    let s = parse_csv("TankSlosh_ref.csv", &generate("TankSlosh").unwrap().ref_csv).unwrap();
    let cg_x = col(&s, "cargo.cg.x");
    let cg_y = col(&s, "cargo.cg.y");
    // at 3 s: turning left, not braking -> liquid to the right (y < 0); at 6 s braking -> forward
    assert!(cg_y[300] < -0.05 && cg_x[300].abs() < 1e-9, "cg at 3 s: {} {}", cg_x[300], cg_y[300]);
    assert!(cg_x[600] > 0.1, "cg.x at 6 s: {}", cg_x[600]);
    let v = parse_csv("TankVehicle_ref.csv", &generate("TankVehicle").unwrap().ref_csv).unwrap();
    let speed = col(&v, "tractor.speed");
    let yaw = col(&v, "tractor.yaw_rate");
    assert!((speed[0] - 60.0 / 3.6).abs() < 1e-9 && speed[1000] < speed[200] - 2.0, "speed {} -> {}", speed[200], speed[1000]);
    assert!(yaw[1000] > 0.01, "yaw rate at 10 s: {}", yaw[1000]);
    // the golden comparison can fail: a perturbed table is rejected
    let mut bad = v.clone();
    bad.rows[500][1] *= 1.0 + 1e-6;
    assert!(compare_tables("perturbed", &v, &bad, 1e-9).is_err());
}
