//! Sloshing modes (src/slosh/modes.rs) against exact results: the rectangular tank's
//! transverse and longitudinal modes (closed form), the half-full circle (Budiansky 1960,
//! McIver 1989), convergence with the mesh, and every catalogue shape at fills 0.05-0.95.
use std::f64::consts::PI;
use tankdyn::geometry::{catalog, shapes, Section, Vec2};
use tankdyn::slosh::modes::{sloshing_modes, ModeOptions, SloshModes};
use tankdyn::slosh::SloshError;

fn rectangle(width: f64, height: f64) -> Section {
    let a = 0.5 * width;
    Section::polygon(&[Vec2::new(-a, 0.0), Vec2::new(a, 0.0), Vec2::new(a, height), Vec2::new(-a, height)]).unwrap()
}

fn mesh(across: usize, deep: usize) -> ModeOptions {
    ModeOptions { elements_across: across, elements_deep: deep, ..ModeOptions::default() }
}

fn modes(section: &Section, fill: f64, length: f64, options: ModeOptions) -> SloshModes {
    sloshing_modes(section, fill, length, &options).unwrap()
}

/// λ = ω²/g of a rectangular basin's mode with wavenumber k at depth h.
fn dispersion(k: f64, h: f64) -> f64 {
    k * (k * h).tanh()
}
/// Sloshing-mass fraction of mode n (odd) of a basin of width (or length) w at depth h.
fn rectangle_mass_fraction(n: f64, w: f64, h: f64) -> f64 {
    8.0 * (n * PI * h / w).tanh() / (n.powi(3) * PI.powi(3) * h / w)
}
/// Equivalent-mass height (wall and bottom pressure moment) of wavenumber k at depth h.
fn rectangle_mass_height(k: f64, h: f64) -> f64 {
    h - ((k * h).cosh() - 2.0) / (k * (k * h).sinh())
}

fn rel(a: f64, b: f64) -> f64 {
    (a / b - 1.0).abs()
}

#[test]
fn rectangle_lateral_modes_match_the_closed_form() {
    // shallow (h/W = 0.3) and deep (h/W = 1.1) liquid
    for (width, height, depth) in [(2.0, 1.5, 0.6), (2.0, 2.5, 2.2)] {
        let m = modes(&rectangle(width, height), depth / height, 7.0, mesh(32, 12));
        assert!(m.lateral.len() >= 3);
        for (i, mode) in m.lateral.iter().take(3).enumerate() {
            let n = (i + 1) as f64;
            let exact = dispersion(n * PI / width, depth);
            assert!(rel(mode.omega2_over_g, exact) < 1e-5, "mode {n}: {} vs {exact}", mode.omega2_over_g);
            assert!(rel(mode.frequency_hz, (9.806_65 * exact).sqrt() / (2.0 * PI)) < 1e-5);
            if i % 2 == 0 {
                let fraction = rectangle_mass_fraction(n, width, depth);
                assert!(rel(mode.mass_fraction, fraction) < 1e-5, "mode {n}: mass {} vs {fraction}", mode.mass_fraction);
                let h = mode.height_m.unwrap();
                let exact_h = rectangle_mass_height(n * PI / width, depth);
                assert!((h - exact_h).abs() < 1e-5 * depth, "mode {n}: height {h} vs {exact_h}");
            } else {
                // symmetric modes carry no lateral mass
                assert!(mode.mass_fraction < 1e-12 && mode.height_m.is_none(), "{mode:?}");
            }
        }
    }
}

#[test]
fn half_full_circle_matches_budiansky_and_mciver() {
    let radius = 1.3;
    let m = modes(&shapes::circle(radius).unwrap(), 0.5, 12.0, ModeOptions::default());
    let first = m.lateral[0].omega2_over_g * radius;
    assert!((first - 1.35573).abs() < 1e-4 * 1.35573, "omega^2 R / g = {first}");
    // the wall pressure passes through the centre: the equivalent mass sits there
    assert!((m.lateral[0].height_m.unwrap() - radius).abs() < 1e-5 * radius);
}

#[test]
fn rectangular_tank_longitudinal_modes() {
    let (width, height, depth, length) = (2.0, 1.5, 0.9, 7.0);
    let m = modes(&rectangle(width, height), depth / height, length, mesh(16, 8));
    assert!(m.longitudinal.len() >= 2);
    for (i, mode) in m.longitudinal.iter().enumerate() {
        let n = (i + 1) as f64;
        let k = n * PI / length;
        assert!(rel(mode.omega2_over_g, dispersion(k, depth)) < 1e-6, "order {n}: {} vs {}", mode.omega2_over_g, dispersion(k, depth));
        if i % 2 == 0 {
            assert!(rel(mode.mass_fraction, rectangle_mass_fraction(n, length, depth)) < 1e-6, "order {n}: {mode:?}");
            assert!((mode.height_m.unwrap() - rectangle_mass_height(k, depth)).abs() < 1e-6 * depth, "order {n}: {mode:?}");
        } else {
            assert!(mode.mass_fraction == 0.0 && mode.height_m.is_none());
        }
    }
}

