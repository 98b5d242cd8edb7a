//! 3-D quasi-static load shift: closed forms, independent analytic and
//! brute-force references, conservation, symmetry, the roll-plane limit.
mod slosh3d_support;

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use slosh3d_support::{brute_force, circle, eight_arc_like, ellipse, rectangle};
use std::f64::consts::PI;
use tankdyn::geometry::{Section, Vec2};
use tankdyn::slosh::tank3d::{Compartment, LoadShift, Tank, VolumeMoments};
use tankdyn::STANDARD_GRAVITY as G;

/// f = g_tank - a_tank for a level tank (roll = pitch = 0) accelerating by (ax, ay) g.
fn level_force(ax_g: f64, ay_g: f64) -> [f64; 3] {
    [-ax_g * G, -ay_g * G, -G]
}

fn close(a: f64, b: f64, tol: f64, what: &str) {
    assert!((a - b).abs() <= tol, "{what}: {a} vs {b} (diff {:e}, tol {tol:e})", a - b);
}

/// Box W x H x L, surface touching neither top nor bottom: reference/vehicle.md formulas
/// (shift W² (a_y/g)/(12 d), L² (a_x/g)/(12 d), rise (W² (a_y/g)² + L² (a_x/g)²)/(24 d)),
/// the liquid moving against the acceleration.
#[test]
fn box_closed_forms_surface_inside() {
    let (w, h, l) = (2.4, 2.0, 12.0);
    for &(fill, ax, ay) in &[(0.5, 0.05, 0.2), (0.6, -0.05, -0.3), (0.4, 0.0, 0.25), (0.55, 0.1, 0.0), (0.5, 0.1, -0.3)] {
        let tank = Tank::cleanbore(rectangle(w, h), l, fill).unwrap();
        let s = tank.load_shift(level_force(ax, ay)).unwrap();
        let d = fill * h;
        // The surface line stays inside the walls (meets neither the top nor the bottom face).
        assert!(d + (ax.abs() * l + ay.abs() * w) / 2.0 < h && d - (ax.abs() * l + ay.abs() * w) / 2.0 > 0.0);
        let c = s.compartments[0].contact;
        assert!(c.rear_head && c.front_head && !c.top && !c.bottom, "{c:?}");
        close(s.volume, fill * w * h * l, 1e-12 * w * h * l, "volume");
        close(s.cg[0], -l * l * ax / (12.0 * d), 1e-9, "X shift");
        close(s.cg[1], -w * w * ay / (12.0 * d), 1e-9, "Y shift");
        close(s.cg[2], d / 2.0 + (w * w * ay * ay + l * l * ax * ax) / (24.0 * d), 1e-9, "Z rise");
        // The surface is z = d - ax x - ay y.
        let surf = s.compartments[0].surface;
        close(surf.height_at(1.0, 0.5).unwrap(), d - ax - 0.5 * ay, 1e-12, "surface plane");
    }
}

/// Exact moments of box ∩ {k·r <= c} by inclusion-exclusion over corner simplices
/// (independent of the slicing: the box indicator is a signed sum of 8 octants, each octant
/// ∩ half-space a tetrahedron with closed-form moments). Needs every k_i != 0.
fn box_halfspace_exact(lo: [f64; 3], hi: [f64; 3], k: [f64; 3], c: f64) -> VolumeMoments {
    let mut out = VolumeMoments::default();
    for mask in 0..8u32 {
        let mut v = [0.0; 3];
        let mut sign = 1.0;
        let mut dirs = [0.0; 3];
        for i in 0..3 {
            let use_far = mask & (1 << i) != 0;
            // k_i > 0: 1[a<=r<b] = 1[r>=a] - 1[r>=b]; k_i < 0: 1[r<=b] - 1[r<=a].
            let (near, far) = if k[i] > 0.0 { (lo[i], hi[i]) } else { (hi[i], lo[i]) };
            dirs[i] = k[i].signum();
            v[i] = if use_far { far } else { near };
            if use_far {
                sign = -sign;
            }
        }
        let s = c - (k[0] * v[0] + k[1] * v[1] + k[2] * v[2]);
        if s <= 0.0 {
            continue;
        }
        let mut p = [v; 4];
        for i in 0..3 {
            p[i + 1][i] += dirs[i] * s / k[i].abs();
        }
        let vol = s.powi(3) / (6.0 * (k[0] * k[1] * k[2]).abs());
        let mut sum = [0.0; 3];
        for a in &p {
            for i in 0..3 {
                sum[i] += a[i];
            }
        }
        out.volume += sign * vol;
        for i in 0..3 {
            out.first[i] += sign * vol * sum[i] / 4.0;
            for j in 0..3 {
                let mut pp = 0.0;
                for a in &p {
                    pp += a[i] * a[j];
                }
                out.second[i][j] += sign * vol / 20.0 * (pp + sum[i] * sum[j]);
            }
        }
    }
    out
}

