//! Design families and the multi-start constrained optimiser.
//!
//! **Parametrisation.** The thesis (section 2.3.1) eliminates R3 and a3 with eqs 2.7-2.9 and
//! treats the area as an equality. Here the two closure conditions are eliminated exactly
//! and the area by similarity, so that every iterate is a closed section of exactly the
//! design area and only inequality constraints remain:
//! * [`Family::General`]: raw vector `x = (R1, R2, R3, R4, a1, a2, a3, a4)`; a5 = π − Σ
//!   (eq. 2.9); R5 = Y4 / sin a5 puts the end of arc 5 on the centre line (Y4 = lateral
//!   coordinate of the joint of arcs 4 and 5, eq. 2.5). 7 degrees of freedom after scaling,
//!   as in the thesis' design vector (R1, a1, R2, R3, R4, R5, a5).
//! * [`Family::Symmetric`] (modified-oval family, section 2.6.2): `x = (R1, R2, R3, a1, a2)`
//!   with R5 = R1, R4 = R2, a5 = a1, a4 = a2, a3 = π − 2(a1 + a2); closes by symmetry.
//!   4 degrees of freedom after scaling (the thesis' five parameters less the area).
//!
//! Then all radii are multiplied by √(A / A_raw) (a similarity keeps the angles and the
//! closure and scales the area by the square of the factor).
//!
//! **Solvers.** Kraft's SLSQP (sequential quadratic programming with a BFGS Hessian and an
//! L1 merit line search; the `slsqp` crate, a pure-Rust translation of NLopt 2.7.1) with
//! central-difference gradients, from several deterministic (Halton, optionally shifted)
//! starting shapes. Each SLSQP run works on coordinates preconditioned by the
//! finite-difference Hessian at its start (`Preconditioner`), so that SLSQP's unit initial
//! BFGS matrix is the local Hessian: without it the runs stopped RoundoffLimited short of
//! the optimum of narrow curved valleys, at points that moved with the objective's last
//! digits. The solvers work on the reduced vector of `Family::reduce` (scale removed, log
//! radius ratios). The best few distinct local results, near-feasible ones included, are
//! polished (`Evaluator::polish`: a free restart, then SLSQP rounds in a trust box; one
//! just outside an active limit with its limits tightened by twice its violation), so that a
//! best basin reached by a single start, possibly stopped outside an active radius limit,
//! is not lost; the best result is polished again while that gains. A derivative-free
//! cross-check runs Powell's COBYLA (`cobyla` crate) from the best start.
#![forbid(unsafe_code)]
#![deny(missing_docs)]

use super::constraints::{all_satisfied, worst, ConstraintValue, DesignLimits, FEASIBILITY_TOLERANCE};
use super::objectives::Objective;
use super::OptimizeError;
use crate::geometry::catalog;
use crate::geometry::eight_arc::EightArcParams;
use serde::{Deserialize, Serialize};
use std::cell::{Cell, RefCell};
use std::f64::consts::PI;
use std::time::Instant;

/// Smallest angle of the top arc a5 (general family), rad: keeps R5 = Y4 / sin a5 finite.
const MIN_TOP_ANGLE: f64 = 1e-3;
/// Smallest bottom half angle a1, rad.
const MIN_BOTTOM_ANGLE: f64 = 1e-3;
/// Raw radius bounds, m (the true limits are nonlinear constraints on the scaled radii).
const RAW_RADIUS_BOUNDS: (f64, f64) = (0.02, 400.0);
/// Bounds of the raw radii relative to the first (the scaled radii span 0.39..50 m, a ratio
/// of 128 either way, at the thesis' limits).
const RADIUS_RATIO_BOUNDS: (f64, f64) = (-6.907755278982137, 6.907755278982137);
/// Normalised objective returned at an invalid (non-closing) raw vector.
const INVALID_OBJECTIVE: f64 = 1e3;
/// Constraint value returned at an invalid raw vector (violated).
const INVALID_CONSTRAINT: f64 = 1e3;

/// Which shapes are searched.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Family {
    /// The generic 8-arc section (7 free parameters).
    General,
    /// Symmetric about both axes (modified-oval family, 4 free parameters).
    Symmetric,
}

impl Family {
    /// Length of the raw design vector.
    pub fn dimension(self) -> usize {
        match self {
            Family::General => 8,
            Family::Symmetric => 5,
        }
    }

    fn unscaled(self, x: &[f64]) -> Option<EightArcParams> {
        if x.len() != self.dimension() || x.iter().any(|v| !v.is_finite()) {
            return None;
        }
        let p = match self {
            Family::General => {
                let a5 = PI - (x[4] + x[5] + x[6] + x[7]);
                if !(a5 >= MIN_TOP_ANGLE * 0.5) || !(x[4] > 0.0) || x[5..8].iter().any(|&a| a < 0.0) {
                    return None;
                }
                let mut p = EightArcParams::new([x[0], x[1], x[2], x[3], 1.0], [x[4], x[5], x[6], x[7], a5]);
                let y4 = p.characteristic_points().joints[4].y;
                let r5 = y4 / a5.sin();
                if !(r5 > 0.0 && r5.is_finite()) {
                    return None;
                }
                p.radii[4] = r5;
                p
            }
            Family::Symmetric => {
                let a3 = PI - 2.0 * (x[3] + x[4]);
                if !(a3 >= 0.0) || !(x[3] > 0.0) || !(x[4] >= 0.0) {
                    return None;
                }
                EightArcParams::new([x[0], x[1], x[2], x[1], x[0]], [x[3], x[4], a3, x[4], x[3]])
            }
        };
        if p.radii.iter().any(|&r| !(r > 0.0)) {
            return None;
        }
        Some(p)
    }

    /// The closed shape of area `area` for the raw vector `x` (None if `x` gives no closed
    /// convex section).
    pub fn params(self, x: &[f64], area: f64) -> Option<EightArcParams> {
        let mut p = self.unscaled(x)?;
        let a0 = p.characteristics().area;
        if !(a0 > 0.0 && a0.is_finite()) {
            return None;
        }
        let s = (area / a0).sqrt();
        for r in &mut p.radii {
            *r *= s;
        }
        Some(p)
    }

    /// Raw vector of a shape of this family (the inverse of [`Self::params`] up to scale).
    pub fn encode(self, p: &EightArcParams) -> Vec<f64> {
        let (r, a) = (p.radii, p.angles);
        match self {
            Family::General => vec![r[0], r[1], r[2], r[3], a[0], a[1], a[2], a[3]],
            Family::Symmetric => vec![r[0], r[1], r[2], a[0], a[1]],
        }
    }

    /// Number of raw radii at the head of the raw vector.
    fn radius_count(self) -> usize {
        match self {
            Family::General => 4,
            Family::Symmetric => 3,
        }
    }

    fn bounds(self) -> Vec<(f64, f64)> {
        let nr = self.radius_count();
        let na = self.dimension() - nr;
        let mut b = vec![RAW_RADIUS_BOUNDS; nr];
        b.push((MIN_BOTTOM_ANGLE, PI));
        b.extend(std::iter::repeat_n((0.0, PI), na - 1));
        b
    }

