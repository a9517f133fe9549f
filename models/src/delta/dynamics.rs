//! Delta dynamics: inverse dynamics by Lagrange multipliers, mass matrix, forward dynamics,
//! RK4 step and energy (physics.md §3).

use super::geometry::{Delta, DeltaError, SINGULAR_TOLERANCE, Trig, check_finite};
use super::kinematics::Jacobian;
use nalgebra::{Matrix3, Vector3};

/// Plant state x = (θ, θ̇), physics.md §3.4.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DeltaState {
    /// Joint angles θ (rad).
    pub theta: Vector3<f64>,
    /// Joint rates θ̇ (rad/s).
    pub dtheta: Vector3<f64>,
}

/// Result of [`Delta::inverse_dynamics`], physics.md §3.3.
#[derive(Debug, Clone, PartialEq)]
pub struct InverseDynamics {
    /// Feed-forward joint torques τ_ff (N·m).
    pub tau: Vector3<f64>,
    /// θ_d = IK(P_d) (rad).
    pub theta: Vector3<f64>,
    /// θ̇_d = J⁻¹ Ṗ_d (rad/s).
    pub dtheta: Vector3<f64>,
    /// θ̈_d = J⁻¹ (P̈_d − a_c) (rad/s²).
    pub ddtheta: Vector3<f64>,
    /// Lagrange multipliers λ = ½ N⁻ᵀ [m_eq (P̈_d + g e_z) − F] (N/m).
    pub lambda: Vector3<f64>,
}

#[inline]
fn dot(x: &[f64; 3], y: &[f64; 3]) -> f64 {
    x[0] * y[0] + x[1] * y[1] + x[2] * y[2]
}

#[inline]
fn cross(x: &[f64; 3], y: &[f64; 3]) -> [f64; 3] {
    [
        x[1] * y[2] - x[2] * y[1],
        x[2] * y[0] - x[0] * y[2],
        x[0] * y[1] - x[1] * y[0],
    ]
}

/// Desired joint motion and Jacobian for a desired Cartesian motion (physics.md §3.3 steps 1–2).
struct JointMotion {
    jacobian: Jacobian,
    dtheta: Vector3<f64>,
    ddtheta: Vector3<f64>,
}

/// What [`Delta::jacobian_arrays`] returns: forearms n_i, the cofactors of N (row i = the
/// cofactor column i, so (N⁻¹)_{rc} = cof[c][r] / det N), 1/det N and J.
struct ArrayJacobian {
    n: [[f64; 3]; 3],
    cof: [[f64; 3]; 3],
    inv_det: f64,
    j: [[f64; 3]; 3],
}

impl Delta {
    /// Generalised gravity force G_i(θ) = m_elbow g a cos θ_i (N·m), physics.md §3.1.
    pub fn gravity_torque(&self, theta: &Vector3<f64>) -> Vector3<f64> {
        let p = self.params();
        theta.map(|t| self.elbow_mass() * p.gravity * p.arm_length * t.cos())
    }

    /// m_eq (P̈ + g e_z) − F (N): the force the platform must receive from the forearms,
    /// physics.md §3.2 eq. (50).
    fn platform_force(&self, acceleration: &Vector3<f64>, force: &Vector3<f64>) -> Vector3<f64> {
        (acceleration + Vector3::z() * self.params().gravity) * self.translating_mass() - force
    }

    fn joint_motion(
        &self,
        position: &Vector3<f64>,
        velocity: &Vector3<f64>,
        acceleration: &Vector3<f64>,
    ) -> Result<JointMotion, DeltaError> {
        check_finite("inverse dynamics velocity dP_d", velocity)?;
        check_finite("inverse dynamics acceleration ddP_d", acceleration)?;
        let theta = self.ik(position)?;
        // One sin/cos per joint, shared by the Jacobian and a_c (the values `jacobian` and
        // `accel_term` compute themselves, so the same numbers), physics.md §3.3.
        let trig = Trig::new(&theta);
        let jacobian = self.jacobian_trig(&theta, position, &trig)?;
        let dtheta = jacobian.j_inv * velocity;
        let accel_term = self.accel_term_trig(&jacobian, &trig, &dtheta, velocity);
        let ddtheta = jacobian.j_inv * (acceleration - accel_term);
        Ok(JointMotion {
            jacobian,
            dtheta,
            ddtheta,
        })
    }