fn compare_moments(got: &VolumeMoments, want: &VolumeMoments, tol: f64, what: &str) {
    let scale = want.volume.abs().max(1.0);
    close(got.volume, want.volume, tol * scale, &format!("{what} volume"));
    for i in 0..3 {
        close(got.first[i], want.first[i], tol * scale * 10.0, &format!("{what} first[{i}]"));
        for j in 0..3 {
            close(got.second[i][j], want.second[i][j], tol * scale * 100.0, &format!("{what} second[{i}][{j}]"));
        }
    }
}

/// Box tanks where the surface meets a head, the top and/or the bottom, with roll and pitch:
/// against the inclusion-exclusion closed form, at the solved intercept and at others.
#[test]
fn box_every_surface_pattern_matches_inclusion_exclusion() {
    let (w, h, l) = (2.0, 1.6, 8.0);
    let tank = Tank::cleanbore(rectangle(w, h), l, 0.5).unwrap();
    let mut patterns = std::collections::HashSet::new();
    for &(fill, fx, fy, fz) in &[
        (0.5, -0.3, 0.2, -1.0),   // steep pitch: meets top and bottom
        (0.1, 0.15, 0.3, -1.0),   // low fill: dry strip at the front
        (0.9, -0.12, -0.4, -1.0), // high fill: full strip
        (0.5, 0.02, 0.1, -1.0),   // heads only
        (0.3, 0.6, 0.1, -0.5),    // steep: bottom only, one head
        (0.7, -0.9, 0.05, -0.3),  // nearly vertical in x
    ] {
        let tank = Tank::cleanbore(rectangle(w, h), l, fill).unwrap();
        let s = tank.load_shift([fx * G, fy * G, fz * G]).unwrap();
        let liq = &s.compartments[0];
        patterns.insert(format!("{:?}", liq.contact));
        let u = s.apparent_up;
        let want = box_halfspace_exact([-l / 2.0, -w / 2.0, 0.0], [l / 2.0, w / 2.0, h], u, liq.surface.intercept);
        close(want.volume, fill * w * h * l, 1e-12 * w * h * l, "inclusion-exclusion volume at the solved intercept");
        compare_moments(&s.moments, &want, 1e-11, &format!("fill {fill} f ({fx},{fy},{fz})"));
        // Quadrature-only path at a few other intercepts.
        for dc in [-0.3, 0.17, 0.4] {
            let c = liq.surface.intercept + dc;
            let q = tank.wetted_moments_by_quadrature(0, u, c).unwrap();
            let want = box_halfspace_exact([-l / 2.0, -w / 2.0, 0.0], [l / 2.0, w / 2.0, h], u, c);
            compare_moments(&q, &want, 1e-11, &format!("quadrature c {c}"));
        }
    }
    let _ = tank;
    assert!(patterns.len() >= 4, "expected several distinct surface patterns, got {patterns:?}");
}

/// a_x = 0 and pitch = 0: the 2-D clip of the section times the length.
#[test]
fn zero_pitch_and_ax_equals_roll_plane_clip_times_length() {
    let l = 11.0;
    for section in [circle(1.1), eight_arc_like(), rectangle(2.3, 1.9), ellipse(1.3, 0.9)] {
        for &(fill, ay, roll) in &[(0.3, 0.2, 0.05), (0.75, -0.35, 0.0), (0.5, 0.45, -0.1), (0.95, 0.1, 0.2)] {
            let tank = Tank::cleanbore(section.clone(), l, fill).unwrap();
            // Horizontal lateral acceleration ay g and roll, expressed in the tank frame.
            let (sr, cr) = f64::sin_cos(roll);
            let accel = [0.0, ay * G * cr, -ay * G * sr];
            let grav = [0.0, -G * sr, -G * cr];
            let s = tank.load_shift([grav[0] - accel[0], grav[1] - accel[1], grav[2] - accel[2]]).unwrap();
            let phi = ay.atan() + roll; // exact surface angle (reference README)
            let n = Vec2::new(phi.sin(), phi.cos());
            let (_, clip) = section.offset_for_area(n, fill * section.area()).unwrap();
            let m = clip.moments;
            close(s.volume, m.area * l, 1e-12 * section.area() * l, "volume");
            close(s.cg[0], 0.0, 1e-12, "X");
            close(s.cg[1], m.first_y / m.area, 1e-12, "Y");
            close(s.cg[2], m.first_z / m.area, 1e-12, "Z");
            let (yy, zz, yz) = m.central_second();
            close(s.inertia_cg[0][0], (yy + zz) * l, 1e-10, "roll inertia");
            close(s.inertia_cg[1][1], zz * l + m.area * l.powi(3) / 12.0, 1e-9, "pitch inertia");
            close(s.inertia_cg[2][2], yy * l + m.area * l.powi(3) / 12.0, 1e-9, "yaw inertia");
            close(s.inertia_cg[1][2], -yz * l, 1e-10, "Iyz");
            close(s.inertia_cg[0][1], 0.0, 1e-10, "Ixy");
        }
    }
}