    /// The raw vector with its scale removed: the radii after the first divided by it, the
    /// first dropped. Raw radii multiplied by any k > 0 give the same shape (the area is set
    /// by similarity), so the raw vector has a direction along which nothing changes; the
    /// local solvers work on this reduced vector instead (with that direction in, BFGS
    /// drifts along it and needs about ten times the evaluations).
    fn reduce(self, x: &[f64]) -> Vec<f64> {
        let nr = self.radius_count();
        x[1..nr].iter().map(|r| (r / x[0]).ln()).chain(x[nr..].iter().copied()).collect()
    }

    /// Inverse of [`Self::reduce`] with the first raw radius 1.
    fn expand(self, z: &[f64]) -> Vec<f64> {
        let nr = self.radius_count();
        std::iter::once(1.0).chain(z[..nr - 1].iter().map(|l| l.exp())).chain(z[nr - 1..].iter().copied()).collect()
    }

    /// Bounds of the reduced vector ([`Self::reduce`]).
    fn reduced_bounds(self) -> Vec<(f64, f64)> {
        let mut b = self.bounds();
        let nr = self.radius_count();
        b.remove(0);
        b[..nr - 1].fill(RADIUS_RATIO_BOUNDS);
        b
    }

    /// Linear angle constraint (≤ 0): a5 >= MIN_TOP_ANGLE, resp. a3 >= 0.
    fn angle_constraint(self, x: &[f64]) -> f64 {
        match self {
            Family::General => x[4] + x[5] + x[6] + x[7] - (PI - MIN_TOP_ANGLE),
            Family::Symmetric => 2.0 * (x[3] + x[4]) - PI,
        }
    }

    /// Indices of the independent radii whose limits are constraints.
    fn constrained_radii(self) -> &'static [usize] {
        match self {
            Family::General => &[0, 1, 2, 3, 4],
            Family::Symmetric => &[0, 1, 2],
        }
    }
}

/// Options of [`optimise`].
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct SolverOptions {
    /// Number of SLSQP starts (the best `starts` of `candidates_per_start × starts` Halton
    /// shapes by constraint violation, after the circular and modified-oval seeds).
    pub starts: usize,
    /// Halton candidates per start.
    pub candidates_per_start: usize,
    /// Seed of the random shift (Cranley-Patterson rotation, mod 1) of the Halton candidate
    /// shapes; 0 = the plain Halton sequence. Other seeds give other, equally spread start
    /// sets (the robustness tests solve under several).
    #[serde(default)]
    pub start_shift_seed: u64,
    /// Number of distinct best local results (near-feasible ones included, see
    /// [`POLISH_MAX_VIOLATION`]) restarted by SLSQP with a fresh Hessian.
    #[serde(default = "default_polish_count")]
    pub polish_count: usize,
    /// Objective evaluations allowed per SLSQP run (each gradient costs n + 1).
    pub max_evaluations: usize,
    /// Run the COBYLA cross-check.
    pub cobyla_check: bool,
    /// Objective evaluations allowed in the COBYLA cross-check.
    pub cobyla_max_evaluations: usize,
    /// Show a progress bar on stderr.
    pub progress: bool,
    /// Relative step h / max(|z_k|, 1) of the central-difference gradients on the reduced
    /// vector. Default 1e-5: (3 ε / M)^(1/3) for an objective whose rounding noise ε is
    /// ~3e-14 relative (measured on 50 m arcs, see segment::arc_green) balances noise and
    /// truncation near 1e-5. (Forward differences at 1e-7 carried truncation errors of
    /// ~h f''/2 that stopped SLSQP RoundoffLimited along narrow curved valleys.) The
    /// robustness tests also solve at 5e-6 and 2e-5.
    #[serde(default = "default_fd_step")]
    pub fd_step: f64,
}

fn default_fd_step() -> f64 {
    1e-5
}

fn default_polish_count() -> usize {
    4
}

impl Default for SolverOptions {
    fn default() -> Self {
        Self {
            starts: 16,
            candidates_per_start: 24,
            start_shift_seed: 0,
            polish_count: default_polish_count(),
            max_evaluations: 4000,
            cobyla_check: true,
            cobyla_max_evaluations: 4000,
            progress: false,
            fd_step: default_fd_step(),
        }
    }
}

/// Largest constraint violation (m) of a local result still worth polishing: SLSQP with
/// forward-difference gradients often stops (RoundoffLimited) a few 1e-6 m outside an active
/// constraint at the best optimum, or at its evaluation limit still ~1e-2 m outside while
/// approaching the best basin (OPT1 of Table 2.3: two starts of 16 stopped at 9e-3 m with
/// U_y 8.79e-2, the others in a basin at 8.95e-2); a restart from there lands feasible.
pub(crate) const POLISH_MAX_VIOLATION: f64 = 2e-2;
/// Below this violation (m) a polish restarts with every limit tightened by twice the
/// violation (a point just outside an active limit, where SLSQP accepts the scaled limits to
/// ~1e-7 relative); above it SLSQP restores feasibility itself from the untightened limits.
const POLISH_TIGHTEN_BELOW: f64 = 1e-4;
/// Rounds of a polish ([`Evaluator::polish`]) and the first box half width, relative to
/// each reduced coordinate (at least 0.05).
const POLISH_ROUNDS: usize = 8;
const POLISH_TRUST: f64 = 0.1;
/// Further polishes of the best result, while each lowers its objective by more than
/// `REPOLISH_MIN_GAIN` relative.
const REPOLISH_ROUNDS: usize = 6;
const REPOLISH_MIN_GAIN: f64 = 1e-9;
/// Forward-difference step of the preconditioner's Hessian ([`Evaluator::preconditioner`]),
/// relative to max(|z_k|, 1): rounding noise 3e-14 of the objective gives ~1e-7 absolute
/// error on the normalised Hessian, truncation ~1e-3 relative; enough for a preconditioner.
const HESSIAN_STEP: f64 = 1e-3;
/// Smallest eigenvalue of the preconditioner's Hessian relative to the largest (the
/// condition number of T is at most 1e3).
const HESSIAN_FLOOR: f64 = 1e-6;

/// One local solve.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct LocalRun {
    /// "SLSQP" or "COBYLA".
    pub solver: String,
    /// Index of the start.
    pub start: usize,
    /// Objective value at the returned point (the objective's own unit).
    pub objective: f64,
    /// Largest constraint violation at the returned point.
    pub max_violation: f64,
    /// Every constraint holds within 1e-6.
    pub feasible: bool,
    /// The solver's termination status.
    pub status: String,
    /// Objective evaluations (including finite-difference ones).
    pub evaluations: usize,
    /// Raw design vector at the returned point.
    pub x: Vec<f64>,
}