    /// Computed-torque inverse dynamics by the Lagrange multipliers, physics.md §3.3:
    /// `λ = ½ N⁻ᵀ [m_eq (P̈_d + g e_z) − F]`, `τ_i = I_a θ̈_i − G_i + b_v θ̇_i − 2 λ_i s_i`.
    /// F is the external force ON the platform (N).
    ///
    /// Errors: non-finite input, IK failure, exactly singular N or S.
    pub fn inverse_dynamics(
        &self,
        position: &Vector3<f64>,
        velocity: &Vector3<f64>,
        acceleration: &Vector3<f64>,
        force: &Vector3<f64>,
    ) -> Result<InverseDynamics, DeltaError> {
        check_finite("inverse dynamics force F", force)?;
        let motion = self.joint_motion(position, velocity, acceleration)?;
        let jacobian = &motion.jacobian;
        let lambda = jacobian.n_inv.transpose() * self.platform_force(acceleration, force) * 0.5;
        let tau = motion.ddtheta * self.arm_inertia() - self.gravity_torque(&jacobian.theta)
            + motion.dtheta * self.params().viscous_friction
            - lambda.component_mul(&jacobian.s) * 2.0;
        Ok(InverseDynamics {
            tau,
            theta: jacobian.theta,
            dtheta: motion.dtheta,
            ddtheta: motion.ddtheta,
            lambda,
        })
    }

    /// The same τ by virtual work, physics.md §3.2:
    /// `τ = I_a θ̈ − G(θ) + b_v θ̇ + Jᵀ [m_eq (P̈ + g e_z) − F]`. Errors as
    /// [`Delta::inverse_dynamics`].
    pub fn inverse_dynamics_virtual_work(
        &self,
        position: &Vector3<f64>,
        velocity: &Vector3<f64>,
        acceleration: &Vector3<f64>,
        force: &Vector3<f64>,
    ) -> Result<Vector3<f64>, DeltaError> {
        check_finite("inverse dynamics force F", force)?;
        let motion = self.joint_motion(position, velocity, acceleration)?;
        let jacobian = &motion.jacobian;
        Ok(
            motion.ddtheta * self.arm_inertia() - self.gravity_torque(&jacobian.theta)
                + motion.dtheta * self.params().viscous_friction
                + jacobian.j.transpose() * self.platform_force(acceleration, force),
        )
    }

    /// Joint-space mass matrix M(θ) = I_a 𝟙 + m_eq JᵀJ (kg·m²), physics.md §3.4.
    /// Errors: FK failure or exactly singular N or S.
    pub fn mass_matrix(&self, theta: &Vector3<f64>) -> Result<Matrix3<f64>, DeltaError> {
        let position = self.fk(theta)?;
        let jacobian = self.jacobian(theta, &position)?;
        Ok(self.mass_matrix_of(&jacobian))
    }

    fn mass_matrix_of(&self, jacobian: &Jacobian) -> Matrix3<f64> {
        Matrix3::identity() * self.arm_inertia()
            + jacobian.j.transpose() * jacobian.j * self.translating_mass()
    }

    /// Forward dynamics θ̈ (rad/s²), physics.md §3.4:
    /// `M θ̈ = τ + G(θ) − b_v θ̇ − Jᵀ [m_eq (a_c + g e_z) − F]`, with P = FK(θ), Ṗ = J θ̇.
    ///
    /// Errors: non-finite input, FK failure, exactly singular N or S, or M not positive definite.
    pub fn forward_dynamics(
        &self,
        theta: &Vector3<f64>,
        dtheta: &Vector3<f64>,
        tau: &Vector3<f64>,
        force: &Vector3<f64>,
    ) -> Result<Vector3<f64>, DeltaError> {
        check_finite("forward dynamics rates dtheta", dtheta)?;
        check_finite("forward dynamics torque tau", tau)?;
        check_finite("forward dynamics force F", force)?;
        // One sin/cos per joint, shared by FK, the Jacobian, a_c and G (same values as the
        // per-call helpers, so the same numbers).
        let trig = Trig::new(theta);
        let position = self.fk_trig(theta, &trig)?;
        self.forward_dynamics_core(theta, &position, &trig, dtheta, tau, force)
    }

