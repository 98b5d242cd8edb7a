//! `.tir` reader: the default file's values, and a typed error for each kind of broken file.
use tankdyn::vehicle::tire::tir::{TirFile, TirValue, DEFAULT_TIR};
use tankdyn::vehicle::tire::{TirProperties, TireError};

#[test]
fn default_file_values() {
    let p = TirProperties::default_tire();
    assert_eq!(p.vertical.fnomin, 29912.0);
    assert_eq!(p.vertical.vertical_stiffness, 8.4855e5);
    assert_eq!(p.dimension.unloaded_radius, 0.499);
    assert_eq!(p.lateral.pky1, -9.5432);
    assert_eq!(p.lateral.pdy1, -1.1188);
    assert_eq!(p.longitudinal.pdx1, 0.84003);
    assert_eq!(p.longitudinal.pvx1, -0.0);
    assert_eq!(p.aligning.qdz6, -2.5776e-3);
    assert_eq!(p.model.property_file_format, "MF_05");
    assert!(p.model.friction_ellipse, "FE_METHOD = 'YES'");
    assert_eq!(p.model.vxlow, 1.0);
    assert_eq!(p.slip_angle_range.alpmax, 0.19687);
    assert_eq!(p.vertical_force_range.fzmax, 42193.0);
    // Absent from the file -> neutral defaults.
    assert_eq!(p.lateral.rey1, 0.0);
    assert_eq!(p.scaling.lgax, 1.0);
    // The file on disk equals the embedded copy.
    let on_disk = TirProperties::from_path(concat!(env!("CARGO_MANIFEST_DIR"), "/data/335_65R22_5_G275MSA_95psi.tir")).unwrap();
    assert_eq!(on_disk, p);
}

#[test]
fn raw_file_tables_and_strings() {
    let f = TirFile::parse(DEFAULT_TIR).unwrap();
    assert_eq!(f.tables["SHAPE"].len(), 10);
    assert_eq!(f.tables["SHAPE"][9], vec![0.90, 1.00]);
    assert_eq!(f.tables["BOTTOMING_CURVE"].len(), 3);
    assert_eq!(f.tables["BOTTOMING_CURVE"][2], vec![0.30546, 563080.0]);
    assert_eq!(f.sections["GOODYEAR"]["TEST_NUMBER"].value, TirValue::Text(String::new()));
    assert_eq!(f.sections["UNITS"]["ANGLE"].value, TirValue::Text("radians".into()));
    // A comment character inside quotes is text; outside it starts a comment.
    let g = TirFile::parse("[A]\nNAME = 'a$b!c' $ comment\nX = 1.0D+03 ! comment\n").unwrap();
    assert_eq!(g.sections["A"]["NAME"].value, TirValue::Text("a$b!c".into()));
    assert_eq!(g.sections["A"]["X"].value, TirValue::Number(1000.0));
}

fn replace_line(key: &str, new_line: Option<&str>) -> String {
    DEFAULT_TIR
        .lines()
        .filter_map(|l| if l.trim_start().starts_with(key) && l.contains('=') { new_line.map(str::to_string) } else { Some(l.to_string()) })
        .collect::<Vec<_>>()
        .join("\n")
}

fn line_of(key: &str) -> usize {
    DEFAULT_TIR.lines().position(|l| l.trim_start().starts_with(key) && l.contains('=')).unwrap() + 1
}

#[test]
fn missing_file_names_the_path() {
    match TirProperties::from_path("/nonexistent/dir/tire.tir") {
        Err(TireError::Io { path, .. }) => assert_eq!(path.to_str().unwrap(), "/nonexistent/dir/tire.tir"),
        other => panic!("{other:?}"),
    }
}

