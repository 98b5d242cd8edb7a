//! Incremental solution in the trailer roll angle (thesis 3.3, eqs. 3.11-3.12): from the
//! upright vehicle, θ₃ grows in small increments; at each one the equilibrium equations are
//! solved by Newton's method on their linearisation about the current operating point
//! (tangent spring rates of the tabular, hysteretic springs, finite-difference Jacobian
//! [A]{ΔX} = {Q}), the cargo c.g. is updated and the element states are advanced. Tire
//! lift-offs inside an increment are located exactly (Illinois root finding on the tire
//! compression). The computation stops when every inside tire of the tractor-rear and trailer
//! composite axles has lifted off (relative rollover); the threshold is the highest lateral
//! acceleration met on the way.
#![forbid(unsafe_code)]
#![deny(missing_docs)]

use super::model::{ElementStates, Evaluation, RollPlaneModel, IDX_ACCEL, IDX_THETA_S1, IDX_THETA_S2, IDX_THETA_U, N_UNKNOWNS};
use super::RolloverError;
use crate::geometry::Vec2;

/// A located lift-off: the tire load is zero within this fraction of the total weight (4e-5 N
/// on the ~400 kN vehicle). A load, not a compression: the compressions shrink with the tire
/// stiffness, so a fixed length would limit the precision of a stiffened vehicle.
const LIFT_OFF_LOAD_TOL: f64 = 1e-10;

/// Steady turn (lateral acceleration with gravity) or SAE J2180 tilt table (gravity rotated
/// by the table angle α; the threshold is tan α at lift-off).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Loading {
    /// Steady turn: lateral acceleration with full gravity.
    SteadyTurn,
    /// SAE J2180 tilt table.
    TiltTable,
}

/// Options of the incremental solution.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SolveOptions {
    /// Steady turn or tilt table.
    pub loading: Loading,
    /// Trailer roll increment, rad.
    pub roll_increment: f64,
    /// Stop (no lift-off found) beyond this trailer roll, rad.
    pub max_trailer_roll: f64,
    /// Newton tolerance on the scaled residual.
    pub newton_tolerance: f64,
}

/// One equilibrium point of the response history.
#[derive(Debug, Clone, PartialEq)]
pub struct ResponsePoint {
    /// Trailer sprung roll θ₃ (the driving variable), rad.
    pub trailer_roll: f64,
    /// Lateral acceleration, g (tilt table: tan α).
    pub lateral_accel_g: f64,
    /// Sprung roll angles θs1..3, rad.
    pub sprung_roll: [f64; 3],
    /// Unsprung roll angles θu1..3, rad.
    pub unsprung_roll: [f64; 3],
    /// [axle] tire loads, N, left (inside) to right (outside).
    pub tire_loads: [Vec<f64>; 3],
    /// [axle] tire lateral positions, m (same order).
    pub tire_positions: [Vec<f64>; 3],
    /// [axle] lateral load transfer ratio (F_right - F_left) / (F_right + F_left).
    pub load_transfer_ratio: [f64; 3],
    /// [axle][left, right] suspension spring forces, N.
    pub spring_forces: [[f64; 2]; 3],
    /// Cargo c.g. of each compartment, tank frame, m.
    pub cargo_cg: Vec<Vec2>,
    /// Tractor frame torque, N m.
    pub frame_torque: f64,
    /// Fifth-wheel torque, N m.
    pub fifth_wheel_torque: f64,
    /// Lateral deflection of the outside tires y_i, m.
    pub lateral_deflection: [f64; 3],
    /// `Some((axle, tire))` if this point is a located lift-off.
    pub lift_off: Option<(usize, usize)>,
}

/// Why the incremental solution stopped.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Termination {
    /// All inside tires of the tractor-rear and trailer composite axles lifted off.
    InnerTiresLifted,
    /// No equilibrium beyond this point (the vehicle rolls over before the lift-off criterion).
    NoEquilibrium,
    /// After a lift-off on the tractor-rear or trailer axle the lateral acceleration fell
    /// below 90 % of its maximum: the combination is past its threshold (rolling over)
    /// before the remaining inside tires lift.
    PastPeak,
    /// `max_trailer_roll` reached without the criterion.
    MaxRoll,
}

