//! Rigid-body kinematics and small dense linear algebra for the vehicle right-hand side.
//!
//! Each sprung body moves in 3-D with body-fixed velocities `nu = (v, omega)` (body frame,
//! ISO 8855: x forward, y left, z up) about a body-fixed reference point O, and Euler angles
//! yaw-pitch-roll (Z-Y-X, `R = Rz(yaw) Ry(pitch) Rx(roll)`, body to earth). Roll positive =
//! right side down, pitch positive = nose down. The Newton-Euler equations about O for a body
//! whose c.g. is at `c` from O (Greenwood, *Principles of Dynamics*, 1988, sec. 7.7):
//!
//! ```text
//! m (v' + w x v + w' x c + w x (w x c))        = F
//! I_O w' + w x I_O w + m c x (v' + w x v)       = M_O
//! ```
//!
//! written as `M nu' = f - bias(nu)` with the 6x6 mass matrix
//! `M = [[m E, -m [c]x], [m [c]x, I_O]]`.
#![forbid(unsafe_code)]
#![deny(missing_docs)]

/// A 3-vector.
pub type V3 = [f64; 3];
/// A 3x3 matrix, row-major.
pub type M3 = [[f64; 3]; 3];

/// `a + b`.
#[inline]
pub(crate) fn add(a: V3, b: V3) -> V3 {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}
/// `a - b`.
#[inline]
pub(crate) fn sub(a: V3, b: V3) -> V3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
/// `s a`.
#[inline]
pub(crate) fn scale(s: f64, a: V3) -> V3 {
    [s * a[0], s * a[1], s * a[2]]
}
/// `a . b`.
#[inline]
pub(crate) fn dot(a: V3, b: V3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
/// `a x b`.
#[inline]
pub(crate) fn cross(a: V3, b: V3) -> V3 {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}
/// Velocity-product part of the acceleration of body point `r` (body frame): w x v + w x (w x r).
#[inline]
pub(crate) fn point_bias_accel(omega: V3, vel: V3, r: V3) -> V3 {
    add(cross(omega, vel), cross(omega, cross(omega, r)))
}
/// Acceleration (body frame) of body point `r` from the body-frame rates `nudot = (v', w')`:
/// v' + w' x r + w x v + w x (w x r).
#[inline]
pub(crate) fn point_accel(nudot: &[f64; 6], omega: V3, vel: V3, r: V3) -> V3 {
    add(add([nudot[0], nudot[1], nudot[2]], cross([nudot[3], nudot[4], nudot[5]], r)), point_bias_accel(omega, vel, r))
}
/// `m v`.
#[inline]
pub(crate) fn mat_vec(m: &M3, v: V3) -> V3 {
    [dot(m[0], v), dot(m[1], v), dot(m[2], v)]
}
/// `m^T v`.
#[inline]
pub(crate) fn mat_t_vec(m: &M3, v: V3) -> V3 {
    [
        m[0][0] * v[0] + m[1][0] * v[1] + m[2][0] * v[2],
        m[0][1] * v[0] + m[1][1] * v[1] + m[2][1] * v[2],
        m[0][2] * v[0] + m[1][2] * v[1] + m[2][2] * v[2],
    ]
}

/// Body-to-earth rotation `R = Rz(yaw) Ry(pitch) Rx(roll)`.
pub(crate) fn rotation(roll: f64, pitch: f64, yaw: f64) -> M3 {
    let (sf, cf) = roll.sin_cos();
    let (st, ct) = pitch.sin_cos();
    let (sp, cp) = yaw.sin_cos();
    [
        [cp * ct, cp * st * sf - sp * cf, cp * st * cf + sp * sf],
        [sp * ct, sp * st * sf + cp * cf, sp * st * cf - cp * sf],
        [-st, ct * sf, ct * cf],
    ]
}

/// Euler-angle rates from body angular velocity `(p, q, r)` (Z-Y-X sequence).
/// Singular at pitch = +-90 deg, far outside the model's valid range (checked by the model).
pub(crate) fn euler_rates(roll: f64, pitch: f64, w: V3) -> V3 {
    let (sf, cf) = roll.sin_cos();
    let (tt, ct) = (pitch.tan(), pitch.cos());
    let (p, q, r) = (w[0], w[1], w[2]);
    [p + (q * sf + r * cf) * tt, q * cf - r * sf, (q * sf + r * cf) / ct]
}

/// 6x6 mass matrix and inertia of a rigid body about a reference point O, accumulated from
/// parts (Huygens-Steiner parallel-axis theorem).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct MassProperties {
    /// kg
    pub mass: f64,
    /// first moment `sum m_i c_i` about O, kg m (body frame)
    pub first_moment: V3,
    /// inertia tensor about O, kg m2 (body axes)
    pub inertia_o: M3,
}

