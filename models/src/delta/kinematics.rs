//! Inverse and forward kinematics, Jacobians, acceleration term and singularities
//! (physics.md §2.3–§2.6).

use super::geometry::{Delta, DeltaError, SINGULAR_TOLERANCE, Trig, check_finite};
use nalgebra::{Matrix3, Vector3};
use std::f64::consts::PI;

/// The Jacobians of one regular pose (physics.md §2.5). Built by [`Delta::jacobian`].
#[derive(Debug, Clone, PartialEq)]
pub struct Jacobian {
    /// Joint angles θ the matrices were evaluated at (rad).
    pub theta: Vector3<f64>,
    /// Platform position P the matrices were evaluated at (m).
    pub position: Vector3<f64>,
    /// N = [n_1ᵀ; n_2ᵀ; n_3ᵀ] (m).
    pub n: Matrix3<f64>,
    /// N⁻¹ (1/m).
    pub n_inv: Matrix3<f64>,
    /// Diagonal of S, s_i = a[(P·u_i + h − H) sin θ_i + P_z cos θ_i] (m²/rad).
    pub s: Vector3<f64>,
    /// J = −N⁻¹ S, so Ṗ = J θ̇ (m/rad).
    pub j: Matrix3<f64>,
    /// J⁻¹ = −S⁻¹ N, so θ̇ = J⁻¹ Ṗ (rad/m).
    pub j_inv: Matrix3<f64>,
}

impl Jacobian {
    /// Singular values of J, descending (m/rad), physics.md §2.6.
    pub fn singular_values(&self) -> Vector3<f64> {
        let mut sigma = self.j.singular_values();
        sigma.as_mut_slice().sort_by(|x, y| y.total_cmp(x));
        sigma
    }

    /// κ(J) = σ_max / σ_min (2-norm), physics.md §2.6. Equals κ(J⁻¹).
    pub fn condition_number(&self) -> f64 {
        let sigma = self.singular_values();
        sigma[0] / sigma[2]
    }
}

/// Singularity classification of a pose (physics.md §2.6).
#[derive(Debug, Clone, PartialEq)]
pub struct Singularity {
    /// Inverse (serial) flag: some |s_i| < ε_s a b.
    pub inverse: bool,
    /// Direct (parallel) flag: |det N| < ε_N b³.
    pub direct: bool,
    /// Both flags at once (\[S2\] Fig. 5d).
    pub combined: bool,
    /// κ(J) > κ_max (the runtime rule of §2.6 also refuses such moves).
    pub ill_conditioned: bool,
    /// κ(J); infinite where N or S is exactly singular.
    pub kappa: f64,
    /// det N / b³.
    pub normalized_det_n: f64,
    /// s_i / (a b).
    pub normalized_s: Vector3<f64>,
    /// Passive angles θ_2i (rad), physics.md §2.2.
    pub theta2: Vector3<f64>,
    /// Passive angles θ_3i (rad), physics.md §2.2.
    pub theta3: Vector3<f64>,
}

impl Singularity {
    /// True if any flag of §2.6 fires or κ > κ_max: the runtime rule refuses the move.
    pub fn refuses_motion(&self) -> bool {
        self.inverse || self.direct || self.ill_conditioned
    }
}