#[test]
fn missing_required_coefficient_names_the_key() {
    for (key, section) in [("PKY1 ", "LATERAL_COEFFICIENTS"), ("FNOMIN", "VERTICAL"), ("QBZ1 ", "ALIGNING_COEFFICIENTS")] {
        let err = TirProperties::parse(&replace_line(key, None)).unwrap_err();
        assert_eq!(err, TireError::MissingCoefficient { section: match section {
            "LATERAL_COEFFICIENTS" => "LATERAL_COEFFICIENTS", "VERTICAL" => "VERTICAL", _ => "ALIGNING_COEFFICIENTS" }, key: match key.trim() {
            "PKY1" => "PKY1", "FNOMIN" => "FNOMIN", _ => "QBZ1" } });
        assert!(err.to_string().contains(key.trim()), "{err}");
    }
}

#[test]
fn malformed_line_names_the_line() {
    let n = line_of("PCX1");
    let err = TirProperties::parse(&replace_line("PCX1", Some("PCX1   1.4"))).unwrap_err();
    match err {
        TireError::MalformedLine { line, text, .. } => {
            assert_eq!(line, n);
            assert_eq!(text, "PCX1   1.4");
        }
        other => panic!("{other:?}"),
    }
    assert!(matches!(TirFile::parse("[A\nX = 1"), Err(TireError::MalformedLine { line: 1, .. })));
    assert!(matches!(TirFile::parse("X = 1\n[A]"), Err(TireError::MalformedLine { line: 1, .. })));
    assert!(matches!(TirFile::parse("[A]\nX = 'open"), Err(TireError::MalformedLine { line: 2, .. })));
    assert!(matches!(TirFile::parse("[A]\nX = "), Err(TireError::MalformedLine { line: 2, .. })));
}

#[test]
fn non_finite_value_names_key_line_and_value() {
    for bad in ["NaN", "inf", "1e999", "-Infinity"] {
        let n = line_of("PDX1");
        let err = TirProperties::parse(&replace_line("PDX1", Some(&format!("PDX1 = {bad} $ broken")))).unwrap_err();
        assert_eq!(err, TireError::NonFiniteValue { key: "PDX1".into(), line: n, value: bad.into() });
    }
}

#[test]
fn wrong_type_duplicate_and_units() {
    let err = TirProperties::parse(&replace_line("PCY1", Some("PCY1 = 'abc'"))).unwrap_err();
    assert!(matches!(&err, TireError::WrongValueType { key, value, .. } if key == "PCY1" && value == "abc"), "{err:?}");
    let dup = DEFAULT_TIR.replace("PCY1 ", "PCY1 = 1\nPCY1 ");
    assert!(matches!(TirProperties::parse(&dup), Err(TireError::DuplicateKey { key, .. }) if key == "PCY1"));
    let mm = DEFAULT_TIR.replace("'meter'", "'mm'");
    assert_eq!(TirProperties::parse(&mm).unwrap_err(), TireError::UnsupportedUnit { key: "LENGTH".into(), value: "mm".into() });
    let zero_radius = replace_line("UNLOADED_RADIUS", Some("UNLOADED_RADIUS = 0"));
    assert!(matches!(TirProperties::parse(&zero_radius), Err(TireError::InvalidCoefficient { key: "UNLOADED_RADIUS", .. })));
}

#[test]
fn serde_round_trip_json_and_toml() {
    let p = TirProperties::default_tire();
    let json = serde_json::to_string(&p).unwrap();
    assert_eq!(serde_json::from_str::<TirProperties>(&json).unwrap(), p);
    let toml_text = toml::to_string(&p).unwrap();
    assert_eq!(toml::from_str::<TirProperties>(&toml_text).unwrap(), p);
}

#[test]
fn rolling_radius_values() {
    let p = TirProperties::default_tire();
    // Re = R0 - Fz0/Cz (DREFF atan(BREFF) + FREFF) at Fz = Fz0: 0.499 - 0.035251 * 0.163 * atan(8.399).
    let expected = 0.499 - 29912.0 / 8.4855e5 * (0.163 * 8.399_f64.atan());
    assert!((p.effective_rolling_radius(29912.0) - expected).abs() < 1e-12);
    assert!((p.loaded_radius(29912.0) - (0.499 - 29912.0 / 8.4855e5)).abs() < 1e-12);
    assert_eq!(p.effective_rolling_radius(0.0), 0.499);
}