fn random_section(rng: &mut ChaCha8Rng) -> Section {
    match rng.gen_range(0..5) {
        0 => circle(rng.gen_range(0.6..1.4)),
        1 => rectangle(rng.gen_range(1.0..3.0), rng.gen_range(0.8..2.5)),
        2 => ellipse(rng.gen_range(0.8..1.6), rng.gen_range(0.5..1.2)),
        3 => eight_arc_like(),
        _ => {
            // random convex polygon: points on an ellipse at sorted random angles
            let (a, b) = (rng.gen_range(0.8..1.5), rng.gen_range(0.6..1.2));
            let k = rng.gen_range(5..12);
            let mut t: Vec<f64> = (0..k).map(|_| rng.gen_range(0.0..2.0 * PI)).collect();
            t.sort_by(f64::total_cmp);
            t.dedup_by(|x, y| (*x - *y).abs() < 0.05);
            let pts: Vec<Vec2> = t.iter().map(|t| Vec2::new(a * t.cos(), b * (1.0 + t.sin()))).collect();
            Section::polygon(&pts).unwrap_or_else(|_| rectangle(2.0, 1.5))
        }
    }
}

fn random_force(rng: &mut ChaCha8Rng) -> [f64; 3] {
    let roll: f64 = rng.gen_range(-0.3..0.3);
    let pitch: f64 = rng.gen_range(-0.15..0.15);
    let g = tankdyn::slosh::loads::gravity_in_tank_frame(roll, pitch);
    let a = [rng.gen_range(-0.6..0.6) * G, rng.gen_range(-0.6..0.6) * G, rng.gen_range(-0.1..0.1) * G];
    [g[0] - a[0], g[1] - a[1], g[2] - a[2]]
}

/// Wetted volume = fill x volume to 1e-12 relative (randomised, fixed seed), by the
/// closed form the solver uses and by independent piecewise Gauss-Legendre at the solved
/// intercept; compartment sums equal separate evaluations.
#[test]
fn volume_conserved_randomised() {
    let mut rng = ChaCha8Rng::seed_from_u64(20011);
    for case in 0..120 {
        let section = random_section(&mut rng);
        let ncomp = rng.gen_range(1..4);
        let comps: Vec<Compartment> = (0..ncomp)
            .map(|_| Compartment { length: rng.gen_range(2.0..7.0), fill: if rng.gen_bool(0.1) { 1.0 } else { rng.gen_range(0.02..1.0) } })
            .collect();
        let tank = Tank::new(section.clone(), comps.clone()).unwrap();
        let fine = tank.clone().with_quadrature_order(24);
        let f = random_force(&mut rng);
        let s = tank.load_shift(f).unwrap();
        let want: f64 = comps.iter().map(|c| c.fill * c.length * section.area()).sum();
        close(s.volume, want, 1e-12 * want, &format!("case {case} volume"));
        for (k, (liq, comp)) in s.compartments.iter().zip(&comps).enumerate() {
            let v = comp.fill * comp.length * section.area();
            close(liq.moments.volume, v, 1e-12 * v, &format!("case {case} compartment {k}"));
            let q = tank.wetted_moments_by_quadrature(k, s.apparent_up, liq.surface.intercept).unwrap();
            // Independent path: the piecewise Gauss-Legendre volume at the solved intercept,
            // at the default order (1e-9) and at a high order (1e-12).
            close(q.volume, v, 1e-9 * v, &format!("case {case} compartment {k} quadrature volume"));
            let q_hi = fine.wetted_moments_by_quadrature(k, s.apparent_up, liq.surface.intercept).unwrap();
            close(q_hi.volume, v, 1e-12 * v, &format!("case {case} compartment {k} high-order quadrature volume"));
            for i in 0..3 {
                close(q_hi.first[i], liq.moments.first[i], 1e-11 * v, &format!("case {case} first moment {i}: quadrature vs closed form"));
            }
        }
        check_sum_of_separate(&tank, &s, f);
    }
}