impl MassProperties {
    /// No mass.
    pub fn zero() -> Self {
        Self { mass: 0.0, first_moment: [0.0; 3], inertia_o: [[0.0; 3]; 3] }
    }
    /// Adds a part of mass `m` with c.g. at `c` (from O) and inertia `inertia_cg` about its c.g.
    pub fn add_part(&mut self, m: f64, c: V3, inertia_cg: &M3) {
        self.mass += m;
        self.first_moment = add(self.first_moment, scale(m, c));
        let cc = dot(c, c);
        for i in 0..3 {
            for j in 0..3 {
                let delta = if i == j { 1.0 } else { 0.0 };
                self.inertia_o[i][j] += inertia_cg[i][j] + m * (cc * delta - c[i] * c[j]);
            }
        }
    }
    /// c.g. offset from O.
    pub fn cg(&self) -> V3 {
        scale(1.0 / self.mass, self.first_moment)
    }
    /// Row-major 6x6 `M = [[m E, -[mc]x], [[mc]x, I_O]]`.
    pub fn matrix(&self) -> [f64; 36] {
        let mut m = [0.0; 36];
        let s = self.first_moment;
        // [s]x
        let sx = [[0.0, -s[2], s[1]], [s[2], 0.0, -s[0]], [-s[1], s[0], 0.0]];
        for i in 0..3 {
            m[i * 6 + i] = self.mass;
            for j in 0..3 {
                m[i * 6 + 3 + j] = -sx[i][j];
                m[(3 + i) * 6 + j] = sx[i][j];
                m[(3 + i) * 6 + 3 + j] = self.inertia_o[i][j];
            }
        }
        m
    }
    /// Velocity-dependent terms `bias(nu)` of the Newton-Euler equations about O.
    pub fn bias(&self, v: V3, w: V3) -> [f64; 6] {
        let s = self.first_moment;
        let wxv = cross(w, v);
        let f = add(scale(self.mass, wxv), cross(w, cross(w, s)));
        let iw = mat_vec(&self.inertia_o, w);
        let m = add(cross(w, iw), cross(s, wxv));
        [f[0], f[1], f[2], m[0], m[1], m[2]]
    }
}

/// Adds to the 6x6 matrix `m` the horizontal (body x, y) inertia of a point mass `mass`
/// rigidly attached to the body at `r` in those two directions only: `mass G^T P G` with
/// `G = [E, -[r]x]` and `P = diag(1, 1, 0)`. Models an axle that follows its sprung body in
/// the ground plane while its bounce and roll are separate degrees of freedom.
pub(crate) fn add_horizontal_point_mass(m: &mut [f64; 36], mass: f64, r: V3) {
    // rows of G for x and y: velocity_x = v_x + w_y r_z - w_z r_y ; velocity_y = v_y + w_z r_x - w_x r_z
    let gx = [1.0, 0.0, 0.0, 0.0, r[2], -r[1]];
    let gy = [0.0, 1.0, 0.0, -r[2], 0.0, r[0]];
    for i in 0..6 {
        for j in 0..6 {
            m[i * 6 + j] += mass * (gx[i] * gx[j] + gy[i] * gy[j]);
        }
    }
}

/// Generalised force (body frame, about O) of a force `f` applied at the body point `r`.
#[inline]
pub(crate) fn wrench(f: V3, r: V3) -> [f64; 6] {
    let m = cross(r, f);
    [f[0], f[1], f[2], m[0], m[1], m[2]]
}

/// `a += b` for 6-vectors.
#[inline]
pub(crate) fn add6(a: &mut [f64; 6], b: [f64; 6]) {
    for i in 0..6 {
        a[i] += b[i];
    }
}

