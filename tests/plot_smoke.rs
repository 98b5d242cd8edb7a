//! The plot helpers write real PNG files (checked by signature and size).
use std::f64::consts::PI;
use tankdyn::geometry::{HalfPlane, Section, Segment, Vec2};
use tankdyn::plot::{self, Panel, Series};

fn png_ok(p: &std::path::Path) {
    let bytes = std::fs::read(p).unwrap();
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n");
    assert!(bytes.len() > 2000);
}

#[test]
fn line_chart_and_section_png() {
    let dir = std::env::temp_dir().join(format!("tankdyn-plot-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let s = Series::new("sin", (0..50).map(|i| (i as f64 * 0.1, (i as f64 * 0.1).sin())).collect());
    let p1 = dir.join("chart.png");
    plot::line_chart(&p1, "test", "x", "y", &[s.clone()]).unwrap();
    png_ok(&p1);
    let p2 = dir.join("panels.png");
    let panel = Panel { title: "a".into(), x_label: "x".into(), y_label: "y".into(), series: vec![s] };
    plot::panels(&p2, "two", &[panel.clone(), panel], 2).unwrap();
    png_ok(&p2);
    let sec = Section::from_segments(vec![Segment::circular_arc(Vec2::new(0.0, 1.0), 1.0, -PI / 2.0, 2.0 * PI)], true).unwrap();
    let n = Vec2::new(0.3f64.sin(), 0.3f64.cos());
    let (off, clip) = sec.offset_for_area(n, 0.4 * sec.area()).unwrap();
    let p3 = dir.join("section.png");
    let cg = clip.moments.centroid().unwrap();
    plot::section_with_liquid(&p3, "circle 40 %", &sec, HalfPlane { normal: n, offset: off }, &[("liquid c.g.".into(), cg)]).unwrap();
    png_ok(&p3);
    // bad input: NaN is named, nothing panics
    let bad = Series::new("bad", vec![(0.0, f64::NAN)]);
    let e = plot::line_chart(&dir.join("bad.png"), "t", "x", "y", &[bad]).unwrap_err();
    assert!(e.to_string().contains("NaN"), "{e}");
    eprintln!("{}", dir.display());
}

#[test]
fn chart_with_legend_column_dashed_and_equal_aspect() {
    use tankdyn::plot::{chart, ChartSpec, Curve};
    let dir = std::env::temp_dir().join(format!("tankdyn-plot-chart-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let circle = Series::new("unit circle", (0..=64).map(|i| { let t = i as f64 * PI / 32.0; (t.cos(), 1.0 + t.sin()) }).collect());
    let line = Series::new("limit", vec![(-1.0, 0.5), (1.0, 0.5)]);
    let mut spec = ChartSpec::new("outline", "y (m)", "z (m)");
    spec.equal_aspect = true;
    spec.y_include = vec![0.0];
    let p = dir.join("chart_outline.png");
    chart(&p, &spec, &[Curve::solid(circle), Curve::dashed(line).with_color(3)]).unwrap();
    png_ok(&p);
    // no data is an error naming the file
    assert!(chart(&dir.join("empty.png"), &spec, &[]).is_err());
}