/// Multi-compartment results = the separate single-compartment tanks, shifted to their place.
fn check_sum_of_separate(tank: &Tank, s: &LoadShift, f: [f64; 3]) {
    let mut total = VolumeMoments::default();
    for (comp, &(x0, x1)) in tank.compartments().iter().zip(tank.compartment_ranges()) {
        let single = Tank::cleanbore(tank.section().clone(), comp.length, comp.fill).unwrap();
        let r = single.load_shift(f).unwrap();
        let v = comp.fill * comp.length * tank.section().area();
        close(r.volume, v, 1e-12 * v, &format!("single-compartment volume {comp:?} f {f:?} section {:?}", tank.section().segments()));
        // Shift by dx = mid-point of the compartment: ∫(x+dx) = Qx + dx V, ∫(x+dx)² = Sxx + 2dx Qx + dx² V, ...
        let dx = 0.5 * (x0 + x1);
        let m = r.moments;
        let mut shifted = m;
        shifted.first[0] += dx * m.volume;
        shifted.second[0][0] += 2.0 * dx * m.first[0] + dx * dx * m.volume;
        for j in 1..3 {
            shifted.second[0][j] += dx * m.first[j];
            shifted.second[j][0] = shifted.second[0][j];
        }
        total += shifted;
    }
    compare_moments(&s.moments, &total, 1e-9, "compartment sum");
    let m = total.volume;
    let cg = total.centroid().unwrap();
    for i in 0..3 {
        close(s.cg[i], cg[i], 1e-9, "compartment-sum cg");
    }
    let i_cg = total.inertia_centroid();
    for i in 0..3 {
        for j in 0..3 {
            close(s.inertia_cg[i][j], i_cg[i][j], 1e-8 * m.max(1.0), "parallel-axis inertia");
        }
    }
}

/// a_y -> -a_y and roll -> -roll on a mirror-symmetric section mirrors Y (and Ixy, Iyz).
#[test]
fn mirror_symmetry() {
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    for section in [circle(1.0), eight_arc_like(), rectangle(2.0, 1.5), ellipse(1.2, 0.8)] {
        for _ in 0..10 {
            let fill = rng.gen_range(0.05..1.0);
            let tank = Tank::cleanbore(section.clone(), 9.0, fill).unwrap();
            let f = random_force(&mut rng);
            let a = tank.load_shift(f).unwrap();
            let b = tank.load_shift([f[0], -f[1], f[2]]).unwrap();
            close(a.cg[0], b.cg[0], 1e-10, "X");
            close(a.cg[1], -b.cg[1], 1e-10, "Y mirrored");
            close(a.cg[2], b.cg[2], 1e-10, "Z");
            for (i, j, sign) in [(0, 0, 1.0), (1, 1, 1.0), (2, 2, 1.0), (0, 1, -1.0), (0, 2, 1.0), (1, 2, -1.0)] {
                close(a.inertia_cg[i][j], sign * b.inertia_cg[i][j], 1e-9, &format!("I[{i}][{j}]"));
            }
        }
    }
}

/// Circle: every slice's centroid lies on the line through the centre along the roll-plane
/// normal, so the liquid force line passes through the tank axis (zero moment about it).
#[test]
fn circle_resultant_passes_through_axis() {
    let r = 1.015;
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    for _ in 0..40 {
        let fill = rng.gen_range(0.03..1.0);
        let tank = Tank::cleanbore(circle(r), 12.19, fill).unwrap();
        let f = random_force(&mut rng);
        let s = tank.load_shift(f).unwrap();
        // Moment about the x axis through (0, r): (Y) f_z - (Z - r) f_y.
        let moment = s.cg[1] * f[2] - (s.cg[2] - r) * f[1];
        assert!(moment.abs() < 1e-9 * G, "fill {fill}: moment per unit mass {moment}");
    }
}