/// Solves `a x = b` in place (row-major `n x n`, Gaussian elimination with partial pivoting).
/// Returns false if `a` is singular to working precision.
pub fn solve_in_place(n: usize, a: &mut [f64], b: &mut [f64]) -> bool {
    for k in 0..n {
        let mut piv = k;
        let mut best = a[k * n + k].abs();
        for i in k + 1..n {
            let v = a[i * n + k].abs();
            if v > best {
                best = v;
                piv = i;
            }
        }
        if !(best > 1e-300) {
            return false;
        }
        if piv != k {
            for j in 0..n {
                a.swap(k * n + j, piv * n + j);
            }
            b.swap(k, piv);
        }
        let d = a[k * n + k];
        for i in k + 1..n {
            let f = a[i * n + k] / d;
            if f != 0.0 {
                for j in k..n {
                    a[i * n + j] -= f * a[k * n + j];
                }
                b[i] -= f * b[k];
            }
        }
    }
    for k in (0..n).rev() {
        let mut s = b[k];
        for j in k + 1..n {
            s -= a[k * n + j] * b[j];
        }
        b[k] = s / a[k * n + k];
    }
    true
}

/// LU factors of a 6x6 matrix for repeated solves (Doolittle with partial pivoting).
#[derive(Debug, Clone)]
pub(crate) struct Lu6 {
    lu: [f64; 36],
    perm: [usize; 6],
}

impl Lu6 {
    /// Factors `m`; `None` if it is singular to working precision.
    pub fn new(m: &[f64; 36]) -> Option<Self> {
        let mut lu = *m;
        let mut perm = [0, 1, 2, 3, 4, 5];
        for k in 0..6 {
            let mut piv = k;
            for i in k + 1..6 {
                if lu[i * 6 + k].abs() > lu[piv * 6 + k].abs() {
                    piv = i;
                }
            }
            if !(lu[piv * 6 + k].abs() > 1e-300) {
                return None;
            }
            if piv != k {
                for j in 0..6 {
                    lu.swap(k * 6 + j, piv * 6 + j);
                }
                perm.swap(k, piv);
            }
            for i in k + 1..6 {
                let f = lu[i * 6 + k] / lu[k * 6 + k];
                lu[i * 6 + k] = f;
                for j in k + 1..6 {
                    lu[i * 6 + j] -= f * lu[k * 6 + j];
                }
            }
        }
        Some(Self { lu, perm })
    }
    /// Solves `m x = b`.
    pub fn solve(&self, b: &[f64; 6]) -> [f64; 6] {
        let mut x = [0.0; 6];
        for i in 0..6 {
            x[i] = b[self.perm[i]];
        }
        for i in 0..6 {
            for j in 0..i {
                x[i] -= self.lu[i * 6 + j] * x[j];
            }
        }
        for i in (0..6).rev() {
            for j in i + 1..6 {
                x[i] -= self.lu[i * 6 + j] * x[j];
            }
            x[i] /= self.lu[i * 6 + i];
        }
        x
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    #[test]
    fn rotation_is_orthonormal_and_signs_follow_iso8855() {
        let r = rotation(0.1, -0.2, 0.7);
        for i in 0..3 {
            for j in 0..3 {
                let d: f64 = (0..3).map(|k| r[k][i] * r[k][j]).sum();
                assert!((d - if i == j { 1.0 } else { 0.0 }).abs() < 1e-14);
            }
        }
        // positive roll: left side (+y) goes up
        let rr = rotation(0.1, 0.0, 0.0);
        assert!(mat_vec(&rr, [0.0, 1.0, 0.0])[2] > 0.0);
        // positive pitch: nose (+x) goes down
        let rp = rotation(0.0, 0.1, 0.0);
        assert!(mat_vec(&rp, [1.0, 0.0, 0.0])[2] < 0.0);
    }
    #[test]
    fn lu_solves_against_gauss() {
        let mut mp = MassProperties::zero();
        mp.add_part(100.0, [0.3, -0.1, 0.5], &[[10.0, 1.0, 0.0], [1.0, 20.0, 0.0], [0.0, 0.0, 30.0]]);
        let m = mp.matrix();
        let lu = Lu6::new(&m).unwrap();
        let b = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0];
        let x = lu.solve(&b);
        let mut a = m;
        let mut y = b;
        assert!(solve_in_place(6, &mut a, &mut y));
        for i in 0..6 {
            assert!((x[i] - y[i]).abs() < 1e-12 * (1.0 + y[i].abs()));
            let r: f64 = (0..6).map(|j| m[i * 6 + j] * x[j]).sum();
            assert!((r - b[i]).abs() < 1e-9);
        }
    }
}