/// Wraps an angle to (−π, π].
/// κ = σ_max / σ_min of a 3×3 matrix without an SVD: the eigenvalues of JᵀJ in closed form
/// (Smith 1961), the smallest one through det(JᵀJ) = det(J)² so that it keeps full relative
/// precision. Falls back to [`Jacobian::singular_values`]'s SVD when two singular values are
/// tiny or anything is not finite.
fn condition_number_fast(j: &Matrix3<f64>) -> f64 {
    let m = j.transpose() * j;
    let det_j = j.determinant();
    let (a00, a11, a22) = (m[(0, 0)], m[(1, 1)], m[(2, 2)]);
    let (a01, a02, a12) = (m[(0, 1)], m[(0, 2)], m[(1, 2)]);
    let q = (a00 + a11 + a22) / 3.0;
    let p1 = a01 * a01 + a02 * a02 + a12 * a12;
    let (d0, d1, d2) = (a00 - q, a11 - q, a22 - q);
    let p2 = d0 * d0 + d1 * d1 + d2 * d2 + 2.0 * p1;
    let kappa = if p2 > 0.0 {
        let p = (p2 / 6.0).sqrt();
        // det((A − q I) / p) / 2, in [−1, 1] up to rounding.
        let det_b = d0 * (d1 * d2 - a12 * a12) - a01 * (a01 * d2 - a12 * a02)
            + a02 * (a01 * a12 - d1 * a02);
        let r = (det_b / (2.0 * p * p * p)).clamp(-1.0, 1.0);
        let phi = r.acos() / 3.0;
        let l1 = q + 2.0 * p * phi.cos();
        let l3 = q + 2.0 * p * (phi + 2.0 * PI / 3.0).cos();
        let l2 = 3.0 * q - l1 - l3;
        if l2 > 1e-4 * l1 {
            (l1 * l1 * l2).sqrt() / det_j.abs()
        } else {
            f64::NAN
        }
    } else if p2 == 0.0 {
        // JᵀJ = q I: all singular values equal.
        1.0
    } else {
        f64::NAN
    };
    if kappa.is_finite() {
        kappa
    } else {
        let mut sigma = j.singular_values();
        sigma.as_mut_slice().sort_by(|x, y| y.total_cmp(x));
        sigma[0] / sigma[2]
    }
}

fn wrap_angle(angle: f64) -> f64 {
    let wrapped = angle.rem_euclid(2.0 * PI);
    if wrapped > PI {
        wrapped - 2.0 * PI
    } else {
        wrapped
    }
}

impl Delta {
    /// Inverse kinematics, closed form per limb, elbow-out branch (physics.md §2.3):
    /// `θ_i = −atan2(z, x_i) − arccos(K_i / R_i)`, wrapped to (−π, π].
    ///
    /// Errors: non-finite P, or a limb with R_i = 0 or |K_i| > R_i ([`DeltaError::Unreachable`]).
    /// Never clamps.
    ///
    /// # Example
    /// ```
    /// use models::delta::DeltaParams;
    /// let delta = DeltaParams::default().validate()?;
    /// let theta = delta.ik(&delta.params().home)?;
    /// approx::assert_relative_eq!(theta[0], 0.27373707754, epsilon = 1e-10);
    /// # Ok::<(), models::delta::DeltaError>(())
    /// ```
    pub fn ik(&self, position: &Vector3<f64>) -> Result<Vector3<f64>, DeltaError> {
        check_finite("ik position P", position)?;
        let p = self.params();
        let (a, b) = (p.arm_length, p.forearm_length);
        let mut theta = Vector3::zeros();
        for i in 0..3 {
            let x = position.dot(&self.radial_directions()[i]) + p.platform_radius - p.base_radius;
            let y = position.dot(&self.axis_directions()[i]);
            let z = position.z;
            let k = x * x + y * y + z * z + a * a - b * b;
            let r = 2.0 * a * x.hypot(z);
            let ratio = if r > 0.0 { k / r } else { f64::INFINITY };
            if ratio.abs() > 1.0 || !ratio.is_finite() {
                return Err(DeltaError::Unreachable {
                    position: (*position).into(),
                    limb: i + 1,
                    ratio: ratio.abs(),
                });
            }
            theta[i] = wrap_angle(-z.atan2(x) - ratio.acos());
        }
        Ok(theta)
    }

    /// Forward kinematics by three-sphere intersection, lower assembly mode (physics.md §2.4).
    ///
    /// Errors: non-finite θ; collinear sphere centres (|d|² < 1e-18,
    /// [`DeltaError::DegenerateSpheres`]); negative discriminant ([`DeltaError::NoAssembly`]).
    pub fn fk(&self, theta: &Vector3<f64>) -> Result<Vector3<f64>, DeltaError> {
        self.fk_trig(theta, &Trig::new(theta))
    }