/// Full box: the solid-box inertia m (b² + c²)/12 about each axis.
#[test]
fn full_box_inertia() {
    let (w, h, l) = (2.1, 1.7, 10.0);
    let tank = Tank::cleanbore(rectangle(w, h), l, 1.0).unwrap();
    for f in [level_force(0.0, 0.0), level_force(0.3, -0.2), [1.0, 2.0, -3.0]] {
        let s = tank.load_shift(f).unwrap();
        let v = w * h * l;
        close(s.volume, v, 1e-12 * v, "volume");
        close(s.cg[2], h / 2.0, 1e-12, "Z");
        close(s.inertia_cg[0][0], v * (w * w + h * h) / 12.0, 1e-10, "Ixx");
        close(s.inertia_cg[1][1], v * (l * l + h * h) / 12.0, 1e-10, "Iyy");
        close(s.inertia_cg[2][2], v * (l * l + w * w) / 12.0, 1e-10, "Izz");
        close(s.inertia_origin[0][0], v * (w * w + h * h) / 12.0 + v * h * h / 4.0, 1e-10, "Ixx about origin");
    }
}

/// Surface perpendicular to the tank axis (a tank standing on its rear head): a slab.
#[test]
fn surface_perpendicular_to_axis() {
    let section = eight_arc_like();
    let tank = Tank::cleanbore(section.clone(), 6.0, 0.25).unwrap();
    let s = tank.load_shift([-G, 0.0, 0.0]).unwrap(); // liquid pushed to the rear head
    close(s.volume, 0.25 * 6.0 * section.area(), 1e-12, "volume");
    close(s.cg[0], -3.0 + 0.75, 1e-12, "X");
    close(s.cg[2], section.centroid().z, 1e-12, "Z");
    // Nearly perpendicular: continuous with the exact case.
    let t = tank.load_shift([-G, 1e-9 * G, -1e-9 * G]).unwrap();
    close(t.cg[0], s.cg[0], 1e-8, "X near perpendicular");
    close(t.volume, s.volume, 1e-12 * s.volume, "volume near perpendicular");
}

/// Independent brute force (dense polygon, fine slices) agrees to 1e-6 m on randomised
/// curved and polygonal tanks.
#[test]
fn brute_force_agrees() {
    let mut rng = ChaCha8Rng::seed_from_u64(99);
    for case in 0..6 {
        let section = match case % 3 {
            0 => circle(rng.gen_range(0.8..1.2)),
            1 => eight_arc_like(),
            _ => ellipse(1.3, 0.9),
        };
        let fill = rng.gen_range(0.1..0.95);
        let len = rng.gen_range(4.0..12.0);
        let tank = Tank::cleanbore(section.clone(), len, fill).unwrap();
        let f = random_force(&mut rng);
        let s = tank.load_shift(f).unwrap();
        let per_segment = 4000 / section.segments().len();
        let b = brute_force(&section, -len / 2.0, len / 2.0, fill, s.apparent_up, per_segment, 3000);
        for i in 0..3 {
            close(s.cg[i], b.cg[i], 1e-6, &format!("case {case} cg[{i}]"));
        }
        let v = s.volume;
        let icg = s.inertia_cg;
        // brute-force central second moments
        let mut sc = b.second;
        for i in 0..3 {
            for j in 0..3 {
                sc[i][j] = sc[i][j] / b.volume - b.cg[i] * b.cg[j];
            }
        }
        let bi = [sc[1][1] + sc[2][2], sc[0][0] + sc[2][2], sc[0][0] + sc[1][1]];
        for i in 0..3 {
            // radii of gyration squared, m²
            close(icg[i][i] / v, bi[i], 1e-5, &format!("case {case} gyration² {i}"));
        }
    }
}

/// The quadrature converges: the default order agrees with a much higher order on curved
/// sections (spectral accuracy of the piecewise rule).
#[test]
fn quadrature_converged_on_curved_sections() {
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    for _ in 0..30 {
        let section = match rng.gen_range(0..3) {
            0 => circle(1.0),
            1 => eight_arc_like(),
            _ => ellipse(1.4, 0.8),
        };
        let fill = rng.gen_range(0.02..1.0);
        let tank = Tank::cleanbore(section.clone(), 10.0, fill).unwrap();
        let fine = tank.clone().with_quadrature_order(40);
        let f = random_force(&mut rng);
        let a = tank.load_shift(f).unwrap();
        let b = fine.load_shift(f).unwrap();
        for i in 0..3 {
            for j in 0..3 {
                let scale = b.inertia_cg[i][i].abs().max(b.inertia_cg[j][j].abs());
                close(a.inertia_cg[i][j], b.inertia_cg[i][j], 1e-9 * scale, &format!("fill {fill} I[{i}][{j}]"));
            }
        }
    }
}



