//! Small dense and banded symmetric linear algebra for the sloshing eigenproblem: a banded
//! Cholesky factorisation (the interior stiffness of the structured mesh is banded in its
//! column-by-column node order), a dense Cholesky and the cyclic Jacobi eigenvalue method
//! (robust and accurate for the few hundred free-surface unknowns; no crate needed).
#![forbid(unsafe_code)]

/// A symmetric positive-definite matrix stored as its lower band: `data[i * (b + 1) + (i - j)]`
/// holds entry (i, j) for `i - b <= j <= i`.
pub(super) struct BandSpd {
    n: usize,
    b: usize,
    data: Vec<f64>,
}

impl BandSpd {
    /// A zero n x n matrix of half-bandwidth `b`.
    pub(super) fn zeros(n: usize, b: usize) -> Self {
        Self { n, b, data: vec![0.0; n * (b + 1)] }
    }
    /// Add `v` to entry (i, j) (and so to (j, i)); |i - j| must be at most the bandwidth.
    pub(super) fn add(&mut self, i: usize, j: usize, v: f64) {
        let (i, j) = if i >= j { (i, j) } else { (j, i) };
        debug_assert!(i - j <= self.b);
        self.data[i * (self.b + 1) + (i - j)] += v;
    }
    fn at(&self, i: usize, j: usize) -> f64 {
        self.data[i * (self.b + 1) + (i - j)]
    }
    /// In-place Cholesky factorisation A = L Lᵀ; `Err(row)` where a pivot is not positive.
    pub(super) fn factor(&mut self) -> Result<(), usize> {
        let (n, b) = (self.n, self.b);
        let w = b + 1;
        for i in 0..n {
            let j0 = i.saturating_sub(b);
            for j in j0..=i {
                let k0 = j0.max(j.saturating_sub(b));
                let mut sum = self.data[i * w + (i - j)];
                for k in k0..j {
                    sum -= self.data[i * w + (i - k)] * self.data[j * w + (j - k)];
                }
                if i == j {
                    if !(sum > 0.0) {
                        return Err(i);
                    }
                    self.data[i * w] = sum.sqrt();
                } else {
                    self.data[i * w + (i - j)] = sum / self.data[j * w];
                }
            }
        }
        Ok(())
    }
    /// Solve A x = rhs in place with the factor of [`Self::factor`].
    pub(super) fn solve(&self, x: &mut [f64]) {
        let (n, b) = (self.n, self.b);
        for i in 0..n {
            let mut sum = x[i];
            for k in i.saturating_sub(b)..i {
                sum -= self.at(i, k) * x[k];
            }
            x[i] = sum / self.at(i, i);
        }
        for i in (0..n).rev() {
            let mut sum = x[i];
            for k in (i + 1)..n.min(i + b + 1) {
                sum -= self.at(k, i) * x[k];
            }
            x[i] = sum / self.at(i, i);
        }
    }
}

/// Dense lower Cholesky factor of a symmetric positive-definite row-major n x n matrix;
/// `None` if it is not positive definite.
pub(super) fn cholesky(a: &[f64], n: usize) -> Option<Vec<f64>> {
    let mut l = vec![0.0; n * n];
    for i in 0..n {
        for j in 0..=i {
            let mut sum = a[i * n + j];
            for k in 0..j {
                sum -= l[i * n + k] * l[j * n + k];
            }
            if i == j {
                if !(sum > 0.0) {
                    return None;
                }
                l[i * n + i] = sum.sqrt();
            } else {
                l[i * n + j] = sum / l[j * n + j];
            }
        }
    }
    Some(l)
}

/// C = L⁻¹ S L⁻ᵀ for a lower-triangular L and symmetric S (both row-major n x n).
pub(super) fn congruence_inverse(l: &[f64], s: &[f64], n: usize) -> Vec<f64> {
    // Y = L⁻¹ S (forward substitution per column), then C = L⁻¹ Yᵀ (S symmetric: C = L⁻¹ (L⁻¹ S)ᵀ).
    let forward = |m: &[f64]| {
        let mut y = m.to_vec();
        for col in 0..n {
            for i in 0..n {
                let mut sum = y[i * n + col];
                for k in 0..i {
                    sum -= l[i * n + k] * y[k * n + col];
                }
                y[i * n + col] = sum / l[i * n + i];
            }
        }
        y
    };
    let y = forward(s);
    let mut yt = vec![0.0; n * n];
    for i in 0..n {
        for j in 0..n {
            yt[j * n + i] = y[i * n + j];
        }
    }
    let mut c = forward(&yt);
    for i in 0..n {
        for j in 0..i {
            let m = 0.5 * (c[i * n + j] + c[j * n + i]);
            c[i * n + j] = m;
            c[j * n + i] = m;
        }
    }
    c
}

/// x = L⁻ᵀ v (back substitution with the transpose of the lower factor L).
pub(super) fn back_transposed(l: &[f64], v: &[f64], n: usize) -> Vec<f64> {
    let mut x = v.to_vec();
    for i in (0..n).rev() {
        let mut sum = x[i];
        for k in (i + 1)..n {
            sum -= l[k * n + i] * x[k];
        }
        x[i] = sum / l[i * n + i];
    }
    x
}

/// Eigenvalues (ascending) and unit eigenvectors (`vectors[m]`, one per eigenvalue) of the
/// symmetric row-major n x n matrix `a` ([`crate::linalg::symmetric_eigen`], sorted).
pub(super) fn symmetric_eigen(a: Vec<f64>, n: usize) -> (Vec<f64>, Vec<Vec<f64>>) {
    let (diagonal, v) = crate::linalg::symmetric_eigen(a, n);
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&i, &j| diagonal[i].total_cmp(&diagonal[j]));
    let values = order.iter().map(|&i| diagonal[i]).collect();
    let vectors = order.iter().map(|&i| (0..n).map(|k| v[k * n + i]).collect()).collect();
    (values, vectors)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn jacobi_and_band_cholesky_solve_a_small_system() {
        // tridiagonal 2, -1: eigenvalues 2 - 2 cos(k pi / (n + 1))
        let n = 6;
        let mut a = vec![0.0; n * n];
        let mut band = BandSpd::zeros(n, 1);
        for i in 0..n {
            a[i * n + i] = 2.0;
            band.add(i, i, 2.0);
            if i + 1 < n {
                a[i * n + i + 1] = -1.0;
                a[(i + 1) * n + i] = -1.0;
                band.add(i + 1, i, -1.0);
            }
        }
        let (values, vectors) = symmetric_eigen(a.clone(), n);
        for (k, lam) in values.iter().enumerate() {
            let exact = 2.0 - 2.0 * ((k + 1) as f64 * std::f64::consts::PI / (n + 1) as f64).cos();
            assert!((lam - exact).abs() < 1e-13, "{lam} vs {exact}");
            let av: Vec<f64> = (0..n).map(|i| (0..n).map(|j| a[i * n + j] * vectors[k][j]).sum()).collect();
            assert!((0..n).all(|i| (av[i] - lam * vectors[k][i]).abs() < 1e-12));
        }
        band.factor().unwrap();
        let mut x = vec![1.0; n];
        band.solve(&mut x);
        let ax: Vec<f64> = (0..n).map(|i| (0..n).map(|j| a[i * n + j] * x[j]).sum()).collect();
        assert!(ax.iter().all(|v| (v - 1.0).abs() < 1e-12));
        let l = cholesky(&a, n).unwrap();
        let c = congruence_inverse(&l, &a, n);
        assert!((0..n).all(|i| (c[i * n + i] - 1.0).abs() < 1e-12));
    }
}