/// Result of [`optimise`].
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Optimum {
    /// Shape family searched.
    pub family: Family,
    /// The optimal shape.
    pub params: EightArcParams,
    /// Objective value at the optimum.
    pub objective: f64,
    /// Constraint values at the optimum.
    pub constraints: Vec<ConstraintValue>,
    /// Every constraint holds within 1e-6.
    pub feasible: bool,
    /// Which local solver produced the optimum ("SLSQP" or, if it did better, "COBYLA").
    pub solver: String,
    /// Every SLSQP run (starts and polishes).
    pub runs: Vec<LocalRun>,
    /// The derivative-free cross-check from the best start.
    pub cobyla: Option<LocalRun>,
    /// Objective evaluations of all runs.
    pub evaluations: usize,
    /// Wall-clock time, s.
    pub elapsed_s: f64,
}

/// Objective, constraints and family bundled for the local solvers.
struct Evaluator<'a> {
    family: Family,
    objective: &'a Objective,
    limits: &'a DesignLimits,
    evaluations: Cell<usize>,
    /// Safety margin, m, by which the metre-valued limits are tightened for SLSQP (0 except
    /// in the polish of a slightly infeasible point; see [`Evaluator::slsqp`]).
    margin: Cell<f64>,
    /// Relative central-difference step ([`SolverOptions::fd_step`]).
    fd_step: f64,
    /// Cached constraint values and central-difference Jacobian at the last x.
    cache: RefCell<Option<(Vec<f64>, Vec<f64>, Vec<Vec<f64>>)>>,
}

impl<'a> Evaluator<'a> {
    fn new(family: Family, objective: &'a Objective, limits: &'a DesignLimits, fd_step: f64) -> Self {
        Self { family, objective, limits, evaluations: Cell::new(0), margin: Cell::new(0.0), fd_step, cache: RefCell::new(None) }
    }

    /// Objective value (own unit) or None at an invalid point.
    fn raw_objective(&self, x: &[f64]) -> Option<f64> {
        self.evaluations.set(self.evaluations.get() + 1);
        let p = self.family.params(x, self.limits.area)?;
        let s = p.section().ok()?;
        self.objective.evaluate(&s).ok().filter(|v| v.is_finite())
    }

    /// Constraint vector, each ≤ 0 when satisfied, in metres (None at an invalid point);
    /// every metre-valued limit tightened by the current margin.
    fn constraint_vector(&self, x: &[f64]) -> Option<Vec<f64>> {
        let p = self.family.params(x, self.limits.area)?;
        let c = p.characteristics();
        let l = self.limits;
        let m = self.margin.get();
        let mut g = vec![c.width - l.max_width + m, c.height - l.max_height + m];
        for &i in self.family.constrained_radii() {
            // In logarithms: the solvers work on log radius ratios (Family::reduce), in which
            // these are nearly linear (a limit on R itself, linearised by SLSQP, let steps
            // overshoot R3 <= 50 m by 8 m and stalled OPT1 of Table 2.3).
            g.push((l.min_radius + m).ln() - p.radii[i].ln());
            g.push((p.radii[i] + m).ln() - l.max_radius[i].ln());
        }
        g.push(self.family.angle_constraint(x));
        if let Some(pm) = l.max_perimeter {
            g.push(c.perimeter - pm + m);
        }
        if let Some(z) = l.max_cg_height {
            g.push(c.cg_height - z + m);
        }
        Some(g)
    }

    /// Set the safety margin of [`Self::constraint_vector`] (drops the cached constraints).
    fn set_margin(&self, margin: f64) {
        self.margin.set(margin);
        *self.cache.borrow_mut() = None;
    }

    fn constraint_count(&self) -> usize {
        2 + 2 * self.family.constrained_radii().len() + 1 + self.limits.max_perimeter.is_some() as usize + self.limits.max_cg_height.is_some() as usize
    }

    fn violation(&self, x: &[f64]) -> f64 {
        self.constraint_vector(x).map_or(f64::INFINITY, |g| g.iter().fold(0.0f64, |m, &v| m.max(v)))
    }

    /// Central-difference step of a reduced coordinate `x`: [`SolverOptions::fd_step`]
    /// times max(|x|, 1).
    fn step(&self, x: f64) -> f64 {
        self.fd_step * x.abs().max(1.0)
    }

    /// Constraint i and its central-difference gradient at the reduced vector `x` (cached
    /// per x).
    fn constraint(&self, x: &[f64], i: usize, grad: Option<&mut [f64]>) -> f64 {
        let hit = matches!(&*self.cache.borrow(), Some((cx, _, _)) if cx.as_slice() == x);
        if !hit {
            let m = self.constraint_count();
            let g0 = self.constraint_vector(&self.family.expand(x));
            let (g, jac) = match g0 {
                None => (vec![INVALID_CONSTRAINT; m], vec![vec![0.0; x.len()]; m]),
                Some(g) => {
                    let mut jac = vec![vec![0.0; x.len()]; m];
                    let mut xp = x.to_vec();
                    for k in 0..x.len() {
                        let h = self.step(x[k]);
                        xp[k] = x[k] + h;
                        let plus = self.constraint_vector(&self.family.expand(&xp));
                        xp[k] = x[k] - h;
                        let minus = self.constraint_vector(&self.family.expand(&xp));
                        xp[k] = x[k];
                        let Some((hi, lo, width)) = difference_ends(&plus, &minus, &g, h) else { continue };
                        for j in 0..m {
                            jac[j][k] = (hi[j] - lo[j]) / width;
                        }
                    }
                    (g, jac)
                }
            };
            *self.cache.borrow_mut() = Some((x.to_vec(), g, jac));
        }
        let cache = self.cache.borrow();
        let (_, g, jac) = cache.as_ref().expect("filled above");
        if let Some(gr) = grad {
            gr.copy_from_slice(&jac[i]);
        }
        g[i]
    }

    /// Normalised objective and its central-difference gradient at the reduced vector `x`.
    fn scaled_objective(&self, x: &[f64], grad: Option<&mut [f64]>, scale: f64) -> f64 {
        let f0 = match self.raw_objective(&self.family.expand(x)) {
            Some(v) => v / scale,
            None => {
                if let Some(g) = grad {
                    g.iter_mut().for_each(|v| *v = 0.0);
                }
                return INVALID_OBJECTIVE;
            }
        };
        if let Some(g) = grad {
            let mut xp = x.to_vec();
            for k in 0..x.len() {
                let h = self.step(x[k]);
                xp[k] = x[k] + h;
                let plus = self.raw_objective(&self.family.expand(&xp)).map(|v| v / scale);
                xp[k] = x[k] - h;
                let minus = self.raw_objective(&self.family.expand(&xp)).map(|v| v / scale);
                g[k] = difference_ends(&plus, &minus, &f0, h).map_or(0.0, |(p, m, width)| (p - m) / width);
                xp[k] = x[k];
            }
        }
        f0
    }