    /// [`Delta::fk`] with the joint sines and cosines given.
    #[inline]
    pub(crate) fn fk_trig(
        &self,
        theta: &Vector3<f64>,
        trig: &Trig,
    ) -> Result<Vector3<f64>, DeltaError> {
        check_finite("fk joint angles theta", theta)?;
        let p = self.params();
        let (a, h, b) = (p.arm_length, p.platform_radius, p.forearm_length);
        let base = p.base_radius;
        // Sphere centres Q_i = B_i − h u_i, radius b, on plain arrays (the same operations
        // as the vector form, physics.md §2.4, §3.4).
        let centre = |i: usize| {
            let u = self.radial_directions()[i];
            let along = base + trig.cos[i] * a;
            [
                u.x * along - u.x * h,
                u.y * along - u.y * h,
                -(a * trig.sin[i]),
            ]
        };
        let [q0, q1, q2] = [centre(0), centre(1), centre(2)];
        let sub = |x: &[f64; 3], y: &[f64; 3]| [x[0] - y[0], x[1] - y[1], x[2] - y[2]];
        let dot = |x: &[f64; 3], y: &[f64; 3]| x[0] * y[0] + x[1] * y[1] + x[2] * y[2];
        let cross = |x: &[f64; 3], y: &[f64; 3]| {
            [
                x[1] * y[2] - x[2] * y[1],
                x[2] * y[0] - x[0] * y[2],
                x[0] * y[1] - x[1] * y[0],
            ]
        };
        let twice = |x: [f64; 3]| [x[0] * 2.0, x[1] * 2.0, x[2] * 2.0];
        let a1 = twice(sub(&q1, &q0));
        let a2 = twice(sub(&q2, &q0));
        let n0 = dot(&q0, &q0);
        let c1 = dot(&q1, &q1) - n0;
        let c2 = dot(&q2, &q2) - n0;
        let d = cross(&a1, &a2);
        let d2 = dot(&d, &d);
        if d2 < 1e-18 {
            return Err(DeltaError::DegenerateSpheres {
                theta: (*theta).into(),
                line_norm_sq: d2,
            });
        }
        let (e1, e2) = (cross(&a2, &d), cross(&d, &a1));
        let x0 = [
            (e1[0] * c1 + e2[0] * c2) / d2,
            (e1[1] * c1 + e2[1] * c2) / d2,
            (e1[2] * c1 + e2[2] * c2) / d2,
        ];
        let offset = sub(&x0, &q0);
        // |d|² t² + 2 d·offset t + |offset|² − b² = 0, with half-coefficient β = d·offset.
        let beta = dot(&d, &offset);
        let discriminant = beta * beta - d2 * (dot(&offset, &offset) - b * b);
        if discriminant < 0.0 {
            return Err(DeltaError::NoAssembly {
                theta: (*theta).into(),
                discriminant: discriminant / (d2 * b * b),
            });
        }
        let root = discriminant.sqrt();
        let t_plus = (-beta + root) / d2;
        let t_minus = (-beta - root) / d2;
        // The lower assembly mode: the smaller z of x0 + d t.
        let t = if x0[2] + d[2] * t_plus < x0[2] + d[2] * t_minus {
            t_plus
        } else {
            t_minus
        };
        Ok(Vector3::new(
            x0[0] + d[0] * t,
            x0[1] + d[1] * t,
            x0[2] + d[2] * t,
        ))
    }

    /// N (rows n_iᵀ) and the diagonal of S at a pose, without any regularity check
    /// (physics.md §2.5): `s_i = −n_i·∂B_i/∂θ_i`.
    pub fn constraint_matrices(
        &self,
        theta: &Vector3<f64>,
        position: &Vector3<f64>,
    ) -> (Matrix3<f64>, Vector3<f64>) {
        let trig = Trig::new(theta);
        self.constraint_matrices_of(&self.forearms_trig(&trig, position), &trig)
    }

    /// N (rows n_iᵀ) and s from the forearm vectors and the joint sines and cosines.
    #[inline]
    fn constraint_matrices_of(
        &self,
        forearms: &[Vector3<f64>; 3],
        trig: &Trig,
    ) -> (Matrix3<f64>, Vector3<f64>) {
        let [f0, f1, f2] = forearms;
        let n = Matrix3::from_rows(&[f0.transpose(), f1.transpose(), f2.transpose()]);
        let s_i = |i: usize| -forearms[i].dot(&self.elbow_tangent_cs(i, trig.cos[i], trig.sin[i]));
        (n, Vector3::new(s_i(0), s_i(1), s_i(2)))
    }