/// The threshold and the whole response history of one solve.
#[derive(Debug, Clone, PartialEq)]
pub struct RolloverResult {
    /// Rollover threshold, g (highest lateral acceleration of the history).
    pub threshold_g: f64,
    /// Trailer roll at the threshold, rad.
    pub threshold_trailer_roll: f64,
    /// Why the solution stopped.
    pub termination: Termination,
    /// Equilibrium points from upright to the end, with the located lift-offs.
    pub history: Vec<ResponsePoint>,
    /// Located lift-offs: (axle, tire, lateral acceleration g, trailer roll rad).
    pub lift_offs: Vec<(usize, usize, f64, f64)>,
    /// Newton iterations in total (performance diagnostics).
    pub newton_iterations: usize,
}

/// Dense Gaussian elimination with partial pivoting (12 x 12).
fn solve_linear(mut a: [[f64; N_UNKNOWNS]; N_UNKNOWNS], mut b: [f64; N_UNKNOWNS]) -> Option<[f64; N_UNKNOWNS]> {
    let n = N_UNKNOWNS;
    for k in 0..n {
        let p = (k..n).max_by(|&i, &j| a[i][k].abs().total_cmp(&a[j][k].abs()))?;
        if !(a[p][k].abs() > 1e-300) {
            return None;
        }
        a.swap(k, p);
        b.swap(k, p);
        for i in k + 1..n {
            let f = a[i][k] / a[k][k];
            if f != 0.0 {
                for j in k..n {
                    a[i][j] -= f * a[k][j];
                }
                b[i] -= f * b[k];
            }
        }
    }
    let mut x = [0.0; N_UNKNOWNS];
    for k in (0..n).rev() {
        let s: f64 = (k + 1..n).map(|j| a[k][j] * x[j]).sum();
        x[k] = (b[k] - s) / a[k][k];
    }
    x.iter().all(|v| v.is_finite()).then_some(x)
}

fn norm(r: &[f64; N_UNKNOWNS]) -> f64 {
    r.iter().fold(0.0, |m, v| m.max(v.abs()))
}

struct Solver<'a> {
    model: &'a RollPlaneModel,
    tilt: bool,
    tol: f64,
    iterations: usize,
    cg: Vec<Vec2>,
    cg_da: Vec<Vec2>,
    jacobian: Option<[[f64; N_UNKNOWNS]; N_UNKNOWNS]>,
}

impl<'a> Solver<'a> {
    /// Newton on the equilibrium at `theta3` from `guess`. The Jacobian (the linearisation
    /// about the operating point, by finite differences) is kept between iterations and
    /// increments while it still contracts the residual (chord steps) and rebuilt otherwise.
    fn equilibrium(&mut self, theta3: f64, guess: [f64; N_UNKNOWNS], states: &ElementStates) -> Result<([f64; N_UNKNOWNS], Evaluation), RolloverError> {
        let m = self.model;
        let mut x = guess;
        m.cargo_cgs(x[IDX_ACCEL], theta3, &mut self.cg)?;
        let mut ev = m.evaluate(theta3, &x, states, &self.cg, self.tilt);
        let mut r = norm(&ev.residual);
        let mut fresh = false;
        for _ in 0..80 {
            if r <= self.tol {
                return Ok((x, ev));
            }
            self.iterations += 1;
            if self.jacobian.is_none() {
                self.jacobian = Some(self.jacobian_at(theta3, &x, &ev, states)?);
                fresh = true;
            }
            let neg: [f64; N_UNKNOWNS] = ev.residual.map(|v| -v);
            let Some(dx) = solve_linear(self.jacobian.unwrap(), neg) else {
                if fresh {
                    return Err(RolloverError::NoEquilibrium { trailer_roll: theta3, residual: r });
                }
                self.jacobian = None;
                continue;
            };
            // full step first (kept if it contracts the residual well); a stale Jacobian is
            // rebuilt, a fresh one gets a backtracking line search and is rebuilt afterwards
            let mut step = 1.0;
            loop {
                let mut xt = x;
                for (xi, di) in xt.iter_mut().zip(dx.iter()) {
                    *xi += step * di;
                }
                m.cargo_cgs(xt[IDX_ACCEL], theta3, &mut self.cg)?;
                let evt = m.evaluate(theta3, &xt, states, &self.cg, self.tilt);
                let rt = norm(&evt.residual);
                if step == 1.0 && (rt < 0.3 * r || rt <= self.tol) {
                    x = xt;
                    ev = evt;
                    r = rt;
                    fresh = false;
                    break;
                }
                if !fresh {
                    self.jacobian = None;
                    m.cargo_cgs(x[IDX_ACCEL], theta3, &mut self.cg)?;
                    break;
                }
                if rt < r || step < 1.0 / 256.0 {
                    x = xt;
                    ev = evt;
                    r = rt;
                    fresh = false;
                    self.jacobian = None;
                    break;
                }
                step *= 0.5;
            }
        }
        if r <= self.tol * 1e3 {
            return Ok((x, ev));
        }
        self.jacobian = None;
        Err(RolloverError::NoEquilibrium { trailer_roll: theta3, residual: r })
    }

