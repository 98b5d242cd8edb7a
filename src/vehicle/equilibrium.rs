//! Initial state: static (vertical and pitch) equilibrium at a given straight-line speed.
//!
//! Unknowns: tractor c.g. height and pitch, trailer pitch (its position follows from the
//! kingpin), every axle's height, every wheel's spin speed and, in constant-speed mode, the
//! controller's integral. Residuals: the earth-vertical acceleration of the tractor c.g., both
//! pitch accelerations, every axle's vertical acceleration, every wheel's circumferential
//! acceleration minus the tractor's, and (constant speed) the tractor's forward acceleration.
//! Solved by damped Newton with a finite-difference Jacobian, starting from a lever-rule load
//! estimate; the cargo-loop filter is set to the resulting tank acceleration (outer fixed point).
#![forbid(unsafe_code)]

use crate::vehicle::bodies::*;
use crate::vehicle::model::{ModelError, SpeedMode, VehicleInputs, VehicleModel};
use crate::vehicle::params::Unit;
use crate::vehicle::tire_force::TireForceModel;

const G: f64 = crate::STANDARD_GRAVITY;

/// Places the trailer so that its kingpin coincides with the tractor's and both move at
/// `speed` along the earth x axis with no rotation.
fn assemble<T: TireForceModel>(model: &VehicleModel<T>, x: &mut [f64], z1: f64, pitch1: f64, pitch2: f64, speed: f64) {
    let lay = model.layout;
    let p = &model.params;
    let kp = model.kingpin_points();
    let o1 = lay.body(0);
    let o2 = lay.body(1);
    x[o1] = p.tractor.cg_x;
    x[o1 + 1] = 0.0;
    x[o1 + 2] = z1;
    x[o1 + 3] = 0.0;
    x[o1 + 4] = pitch1;
    x[o1 + 5] = 0.0;
    let r1 = rotation(0.0, pitch1, 0.0);
    let r2 = rotation(0.0, pitch2, 0.0);
    let k_earth = add([x[o1], x[o1 + 1], x[o1 + 2]], mat_vec(&r1, kp[0]));
    let o2pos = sub(k_earth, mat_vec(&r2, kp[1]));
    x[o2] = o2pos[0];
    x[o2 + 1] = o2pos[1];
    x[o2 + 2] = o2pos[2];
    x[o2 + 3] = 0.0;
    x[o2 + 4] = pitch2;
    x[o2 + 5] = 0.0;
    for (o, r) in [(o1, r1), (o2, r2)] {
        let v = mat_t_vec(&r, [speed, 0.0, 0.0]);
        x[o + 6] = v[0];
        x[o + 7] = v[1];
        x[o + 8] = v[2];
        for k in 9..12 {
            x[o + k] = 0.0;
        }
    }
}

