//! The catalogue against the thesis' printed numbers (tank_catalog.csv; section 2.2,
//! Tables 2.2-2.4, Figure 2.17).
use tankdyn::geometry::catalog::{self, SectionKind};
use tankdyn::geometry::{GeometryError, Segment};

/// Rows whose printed data do not close exactly (reference/README.md): reported, not asserted.
const EXCEPTED: [&str; 3] = ["opt_4", "opt_5", "uzcg0_0.96"];

#[test]
fn catalogue_reproduces_printed_cg_heights_and_perimeters() {
    let names = catalog::names();
    assert_eq!(names.len(), 22);
    println!("{:<16} {:>8} {:>8} {:>8} {:>8} {:>8} {:>8} {:>9}  angles a1..a5 (deg)", "name", "cg_pr", "cg", "d_cg", "P_pr", "P", "d_P", "max_res");
    let mut failures = Vec::new();
    for n in &names {
        let e = catalog::entry(n).unwrap();
        let d_cg = e.cg_height_residual();
        let d_p = e.perimeter_residual();
        let rec = e.reconstruction.as_ref();
        println!(
            "{:<16} {:>8.3} {:>8.4} {:>+8.4} {:>8} {:>8.4} {:>8} {:>9}  {}",
            n,
            e.row.printed_cg_height,
            e.section.centroid().z,
            d_cg,
            e.row.printed_perimeter.map_or("-".into(), |p| format!("{p:.2}")),
            e.section.perimeter(),
            d_p.map_or("-".into(), |d| format!("{d:+.4}")),
            rec.map_or("-".into(), |r| format!("{:.2e}", r.max_abs_residual)),
            e.params.map_or(String::new(), |p| p.angles.iter().map(|a| format!("{:.3}", a.to_degrees())).collect::<Vec<_>>().join(" ")),
        );
        if let Some(r) = rec {
            for x in &r.residuals {
                println!("    {:<22} target {:>9.4} computed {:>9.5} residual {:+.2e}", x.name, x.target, x.computed, x.residual);
            }
        }
        // Width and height as printed (to the table's rounding).
        assert!((e.section.width() - e.row.width).abs() < 0.01 || EXCEPTED.contains(n), "{n} width {}", e.section.width());
        assert!((e.section.height() - e.row.height).abs() < 0.01 || EXCEPTED.contains(n), "{n} height {}", e.section.height());
        if EXCEPTED.contains(n) {
            continue;
        }
        // 0.005 m plus 1e-4 m for the printed 2-decimal rounding of the inputs.
        if d_cg.abs() > 0.0051 {
            failures.push(format!("{n}: cg residual {d_cg:+.5}"));
        }
        if let Some(d) = d_p {
            if d.abs() > 0.005 && *n != "optimal_oval" {
                failures.push(format!("{n}: perimeter residual {d:+.5}"));
            }
        }
    }
    assert!(failures.is_empty(), "{failures:#?}");
}

#[test]
fn section_2_2_conventional_tanks() {
    // Thesis section 2.2: c.g. heights 1.015 (circular), 1.00 (elliptic), 0.825 (modified-oval),
    // 0.75 (modified-square); modified_oval area 3.2586 m2.
    for (name, cg) in [("circular", 1.015), ("elliptic", 1.00), ("modified_oval", 0.825), ("modified_square", 0.75)] {
        let s = catalog::section(name).unwrap();
        assert!((s.centroid().z - cg).abs() < 0.0005, "{name}: cg {}", s.centroid().z);
        assert!(s.centroid().y.abs() < 1e-12);
        assert!(s.z_range().0.abs() < 1e-12, "{name}: lowest point not at z = 0");
    }
    let oval = catalog::section("modified_oval").unwrap();
    assert!((oval.area() - 3.2586).abs() < 5e-5, "modified_oval area {}", oval.area());
    let circ = catalog::section("circular").unwrap();
    assert!((circ.area() - 3.2365).abs() < 5e-5);
}

#[test]
fn catalogue_kinds_are_exact_shapes() {
    let c = catalog::entry("circular").unwrap();
    assert_eq!(c.kind, SectionKind::Circle);
    assert!(matches!(c.section.segments(), [Segment::Arc { semi_y, semi_z, .. }] if semi_y == semi_z));
    let e = catalog::entry("elliptic").unwrap();
    assert!(matches!(e.section.segments(), [Segment::Arc { semi_y, semi_z, .. }] if (semi_y - 1.05).abs() < 1e-15 && (semi_z - 1.0).abs() < 1e-15));
    let q = catalog::entry("modified_square").unwrap();
    let lines = q.section.segments().iter().filter(|s| matches!(s, Segment::Line { .. })).count();
    assert_eq!((lines, q.section.segments().len()), (4, 8));
    assert!((q.section.width() - 2.26).abs() < 1e-12 && (q.section.height() - 1.5).abs() < 1e-12);
    let o = catalog::entry("optimal_oval").unwrap();
    let a = o.params.unwrap().angles;
    assert!((a[0] - a[4]).abs() < 1e-12 && (a[1] - a[3]).abs() < 1e-12);
}

#[test]
fn names_match_exactly_then_case_insensitively() {
    assert!(catalog::entry("OPT1").is_ok());
    let lower = catalog::entry("opt1").unwrap();
    assert_eq!(lower.row.name, "OPT1");
    // Exact match wins over case-insensitive.
    assert_eq!(catalog::entry("OPT2u").unwrap().row.name, "OPT2u");
    assert_eq!(catalog::entry("opt_1").unwrap().row.name, "opt_1");
    match catalog::section("no_such_tank") {
        Err(GeometryError::UnknownSection { name, known }) => {
            assert_eq!(name, "no_such_tank");
            assert!(known.contains("modified_oval"));
        }
        other => panic!("{other:?}"),
    }
}