    fn summarise(&self, solver: &str, start: usize, x: Vec<f64>, status: String, evaluations: usize) -> LocalRun {
        let objective = self.raw_objective(&x).unwrap_or(f64::INFINITY);
        let max_violation = self.family.params(&x, self.limits.area).map_or(f64::INFINITY, |p| worst(&self.limits.evaluate(&p)).0.max(self.family.angle_constraint(&x).max(0.0)));
        LocalRun { solver: solver.into(), start, objective, max_violation, feasible: max_violation <= FEASIBILITY_TOLERANCE && objective.is_finite(), status, evaluations, x }
    }

    /// The reduced vector ([`Family::reduce`]) of the raw vector `x`, within its bounds.
    fn reduced_start(&self, x: &[f64]) -> Vec<f64> {
        self.family.reduce(x).iter().zip(self.family.reduced_bounds()).map(|(&v, (lo, hi))| v.clamp(lo, hi)).collect()
    }

    /// SLSQP from the raw vector `x0` (solving on the reduced vector).
    fn slsqp(&self, start: usize, x0: &[f64], max_evaluations: usize) -> LocalRun {
        self.slsqp_in(start, x0, max_evaluations, None)
    }

    /// [`Self::slsqp`] within a box of half width `trust × max(|z_k|, 0.05)` about the
    /// reduced start z if `trust` is given.
    ///
    /// SLSQP runs on preconditioned coordinates w, z = z0 + T w ([`Preconditioner`]): T
    /// maps the unit ball onto the ellipsoid of the finite-difference Hessian of the
    /// objective at z0, so that SLSQP's initial (unit) BFGS matrix is the local Hessian and
    /// its first QP step a Newton step. On the raw reduced vector the unit matrix is far off
    /// the Hessian of the narrow curved valleys of the U_y range problems (condition numbers
    /// ~1e6): the QP steps overshot, line searches cut them to ~1 %, and after five BFGS
    /// resets SLSQP stopped RoundoffLimited short of the optimum, at points that moved with
    /// the last digits of the objective.
    /// The box about z0 becomes 2n linear constraints on w (an oblique T does not map boxes
    /// to boxes); points outside it are evaluated at their projection onto it.
    fn slsqp_in(&self, start: usize, x0: &[f64], max_evaluations: usize, trust: Option<f64>) -> LocalRun {
        let z0 = self.reduced_start(x0);
        let mut bounds = self.family.reduced_bounds();
        if let Some(t) = trust {
            for (b, &z) in bounds.iter_mut().zip(&z0) {
                let h = t * z.abs().max(0.05);
                *b = (b.0.max(z - h), b.1.min(z + h));
            }
        }
        let scale = self.raw_objective(&self.family.expand(&z0)).map(f64::abs).filter(|v| *v > 0.0).unwrap_or(1.0);
        let before = self.evaluations.get();
        let pre = self.preconditioner(&z0, scale, &bounds);
        let n = z0.len();
        let m = self.constraint_count();
        let w_bounds = pre.w_bounds(&bounds);
        let pre = &pre;
        let bounds_ref = &bounds;
        let mut closures: Vec<Box<dyn slsqp::Func<()> + '_>> = Vec::with_capacity(m + 2 * n);
        for i in 0..m {
            closures.push(Box::new(move |w: &[f64], g: Option<&mut [f64]>, _: &mut ()| {
                let z = pre.z(w, bounds_ref);
                match g {
                    Some(g) => {
                        let mut gz = vec![0.0; n];
                        let v = self.constraint(&z, i, Some(&mut gz));
                        pre.pull_back(&gz, g);
                        v
                    }
                    None => self.constraint(&z, i, None),
                }
            }));
        }
        for k in 0..n {
            for upper in [false, true] {
                closures.push(Box::new(move |w: &[f64], g: Option<&mut [f64]>, _: &mut ()| {
                    let zk = pre.origin[k] + (0..n).map(|j| pre.t[k][j] * w[j]).sum::<f64>();
                    let sign = if upper { 1.0 } else { -1.0 };
                    if let Some(g) = g {
                        for (gj, tkj) in g.iter_mut().zip(&pre.t[k]) {
                            *gj = sign * tkj;
                        }
                    }
                    if upper {
                        zk - bounds_ref[k].1
                    } else {
                        bounds_ref[k].0 - zk
                    }
                }));
            }
        }
        let cons: Vec<&dyn slsqp::Func<()>> = closures.iter().map(|c| c.as_ref()).collect();
        let tols = slsqp::StopTols { ftol_rel: 1e-10, xtol_rel: 1e-9, ..Default::default() };
        // maxeval counts callback calls (one per iterate; the FD gradient is 2n more
        // objective evaluations inside the call).
        let calls = (max_evaluations / (n + 1)).max(10);
        let objective = |w: &[f64], g: Option<&mut [f64]>, _: &mut ()| {
            let z = pre.z(w, bounds_ref);
            match g {
                Some(g) => {
                    let mut gz = vec![0.0; n];
                    let v = self.scaled_objective(&z, Some(&mut gz), scale);
                    pre.pull_back(&gz, g);
                    v
                }
                None => self.scaled_objective(&z, None, scale),
            }
        };
        let w0 = vec![0.0; n];
        let out = slsqp::minimize(objective, &w0, &w_bounds, &cons, (), calls, Some(tols));
        let (w, status) = match out {
            Ok((s, w, _)) => (w, format!("{s:?}")),
            Err((s, w, _)) => (w, format!("{s:?}")),
        };
        let evals = self.evaluations.get() - before;
        self.summarise("SLSQP", start, self.family.expand(&pre.z(&w, &bounds)), status, evals)
    }

    /// The preconditioner of an SLSQP run from the reduced vector `z0` ([`Self::slsqp_in`]):
    /// forward-difference Hessian H of the objective divided by `scale` at z0, steps
    /// [`HESSIAN_STEP`] pointing into `bounds`, then [`Preconditioner::from_hessian`]; the
    /// identity if an evaluation fails (no closed section) or H is not finite. Costs
    /// n + n(n + 1)/2 objective evaluations (35 for the general family, ~1 % of a run).
    /// (Not the Hessian of the Lagrangian: estimated at the near-feasible starts of OPT1 it
    /// leads away from the best basin, and near feasibility it is no better than this one.)
    fn preconditioner(&self, z0: &[f64], scale: f64, bounds: &[(f64, f64)]) -> Preconditioner {
        let n = z0.len();
        let identity = Preconditioner::identity(z0);
        let f = |z: &[f64]| self.raw_objective(&self.family.expand(z)).map(|v| v / scale);
        let Some(f0) = f(z0) else { return identity };
        let h: Vec<f64> = (0..n)
            .map(|k| {
                let h = HESSIAN_STEP * z0[k].abs().max(1.0);
                if z0[k] + h > bounds[k].1 && z0[k] - h >= bounds[k].0 {
                    -h
                } else {
                    h
                }
            })
            .collect();
        let mut single = vec![0.0; n];
        let mut z = z0.to_vec();
        for k in 0..n {
            z[k] += h[k];
            let Some(v) = f(&z) else { return identity };
            single[k] = v;
            z[k] = z0[k];
        }
        let mut hess = vec![vec![0.0; n]; n];
        for i in 0..n {
            for j in i..n {
                z[i] += h[i];
                z[j] += h[j];
                let Some(v) = f(&z) else { return identity };
                z[i] = z0[i];
                z[j] = z0[j];
                let d = if i == j {
                    // f(z + 2h) - 2 f(z + h) + f(z)
                    (v - 2.0 * single[i] + f0) / (h[i] * h[i])
                } else {
                    (v - single[i] - single[j] + f0) / (h[i] * h[j])
                };
                hess[i][j] = d;
                hess[j][i] = d;
            }
        }
        if hess.iter().flatten().any(|v| !v.is_finite()) {
            return identity;
        }
        Preconditioner::from_hessian(z0, hess).unwrap_or(identity)
    }