/// Static equilibrium state at straight-line `speed` (m/s), zero steer and zero brake.
pub fn initial_state<T: TireForceModel>(model: &VehicleModel<T>, speed: f64) -> Result<Vec<f64>, ModelError> {
    if !speed.is_finite() || speed < 0.0 {
        return Err(ModelError::NonFinite { what: "speed.initial (must be finite and >= 0)", value: speed });
    }
    let lay = model.layout;
    let p = &model.params;
    let na = p.axles.len();
    let r0 = p.tire.free_radius;
    let kt = p.tire.vertical_stiffness;

    // --- lever-rule load estimate
    let cargo0 = model.cargo.state([0.0; 3], 0.0, 0.0)?;
    let m2 = p.trailer.mass + cargo0.mass;
    let x_c2 = (p.trailer.mass * p.trailer.cg_x + cargo0.mass * (p.tank.x + cargo0.cg[0])) / m2;
    let trailer_axles: Vec<usize> = (0..na).filter(|&i| p.axles[i].unit == Unit::Trailer).collect();
    let tractor_axles: Vec<usize> = (0..na).filter(|&i| p.axles[i].unit == Unit::Tractor).collect();
    let xg2 = trailer_axles.iter().map(|&i| p.axles[i].x).sum::<f64>() / trailer_axles.len().max(1) as f64;
    let w2 = m2 * G;
    let kingpin_load = w2 * (x_c2 - xg2) / (0.0 - xg2);
    let mut axle_sprung_load = vec![0.0; na];
    for &i in &trailer_axles {
        axle_sprung_load[i] = (w2 - kingpin_load) / trailer_axles.len() as f64;
    }
    // tractor: front axle = first tractor axle, rear = the others
    let w1 = p.tractor.mass * G;
    let xf = p.axles[tractor_axles[0]].x;
    let rear: Vec<usize> = tractor_axles[1..].to_vec();
    let xr = rear.iter().map(|&i| p.axles[i].x).sum::<f64>() / rear.len().max(1) as f64;
    let moment_about_rear = w1 * (p.tractor.cg_x - xr) + kingpin_load * (p.fifth_wheel.x - xr);
    let front_load = moment_about_rear / (xf - xr);
    axle_sprung_load[tractor_axles[0]] = front_load;
    for &i in &rear {
        axle_sprung_load[i] = (w1 + kingpin_load - front_load) / rear.len() as f64;
    }
    let mut x = vec![0.0; lay.len()];
    let mut top_height = vec![0.0; na];
    for (i, a) in p.axles.iter().enumerate() {
        let tire_load = axle_sprung_load[i] + a.unsprung_mass * G;
        let defl = tire_load / (2.0 * a.tires_per_wheel_end as f64 * kt);
        let za = r0 - defl;
        x[lay.axle(i)] = za;
        let c = a.spring.compression_for_force(0.5 * axle_sprung_load[i]);
        top_height[i] = za - c;
    }
    // least-squares line through the spring-top heights of each unit: z_top(x) = z_ref + s x
    let fit = |idx: &[usize], extra: Option<(f64, f64)>| -> (f64, f64) {
        let mut pts: Vec<(f64, f64)> = idx.iter().map(|&i| (p.axles[i].x, top_height[i])).collect();
        if let Some(e) = extra {
            pts.push(e);
        }
        let n = pts.len() as f64;
        let mx = pts.iter().map(|q| q.0).sum::<f64>() / n;
        let mz = pts.iter().map(|q| q.1).sum::<f64>() / n;
        let sxx: f64 = pts.iter().map(|q| (q.0 - mx).powi(2)).sum();
        let sxz: f64 = pts.iter().map(|q| (q.0 - mx) * (q.1 - mz)).sum();
        let s = if sxx > 0.0 { sxz / sxx } else { 0.0 };
        (mz - s * mx, s)
    };
    let (zt1, s1) = fit(&tractor_axles, None);
    // pitch positive nose down: height rises toward the rear => slope dz/dx = -tan(pitch)
    let pitch1 = (-s1).atan();
    let z1 = zt1 + s1 * p.tractor.cg_x + (p.tractor.cg_height - r0);
    // trailer: spring tops of its axles and the kingpin (free geometry offset from the tops)
    let kp_height_guess = z1 + (p.fifth_wheel.height - p.tractor.cg_height) - pitch1 * (p.fifth_wheel.x - p.tractor.cg_x);
    let (_, s2) = fit(&trailer_axles, Some((0.0, kp_height_guess - (p.fifth_wheel.height - r0))));
    let pitch2 = (-s2).atan();

    let constant = matches!(model.speed_mode, SpeedMode::Constant { .. });
    let nq = 3 + na + 2 * na + usize::from(constant);
    let mut q = vec![0.0; nq];
    q[0] = z1;
    q[1] = pitch1;
    q[2] = pitch2;
    for i in 0..na {
        q[3 + i] = x[lay.axle(i)];
        for s in 0..2 {
            q[3 + na + 2 * i + s] = speed / (r0 - (r0 - x[lay.axle(i)]) / 3.0);
        }
    }
    let inputs = VehicleInputs::new(0.0, 0.0);
    let unpack = |q: &[f64], x: &mut Vec<f64>| {
        assemble(model, x, q[0], q[1], q[2], speed);
        for i in 0..na {
            x[lay.axle(i)] = q[3 + i];
            x[lay.axle(i) + 1] = 0.0;
            x[lay.axle(i) + 2] = 0.0;
            x[lay.axle(i) + 3] = 0.0;
            for s in 0..2 {
                x[lay.wheel(2 * i + s)] = q[3 + na + 2 * i + s];
            }
        }
        if constant {
            x[lay.speed_integral()] = q[nq - 1];
        }
    };
    let residual = |q: &[f64], x: &mut Vec<f64>| -> Result<Vec<f64>, ModelError> {
        unpack(q, x);
        let ev = model.evaluate(0.0, x, &inputs)?;
        let d = &ev.state_dot;
        let o1 = lay.body(0);
        let o2 = lay.body(1);
        let r1 = rotation(0.0, x[o1 + 4], 0.0);
        let a1 = mat_vec(&r1, [d[o1 + 6], d[o1 + 7], d[o1 + 8]]);
        let mut r = Vec::with_capacity(nq);
        r.push(a1[2]);
        r.push(d[o1 + 10]);
        r.push(d[o2 + 10]);
        for i in 0..na {
            r.push(d[lay.axle(i) + 2]);
        }
        for i in 0..na {
            let reff = r0 - (r0 - x[lay.axle(i)]).max(0.0) / 3.0;
            for s in 0..2 {
                r.push(d[lay.wheel(2 * i + s)] * reff - a1[0]);
            }
        }
        if constant {
            r.push(a1[0]);
        }
        Ok(r)
    };
    let norm = |r: &[f64]| r.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let mut iterations = 0;
    for _outer in 0..4 {
        let mut res = residual(&q, &mut x)?;
        for _ in 0..60 {
            if norm(&res) < 1e-10 {
                break;
            }
            iterations += 1;
            let mut jac = vec![0.0; nq * nq];
            for j in 0..nq {
                let h = if j < 3 + na { 1e-7 } else { 1e-5 };
                let mut qp = q.clone();
                qp[j] += h;
                let rp = residual(&qp, &mut x)?;
                for i in 0..nq {
                    jac[i * nq + j] = (rp[i] - res[i]) / h;
                }
            }
            let mut step: Vec<f64> = res.iter().map(|v| -v).collect();
            if !solve_in_place(nq, &mut jac, &mut step) {
                return Err(ModelError::Singular { what: "static equilibrium Jacobian" });
            }
            let mut lambda = 1.0;
            let n0 = norm(&res);
            loop {
                let qt: Vec<f64> = q.iter().zip(&step).map(|(a, b)| a + lambda * b).collect();
                match residual(&qt, &mut x) {
                    Ok(rt) if norm(&rt) < n0 || lambda < 1e-3 => {
                        q = qt;
                        res = rt;
                        break;
                    }
                    _ => lambda *= 0.5,
                }
                if lambda < 1e-4 {
                    return Err(ModelError::NoEquilibrium { residual: n0, iterations });
                }
            }
        }
        let n = norm(&res);
        if n > 1e-8 {
            return Err(ModelError::NoEquilibrium { residual: n, iterations });
        }
        unpack(&q, &mut x);
        let ev = model.evaluate(0.0, &x, &inputs)?;
        let cf = lay.cargo_filter();
        let change = (0..3).fold(0.0f64, |m, k| m.max((ev.tank_accel[k] - x[cf + k]).abs()));
        for k in 0..3 {
            x[cf + k] = ev.tank_accel[k];
        }
        if change < 1e-9 {
            break;
        }
    }
    let cf = lay.cargo_filter();
    let saved = [x[cf], x[cf + 1], x[cf + 2]];
    unpack(&q, &mut x);
    x[cf..cf + 3].copy_from_slice(&saved);
    Ok(x)
}