    /// N, s, N⁻¹ (as cofactors and 1/det N) and J = −N⁻¹S on plain arrays (physics.md §2.5),
    /// with the checks of `jacobian`: the pose residual |Γ_i| / b² ≤ [`super::POSE_TOLERANCE`],
    /// |det N| / b³ and |s_i| / (a b) against [`super::SINGULAR_TOLERANCE`].
    #[inline]
    fn jacobian_arrays(
        &self,
        theta: &Vector3<f64>,
        position: &Vector3<f64>,
        trig: &Trig,
    ) -> Result<ArrayJacobian, DeltaError> {
        check_finite("platform position P", position)?;
        let p = self.params();
        let (a, b, h) = (p.arm_length, p.forearm_length, p.platform_radius);
        let base = p.base_radius;
        let radial = self.radial_directions();
        let pos = [position.x, position.y, position.z];
        let (c, sn) = (trig.cos, trig.sin);
        // Forearms n_i = P + h u_i − B_i, B_i = (H + a cos θ_i) u_i − a sin θ_i e_z (§2.2).
        let mut n = [[0.0f64; 3]; 3];
        let mut s = [0.0f64; 3];
        let b2 = b * b;
        for i in 0..3 {
            let u = radial[i];
            let along = base + a * c[i];
            let elbow = [u.x * along, u.y * along, -(a * sn[i])];
            let ni = [
                pos[0] + u.x * h - elbow[0],
                pos[1] + u.y * h - elbow[1],
                pos[2] - elbow[2],
            ];
            let r = dot(&ni, &ni) - b * b;
            if r.abs() / b2 > super::POSE_TOLERANCE {
                return Err(DeltaError::InconsistentPose {
                    theta: (*theta).into(),
                    position: (*position).into(),
                    limb: i + 1,
                    residual: r / b2,
                });
            }
            // s_i = −n_i·∂B_i/∂θ_i with ∂B_i/∂θ_i = −a (sin θ_i u_i + cos θ_i e_z) (§2.5).
            s[i] = a * (sn[i] * (ni[0] * u.x + ni[1] * u.y) + c[i] * ni[2]);
            n[i] = ni;
        }
        // N⁻¹ by cofactors; det N checked as in `jacobian_of`.
        let cof = [
            cross(&n[1], &n[2]),
            cross(&n[2], &n[0]),
            cross(&n[0], &n[1]),
        ];
        let det = dot(&n[0], &cof[0]);
        let normalized_det = det / (b * b * b);
        if det == 0.0 || normalized_det.is_nan() || normalized_det.abs() < SINGULAR_TOLERANCE {
            return Err(DeltaError::DirectSingular {
                theta: (*theta).into(),
                normalized_det,
            });
        }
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
        let inv_det = 1.0 / det;
        // (N⁻¹)_{rc} = cof[c][r] / det; J_{rc} = −(N⁻¹)_{rc} s_c.
        let n_inv = |r: usize, col: usize| cof[col][r] * inv_det;
        let mut j = [[0.0f64; 3]; 3];
        for (r, row) in j.iter_mut().enumerate() {
            for (col, entry) in row.iter_mut().enumerate() {
                *entry = -(n_inv(r, col) * s[col]);
            }
        }
        Ok(ArrayJacobian { n, cof, inv_det, j })
    }