    /// Polish: SLSQP rounds of `max_evaluations / POLISH_ROUNDS` evaluations each within a
    /// box about the best point so far ([`Self::slsqp_in`]), doubling the box after a round
    /// that improved (by [`better`]) and quartering it after one that did not; every
    /// metre-valued limit tightened by `margin`. Unboxed SLSQP from a point ~1e-2 m outside
    /// the limits crept along them with line searches cutting each step to ~1 % (its linear
    /// models of the scaled-radius constraints overshoot); in a box it lands feasible within a
    /// round or two.
    fn polish(&self, start: usize, x0: &[f64], max_evaluations: usize, margin: f64) -> LocalRun {
        self.set_margin(margin);
        let budget = (max_evaluations / POLISH_ROUNDS).max(10 * (x0.len() + 1));
        // an unboxed restart first (it reaches further when it converges), then the boxes
        let free = self.slsqp(start, x0, max_evaluations);
        let mut evaluations = free.evaluations;
        let mut from = if free.feasible { free.x.clone() } else { x0.to_vec() };
        let mut best = free;
        let mut trust = POLISH_TRUST;
        for _ in 0..POLISH_ROUNDS {
            let run = self.slsqp_in(start, &from, budget, Some(trust));
            evaluations += run.evaluations;
            if better(&run, &best) {
                from = run.x.clone();
                best = run;
                trust *= 2.0;
            } else {
                trust *= 0.25;
            }
        }
        self.set_margin(0.0);
        best.evaluations = evaluations;
        best
    }

    /// COBYLA from the raw vector `x0` (solving on the reduced vector).
    fn cobyla(&self, start: usize, x0: &[f64], max_evaluations: usize) -> LocalRun {
        let x0 = self.reduced_start(x0);
        let scale = self.raw_objective(&self.family.expand(&x0)).map(f64::abs).filter(|v| *v > 0.0).unwrap_or(1.0);
        let before = self.evaluations.get();
        let m = self.constraint_count();
        // COBYLA wants c(x) >= 0.
        let closures: Vec<Box<dyn cobyla::Func<()> + '_>> =
            (0..m).map(|i| Box::new(move |x: &[f64], _: &mut ()| -self.constraint_vector(&self.family.expand(x)).map_or(INVALID_CONSTRAINT, |g| g[i])) as Box<dyn cobyla::Func<()> + '_>).collect();
        let cons: Vec<&dyn cobyla::Func<()>> = closures.iter().map(|c| c.as_ref()).collect();
        // initial steps: 20 % of each radius ratio, 0.1 rad of each angle
        let ratios = self.family.radius_count() - 1;
        let rho: Vec<f64> = (0..x0.len()).map(|k| if k < ratios { 0.2 } else { 0.1 }).collect();
        let tols = cobyla::StopTols { ftol_rel: 1e-11, xtol_rel: 1e-10, ..Default::default() };
        let out = cobyla::minimize(
            |x: &[f64], _: &mut ()| self.raw_objective(&self.family.expand(x)).map_or(INVALID_OBJECTIVE, |v| v / scale),
            &x0,
            &self.family.reduced_bounds(),
            &cons,
            (),
            max_evaluations,
            cobyla::RhoBeg::Set(rho),
            Some(tols),
        );
        let (x, status) = match out {
            Ok((s, x, _)) => (x, format!("{s:?}")),
            Err((s, x, _)) => (x, format!("{s:?}")),
        };
        let evals = self.evaluations.get() - before;
        self.summarise("COBYLA", start, self.family.expand(&x), status, evals)
    }
}

/// Affine change of the reduced coordinates of one SLSQP run: z = origin + T w.
struct Preconditioner {
    origin: Vec<f64>,
    /// n × n, row-major (t[r][c]).
    t: Vec<Vec<f64>>,
}

impl Preconditioner {
    fn identity(z0: &[f64]) -> Self {
        let n = z0.len();
        Self { origin: z0.to_vec(), t: identity_matrix(n) }
    }

    /// T = V |Λ|^(-1/2) of the symmetric `hess` = V Λ Vᵀ, |λ| floored at [`HESSIAN_FLOOR`]
    /// times the largest (None if `hess` is not finite or zero): Tᵀ H T = diag(±1) for the
    /// unfloored eigenvalues.
    fn from_hessian(z0: &[f64], hess: Vec<Vec<f64>>) -> Option<Self> {
        let n = z0.len();
        if hess.len() != n || hess.iter().any(|r| r.len() != n || r.iter().any(|v| !v.is_finite())) {
            return None;
        }
        let (values, vectors) = symmetric_eigen(hess);
        let top = values.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        if !(top > 0.0 && top.is_finite()) {
            return None;
        }
        let floor = HESSIAN_FLOOR * top;
        let mut t = vec![vec![0.0; n]; n];
        for (c, lambda) in values.iter().enumerate() {
            let s = 1.0 / lambda.abs().max(floor).sqrt();
            for r in 0..n {
                t[r][c] = vectors[r][c] * s;
            }
        }
        Some(Self { origin: z0.to_vec(), t })
    }

    /// z = origin + T w, projected onto `bounds`.
    fn z(&self, w: &[f64], bounds: &[(f64, f64)]) -> Vec<f64> {
        self.origin.iter().zip(&self.t).zip(bounds).map(|((o, row), b)| (o + row.iter().zip(w).map(|(a, x)| a * x).sum::<f64>()).clamp(b.0, b.1)).collect()
    }

    /// Gradient in w from the gradient in z: Tᵀ g_z.
    fn pull_back(&self, gz: &[f64], gw: &mut [f64]) {
        for (c, out) in gw.iter_mut().enumerate() {
            *out = self.t.iter().zip(gz).map(|(row, g)| row[c] * g).sum();
        }
    }