    /// Jacobians N, S, J = −N⁻¹S and J⁻¹ = −S⁻¹N at the pose (θ, P) (physics.md §2.5).
    ///
    /// Errors: non-finite input; θ and P not satisfying Γ_i = 0 ([`DeltaError::InconsistentPose`]);
    /// |det N| / b³ < [`SINGULAR_TOLERANCE`] ([`DeltaError::DirectSingular`]); some
    /// |s_i| / (a b) < [`SINGULAR_TOLERANCE`] ([`DeltaError::InverseSingular`]). Near-singular
    /// poses succeed; use [`Delta::singularity`] for the ε_s / ε_N flags.
    pub fn jacobian(
        &self,
        theta: &Vector3<f64>,
        position: &Vector3<f64>,
    ) -> Result<Jacobian, DeltaError> {
        self.jacobian_trig(theta, position, &Trig::new(theta))
    }

    /// [`Delta::jacobian`] with the joint sines and cosines given.
    #[inline]
    pub(crate) fn jacobian_trig(
        &self,
        theta: &Vector3<f64>,
        position: &Vector3<f64>,
        trig: &Trig,
    ) -> Result<Jacobian, DeltaError> {
        let forearms = self.check_pose_trig(theta, position, trig)?;
        let (n, s) = self.constraint_matrices_of(&forearms, trig);
        self.jacobian_of(theta, position, n, s)
    }

    /// The Jacobian of a checked pose from its N and s.
    #[inline]
    fn jacobian_of(
        &self,
        theta: &Vector3<f64>,
        position: &Vector3<f64>,
        n: Matrix3<f64>,
        s: Vector3<f64>,
    ) -> Result<Jacobian, DeltaError> {
        let (a, b) = (self.params().arm_length, self.params().forearm_length);
        let normalized_det = n.determinant() / b.powi(3);
        let n_inv = match n.try_inverse() {
            Some(inv) if normalized_det.abs() >= SINGULAR_TOLERANCE => inv,
            _ => {
                return Err(DeltaError::DirectSingular {
                    theta: (*theta).into(),
                    normalized_det,
                });
            }
        };
        if let Some(i) = s
            .iter()
            .position(|si| si.abs() / (a * b) < SINGULAR_TOLERANCE)
        {
            return Err(DeltaError::InverseSingular {
                theta: (*theta).into(),
                limb: i + 1,
                normalized: s[i] / (a * b),
            });
        }
        let s_diag = Matrix3::from_diagonal(&s);
        let s_inv = Matrix3::from_diagonal(&s.map(|si| 1.0 / si));
        Ok(Jacobian {
            theta: *theta,
            position: *position,
            j: -(n_inv * s_diag),
            j_inv: -(s_inv * n),
            n,
            n_inv,
            s,
        })
    }

    /// [`Delta::jacobian`] at θ = IK(P), for a desired position (physics.md §2.3, §2.5).
    pub fn jacobian_at_position(&self, position: &Vector3<f64>) -> Result<Jacobian, DeltaError> {
        self.jacobian(&self.ik(position)?, position)
    }

    /// [`Delta::jacobian`] at P = FK(θ), for measured joints (physics.md §2.4, §2.5).
    pub fn jacobian_at_joints(&self, theta: &Vector3<f64>) -> Result<Jacobian, DeltaError> {
        self.jacobian(theta, &self.fk(theta)?)
    }

    /// Acceleration term a_c = −N⁻¹γ of P̈ = J θ̈ + a_c (m/s²), physics.md §2.5:
    /// `γ_i = |ṅ_i|² − θ̇_i² n_i·∂²B_i/∂θ_i²`, `ṅ_i = Ṗ − θ̇_i ∂B_i/∂θ_i`.
    /// Precondition (not checked): Ṗ = J θ̇.
    pub fn accel_term(
        &self,
        jacobian: &Jacobian,
        dtheta: &Vector3<f64>,
        velocity: &Vector3<f64>,
    ) -> Vector3<f64> {
        self.accel_term_trig(jacobian, &Trig::new(&jacobian.theta), dtheta, velocity)
    }