    /// The body of [`Delta::forward_dynamics`] once P = FK(θ) is known, physics.md §3.4, on
    /// plain `[f64; 3]` arithmetic: the same N, s, J = −N⁻¹S, a_c = −N⁻¹γ, G and
    /// M = I_a 𝟙 + m_eq JᵀJ as [`Delta::jacobian`], [`Delta::accel_term`] and
    /// [`Delta::mass_matrix`] (equal to round-off), without the intermediate matrices:
    /// N⁻¹ by cofactors, JᵀJ and Jᵀf formed directly, M solved by a closed-form LDLᵀ.
    ///
    /// The same checks and error variants as the general path, in the same order: the pose
    /// residual |Γ_i| / b² ≤ [`super::POSE_TOLERANCE`] (P comes from FK of the same θ, so it
    /// holds by construction, but it stays as a guard), |det N| / b³ and |s_i| / (a b) against
    /// [`super::SINGULAR_TOLERANCE`], and a positive pivot for every step of the factorisation
    /// of M (as the Cholesky of nalgebra requires).
    #[inline]
    fn forward_dynamics_core(
        &self,
        theta: &Vector3<f64>,
        position: &Vector3<f64>,
        trig: &Trig,
        dtheta: &Vector3<f64>,
        tau: &Vector3<f64>,
        force: &Vector3<f64>,
    ) -> Result<Vector3<f64>, DeltaError> {
        let ArrayJacobian { n, cof, inv_det, j } = self.jacobian_arrays(theta, position, trig)?;
        let p = self.params();
        let a = p.arm_length;
        let radial = self.radial_directions();
        let (c, sn) = (trig.cos, trig.sin);
        let n_inv = |r: usize, col: usize| cof[col][r] * inv_det;
        let dq = [dtheta.x, dtheta.y, dtheta.z];
        let velocity = [dot(&j[0], &dq), dot(&j[1], &dq), dot(&j[2], &dq)];
        // γ_i = |Ṗ − θ̇_i ∂B_i/∂θ_i|² − θ̇_i² n_i·∂²B_i/∂θ_i² (§2.5).
        let mut gamma = [0.0f64; 3];
        for i in 0..3 {
            let u = radial[i];
            let tangent = [-(u.x * sn[i]) * a, -(u.y * sn[i]) * a, -c[i] * a];
            let curvature = [-(u.x * c[i]) * a, -(u.y * c[i]) * a, sn[i] * a];
            let rate = [
                velocity[0] - tangent[0] * dq[i],
                velocity[1] - tangent[1] * dq[i],
                velocity[2] - tangent[2] * dq[i],
            ];
            gamma[i] = dot(&rate, &rate) - dq[i] * dq[i] * dot(&n[i], &curvature);
        }
        // f = m_eq (a_c + g e_z) − F with a_c = −N⁻¹γ (§3.2 eq. (50)).
        let m_eq = self.translating_mass();
        let mut f = [0.0f64; 3];
        for (r, fr) in f.iter_mut().enumerate() {
            let ac = -(n_inv(r, 0) * gamma[0] + n_inv(r, 1) * gamma[1] + n_inv(r, 2) * gamma[2]);
            let gz = if r == 2 { p.gravity } else { 0.0 };
            *fr = (ac + gz) * m_eq - force[r];
        }
        let g_coef = self.elbow_mass() * p.gravity * p.arm_length;
        let mut rhs = [0.0f64; 3];
        for (k, rk) in rhs.iter_mut().enumerate() {
            let jt_f = j[0][k] * f[0] + j[1][k] * f[1] + j[2][k] * f[2];
            *rk = tau[k] + g_coef * c[k] - dq[k] * p.viscous_friction - jt_f;
        }
        // M = I_a 𝟙 + m_eq JᵀJ (symmetric; lower triangle used).
        let ia = self.arm_inertia();
        let jtj = |x: usize, y: usize| j[0][x] * j[0][y] + j[1][x] * j[1][y] + j[2][x] * j[2][y];
        let m00 = ia + m_eq * jtj(0, 0);
        let m10 = m_eq * jtj(1, 0);
        let m11 = ia + m_eq * jtj(1, 1);
        let m20 = m_eq * jtj(2, 0);
        let m21 = m_eq * jtj(2, 1);
        let m22 = ia + m_eq * jtj(2, 2);
        // LDLᵀ: every pivot must be > 0 (M positive definite), as for the Cholesky factor.
        let not_positive = || DeltaError::MassMatrixNotPositive {
            theta: (*theta).into(),
        };
        let d0 = m00;
        if d0.is_nan() || d0 <= 0.0 {
            return Err(not_positive());
        }
        let l10 = m10 / d0;
        let l20 = m20 / d0;
        let d1 = m11 - l10 * m10;
        if d1.is_nan() || d1 <= 0.0 {
            return Err(not_positive());
        }
        let l21 = (m21 - l20 * m10) / d1;
        let d2 = m22 - l20 * m20 - l21 * l21 * d1;
        if d2.is_nan() || d2 <= 0.0 {
            return Err(not_positive());
        }
        // L y = rhs, D z = y, Lᵀ x = z.
        let y0 = rhs[0];
        let y1 = rhs[1] - l10 * y0;
        let y2 = rhs[2] - l20 * y0 - l21 * y1;
        let x2 = y2 / d2;
        let x1 = y1 / d1 - l21 * x2;
        let x0 = y0 / d0 - l10 * x1 - l20 * x2;
        Ok(Vector3::new(x0, x1, x2))
    }