/// The thesis catalogue's 8-arc sections: a_x = 0 and pitch = 0 reproduce
/// `roll_plane_shift` (c.g. and wetted area x length), and the brute force agrees in 3-D.
#[test]
fn catalogue_sections_roll_plane_and_brute_force() {
    use tankdyn::slosh::roll_plane::roll_plane_shift;
    let l = 12.19;
    for name in ["modified_oval", "circular", "modified_square"] {
        let section = tankdyn::geometry::catalog::section(name).unwrap();
        for &(fill, ay, roll) in &[(0.5, 0.3, 0.04), (0.8, -0.2, 0.0), (0.3, 0.1, -0.05)] {
            let tank = Tank::cleanbore(section.clone(), l, fill).unwrap();
            let (sr, cr) = f64::sin_cos(roll);
            let f = [0.0, -G * sr - ay * G * cr, -G * cr + ay * G * sr];
            let s = tank.load_shift(f).unwrap();
            let rp = roll_plane_shift(&section, fill, ay, roll).unwrap();
            close(s.volume, rp.area * l, 1e-11 * s.volume, &format!("{name} volume"));
            close(s.cg[1], rp.cg.y, 1e-10, &format!("{name} Y"));
            close(s.cg[2], rp.cg.z, 1e-10, &format!("{name} Z"));
            let (yy, zz, _) = rp.central_second;
            close(s.inertia_cg[0][0], (yy + zz) * l, 1e-9 * s.inertia_cg[0][0], &format!("{name} roll inertia"));
        }
    }
    let section = tankdyn::geometry::catalog::section("modified_oval").unwrap();
    let tank = Tank::cleanbore(section.clone(), 12.19, 0.6).unwrap();
    let g = tankdyn::slosh::loads::gravity_in_tank_frame(0.05, 0.02);
    let s = tank.load_shift([g[0] + 0.3 * G, g[1] - 0.3 * G, g[2]]).unwrap();
    let b = brute_force(&section, -l / 2.0, l / 2.0, 0.6, s.apparent_up, 500, 3000);
    for i in 0..3 {
        close(s.cg[i], b.cg[i], 1e-6, &format!("modified_oval brute force cg[{i}]"));
    }
}


/// Large longitudinal spans (braking, pitch): every moment in closed form (third area moments)
/// agrees with the independent piecewise Gauss-Legendre quadrature along x at order 40.
#[test]
fn closed_form_moments_match_quadrature_at_large_spans() {
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    let sections = [
        ("modified_oval", tankdyn::geometry::catalog::section("modified_oval").unwrap()),
        ("OPT1", tankdyn::geometry::catalog::section("OPT1").unwrap()),
        ("modified_square", tankdyn::geometry::catalog::section("modified_square").unwrap()),
        ("ellipse", ellipse(1.4, 0.8)),
        ("eight_arc_like", eight_arc_like()),
    ];
    for (name, section) in &sections {
        for _ in 0..12 {
            let fill = rng.gen_range(0.05..0.98);
            let tank = Tank::cleanbore(section.clone(), 12.19, fill).unwrap().with_quadrature_order(40);
            // |a_x| from 0.05 g to 0.8 g, lateral up to 0.5 g, pitch and roll small.
            let ax = rng.gen_range(0.05..0.8) * if rng.gen_bool(0.5) { 1.0 } else { -1.0 };
            let ay = rng.gen_range(-0.5..0.5);
            let g = tankdyn::slosh::loads::gravity_in_tank_frame(rng.gen_range(-0.1..0.1), rng.gen_range(-0.05..0.05));
            let f = [g[0] - ax * G, g[1] - ay * G, g[2]];
            let s = tank.load_shift(f).unwrap();
            let c = &s.compartments[0];
            let q = tank.wetted_moments_by_quadrature(0, s.apparent_up, c.surface.intercept).unwrap();
            let what = format!("{name} fill {fill:.3} ax {ax:.3} ay {ay:.3}");
            close(c.moments.volume, q.volume, 1e-10 * q.volume, &format!("{what} volume"));
            for i in 0..3 {
                close(c.moments.first[i], q.first[i], 1e-10 * q.volume * 12.19, &format!("{what} first[{i}]"));
                for j in 0..3 {
                    let scale = q.second[i][i].abs().max(q.second[j][j].abs());
                    close(c.moments.second[i][j], q.second[i][j], 1e-9 * scale, &format!("{what} second[{i}][{j}]"));
                }
            }
        }
    }
}