    fn jacobian_at(&mut self, theta3: f64, x: &[f64; N_UNKNOWNS], ev: &Evaluation, states: &ElementStates) -> Result<[[f64; N_UNKNOWNS]; N_UNKNOWNS], RolloverError> {
        let m = self.model;
        let mut jac = [[0.0; N_UNKNOWNS]; N_UNKNOWNS];
        let h = 1e-8;
        m.cargo_cgs(x[IDX_ACCEL] + h, theta3, &mut self.cg_da)?;
        for k in 0..N_UNKNOWNS {
            let mut xk = *x;
            xk[k] += h;
            let cg = if k == IDX_ACCEL { &self.cg_da } else { &self.cg };
            let rk = m.evaluate(theta3, &xk, states, cg, self.tilt).residual;
            for (row, (rk_i, r0_i)) in jac.iter_mut().zip(rk.iter().zip(ev.residual.iter())) {
                row[k] = (rk_i - r0_i) / h;
            }
        }
        Ok(jac)
    }
}

fn contact_status(ev: &Evaluation) -> Vec<bool> {
    ev.tire_compressions.iter().flat_map(|c| c.iter().map(|&d| d > 0.0)).collect()
}

fn point(model: &RollPlaneModel, theta3: f64, x: &[f64; N_UNKNOWNS], ev: &Evaluation, cg: &[Vec2], lift_off: Option<(usize, usize)>) -> ResponsePoint {
    let ltr = |loads: &Vec<f64>, pos: &[f64]| {
        let (mut l, mut r) = (0.0, 0.0);
        for (f, p) in loads.iter().zip(pos) {
            if *p > 0.0 { l += f } else { r += f }
        }
        if l + r > 0.0 { (r - l) / (r + l) } else { 0.0 }
    };
    let positions: [Vec<f64>; 3] = std::array::from_fn(|i| model.axles[i].tires.iter().map(|t| t.position).collect());
    ResponsePoint {
        trailer_roll: theta3,
        lateral_accel_g: x[IDX_ACCEL],
        sprung_roll: [x[IDX_THETA_S1], x[IDX_THETA_S2], theta3],
        unsprung_roll: [x[IDX_THETA_U], x[IDX_THETA_U + 1], x[IDX_THETA_U + 2]],
        load_transfer_ratio: std::array::from_fn(|i| ltr(&ev.tire_loads[i], &positions[i])),
        tire_loads: ev.tire_loads.clone(),
        tire_positions: positions,
        spring_forces: ev.spring_forces,
        cargo_cg: cg.to_vec(),
        frame_torque: ev.frame_torque,
        fifth_wheel_torque: ev.fifth_wheel_torque,
        lateral_deflection: ev.lateral_deflection,
        lift_off,
    }
}

/// Relative rollover: every inside tire of the tractor-rear (1) and trailer (2) axles lifted.
fn inner_tires_lifted(model: &RollPlaneModel, status: &[bool]) -> bool {
    let mut k = 0;
    let mut all = true;
    for (i, ax) in model.axles.iter().enumerate() {
        for t in &ax.tires {
            if i >= 1 && t.position > 0.0 && status[k] {
                all = false;
            }
            k += 1;
        }
    }
    all
}

/// The next equilibrium along the path from (`theta`, `x`): a secant predictor from the last
/// two points, Newton from it (or from `x`), the increment halved on failure. `None`: no
/// equilibrium even at 1/64 of the increment (the vehicle rolls over).
#[allow(clippy::too_many_arguments)]
fn next_point(solver: &mut Solver, opts: &SolveOptions, theta: f64, x: &[f64; N_UNKNOWNS], prev_theta: f64, prev_x: &[f64; N_UNKNOWNS], states: &ElementStates) -> Result<Option<([f64; N_UNKNOWNS], Evaluation, f64)>, RolloverError> {
    let mut dtheta = opts.roll_increment;
    loop {
        let t1 = theta + dtheta;
        let mut guess = *x;
        if theta > prev_theta {
            let f = (t1 - theta) / (theta - prev_theta);
            for k in 0..N_UNKNOWNS {
                guess[k] = x[k] + f * (x[k] - prev_x[k]);
            }
        }
        let attempt = solver.equilibrium(t1, guess, states).or_else(|_| solver.equilibrium(t1, *x, states));
        match attempt {
            Ok((x1, ev1)) => return Ok(Some((x1, ev1, t1))),
            Err(e) => {
                if dtheta < opts.roll_increment / 64.0 {
                    if let RolloverError::NoEquilibrium { .. } = e {
                        return Ok(None);
                    }
                    return Err(e);
                }
                dtheta *= 0.5;
            }
        }
    }
}