    /// A box in w containing the preimage of the z box `bounds` (|w_c| ≤ ‖column c of T⁻¹‖
    /// times the box diameter; T⁻¹ = |Λ|^(1/2) Vᵀ has rows of norm 1 / ‖column c of T‖).
    fn w_bounds(&self, bounds: &[(f64, f64)]) -> Vec<(f64, f64)> {
        let diameter = bounds.iter().map(|b| (b.1 - b.0).powi(2)).sum::<f64>().sqrt();
        let n = self.origin.len();
        (0..n)
            .map(|c| {
                let norm = self.t.iter().map(|row| row[c] * row[c]).sum::<f64>().sqrt();
                let r = if norm > 0.0 { diameter / norm } else { f64::MAX };
                (-r, r)
            })
            .collect()
    }
}

/// The n × n identity, row-major.
fn identity_matrix(n: usize) -> Vec<Vec<f64>> {
    (0..n).map(|r| (0..n).map(|c| if r == c { 1.0 } else { 0.0 }).collect()).collect()
}

/// Eigen decomposition of a symmetric matrix ([`crate::linalg::symmetric_eigen`]):
/// (eigenvalues, eigenvectors as the columns of a row-major matrix).
fn symmetric_eigen(a: Vec<Vec<f64>>) -> (Vec<f64>, Vec<Vec<f64>>) {
    let n = a.len();
    let (values, v) = crate::linalg::symmetric_eigen(a.concat(), n);
    (values, v.chunks(n).map(<[f64]>::to_vec).collect())
}

/// Radical inverse in base `b` (Halton sequence).
fn halton(mut i: usize, b: usize) -> f64 {
    let (mut f, mut r) = (1.0, 0.0);
    while i > 0 {
        f /= b as f64;
        r += f * (i % b) as f64;
        i /= b;
    }
    r
}

const PRIMES: [usize; 9] = [2, 3, 5, 7, 11, 13, 17, 19, 23];

fn log_uniform(u: f64, lo: f64, hi: f64) -> f64 {
    (lo.ln() + u * (hi.ln() - lo.ln())).exp()
}

/// Number of fixed seeds at the head of [`candidates`].
const SEEDS: usize = 3;

/// SplitMix64 step (the shift of [`candidates`]; deterministic per seed).
fn splitmix64(state: &mut u64) -> u64 {
    *state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
    let mut z = *state;
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// Per-dimension shift in [0, 1) of the Halton points for `seed` (all zero for seed 0).
fn halton_shift(seed: u64) -> [f64; PRIMES.len()] {
    let mut shift = [0.0; PRIMES.len()];
    if seed != 0 {
        let mut state = seed;
        for v in &mut shift {
            *v = (splitmix64(&mut state) >> 11) as f64 / (1u64 << 53) as f64;
        }
    }
    shift
}

/// Deterministic candidate starting vectors: the circle, the modified oval, a generic conical
/// shape, then Halton shapes (shifted mod 1 by [`halton_shift`] of `shift_seed`).
fn candidates(family: Family, count: usize, shift_seed: u64) -> Vec<Vec<f64>> {
    let shift = halton_shift(shift_seed);
    let mut out = Vec::with_capacity(count + 2);
    let circle = EightArcParams::new([1.0; 5], [PI / 5.0; 5]);
    out.push(family.encode(&circle));
    if let Ok(e) = catalog::entry("modified_oval") {
        if let Some(p) = e.params {
            out.push(family.encode(&p));
        }
    }
    // A generic "nearly conical" shape as the thesis describes its optima (section 2.5.3:
    // high R1 and R3, blend radii R2, R4 near the limit, narrow top); the same for every
    // problem. Its top arc closes the section (R5 from closure in the general family).
    let cone = EightArcParams::new([25.0, 0.45, 20.0, 0.6, 2.0], [1.3_f64.to_radians(), 98.0_f64.to_radians(), 6.0_f64.to_radians(), 70.0_f64.to_radians(), 4.7_f64.to_radians()]);
    let cone = match family {
        Family::General => cone,
        Family::Symmetric => EightArcParams::new([5.0, 0.39, 30.0, 0.39, 5.0], [10.0_f64.to_radians(), 79.0_f64.to_radians(), 2.0_f64.to_radians(), 79.0_f64.to_radians(), 10.0_f64.to_radians()]),
    };
    out.push(family.encode(&cone));
    for i in 1..=count {
        let u = |k: usize| (halton(i, PRIMES[k]) + shift[k]).fract();
        match family {
            Family::General => {
                let r = [log_uniform(u(0), 0.5, 25.0), log_uniform(u(1), 0.39, 2.0), log_uniform(u(2), 0.5, 50.0), log_uniform(u(3), 0.39, 2.0)];
                // Tangent angles after arcs 1-4: sorted uniform points of (0, π).
                let mut theta: Vec<f64> = (4..8).map(|k| PI * (0.01 + 0.98 * u(k))).collect();
                theta.sort_by(f64::total_cmp);
                let a = [theta[0], theta[1] - theta[0], theta[2] - theta[1], theta[3] - theta[2]];
                out.push(vec![r[0], r[1], r[2], r[3], a[0], a[1], a[2], a[3]]);
            }
            Family::Symmetric => {
                let r = [log_uniform(u(0), 0.5, 25.0), log_uniform(u(1), 0.39, 2.0), log_uniform(u(2), 0.5, 50.0)];
                let w: Vec<f64> = (3..6).map(|k| 0.15 + u(k)).collect();
                let sum: f64 = w.iter().sum();
                // a1 + a2 + a3/2 = π/2.
                out.push(vec![r[0], r[1], r[2], 0.5 * PI * w[0] / sum, 0.5 * PI * w[1] / sum]);
            }
        }
    }
    out
}

/// The starting shapes of [`optimise`]: the two seeds, then the Halton candidates ranked by
/// the penalty merit f / f_median + 10 × (largest constraint violation in m), `opts.starts`
/// in all.
fn ranked_starts(ev: &Evaluator, family: Family, opts: &SolverOptions) -> Vec<Vec<f64>> {
    let cands = candidates(family, opts.starts * opts.candidates_per_start.max(1), opts.start_shift_seed);
    let (seeds, rest) = cands.split_at(SEEDS.min(cands.len()));
    let scored: Vec<(usize, f64, f64)> = rest.iter().enumerate().filter_map(|(i, x)| Some((i, ev.raw_objective(x)?, ev.violation(x)))).collect();
    let mut fs: Vec<f64> = scored.iter().map(|s| s.1.abs()).collect();
    fs.sort_by(f64::total_cmp);
    let fmed = fs.get(fs.len() / 2).copied().filter(|v| *v > 0.0).unwrap_or(1.0);
    let mut ranked: Vec<(f64, usize)> = scored.iter().map(|&(i, f, v)| (f / fmed + 10.0 * v, i)).collect();
    ranked.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
    let mut starts: Vec<Vec<f64>> = seeds.to_vec();
    starts.extend(ranked.iter().map(|&(_, i)| rest[i].clone()));
    starts.truncate(opts.starts.max(1));
    starts
}

/// A progress bar of `len` local solves on stderr (hidden unless `show`).
fn progress_bar(name: &str, show: bool, len: u64) -> indicatif::ProgressBar {
    if show {
        let b = indicatif::ProgressBar::new(len);
        b.set_style(indicatif::ProgressStyle::with_template("{prefix} [{bar:30}] {pos}/{len} local solves, {elapsed} {msg}").unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()).progress_chars("=> "));
        b.set_prefix(name.to_string());
        b
    } else {
        indicatif::ProgressBar::hidden()
    }
}

/// Minimise `objective` over `family` subject to `limits`. Errors: an infeasible constraint
/// set (checked before solving) or no feasible local optimum.
pub fn optimise(name: &str, family: Family, objective: &Objective, limits: &DesignLimits, opts: &SolverOptions) -> Result<Optimum, OptimizeError> {
    limits.check()?;
    if opts.starts == 0 {
        return Err(OptimizeError::InvalidParameter { what: "number of starts", value: 0.0, reason: "must be >= 1" });
    }
    let t0 = Instant::now();
    if !(opts.fd_step > 0.0 && opts.fd_step < 0.1) {
        return Err(OptimizeError::InvalidParameter { what: "relative finite-difference step", value: opts.fd_step, reason: "must be in (0, 0.1)" });
    }
    let ev = Evaluator::new(family, objective, limits, opts.fd_step);
    let starts = ranked_starts(&ev, family, opts);
    let bar = progress_bar(name, opts.progress, (starts.len() + opts.polish_count) as u64 + opts.cobyla_check as u64);
    let mut runs = Vec::with_capacity(starts.len() + 1);
    let mut best: Option<LocalRun> = None;
    for (k, x0) in starts.iter().enumerate() {
        let run = ev.slsqp(k, x0, opts.max_evaluations);
        if best.as_ref().is_none_or(|b| better(&run, b)) {
            best = Some(run.clone());
        }
        if let Some(b) = &best {
            bar.set_message(format!("best {:.6e}{}", b.objective, if b.feasible { "" } else { " (infeasible)" }));
        }
        runs.push(run);
        bar.inc(1);
    }
    let mut best = best.expect("at least one start");
    // Polish: restart SLSQP (fresh BFGS Hessian) from the best few distinct local results,
    // near-feasible ones included: the best basin is often reached by one start only, and
    // that start may stop slightly outside an active constraint or at its evaluation limit.
    // A point just outside (≤ POLISH_TIGHTEN_BELOW) is restarted with every limit tightened
    // by twice its violation: SLSQP accepts the scaled upper-radius limits to ~1e-7 relative,
    // i.e. a few 1e-6 m at R = 50 m, beyond FEASIBILITY_TOLERANCE. One further outside is
    // restarted on the plain limits, and once more tightened if it lands just outside.
    let polish_starts: Vec<(usize, Vec<f64>, f64)> = polish_points(&runs, opts.polish_count).into_iter().map(|r| (r.start, r.x.clone(), if r.feasible { 0.0 } else { r.max_violation })).collect();
    for (start, x0, violation) in polish_starts {
        let mut polish = ev.polish(start, &x0, opts.max_evaluations, polish_margin(violation));
        if !polish.feasible && polish.max_violation <= POLISH_TIGHTEN_BELOW && violation > POLISH_TIGHTEN_BELOW {
            // restored to just outside an active limit: once more, tightened
            runs.push(polish.clone());
            polish = ev.polish(start, &polish.x, opts.max_evaluations, polish_margin(polish.max_violation));
        }
        if better(&polish, &best) {
            best = polish.clone();
            best.status = format!("{} (polished)", polish.status);
        }
        runs.push(polish);
        bar.inc(1);
    }
    // The best result polished again while that still improves it (SLSQP often stops
    // RoundoffLimited short of the optimum of a narrow curved valley).
    for _ in 0..REPOLISH_ROUNDS {
        let violation = if best.feasible { 0.0 } else { best.max_violation };
        let polish = ev.polish(best.start, &best.x, opts.max_evaluations, polish_margin(violation));
        let improved = better(&polish, &best) && (!best.feasible || polish.objective < best.objective - REPOLISH_MIN_GAIN * best.objective.abs());
        runs.push(polish.clone());
        if !improved {
            break;
        }
        best = polish;
        best.status = format!("{} (polished)", best.status);
    }
    let mut solver = String::from("SLSQP");
    let cobyla = if opts.cobyla_check {
        let start = best.start;
        let c = ev.cobyla(start, &starts[start.min(starts.len() - 1)], opts.cobyla_max_evaluations);
        bar.inc(1);
        if better(&c, &best) && c.feasible {
            best = c.clone();
            solver = String::from("COBYLA");
        }
        Some(c)
    } else {
        None
    };
    bar.finish_and_clear();
    let params = family.params(&best.x, limits.area).ok_or_else(|| OptimizeError::NoFeasibleOptimum { problem: name.into(), violation: f64::INFINITY, constraint: "no closed section".into() })?;
    let constraints = limits.evaluate(&params);
    let (violation, constraint) = worst(&constraints);
    let feasible = all_satisfied(&constraints, FEASIBILITY_TOLERANCE);
    if !feasible {
        return Err(OptimizeError::NoFeasibleOptimum { problem: name.into(), violation, constraint });
    }
    Ok(Optimum {
        family,
        params,
        objective: best.objective,
        constraints,
        feasible,
        solver,
        runs,
        cobyla,
        evaluations: ev.evaluations.get(),
        elapsed_s: t0.elapsed().as_secs_f64(),
    })
}

/// The ends of a finite difference of step `h` about a point with value `center`: central
/// (plus, minus, 2h) where both evaluations exist, one-sided with the centre at the edge of
/// the valid region (no closed section on one side), None where neither exists.
fn difference_ends<'a, T>(plus: &'a Option<T>, minus: &'a Option<T>, center: &'a T, h: f64) -> Option<(&'a T, &'a T, f64)> {
    match (plus, minus) {
        (Some(p), Some(m)) => Some((p, m, 2.0 * h)),
        (Some(p), None) => Some((p, center, h)),
        (None, Some(m)) => Some((center, m, h)),
        (None, None) => None,
    }
}