    /// One classical RK4 step of x = (θ, θ̇) over h seconds with τ and F held (physics.md §3.4).
    /// FK is re-solved at every stage.
    ///
    /// Hard stops (if `params().hard_stops` is set) act after the step as perfectly inelastic
    /// stops: a joint past a stop is put on it and its velocity into the stop is zeroed
    /// (kinetic energy is lost, the step stays deterministic).
    ///
    /// Errors: h not finite or ≤ 0, and every error of [`Delta::forward_dynamics`] at any stage.
    pub fn rk4_step(
        &self,
        state: &DeltaState,
        tau: &Vector3<f64>,
        force: &Vector3<f64>,
        h: f64,
    ) -> Result<DeltaState, DeltaError> {
        if !(h.is_finite() && h > 0.0) {
            return Err(DeltaError::InvalidStep { h });
        }
        let derivative = |x: &DeltaState| -> Result<DeltaState, DeltaError> {
            Ok(DeltaState {
                theta: x.dtheta,
                dtheta: self.forward_dynamics(&x.theta, &x.dtheta, tau, force)?,
            })
        };
        let advance = |k: &DeltaState, dt: f64| DeltaState {
            theta: state.theta + k.theta * dt,
            dtheta: state.dtheta + k.dtheta * dt,
        };
        let k1 = derivative(state)?;
        let k2 = derivative(&advance(&k1, h / 2.0))?;
        let k3 = derivative(&advance(&k2, h / 2.0))?;
        let k4 = derivative(&advance(&k3, h))?;
        let mut next = DeltaState {
            theta: state.theta + (k1.theta + (k2.theta + k3.theta) * 2.0 + k4.theta) * (h / 6.0),
            dtheta: state.dtheta
                + (k1.dtheta + (k2.dtheta + k3.dtheta) * 2.0 + k4.dtheta) * (h / 6.0),
        };
        if let Some(stops) = self.params().hard_stops {
            for i in 0..3 {
                if next.theta[i] < stops.lower {
                    next.theta[i] = stops.lower;
                    next.dtheta[i] = next.dtheta[i].max(0.0);
                } else if next.theta[i] > stops.upper {
                    next.theta[i] = stops.upper;
                    next.dtheta[i] = next.dtheta[i].min(0.0);
                }
            }
        }
        Ok(next)
    }

    /// Platform position and velocity (P, Ṗ) = (FK(θ), J θ̇) (m, m/s), physics.md §3.4.
    pub fn platform_motion(
        &self,
        state: &DeltaState,
    ) -> Result<(Vector3<f64>, Vector3<f64>), DeltaError> {
        self.platform_motion_trig(state, &Trig::new(&state.theta))
    }

    #[inline]
    fn platform_motion_trig(
        &self,
        state: &DeltaState,
        trig: &Trig,
    ) -> Result<(Vector3<f64>, Vector3<f64>), DeltaError> {
        check_finite("state rates dtheta", &state.dtheta)?;
        let position = self.fk_trig(&state.theta, trig)?;
        let j = self.jacobian_arrays(&state.theta, &position, trig)?.j;
        let dq = [state.dtheta.x, state.dtheta.y, state.dtheta.z];
        let velocity = Vector3::new(dot(&j[0], &dq), dot(&j[1], &dq), dot(&j[2], &dq));
        Ok((position, velocity))
    }

