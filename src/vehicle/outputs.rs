//! Named outputs of the dynamic model (issue 5 item 9 names), computed from a state and its
//! evaluation. Shared by the native runner and the FMI layer.
#![forbid(unsafe_code)]

use crate::vehicle::model::{Evaluation, VehicleModel};
use crate::vehicle::params::Unit;
use crate::vehicle::tire_force::TireForceModel;

/// A wheel is lifted off below this normal load, N.
pub const LIFT_OFF_LOAD: f64 = 1.0;

/// Output names, in the order of [`output_values`]. Wheel-end index k: axle i left = 2 i,
/// right = 2 i + 1 (axles front to rear).
pub fn output_names(n_wheels: usize) -> Vec<String> {
    let mut n: Vec<String> = [
        // m/s2, kinematic acceleration of the sprung c.g. (tractor; empty trailer), body frame, +y left
        "tractor.ay",
        "trailer.ay",
        // rad/s, Euler yaw rate, + = turning left
        "tractor.yaw_rate",
        "trailer.yaw_rate",
        // rad, + = right side down
        "tractor.roll",
        "trailer.roll",
        // rad, tractor yaw - trailer yaw (+ in a steady left turn)
        "articulation",
        // m/s, horizontal speed of the tractor c.g.
        "tractor.speed",
        // m, earth frame (start: steer axle at x = 0), tractor sprung c.g.
        "tractor.x",
        "tractor.y",
        // (Fz_right - Fz_left) / (Fz_right + Fz_left) over the trailer axles, + = load to the right
        "trailer.ltr",
        // m, cargo c.g. in the tank frame (origin: lowest point of the section at mid-length)
        "cargo.cg.x",
        "cargo.cg.y",
        "cargo.cg.z",
        // 1 when every wheel on one side of the trailer axles has lifted off (thesis criterion)
        "rollover",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    for q in ["wheel.omega", "wheel.slip", "wheel.Fz", "wheel.dlf", "wheel.speed", "brake.chamber_pressure"] {
        for k in 0..n_wheels {
            n.push(format!("{q}[{k}]"));
        }
    }
    n
}

/// Output values (see [`output_names`]); `static_fz` are the wheel loads at t = 0 for the DLF.
pub fn output_values<T: TireForceModel>(model: &VehicleModel<T>, x: &[f64], ev: &Evaluation, static_fz: &[f64]) -> Vec<f64> {
    let lay = model.layout;
    let o1 = lay.body(0);
    let o2 = lay.body(1);
    let d = &ev.state_dot;
    let nw = ev.wheel_fz.len();
    let (mut left, mut right) = (0.0, 0.0);
    let (mut left_up, mut right_up) = (true, true);
    for (i, a) in model.params.axles.iter().enumerate() {
        if a.unit == Unit::Trailer {
            left += ev.wheel_fz[2 * i];
            right += ev.wheel_fz[2 * i + 1];
            left_up &= ev.wheel_fz[2 * i] < LIFT_OFF_LOAD;
            right_up &= ev.wheel_fz[2 * i + 1] < LIFT_OFF_LOAD;
        }
    }
    let ltr = if left + right > 0.0 { (right - left) / (right + left) } else { 0.0 };
    let mut v = vec![
        ev.body_accel[0][1],
        ev.body_accel[1][1],
        d[o1 + 5],
        d[o2 + 5],
        x[o1 + 3],
        x[o2 + 3],
        x[o1 + 5] - x[o2 + 5],
        (d[o1].powi(2) + d[o1 + 1].powi(2)).sqrt(),
        x[o1],
        x[o1 + 1],
        ltr,
        ev.cargo.cg[0],
        ev.cargo.cg[1],
        ev.cargo.cg[2],
        if left_up || right_up { 1.0 } else { 0.0 },
    ];
    for k in 0..nw {
        v.push(x[lay.wheel(k)]);
    }
    v.extend_from_slice(&ev.wheel_slip);
    v.extend_from_slice(&ev.wheel_fz);
    for k in 0..nw {
        v.push(if static_fz[k] > 0.0 { ev.wheel_fz[k] / static_fz[k] } else { 0.0 });
    }
    // m/s, circumferential speed omega * effective rolling radius (= forward speed when free rolling)
    for k in 0..nw {
        v.push(x[lay.wheel(k)] * ev.wheel_rolling_radius[k]);
    }
    // Pa, brake chamber pressure (gauge)
    for k in 0..nw {
        v.push(x[lay.brake(k)]);
    }
    v
}