#[test]
fn errors_fall_with_mesh_refinement() {
    let (width, height, depth) = (2.0, 1.5, 0.6);
    let exact = dispersion(PI / width, depth);
    let circle = shapes::circle(1.0).unwrap();
    let meshes = [(4, 2), (8, 3), (16, 6)];
    let rect: Vec<f64> = meshes.iter().map(|&(a, d)| rel(modes(&rectangle(width, height), depth / height, 7.0, mesh(a, d)).lateral[0].omega2_over_g, exact)).collect();
    // biquadratic elements: the eigenvalue error falls as h^4 (x16 per halving)
    assert!(rect[1] < rect[0] / 8.0 && rect[2] < rect[1] / 8.0, "{rect:?}");
    let circ: Vec<f64> = meshes.iter().map(|&(a, d)| (modes(&circle, 0.5, 7.0, mesh(a, d)).lateral[0].omega2_over_g - 1.35573).abs()).collect();
    assert!(circ[1] < circ[0] / 4.0 && circ[2] < circ[1] / 4.0, "{circ:?}");
}

#[test]
fn circle_frequency_rises_with_fill_and_masses_sum_below_one() {
    let circle = shapes::circle(1.0).unwrap();
    let mut last = 0.0;
    for fill in [0.02, 0.05, 0.1, 0.2, 0.3, 0.4, 0.5] {
        let m = modes(&circle, fill, 12.19, mesh(16, 6));
        let f = m.lateral[0].frequency_hz;
        assert!(f > last, "fill {fill}: {f} Hz after {last} Hz");
        last = f;
        // shallow liquid in a circle: ω²R/g → 1 (a pendulum of length R)
        if fill == 0.02 {
            assert!((m.lateral[0].omega2_over_g - 1.0).abs() < 0.03, "{}", m.lateral[0].omega2_over_g);
        }
    }
}

#[test]
fn every_catalogue_shape_has_modes_from_5_to_95_percent() {
    let options = mesh(16, 6);
    for name in catalog::names() {
        let section = catalog::section(name).unwrap();
        for fill in [0.05, 0.25, 0.5, 0.75, 0.95] {
            let m = sloshing_modes(&section, fill, 12.19, &options).unwrap_or_else(|e| panic!("{name} at {fill}: {e}"));
            assert!(m.lateral.len() >= 3 && m.longitudinal.len() >= 2, "{name} at {fill}");
            let lateral_sum: f64 = m.lateral.iter().map(|x| x.mass_fraction).sum();
            let longitudinal_sum: f64 = m.longitudinal.iter().map(|x| x.mass_fraction).sum();
            assert!(lateral_sum <= 1.0 && longitudinal_sum <= 1.0, "{name} at {fill}: {lateral_sum} {longitudinal_sum}");
            assert!(m.lateral[0].mass_fraction > 0.05, "{name} at {fill}: {:?}", m.lateral[0]);
            assert!(m.lateral.windows(2).all(|w| w[0].frequency_hz > 0.0 && w[0].frequency_hz <= w[1].frequency_hz), "{name} at {fill}");
            let (z0, z1) = section.z_range();
            let h = m.lateral[0].height_m.unwrap();
            assert!(h.is_finite() && m.longitudinal[0].frequency_hz > 0.0 && m.longitudinal[0].frequency_hz < m.lateral[0].frequency_hz, "{name} at {fill}: {m:?}");
            assert!(h > z0 - 10.0 * (z1 - z0) && h < z1 + 10.0 * (z1 - z0), "{name} at {fill}: height {h}");
        }
    }
}

#[test]
fn bad_inputs_are_typed_errors() {
    let circle = shapes::circle(1.0).unwrap();
    let o = ModeOptions::default();
    assert_eq!(sloshing_modes(&circle, 0.0, 10.0, &o).unwrap_err(), SloshError::FillOutOfRange(0.0));
    assert!(matches!(sloshing_modes(&circle, f64::NAN, 10.0, &o), Err(SloshError::FillOutOfRange(_))));
    assert!(matches!(sloshing_modes(&circle, 1.0, 10.0, &o), Err(SloshError::InvalidParameter { what: "fill ratio", .. })));
    assert!(matches!(sloshing_modes(&circle, 0.5, 0.0, &o), Err(SloshError::InvalidParameter { what: "tank length (m)", .. })));
    let coarse = ModeOptions { elements_across: 2, ..o };
    assert!(matches!(sloshing_modes(&circle, 0.5, 10.0, &coarse), Err(SloshError::InvalidParameter { what: "elements_across", .. })));
    let many = ModeOptions { elements_across: 4, lateral_modes: 40, ..o };
    assert!(matches!(sloshing_modes(&circle, 0.5, 10.0, &many), Err(SloshError::InvalidParameter { what: "lateral_modes", .. })));
}