/// Whether local result `a` beats `b`: feasible before infeasible, then the lower objective,
/// or among infeasible ones the smaller violation.
fn better(a: &LocalRun, b: &LocalRun) -> bool {
    match (a.feasible, b.feasible) {
        (true, false) => true,
        (false, true) => false,
        (true, true) => a.objective < b.objective,
        (false, false) => a.max_violation < b.max_violation,
    }
}

/// Limit tightening of a polish from a point `violation` (m) outside the limits.
fn polish_margin(violation: f64) -> f64 {
    if violation > 0.0 && violation <= POLISH_TIGHTEN_BELOW {
        2.0 * violation
    } else {
        0.0
    }
}

/// The starting points of the polish: up to `count` local results with violation at most
/// [`POLISH_MAX_VIOLATION`], lowest objective first, one per distinct optimum (objectives
/// within 1e-9 relative count as the same optimum).
fn polish_points(runs: &[LocalRun], count: usize) -> Vec<&LocalRun> {
    let mut ranked: Vec<&LocalRun> = runs.iter().filter(|r| r.objective.is_finite() && r.max_violation <= POLISH_MAX_VIOLATION).collect();
    ranked.sort_by(|a, b| a.objective.total_cmp(&b.objective).then(a.start.cmp(&b.start)));
    let mut out: Vec<&LocalRun> = Vec::with_capacity(count);
    for r in ranked {
        if out.len() == count {
            break;
        }
        if !out.iter().any(|o| (o.objective - r.objective).abs() <= 1e-9 * o.objective.abs()) {
            out.push(r);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn matmul(a: &[Vec<f64>], b: &[Vec<f64>]) -> Vec<Vec<f64>> {
        let n = a.len();
        (0..n).map(|r| (0..n).map(|c| (0..n).map(|k| a[r][k] * b[k][c]).sum()).collect()).collect()
    }

    fn transpose(a: &[Vec<f64>]) -> Vec<Vec<f64>> {
        let n = a.len();
        (0..n).map(|r| (0..n).map(|c| a[c][r]).collect()).collect()
    }

    /// A symmetric 7 × 7 test matrix Q diag(d) Qᵀ with a Householder Q and the given spectrum.
    fn with_spectrum(d: &[f64]) -> Vec<Vec<f64>> {
        let n = d.len();
        let v: Vec<f64> = (0..n).map(|i| 1.0 + (i as f64 * 1.7).sin()).collect();
        let vv: f64 = v.iter().map(|x| x * x).sum();
        let q: Vec<Vec<f64>> = (0..n).map(|r| (0..n).map(|c| if r == c { 1.0 } else { 0.0 } - 2.0 * v[r] * v[c] / vv).collect()).collect();
        let qd: Vec<Vec<f64>> = (0..n).map(|r| (0..n).map(|c| q[r][c] * d[c]).collect()).collect();
        matmul(&qd, &transpose(&q))
    }

    #[test]
    fn jacobi_eigen_decomposition_reproduces_the_matrix() {
        let d = [1613.0, 10.7, 1.4, 0.083, 0.003, -0.085, -0.0115];
        let a = with_spectrum(&d);
        let (values, v) = symmetric_eigen(a.clone());
        let mut got = values.clone();
        got.sort_by(f64::total_cmp);
        let mut want = d.to_vec();
        want.sort_by(f64::total_cmp);
        for (g, w) in got.iter().zip(&want) {
            assert!((g - w).abs() < 1e-10 * 1613.0, "eigenvalues {got:?} vs {want:?}");
        }
        // V orthogonal and A V = V Λ
        let vtv = matmul(&transpose(&v), &v);
        let av = matmul(&a, &v);
        for r in 0..7 {
            for c in 0..7 {
                assert!((vtv[r][c] - if r == c { 1.0 } else { 0.0 }).abs() < 1e-12, "VᵀV[{r}][{c}] = {}", vtv[r][c]);
                assert!((av[r][c] - v[r][c] * values[c]).abs() < 1e-10 * 1613.0, "AV[{r}][{c}]");
            }
        }
    }

    #[test]
    fn preconditioner_whitens_the_hessian_up_to_sign_and_floor() {
        let d = [1613.0, 10.7, 1.4, 0.083, 1e-7, -0.085, -0.0115];
        let h = with_spectrum(&d);
        let p = Preconditioner::from_hessian(&[0.5; 7], h.clone()).unwrap();
        let m = matmul(&matmul(&transpose(&p.t), &h), &p.t);
        // columns of T follow the eigenvalue order of symmetric_eigen: recover it
        let (values, _) = symmetric_eigen(h);
        for r in 0..7 {
            for c in 0..7 {
                let floor = HESSIAN_FLOOR * 1613.0;
                let want = if r != c { 0.0 } else { values[c] / values[c].abs().max(floor) };
                assert!((m[r][c] - want).abs() < 1e-8, "TᵀHT[{r}][{c}] = {} vs {want}", m[r][c]);
            }
        }
        // the floored eigenvalue (1e-7 < 1e-6 × 1613) gives 1e-7 / 1.6e-3, not 1
        assert!(values.iter().any(|v| (v - 1e-7).abs() < 1e-9));
        assert!(Preconditioner::from_hessian(&[0.0; 2], vec![vec![f64::NAN, 0.0], vec![0.0, 1.0]]).is_none());
        assert!(Preconditioner::from_hessian(&[0.0; 2], vec![vec![0.0; 2]; 2]).is_none());
    }

    #[test]
    fn preconditioner_maps_and_pulls_back_consistently() {
        let h = with_spectrum(&[4.0, 1.0, 0.25, 9.0, 2.0, 1.0, 1.0]);
        let z0 = [0.1, -0.2, 0.3, 0.4, 0.5, 0.6, 0.7];
        let p = Preconditioner::from_hessian(&z0, h).unwrap();
        let wide = vec![(-100.0, 100.0); 7];
        let w = [0.3, -0.1, 0.2, 0.05, -0.4, 0.1, 0.0];
        let z = p.z(&w, &wide);
        // directional derivative of a linear function a·z: a·(T w) = (Tᵀ a)·w
        let a = [1.0, 2.0, -1.0, 0.5, 0.0, 3.0, -2.0];
        let mut gw = [0.0; 7];
        p.pull_back(&a, &mut gw);
        let lhs: f64 = a.iter().zip(z.iter().zip(&z0)).map(|(ai, (zi, z0i))| ai * (zi - z0i)).sum();
        let rhs: f64 = gw.iter().zip(&w).map(|(g, wi)| g * wi).sum();
        assert!((lhs - rhs).abs() < 1e-12, "{lhs} vs {rhs}");
        // projection onto the box, and a w box that contains the preimage of the z box
        // (a box about z0, as in every SLSQP run)
        let tight: Vec<(f64, f64)> = z0.iter().map(|z| (z - 0.05, z + 0.15)).collect();
        assert!(p.z(&w, &tight).iter().zip(&tight).all(|(v, b)| (b.0..=b.1).contains(v)));
        let wb = p.w_bounds(&tight);
        // the preimage of the far corner z0 + 0.15: w = T⁻¹ (z - z0); the columns of T = V S
        // are orthogonal, so w_c = (column c · (z - z0)) / ‖column c‖²
        let d = [0.15; 7];
        let wc: Vec<f64> = (0..7)
            .map(|c| {
                let dot: f64 = p.t.iter().zip(&d).map(|(row, di)| row[c] * di).sum();
                dot / p.t.iter().map(|row| row[c] * row[c]).sum::<f64>()
            })
            .collect();
        for (row, di) in p.t.iter().zip(&d) {
            let back: f64 = row.iter().zip(&wc).map(|(a, w)| a * w).sum();
            assert!((back - di).abs() < 1e-12, "T w = {back} vs {di}");
        }
        for (v, b) in wc.iter().zip(&wb) {
            assert!(*v >= b.0 && *v <= b.1, "{v} outside {b:?}");
        }
    }
}