/// The last converged point (θ, x, evaluation).
type PathPoint = (f64, [f64; N_UNKNOWNS], Evaluation);

/// Locate the earliest contact change in (θ, t1]: Illinois root finding on the compression of
/// the candidate tire; if another tire changed before the located point, shrink the bracket
/// to it and locate that one instead. Returns the changed tire's flat index and the point.
fn locate_contact_change(solver: &mut Solver, tire_index: &[(usize, usize)], status: &[bool], start: (f64, &[f64; N_UNKNOWNS], &Evaluation), end: PathPoint, changed: Vec<usize>, states: &ElementStates) -> (usize, PathPoint) {
    let (theta, x, ev) = start;
    let comp = |e: &Evaluation, k: usize| { let (i, j) = tire_index[k]; e.tire_compressions[i][j] };
    let model = solver.model;
    let load_tol = |k: usize| LIFT_OFF_LOAD_TOL * model.total_weight / model.axles[tire_index[k].0].tire_vertical;
    let (mut t_hi, mut x_hi, mut ev_hi) = end;
    let mut candidates = changed;
    let mut found;
    let mut k_first;
    loop {
        k_first = candidates.iter().map(|&k| {
            let (d0, d1) = (comp(ev, k), comp(&ev_hi, k));
            (k, if d0 != d1 { d0 / (d0 - d1) } else { 0.5 })
        }).fold((candidates[0], f64::INFINITY), |best, c| if c.1 < best.1 { c } else { best }).0;
        let (mut ta, mut ga) = (theta, comp(ev, k_first));
        let (mut tb, mut gb) = (t_hi, comp(&ev_hi, k_first));
        let (mut xa, mut xb) = (*x, x_hi);
        let mut side = 0;
        found = (t_hi, x_hi, ev_hi.clone());
        for _ in 0..80 {
            let tc = if ga != gb { (ta * gb - tb * ga) / (gb - ga) } else { 0.5 * (ta + tb) };
            let tc = tc.clamp(ta.min(tb), ta.max(tb));
            let w = if tb != ta { (tc - ta) / (tb - ta) } else { 0.5 };
            let mut guess = xa;
            for kk in 0..N_UNKNOWNS {
                guess[kk] = xa[kk] + w * (xb[kk] - xa[kk]);
            }
            let Ok((xc, evc)) = solver.equilibrium(tc, guess, states) else { break };
            let gc = comp(&evc, k_first);
            found = (tc, xc, evc);
            if gc.abs() < load_tol(k_first) || (tb - ta).abs() < 1e-14 {
                break;
            }
            if (gc > 0.0) == (ga > 0.0) {
                ta = tc; ga = gc; xa = xc;
                if side == -1 { gb *= 0.5; }
                side = -1;
            } else {
                tb = tc; gb = gc; xb = xc;
                if side == 1 { ga *= 0.5; }
                side = 1;
            }
        }
        let st = contact_status(&found.2);
        let earlier: Vec<usize> = (0..status.len()).filter(|&k| k != k_first && st[k] != status[k]).collect();
        if earlier.is_empty() || found.0 <= theta {
            break;
        }
        candidates = earlier;
        t_hi = found.0; x_hi = found.1; ev_hi = found.2.clone();
    }
    (k_first, found)
}

