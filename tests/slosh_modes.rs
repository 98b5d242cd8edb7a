//! Sloshing modes (src/slosh/modes.rs) against exact results.
use tankdyn::geometry::{shapes, Section, Vec2};
use tankdyn::slosh::modes::{sloshing_modes, ModeOptions, SloshModes};

fn rectangle(width: f64, height: f64) -> Section {
    let (a, b) = (0.5 * width, height);
    Section::polygon(&[Vec2::new(-a, 0.0), Vec2::new(a, 0.0), Vec2::new(a, b), Vec2::new(-a, b)]).unwrap()
}

fn opts(across: usize, deep: usize) -> ModeOptions {
    ModeOptions { elements_across: across, elements_deep: deep, ..ModeOptions::default() }
}

fn modes(section: &Section, fill: f64, length: f64, o: ModeOptions) -> SloshModes {
    sloshing_modes(section, fill, length, &o).unwrap()
}

#[test]
fn explore() {
    let (w, hh) = (2.0, 1.5);
    let sec = rectangle(w, hh);
    let h = 0.6;
    let fill = h / hh;
    let pi = std::f64::consts::PI;
    let exact = |n: f64| n * pi / w * (n * pi * h / w).tanh();
    let frac = 8.0 * (pi * h / w).tanh() / (pi.powi(3) * h / w);
    for (a, d) in [(8, 3), (16, 6), (32, 12), (64, 24)] {
        let t = std::time::Instant::now();
        let m = modes(&sec, fill, 6.0, opts(a, d));
        let l1 = m.lateral[0].omega2_over_g;
        println!("{a}x{d}: {:?} err1 {:e} err2 {:e} frac err {:e} t {:?}", m.lateral.iter().map(|x| x.omega2_over_g).collect::<Vec<_>>(), l1 / exact(1.0) - 1.0, m.lateral[1].omega2_over_g / exact(2.0) - 1.0, m.lateral[0].mass_fraction / frac - 1.0, t.elapsed());
        println!("  heights {:?} lon {:?}", m.lateral.iter().map(|x| x.height_m).collect::<Vec<_>>(), m.longitudinal);
    }
    let c = shapes::circle(1.0).unwrap();
    for (a, d) in [(8, 3), (16, 6), (32, 12), (64, 24)] {
        let m = modes(&c, 0.5, 6.0, opts(a, d));
        println!("circle {a}x{d}: {:?} err {:e}", m.lateral.iter().map(|x| x.omega2_over_g).collect::<Vec<_>>(), m.lateral[0].omega2_over_g - 1.35573);
    }
}