    /// [`Delta::accel_term`] with the joint sines and cosines of `jacobian.theta` given.
    #[inline]
    pub(crate) fn accel_term_trig(
        &self,
        jacobian: &Jacobian,
        trig: &Trig,
        dtheta: &Vector3<f64>,
        velocity: &Vector3<f64>,
    ) -> Vector3<f64> {
        let gamma_i = |i: usize| {
            let (c, s) = (trig.cos[i], trig.sin[i]);
            let forearm = jacobian.n.row(i).transpose();
            let forearm_rate = velocity - self.elbow_tangent_cs(i, c, s) * dtheta[i];
            forearm_rate.norm_squared()
                - dtheta[i].powi(2) * forearm.dot(&self.elbow_curvature_cs(i, c, s))
        };
        let gamma = Vector3::new(gamma_i(0), gamma_i(1), gamma_i(2));
        -(jacobian.n_inv * gamma)
    }

    /// κ(J) at the pose (θ, P), physics.md §2.6. Errors as [`Delta::jacobian`].
    pub fn condition_number(
        &self,
        theta: &Vector3<f64>,
        position: &Vector3<f64>,
    ) -> Result<f64, DeltaError> {
        Ok(self.jacobian(theta, position)?.condition_number())
    }

    /// Passive angles (θ_2i, θ_3i) in rad, physics.md §2.2:
    /// `θ_3i = asin(n_i·v_i / b)`, `θ_2i = atan2(−n_i·e_z, n_i·u_i) − θ_i` (wrapped to (−π, π]).
    /// Precondition (not checked): (θ, P) satisfies Γ_i = 0; the asin argument is limited to
    /// [−1, 1] only against round-off.
    pub fn passive_angles(
        &self,
        theta: &Vector3<f64>,
        position: &Vector3<f64>,
    ) -> (Vector3<f64>, Vector3<f64>) {
        self.passive_angles_of(theta, &self.forearms(theta, position))
    }

    fn passive_angles_of(
        &self,
        theta: &Vector3<f64>,
        forearms: &[Vector3<f64>; 3],
    ) -> (Vector3<f64>, Vector3<f64>) {
        let b = self.params().forearm_length;
        let mut theta2 = Vector3::zeros();
        let mut theta3 = Vector3::zeros();
        for (i, n) in forearms.iter().enumerate() {
            theta3[i] = (n.dot(&self.axis_directions()[i]) / b)
                .clamp(-1.0, 1.0)
                .asin();
            theta2[i] = wrap_angle((-n.z).atan2(n.dot(&self.radial_directions()[i])) - theta[i]);
        }
        (theta2, theta3)
    }