/// The threshold: the highest lateral acceleration of the history; an interior (non-event)
/// maximum is refined by the parabola through it and its neighbours. (g, trailer roll rad)
fn threshold_of(history: &[ResponsePoint]) -> (f64, f64) {
    let (imax, pmax) = history.iter().enumerate().fold((0, &history[0]), |b, (i, p)| if p.lateral_accel_g > b.1.lateral_accel_g { (i, p) } else { b });
    let (mut thr, mut thr_roll) = (pmax.lateral_accel_g, pmax.trailer_roll);
    if pmax.lift_off.is_none() && imax > 0 && imax + 1 < history.len() {
        let (p0, p2) = (&history[imax - 1], &history[imax + 1]);
        if p0.lift_off.is_none() && p2.lift_off.is_none() {
            let (t0, t1, t2) = (p0.trailer_roll, pmax.trailer_roll, p2.trailer_roll);
            let (a0, a1, a2) = (p0.lateral_accel_g, pmax.lateral_accel_g, p2.lateral_accel_g);
            let den = (t0 - t1) * (t0 - t2) * (t1 - t2);
            let ca = (t2 * (a1 - a0) + t1 * (a0 - a2) + t0 * (a2 - a1)) / den;
            let cb = (t2 * t2 * (a0 - a1) + t1 * t1 * (a2 - a0) + t0 * t0 * (a1 - a2)) / den;
            if ca < 0.0 {
                let tv = -cb / (2.0 * ca);
                if tv > t0 && tv < t2 {
                    let cc = a1 - ca * t1 * t1 - cb * t1;
                    thr = ca * tv * tv + cb * tv + cc;
                    thr_roll = tv;
                }
            }
        }
    }
    (thr, thr_roll)
}

/// Solve the incremental static roll response until relative rollover.
pub fn solve(model: &RollPlaneModel, opts: &SolveOptions) -> Result<RolloverResult, RolloverError> {
    for (what, v) in [("roll_increment", opts.roll_increment), ("max_trailer_roll", opts.max_trailer_roll), ("newton_tolerance", opts.newton_tolerance)] {
        if !v.is_finite() || v <= 0.0 {
            return Err(RolloverError::InvalidParameter { what, value: v, reason: "must be finite and > 0" });
        }
    }
    let mut solver = Solver { model, tilt: opts.loading == Loading::TiltTable, tol: opts.newton_tolerance, iterations: 0, cg: Vec::new(), cg_da: Vec::new(), jacobian: None };
    // upright: the symmetric static solution (no Newton: every hysteretic element sits at its
    // reversal point there)
    let (mut x, mut states) = model.upright()?;
    model.cargo_cgs(0.0, 0.0, &mut solver.cg)?;
    let mut ev = model.evaluate(0.0, &x, &states, &solver.cg, solver.tilt);
    let mut theta = 0.0;
    let mut history = vec![point(model, theta, &x, &ev, &solver.cg, None)];
    let mut lift_offs = Vec::new();
    let mut status = contact_status(&ev);
    let mut prev_x = x;
    let mut prev_theta = theta;
    let mut termination = Termination::MaxRoll;
    let tire_index: Vec<(usize, usize)> = model.axles.iter().enumerate().flat_map(|(i, a)| (0..a.tires.len()).map(move |j| (i, j))).collect();
    while theta < opts.max_trailer_roll {
        let Some((x1, ev1, t1)) = next_point(&mut solver, opts, theta, &x, prev_theta, &prev_x, &states)? else {
            termination = Termination::NoEquilibrium;
            break;
        };
        let status1 = contact_status(&ev1);
        let changed: Vec<usize> = (0..status.len()).filter(|&k| status[k] != status1[k]).collect();
        if !changed.is_empty() {
            let (k_first, (tc, xc, evc)) = locate_contact_change(&mut solver, &tire_index, &status, (theta, &x, &ev), (t1, x1, ev1), changed, &states);
            let (ai, tj) = tire_index[k_first];
            lift_offs.push((ai, tj, xc[IDX_ACCEL], tc));
            history.push(point(model, tc, &xc, &evc, &solver.cg, Some((ai, tj))));
            let mut status_c = status.clone();
            status_c[k_first] = !status[k_first];
            prev_x = x; prev_theta = theta;
            states = model.advance_states(tc, &xc, &states);
            x = xc; ev = evc; theta = tc; status = status_c;
        } else {
            history.push(point(model, t1, &x1, &ev1, &solver.cg, None));
            prev_x = x; prev_theta = theta;
            states = model.advance_states(t1, &x1, &states);
            x = x1; ev = ev1; theta = t1; status = status1;
        }
        if inner_tires_lifted(model, &status) {
            termination = Termination::InnerTiresLifted;
            break;
        }
        let a_max = history.iter().fold(f64::NEG_INFINITY, |m, p| m.max(p.lateral_accel_g));
        if lift_offs.iter().any(|l| l.0 >= 1) && x[IDX_ACCEL] < 0.9 * a_max {
            termination = Termination::PastPeak;
            break;
        }
    }
    let (threshold_g, threshold_trailer_roll) = threshold_of(&history);
    Ok(RolloverResult { threshold_g, threshold_trailer_roll, termination, history, lift_offs, newton_iterations: solver.iterations })
}
