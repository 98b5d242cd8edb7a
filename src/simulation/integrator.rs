//! Fixed-step classical Runge-Kutta (RK4) for any right-hand side `f(t, x) -> x_dot`.
//!
//! The integrator knows nothing of vehicles: it takes a closure. The vehicle's step rule is in
//! [`crate::simulation::stepper`], justified by the convergence tests (halving it changes key
//! outputs < 0.5 %; measured < 1e-5).
#![forbid(unsafe_code)]
#![deny(missing_docs)]

/// One RK4 step of size `h` from `(t, x)`; `f` may fail (the model's valid range), and the
/// error is passed through unchanged with `x` untouched.
pub(crate) fn rk4_step<E, F>(f: &mut F, t: f64, x: &mut [f64], h: f64) -> Result<(), E>
where
    F: FnMut(f64, &[f64]) -> Result<Vec<f64>, E>,
{
    let k1 = f(t, x)?;
    rk4_step_from(f, t, x, h, k1)
}

/// [`rk4_step`] with its first stage `k1 = f(t, x)` already known.
pub(crate) fn rk4_step_from<E, F>(f: &mut F, t: f64, x: &mut [f64], h: f64, k1: Vec<f64>) -> Result<(), E>
where
    F: FnMut(f64, &[f64]) -> Result<Vec<f64>, E>,
{
    let n = x.len();
    let mut tmp = vec![0.0; n];
    for i in 0..n {
        tmp[i] = x[i] + 0.5 * h * k1[i];
    }
    let k2 = f(t + 0.5 * h, &tmp)?;
    for i in 0..n {
        tmp[i] = x[i] + 0.5 * h * k2[i];
    }
    let k3 = f(t + 0.5 * h, &tmp)?;
    for i in 0..n {
        tmp[i] = x[i] + h * k3[i];
    }
    let k4 = f(t + h, &tmp)?;
    for i in 0..n {
        x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    }
    Ok(())
}

/// Integrates from `t0` to `t1` with steps no larger than `h_max` (the last one shortened).
pub fn rk4_integrate<E, F>(f: &mut F, t0: f64, t1: f64, x: &mut [f64], h_max: f64) -> Result<(), E>
where
    F: FnMut(f64, &[f64]) -> Result<Vec<f64>, E>,
{
    let n_steps = ((t1 - t0) / h_max - 1e-9).ceil().max(1.0) as usize;
    let h = (t1 - t0) / n_steps as f64;
    for k in 0..n_steps {
        rk4_step(f, t0 + k as f64 * h, x, h)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    #[test]
    fn fourth_order_on_harmonic_oscillator() {
        let mut f = |_t: f64, x: &[f64]| -> Result<Vec<f64>, ()> { Ok(vec![x[1], -x[0]]) };
        let err = |h: f64, f: &mut dyn FnMut(f64, &[f64]) -> Result<Vec<f64>, ()>| {
            let mut x = [1.0, 0.0];
            let mut g = |t: f64, x: &[f64]| f(t, x);
            rk4_integrate(&mut g, 0.0, 2.0, &mut x, h).unwrap();
            (x[0] - 2.0f64.cos()).abs()
        };
        let e1 = err(0.1, &mut f);
        let e2 = err(0.05, &mut f);
        let order = (e1 / e2).log2();
        assert!((order - 4.0).abs() < 0.2, "order {order}");
    }
}