    /// Singularity flags and measures at (θ, P), physics.md §2.6. Works at and near singular
    /// poses (κ is then infinite). Errors: non-finite input or an inconsistent pose.
    pub fn singularity(
        &self,
        theta: &Vector3<f64>,
        position: &Vector3<f64>,
    ) -> Result<Singularity, DeltaError> {
        let trig = Trig::new(theta);
        let forearms = self.check_pose_trig(theta, position, &trig)?;
        let p = self.params();
        let (a, b) = (p.arm_length, p.forearm_length);
        let (n, s) = self.constraint_matrices_of(&forearms, &trig);
        let normalized_det_n = n.determinant() / b.powi(3);
        let normalized_s = s / (a * b);
        // The pose is checked, so this is `jacobian(theta, position)` without the repeat.
        let kappa = match self.jacobian_of(theta, position, n, s) {
            Ok(jacobian) => condition_number_fast(&jacobian.j),
            Err(DeltaError::DirectSingular { .. } | DeltaError::InverseSingular { .. }) => {
                f64::INFINITY
            }
            Err(other) => return Err(other),
        };
        let inverse = normalized_s
            .iter()
            .any(|si| si.abs() < p.inverse_singularity_threshold);
        let direct = normalized_det_n.abs() < p.direct_singularity_threshold;
        let (theta2, theta3) = self.passive_angles_of(theta, &forearms);
        Ok(Singularity {
            inverse,
            direct,
            combined: inverse && direct,
            ill_conditioned: kappa > p.condition_limit,
            kappa,
            normalized_det_n,
            normalized_s,
            theta2,
            theta3,
        })
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::delta::DeltaParams;
    use approx::assert_relative_eq;

    /// splitmix64: a tiny seeded generator so the random cases are reproducible.
    pub(crate) struct SplitMix64(pub u64);

    impl SplitMix64 {
        pub(crate) fn next_u64(&mut self) -> u64 {
            self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
            let mut z = self.0;
            z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
            z ^ (z >> 31)
        }

        /// Uniform in [lo, hi).
        pub(crate) fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
            let unit = (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64;
            lo + (hi - lo) * unit
        }

        /// Uniform in the nominal workspace: cylinder r ≤ 0.30, z ∈ [−0.95, −0.55] (§2.1).
        pub(crate) fn workspace_point(&mut self) -> Vector3<f64> {
            let r = 0.30 * self.uniform(0.0, 1.0).sqrt();
            let angle = self.uniform(0.0, 2.0 * PI);
            Vector3::new(r * angle.cos(), r * angle.sin(), self.uniform(-0.95, -0.55))
        }
    }

    pub(crate) fn nominal() -> Result<Delta, DeltaError> {
        DeltaParams::default().validate()
    }

    #[test]
    fn t_k1_fk_inverts_ik_over_the_workspace() -> Result<(), DeltaError> {
        let delta = nominal()?;
        let mut rng = SplitMix64(0x5eed_0001);
        let (mut max_p, mut max_theta) = (0.0f64, 0.0f64);
        for _ in 0..2000 {
            let p = rng.workspace_point();
            let theta = delta.ik(&p)?;
            let p_back = delta.fk(&theta)?;
            max_p = max_p.max((p_back - p).norm());
            max_theta = max_theta.max((delta.ik(&p_back)? - theta).amax());
        }
        println!(
            "T-K1: max |FK(IK(P)) - P| = {max_p:e} m, max |IK(FK(theta)) - theta| = {max_theta:e} rad (ref 4.7e-16)"
        );
        assert!(max_p < 1e-12);
        assert!(max_theta < 1e-12);
        Ok(())
    }

    #[test]
    fn t_k2_home_values() -> Result<(), DeltaError> {
        let delta = nominal()?;
        let home = delta.params().home;
        let theta = delta.ik(&home)?;
        for ti in theta.iter() {
            assert!((ti - 0.27373707754).abs() < 1e-10, "theta = {ti}");
        }
        let jacobian = delta.jacobian(&theta, &home)?;
        let sigma = jacobian.singular_values();
        let kappa = jacobian.condition_number();
        println!(
            "T-K2: theta = {:.12}, sigma = {sigma:?}, kappa = {kappa:.12}",
            theta[0]
        );
        let sigma_ref = [0.425686882374, 0.425686882374, 0.197474120323];
        for (value, reference) in sigma.iter().zip(sigma_ref) {
            assert_relative_eq!(*value, reference, max_relative = 1e-9);
        }
        assert_relative_eq!(kappa, 2.155659089285, max_relative = 1e-9);

        let flags = delta.singularity(&theta, &home)?;
        println!(
            "T-K2: det N/b^3 = {:.10}, s/(ab) = {:.10}, theta2 = {:.5} deg, theta3 = {:e}",
            flags.normalized_det_n,
            flags.normalized_s[0],
            flags.theta2[0].to_degrees(),
            flags.theta3[0]
        );
        assert_relative_eq!(flags.normalized_det_n, -0.6536369062, max_relative = 1e-9);
        for i in 0..3 {
            assert_relative_eq!(flags.normalized_s[i], -0.9532815218, max_relative = 1e-9);
            assert!((flags.theta2[i].to_degrees() - 107.58278).abs() < 1e-5);
            assert!(flags.theta3[i].abs() < 1e-12);
        }
        assert!(!flags.inverse && !flags.direct && !flags.refuses_motion());
        Ok(())
    }

    #[test]
    fn t_k3_jacobian_matches_central_differences() -> Result<(), DeltaError> {
        let delta = nominal()?;
        let mut rng = SplitMix64(0x5eed_0003);
        let eps = 1e-6;
        let (mut max_fd, mut max_inv) = (0.0f64, 0.0f64);
        for _ in 0..200 {
            let p = rng.workspace_point();
            let theta = delta.ik(&p)?;
            let jacobian = delta.jacobian(&theta, &p)?;
            assert_eq!(delta.jacobian_at_position(&p)?, jacobian);
            let from_joints = delta.jacobian_at_joints(&theta)?;
            assert!((from_joints.j - jacobian.j).amax() < 1e-12);
            for k in 0..3 {
                let mut step = Vector3::zeros();
                step[k] = eps;
                let column =
                    (delta.fk(&(theta + step))? - delta.fk(&(theta - step))?) / (2.0 * eps);
                max_fd = max_fd.max((column - jacobian.j.column(k)).amax());
            }
            max_inv = max_inv.max((jacobian.j_inv * jacobian.j - Matrix3::identity()).amax());
        }
        println!(
            "T-K3: max |J - FD| = {max_fd:e} m/rad (ref 2.4e-10), max |J^-1 J - 1| = {max_inv:e}"
        );
        assert!(max_fd < 1e-8);
        assert!(max_inv < 1e-12);
        Ok(())
    }

    #[test]
    fn t_k4_identities_and_acceleration_term() -> Result<(), DeltaError> {
        let delta = nominal()?;
        let (a, b) = (delta.params().arm_length, delta.params().forearm_length);
        let mut rng = SplitMix64(0x5eed_0004);
        let (mut max_identity, mut max_residual) = (0.0f64, 0.0f64);
        for _ in 0..500 {
            let p = rng.workspace_point();
            let theta = delta.ik(&p)?;
            let p_fk = delta.fk(&theta)?;
            max_residual = max_residual.max(delta.constraint_residuals(&theta, &p_fk).amax());
            let (_, s) = delta.constraint_matrices(&theta, &p_fk);
            let (theta2, theta3) = delta.passive_angles(&theta, &p_fk);
            for i in 0..3 {
                let identity = -a * b * theta3[i].cos() * theta2[i].sin();
                max_identity = max_identity.max((s[i] - identity).abs());
            }
        }
        println!(
            "T-K4: max |s - (-ab cos th3 sin th2)| = {max_identity:e}, max |Gamma| = {max_residual:e}"
        );
        assert!(max_identity < 1e-12);
        assert!(max_residual < 1e-12);

        // Smooth joint path θ(t) = θ0 + A sin(ωt): compare Jθ̈ + a_c with a second difference of FK.
        let theta0 = delta.ik(&Vector3::new(0.08, -0.05, -0.72))?;
        let amplitude = Vector3::new(0.2, -0.15, 0.1);
        let omega = Vector3::new(3.0, 5.0, 7.0);
        let path = |t: f64| theta0 + amplitude.component_mul(&omega.map(|w| (w * t).sin()));
        let h = 1e-4;
        let mut max_rel = 0.0f64;
        for step in 0..20 {
            let t = 0.05 * step as f64;
            let theta = path(t);
            let dtheta = amplitude.component_mul(&omega.map(|w| w * (w * t).cos()));
            let ddtheta = -amplitude.component_mul(&omega.map(|w| w * w * (w * t).sin()));
            let p = delta.fk(&theta)?;
            let jacobian = delta.jacobian(&theta, &p)?;
            let velocity = jacobian.j * dtheta;
            let accel = jacobian.j * ddtheta + delta.accel_term(&jacobian, &dtheta, &velocity);
            let fd = (delta.fk(&path(t + h))? - p * 2.0 + delta.fk(&path(t - h))?) / (h * h);
            max_rel = max_rel.max((accel - fd).norm() / accel.norm());
        }
        println!("T-K4: max relative |P'' - FD| = {max_rel:e}");
        assert!(max_rel < 1e-5);
        Ok(())
    }

    #[test]
    fn t_k5_direct_singularity_of_the_flat_design() -> Result<(), DeltaError> {
        let delta = DeltaParams {
            arm_length: 0.3,
            forearm_length: 0.3,
            base_radius: 0.2,
            platform_radius: 0.05,
            home: Vector3::new(0.0, 0.0, -0.35),
            ..DeltaParams::default()
        }
        .validate()?;
        let mut dets = Vec::new();
        for offset in [1e-4, 1e-5, 1e-6] {
            let theta = Vector3::repeat(PI / 3.0 + offset);
            let p = delta.fk(&theta)?;
            let flags = delta.singularity(&theta, &p)?;
            println!(
                "T-K5: theta - pi/3 = {offset:e}: det N/b^3 = {:.6}, direct = {}",
                flags.normalized_det_n, flags.direct
            );
            assert!(flags.direct);
            dets.push(flags.normalized_det_n.abs());
        }
        assert!((dets[0] - 0.034).abs() < 0.0005, "{}", dets[0]);
        assert!((dets[2] - 0.0034).abs() < 0.00005, "{}", dets[2]);
        // Below π/3 there is no assembly.
        let below = delta.fk(&Vector3::repeat(PI / 3.0 - 1e-3));
        assert!(
            matches!(below, Err(DeltaError::NoAssembly { .. })),
            "{below:?}"
        );
        Ok(())
    }

    #[test]
    fn t_k5_inverse_singularity_when_arm_and_forearm_align() -> Result<(), DeltaError> {
        let delta = nominal()?;
        let p = delta.params();
        let reach = p.arm_length + p.forearm_length;
        // Limb 1 stretched in its own plane, reaching inwards and down: |(x_1, z)| → a + b,
        // so θ_21 → 0 while limbs 2 and 3 can still reach.
        let direction = Vector3::new(-0.3, 0.0, -(reach * reach - 0.09).sqrt()) / reach;
        let mut previous = f64::INFINITY;
        for shrink in [1e-2, 1e-4, 1e-6] {
            let limb_point = direction * (reach * (1.0 - shrink));
            let position = Vector3::new(
                limb_point.x - p.platform_radius + p.base_radius,
                0.0,
                limb_point.z,
            );
            let theta = delta.ik(&position)?;
            let flags = delta.singularity(&theta, &position)?;
            println!(
                "T-K5: stretch 1-{shrink:e}: theta2_1 = {:e} rad, s_1/(ab) = {:e}, inverse = {}",
                flags.theta2[0], flags.normalized_s[0], flags.inverse
            );
            assert!(flags.normalized_s[0].abs() < previous);
            previous = flags.normalized_s[0].abs();
            // θ_21 ~ sqrt(shrink): the flag (ε_s = 0.05) fires from about 1e-3 on.
            assert_eq!(flags.inverse, shrink <= 1e-4);
            assert_eq!(flags.refuses_motion(), flags.inverse);
        }
        assert!(previous < 1e-2);
        Ok(())
    }

    #[test]
    fn t_k5_unreachable_point_is_an_ik_error() -> Result<(), DeltaError> {
        let delta = nominal()?;
        let result = delta.ik(&Vector3::new(0.0, 0.0, -0.40));
        match &result {
            Err(DeltaError::Unreachable {
                position,
                limb,
                ratio,
            }) => {
                assert_eq!(*position, [0.0, 0.0, -0.40]);
                assert_eq!(*limb, 1);
                assert!(*ratio > 1.0);
            }
            other => panic!("expected Unreachable, got {other:?}"),
        }
        let nan = delta.ik(&Vector3::new(f64::NAN, 0.0, -0.7));
        assert!(matches!(nan, Err(DeltaError::NonFinite { .. })));
        Ok(())
    }

    /// Largest κ over the polar angle (1° steps) on the circle of radius r at height z.
    fn max_kappa_on_circle(delta: &Delta, r: f64, z: f64) -> Result<f64, DeltaError> {
        let mut worst = 0.0f64;
        for step in 0..360 {
            let angle = (step as f64).to_radians();
            let p = Vector3::new(r * angle.cos(), r * angle.sin(), z);
            worst = worst.max(delta.condition_number(&delta.ik(&p)?, &p)?);
        }
        Ok(worst)
    }

    #[test]
    fn condition_numbers_of_section_2_6() -> Result<(), DeltaError> {
        let delta = nominal()?;
        let cases = [(0.30, -0.95, 4.38), (0.2, -0.50, 8.07), (0.4, -0.95, 15.5)];
        for (r, z, reference) in cases {
            let kappa = max_kappa_on_circle(&delta, r, z)?;
            println!("kappa max at r = {r}, z = {z}: {kappa:.4} (ref {reference})");
            assert!((kappa - reference).abs() / reference < 3e-3);
        }
        Ok(())
    }

    #[test]
    fn inconsistent_pose_is_rejected() -> Result<(), DeltaError> {
        let delta = nominal()?;
        let home = delta.params().home;
        let theta = delta.ik(&home)?;
        let moved = home + Vector3::new(0.01, 0.0, 0.0);
        let result = delta.jacobian(&theta, &moved);
        assert!(
            matches!(result, Err(DeltaError::InconsistentPose { .. })),
            "{result:?}"
        );
        Ok(())
    }
}