    /// Total energy E = T + V (J), physics.md §3.1:
    /// `T = ½ m_eq |Ṗ|² + ½ I_a Σ θ̇_i²`, `V = g [m_eq P_z − m_elbow a Σ sin θ_i]`.
    pub fn energy(&self, state: &DeltaState) -> Result<f64, DeltaError> {
        let trig = Trig::new(&state.theta);
        let (position, velocity) = self.platform_motion_trig(state, &trig)?;
        let p = self.params();
        let kinetic = 0.5 * self.translating_mass() * velocity.norm_squared()
            + 0.5 * self.arm_inertia() * state.dtheta.norm_squared();
        let potential = p.gravity
            * (self.translating_mass() * position.z
                - self.elbow_mass() * p.arm_length * Vector3::from(trig.sin).sum());
        Ok(kinetic + potential)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::delta::DeltaParams;
    use crate::delta::JointStops;
    use approx::assert_relative_eq;

    fn nominal() -> Result<Delta, DeltaError> {
        DeltaParams::default().validate()
    }

    #[test]
    fn t_d1_inverse_dynamics_inverts_forward_dynamics() -> Result<(), DeltaError> {
        let delta = nominal()?;
        let theta = delta.ik(&Vector3::new(0.05, -0.08, -0.7))?;
        let dtheta = Vector3::new(1.0, -2.0, 0.5);
        let tau = Vector3::new(3.0, -1.0, 2.0);
        let force = Vector3::new(1.0, 0.5, -2.0);
        let ddtheta = delta.forward_dynamics(&theta, &dtheta, &tau, &force)?;
        let position = delta.fk(&theta)?;
        let jacobian = delta.jacobian(&theta, &position)?;
        let velocity = jacobian.j * dtheta;
        let acceleration = jacobian.j * ddtheta + delta.accel_term(&jacobian, &dtheta, &velocity);
        let id = delta.inverse_dynamics(&position, &velocity, &acceleration, &force)?;
        let error = (id.tau - tau).amax();
        println!("T-D1: |ID(FD(tau)) - tau| = {error:e} N·m (ref 3.6e-15)");
        assert!(error < 1e-12);
        assert!((id.dtheta - dtheta).amax() < 1e-12);
        Ok(())
    }

    /// The general nalgebra path of physics.md §3.4 (public `fk`, `jacobian`, `accel_term`,
    /// `mass_matrix`, Cholesky): the reference of the fast `forward_dynamics_core`.
    fn forward_dynamics_reference(
        delta: &Delta,
        theta: &Vector3<f64>,
        dtheta: &Vector3<f64>,
        tau: &Vector3<f64>,
        force: &Vector3<f64>,
    ) -> Result<Vector3<f64>, DeltaError> {
        let position = delta.fk(theta)?;
        let jacobian = delta.jacobian(theta, &position)?;
        let velocity = jacobian.j * dtheta;
        let accel_term = delta.accel_term(&jacobian, dtheta, &velocity);
        let rhs = tau + delta.gravity_torque(theta)
            - dtheta * delta.params().viscous_friction
            - jacobian.j.transpose() * delta.platform_force(&accel_term, force);
        let mass = delta.mass_matrix(theta)?;
        let cholesky = mass.cholesky().ok_or(DeltaError::MassMatrixNotPositive {
            theta: (*theta).into(),
        })?;
        Ok(cholesky.solve(&rhs))
    }

    #[test]
    fn fast_forward_dynamics_matches_the_general_path() -> Result<(), DeltaError> {
        let delta = DeltaParams {
            viscous_friction: 0.02,
            ..DeltaParams::default()
        }
        .validate()?;
        let mut worst = 0.0f64;
        for (k, p) in [
            Vector3::new(0.0, 0.0, -0.7),
            Vector3::new(0.05, -0.08, -0.7),
            Vector3::new(-0.15, 0.1, -0.6),
            Vector3::new(0.2, 0.15, -0.9),
            Vector3::new(-0.1, -0.2, -1.0),
        ]
        .iter()
        .enumerate()
        {
            let theta = delta.ik(p)?;
            let x = k as f64;
            let dtheta = Vector3::new(1.0 - x, -2.0 + 0.5 * x, 0.5 * x);
            let tau = Vector3::new(3.0, -1.0 + x, 2.0 - x);
            let force = Vector3::new(1.0, 0.5 * x, -2.0);
            let fast = delta.forward_dynamics(&theta, &dtheta, &tau, &force)?;
            let reference = forward_dynamics_reference(&delta, &theta, &dtheta, &tau, &force)?;
            worst = worst.max((fast - reference).amax() / reference.amax().max(1.0));
        }
        println!("fast vs general forward dynamics: {worst:e} (relative)");
        assert!(worst < 1e-12);
        let bad = delta.forward_dynamics(
            &Vector3::new(f64::NAN, 0.0, 0.0),
            &Vector3::zeros(),
            &Vector3::zeros(),
            &Vector3::zeros(),
        );
        assert!(
            matches!(
                bad,
                Err(DeltaError::NonFinite {
                    what: "fk joint angles theta",
                    ..
                })
            ),
            "{bad:?}"
        );
        Ok(())
    }

    #[test]
    fn t_d2_inverse_dynamics_regression_values() -> Result<(), DeltaError> {
        let delta = nominal()?;
        let home = delta.params().home;
        let zero = Vector3::zeros();

        let hold = delta.inverse_dynamics(&home, &zero, &zero, &zero)?;
        println!(
            "T-D2: static hold tau = {:.10}, lambda = {:.10}",
            hold.tau[0], hold.lambda[0]
        );
        for i in 0..3 {
            assert_relative_eq!(hold.tau[i], -3.1801433541, max_relative = 1e-9);
            assert_relative_eq!(hold.lambda[i], -3.5442484487, max_relative = 1e-9);
        }

        let up = delta.inverse_dynamics(&home, &zero, &Vector3::new(0.0, 0.0, 20.0), &zero)?;
        println!("T-D2: P''=(0,0,20) tau = {:.10}", up.tau[0]);
        for i in 0..3 {
            assert_relative_eq!(up.tau[i], -9.9656576893, max_relative = 1e-9);
        }

        let cases = [
            (home, zero, zero, zero),
            (home, zero, Vector3::new(0.0, 0.0, 20.0), zero),
            (
                Vector3::new(0.1, -0.05, -0.7),
                Vector3::new(1.0, 0.5, -0.3),
                Vector3::new(5.0, -10.0, 15.0),
                Vector3::new(0.0, 0.0, -2.0),
            ),
        ];
        let reference = Vector3::new(-12.2592691353, 1.0375965110, -11.3190348396);
        let (p, dp, ddp, f) = cases[2];
        let three_point = delta.inverse_dynamics(&p, &dp, &ddp, &f)?;
        println!(
            "T-D2: three-point tau = {:.10?}",
            three_point.tau.as_slice()
        );
        for i in 0..3 {
            assert_relative_eq!(three_point.tau[i], reference[i], max_relative = 1e-9);
        }

        let mut max_gap = 0.0f64;
        for (p, dp, ddp, f) in cases {
            let multipliers = delta.inverse_dynamics(&p, &dp, &ddp, &f)?.tau;
            let virtual_work = delta.inverse_dynamics_virtual_work(&p, &dp, &ddp, &f)?;
            max_gap = max_gap.max((multipliers - virtual_work).amax());
        }
        println!("T-D2: multipliers vs virtual work: {max_gap:e} N·m");
        assert!(max_gap < 1e-12);
        Ok(())
    }

    fn energy_drift(
        delta: &Delta,
        h: f64,
        duration: f64,
    ) -> Result<(f64, f64, DeltaState), DeltaError> {
        let mut state = DeltaState {
            theta: delta.ik(&Vector3::new(0.1, 0.05, -0.7))?,
            dtheta: Vector3::zeros(),
        };
        let zero = Vector3::zeros();
        let initial = delta.energy(&state)?;
        let steps = (duration / h).round() as usize;
        let mut drift = 0.0f64;
        for _ in 0..steps {
            state = delta.rk4_step(&state, &zero, &zero, h)?;
            drift = drift.max((delta.energy(&state)? - initial).abs());
        }
        Ok((initial, drift, state))
    }

    #[test]
    fn t_d3_energy_is_conserved_by_rk4() -> Result<(), DeltaError> {
        let delta = nominal()?;
        let (initial, drift, state) = energy_drift(&delta, 0.5e-3, 0.3)?;
        let (_, drift_half, _) = energy_drift(&delta, 0.25e-3, 0.3)?;
        let (position, _) = delta.platform_motion(&state)?;
        println!(
            "T-D3: E(0) = {initial:.6} J, drift = {drift:e} (ref 1.65e-8), h/2 drift = {drift_half:e} \
             (ratio {:.1}, ref 16), theta3 = {:.4}, final P = {:.6?}",
            drift / drift_half,
            state.theta[2],
            position.as_slice()
        );
        assert!((initial - -10.670994).abs() < 1e-6);
        assert!(drift < 1e-6);
        assert!(drift / drift_half >= 10.0);
        let reference = Vector3::new(0.087313, 0.042137, -1.066217);
        assert!((position - reference).amax() < 1e-6);
        Ok(())
    }

    #[test]
    fn mass_matrix_is_symmetric_positive_with_the_section_7_eigenvalues() -> Result<(), DeltaError>
    {
        let delta = nominal()?;
        let theta = delta.ik(&delta.params().home)?;
        let mass = delta.mass_matrix(&theta)?;
        assert!((mass - mass.transpose()).amax() < 1e-15);
        let mut eigen: Vec<f64> = mass.symmetric_eigenvalues().iter().copied().collect();
        eigen.sort_by(f64::total_cmp);
        println!("M(home) eigenvalues = {eigen:.4?} (physics.md §7: 0.116, 0.322 x2)");
        assert!((eigen[0] - 0.116).abs() < 5e-4);
        assert!((eigen[1] - 0.322).abs() < 5e-4 && (eigen[2] - 0.322).abs() < 5e-4);
        Ok(())
    }

    #[test]
    fn viscous_friction_dissipates_energy() -> Result<(), DeltaError> {
        let delta = DeltaParams {
            viscous_friction: 0.05,
            ..DeltaParams::default()
        }
        .validate()?;
        let zero = Vector3::zeros();
        let mut state = DeltaState {
            theta: delta.ik(&Vector3::new(0.1, 0.05, -0.7))?,
            dtheta: Vector3::zeros(),
        };
        let mut energy = delta.energy(&state)?;
        for _ in 0..200 {
            state = delta.rk4_step(&state, &zero, &zero, 0.5e-3)?;
            let next = delta.energy(&state)?;
            assert!(next <= energy + 1e-9, "{next} > {energy}");
            energy = next;
        }
        Ok(())
    }

    #[test]
    fn hard_stops_hold_the_joint_and_zero_its_inward_speed() -> Result<(), DeltaError> {
        let stops = JointStops {
            lower: -1.2,
            upper: 0.6,
        };
        let delta = DeltaParams {
            hard_stops: Some(stops),
            ..DeltaParams::default()
        }
        .validate()?;
        let zero = Vector3::zeros();
        let mut state = DeltaState {
            theta: delta.ik(&Vector3::new(0.1, 0.05, -0.7))?,
            dtheta: Vector3::zeros(),
        };
        let mut hit = false;
        for _ in 0..600 {
            state = delta.rk4_step(&state, &zero, &zero, 0.5e-3)?;
            for i in 0..3 {
                assert!(state.theta[i] <= stops.upper && state.theta[i] >= stops.lower);
                if state.theta[i] == stops.upper {
                    hit = true;
                    assert!(state.dtheta[i] <= 0.0);
                }
            }
        }
        assert!(hit, "the falling platform should reach the upper stop");
        Ok(())
    }

    #[test]
    fn bad_step_and_inputs_are_errors() -> Result<(), DeltaError> {
        let delta = nominal()?;
        let state = DeltaState {
            theta: delta.ik(&delta.params().home)?,
            dtheta: Vector3::zeros(),
        };
        let zero = Vector3::zeros();
        for h in [0.0, -1e-3, f64::NAN] {
            let result = delta.rk4_step(&state, &zero, &zero, h);
            assert!(
                matches!(result, Err(DeltaError::InvalidStep { .. })),
                "{result:?}"
            );
        }
        let nan_tau = delta.rk4_step(&state, &Vector3::new(f64::NAN, 0.0, 0.0), &zero, 1e-3);
        assert!(matches!(nan_tau, Err(DeltaError::NonFinite { .. })));
        let far = delta.inverse_dynamics(&Vector3::new(0.0, 0.0, -2.0), &zero, &zero, &zero);
        assert!(matches!(far, Err(DeltaError::Unreachable { .. })));
        Ok(())
    }
}
