//! Delta robot parameters, validated model and the points of physics.md §2.1–§2.2.

use nalgebra::Vector3;
use std::f64::consts::PI;

/// Tolerance below which `|det N| / b³` or `|s_i| / (a b)` count as exactly singular:
/// the Jacobian cannot be formed and kinematics/dynamics return an error. The engineering
/// flags of physics.md §2.6 (`eps_s`, `eps_n`) are far larger and only flag.
pub const SINGULAR_TOLERANCE: f64 = 1e-9;

/// Largest `|Γ_i| / b²` accepted when a caller hands a pose (θ, P): larger residuals mean θ and
/// P do not belong together (physics.md §2.2).
pub const POSE_TOLERANCE: f64 = 1e-6;

/// Errors of the delta model. Every variant names the quantity and the values involved.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum DeltaError {
    /// A parameter is out of its physical range.
    #[error("delta parameter {name} = {value} is invalid: it must be {requirement}")]
    InvalidParameter {
        /// Field name in [`DeltaParams`].
        name: &'static str,
        /// Offending value.
        value: f64,
        /// What the value must satisfy.
        requirement: &'static str,
    },
    /// The home position is not a regular, reachable pose of the lower assembly mode.
    #[error("delta home position {home:?} m is not usable: {reason}")]
    InvalidHome {
        /// Home position P_0 (m).
        home: [f64; 3],
        /// Why it failed.
        #[source]
        reason: Box<DeltaError>,
    },
    /// FK of IK(P) returns the other (upper) assembly mode, so P cannot be simulated.
    #[error(
        "delta position {position:?} m lies in the upper assembly mode: FK(IK(P)) = {assembled:?} m"
    )]
    UpperAssemblyMode {
        /// Requested platform position (m).
        position: [f64; 3],
        /// Position returned by FK (lower mode) (m).
        assembled: [f64; 3],
    },
    /// An input vector has a NaN or infinite component.
    #[error("delta {what} has a non-finite component: {value:?}")]
    NonFinite {
        /// Which input (e.g. "ik position P").
        what: &'static str,
        /// The vector as given.
        value: [f64; 3],
    },
    /// Inverse kinematics: a limb cannot reach P (physics.md §2.3).
    #[error(
        "delta inverse kinematics: P = {position:?} m is out of reach of limb {limb} (|K/R| = {ratio}, needs <= 1)"
    )]
    Unreachable {
        /// Requested platform position (m).
        position: [f64; 3],
        /// Limb number, 1..=3.
        limb: usize,
        /// |K_i / R_i| (infinite when R_i = 0).
        ratio: f64,
    },
    /// Forward kinematics: the three spheres do not meet (physics.md §2.4, step 3).
    #[error(
        "delta forward kinematics: theta = {theta:?} rad has no assembly (discriminant {discriminant:e})"
    )]
    NoAssembly {
        /// Joint angles (rad).
        theta: [f64; 3],
        /// Normalised discriminant (negative).
        discriminant: f64,
    },
    /// Forward kinematics: the three sphere centres are collinear (physics.md §2.4, step 2).
    #[error(
        "delta forward kinematics: theta = {theta:?} rad puts the sphere centres on one line (|d|² = {line_norm_sq:e})"
    )]
    DegenerateSpheres {
        /// Joint angles (rad).
        theta: [f64; 3],
        /// |A_1 × A_2|².
        line_norm_sq: f64,
    },
    /// θ and P given together do not satisfy the constraints Γ_i = 0 (physics.md §2.2).
    #[error(
        "delta pose theta = {theta:?} rad, P = {position:?} m breaks the constraint of limb {limb}: Γ/b² = {residual:e}"
    )]
    InconsistentPose {
        /// Joint angles (rad).
        theta: [f64; 3],
        /// Platform position (m).
        position: [f64; 3],
        /// Limb number, 1..=3.
        limb: usize,
        /// Γ_i / b².
        residual: f64,
    },
    /// N is singular: direct (parallel) singularity (physics.md §2.6).
    #[error("delta direct singularity at theta = {theta:?} rad: det N / b³ = {normalized_det:e}")]
    DirectSingular {
        /// Joint angles (rad).
        theta: [f64; 3],
        /// det N / b³.
        normalized_det: f64,
    },
    /// S is singular: inverse (serial) singularity of one limb (physics.md §2.6).
    #[error(
        "delta inverse singularity of limb {limb} at theta = {theta:?} rad: s_i / (a b) = {normalized:e}"
    )]
    InverseSingular {
        /// Joint angles (rad).
        theta: [f64; 3],
        /// Limb number, 1..=3.
        limb: usize,
        /// s_i / (a b).
        normalized: f64,
    },
    /// The joint-space mass matrix failed its Cholesky factorisation (physics.md §3.4).
    #[error("delta mass matrix is not positive definite at theta = {theta:?} rad")]
    MassMatrixNotPositive {
        /// Joint angles (rad).
        theta: [f64; 3],
    },
    /// An integration step that is not finite and positive.
    #[error("delta integration step h = {h} s must be finite and > 0")]
    InvalidStep {
        /// Requested step (s).
        h: f64,
    },
}

/// Optional joint hard stops (physics.md §3.4, option A). Each joint angle is kept in
/// `[lower, upper]` by a perfectly inelastic stop; see `Delta::rk4_step`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JointStops {
    /// Lower stop (rad). physics.md §3.4 default −1.2 (A).
    pub lower: f64,
    /// Upper stop (rad). physics.md §3.4 default 1.55 (A).
    pub upper: f64,
}

impl Default for JointStops {
    fn default() -> Self {
        Self {
            lower: -1.2,
            upper: 1.55,
        }
    }
}

/// Delta robot parameters, SI units. Defaults are physics.md §2.1 and §3.1.
/// Tags: (A) assumption, (S) from a seed, (R) reconstructed.
#[derive(Debug, Clone, PartialEq)]
pub struct DeltaParams {
    /// H: base radius, O to motor axis (m). 0.200 (A).
    pub base_radius: f64,
    /// h: platform radius, P to forearm joint C_i (m). 0.050 (A).
    pub platform_radius: f64,
    /// a: arm (input link) length (m). 0.300 (A).
    pub arm_length: f64,
    /// b: forearm (parallelogram) length (m). 0.800 (A).
    pub forearm_length: f64,
    /// m_p: platform + camera + paddle mass (kg). 1.00 (A).
    pub platform_mass: f64,
    /// m_a: half of the arm mass, lumped at A_i and B_i (kg). 0.40 (S definition / A value).
    pub half_arm_mass: f64,
    /// m_b: half of the forearm-pair mass, lumped at B_i and C_i (kg). 0.15 (S definition / A value).
    pub half_forearm_mass: f64,
    /// I_m: motor + gearbox + shaft axial inertia reflected to the joint (kg·m²). 0.010 (S/A).
    pub motor_inertia: f64,
    /// r_b: fraction of the forearm mass put at the platform end, in [0, 1]. 0.5 (\[S2\], §3.1 option A).
    pub forearm_split: f64,
    /// g: gravity (m/s²), acting along −e_z. 9.81 (§1).
    pub gravity: f64,
    /// b_v: joint viscous friction (N·m·s/rad). 0 (A).
    pub viscous_friction: f64,
    /// τ_max: joint torque limit (N·m), used by controllers. 40 (A).
    pub torque_limit: f64,
    /// q̇_max: joint speed limit (rad/s), logged not enforced (§7). 25 (A).
    pub joint_speed_limit: f64,
    /// Optional joint hard stops (§3.4). Off by default.
    pub hard_stops: Option<JointStops>,
    /// ε_s: inverse-singularity threshold on |s_i| / (a b) (§2.6). 0.05 (A).
    pub inverse_singularity_threshold: f64,
    /// ε_N: direct-singularity threshold on |det N| / b³ (§2.6). 0.05 (A).
    pub direct_singularity_threshold: f64,
    /// κ_max: condition-number limit (§2.6). 10 (A).
    pub condition_limit: f64,
    /// P_0: home position (m). (0, 0, −0.75) (A).
    pub home: Vector3<f64>,
}

impl Default for DeltaParams {
    fn default() -> Self {
        Self {
            base_radius: 0.200,
            platform_radius: 0.050,
            arm_length: 0.300,
            forearm_length: 0.800,
            platform_mass: 1.00,
            half_arm_mass: 0.40,
            half_forearm_mass: 0.15,
            motor_inertia: 0.010,
            forearm_split: 0.5,
            gravity: 9.81,
            viscous_friction: 0.0,
            torque_limit: 40.0,
            joint_speed_limit: 25.0,
            hard_stops: None,
            inverse_singularity_threshold: 0.05,
            direct_singularity_threshold: 0.05,
            condition_limit: 10.0,
            home: Vector3::new(0.0, 0.0, -0.75),
        }
    }
}

impl DeltaParams {
    /// Checks every parameter and the home pose, and builds the model (same as [`Delta::new`]).
    pub fn validate(self) -> Result<Delta, DeltaError> {
        Delta::new(self)
    }
}

fn require(
    name: &'static str,
    value: f64,
    ok: bool,
    requirement: &'static str,
) -> Result<(), DeltaError> {
    if value.is_finite() && ok {
        Ok(())
    } else {
        Err(DeltaError::InvalidParameter {
            name,
            value,
            requirement,
        })
    }
}

/// Rejects a vector with a NaN or infinite component.
pub(crate) fn check_finite(what: &'static str, value: &Vector3<f64>) -> Result<(), DeltaError> {
    if value.iter().all(|x| x.is_finite()) {
        Ok(())
    } else {
        Err(DeltaError::NonFinite {
            what,
            value: (*value).into(),
        })
    }
}

/// A validated delta robot: parameters plus the derived constants of physics.md §3.1.
#[derive(Debug, Clone, PartialEq)]
pub struct Delta {
    params: DeltaParams,
    arm_inertia: f64,
    translating_mass: f64,
    elbow_mass: f64,
    radial: [Vector3<f64>; 3],
    tangential: [Vector3<f64>; 3],
}

impl Delta {
    /// Validates `params` and derives I_a, m_eq and the elbow mass (physics.md §3.1).
    ///
    /// Errors: a non-finite value; a length, mass or inertia ≤ 0; r_b outside [0, 1]; g, b_v < 0;
    /// τ_max, q̇_max, ε_s, ε_N ≤ 0; κ_max ≤ 1; stops with lower ≥ upper; or a home position that
    /// IK cannot reach, that FK does not return (upper assembly mode) or that is exactly singular.
    pub fn new(params: DeltaParams) -> Result<Self, DeltaError> {
        let p = &params;
        let positive = "finite and > 0";
        require("base_radius", p.base_radius, p.base_radius > 0.0, positive)?;
        require(
            "platform_radius",
            p.platform_radius,
            p.platform_radius > 0.0,
            positive,
        )?;
        require("arm_length", p.arm_length, p.arm_length > 0.0, positive)?;
        require(
            "forearm_length",
            p.forearm_length,
            p.forearm_length > 0.0,
            positive,
        )?;
        require(
            "platform_mass",
            p.platform_mass,
            p.platform_mass > 0.0,
            positive,
        )?;
        require(
            "half_arm_mass",
            p.half_arm_mass,
            p.half_arm_mass > 0.0,
            positive,
        )?;
        require(
            "half_forearm_mass",
            p.half_forearm_mass,
            p.half_forearm_mass > 0.0,
            positive,
        )?;
        require(
            "motor_inertia",
            p.motor_inertia,
            p.motor_inertia > 0.0,
            positive,
        )?;
        require(
            "forearm_split",
            p.forearm_split,
            (0.0..=1.0).contains(&p.forearm_split),
            "in [0, 1]",
        )?;
        require("gravity", p.gravity, p.gravity >= 0.0, "finite and >= 0")?;
        require(
            "viscous_friction",
            p.viscous_friction,
            p.viscous_friction >= 0.0,
            "finite and >= 0",
        )?;
        require(
            "torque_limit",
            p.torque_limit,
            p.torque_limit > 0.0,
            positive,
        )?;
        require(
            "joint_speed_limit",
            p.joint_speed_limit,
            p.joint_speed_limit > 0.0,
            positive,
        )?;
        require(
            "inverse_singularity_threshold",
            p.inverse_singularity_threshold,
            p.inverse_singularity_threshold > 0.0,
            positive,
        )?;
        require(
            "direct_singularity_threshold",
            p.direct_singularity_threshold,
            p.direct_singularity_threshold > 0.0,
            positive,
        )?;
        require(
            "condition_limit",
            p.condition_limit,
            p.condition_limit > 1.0,
            "finite and > 1",
        )?;
        if let Some(stops) = p.hard_stops {
            require("hard_stops.lower", stops.lower, stops.lower > -PI, "> -pi")?;
            require(
                "hard_stops.upper",
                stops.upper,
                stops.upper > stops.lower && stops.upper <= PI,
                "> hard_stops.lower and <= pi",
            )?;
        }
        check_finite("home position P_0", &p.home)?;

        let elbow_mass = p.half_arm_mass + 2.0 * (1.0 - p.forearm_split) * p.half_forearm_mass;
        let radial = limb_angles().map(|phi| Vector3::new(phi.cos(), phi.sin(), 0.0));
        let tangential = limb_angles().map(|phi| Vector3::new(-phi.sin(), phi.cos(), 0.0));
        let delta = Self {
            arm_inertia: p.motor_inertia + elbow_mass * p.arm_length.powi(2),
            translating_mass: p.platform_mass + 6.0 * p.forearm_split * p.half_forearm_mass,
            elbow_mass,
            radial,
            tangential,
            params,
        };
        delta.check_home()?;
        Ok(delta)
    }

    fn check_home(&self) -> Result<(), DeltaError> {
        let home = self.params.home;
        let invalid = |reason: DeltaError| DeltaError::InvalidHome {
            home: home.into(),
            reason: Box::new(reason),
        };
        let theta = self.ik(&home).map_err(invalid)?;
        let assembled = self.fk(&theta).map_err(invalid)?;
        let residual = (assembled - home).norm() / self.params.forearm_length;
        if residual > POSE_TOLERANCE {
            // FK picks the lower assembly mode; a home in the upper mode cannot be simulated.
            return Err(invalid(DeltaError::UpperAssemblyMode {
                position: home.into(),
                assembled: assembled.into(),
            }));
        }
        self.jacobian(&theta, &home).map_err(invalid)?;
        Ok(())
    }

    /// The parameters this model was built from.
    pub fn params(&self) -> &DeltaParams {
        &self.params
    }

    /// I_a = I_m + m_elbow a² (kg·m²), physics.md §3.1.
    pub fn arm_inertia(&self) -> f64 {
        self.arm_inertia
    }

    /// m_eq = m_p + 6 r_b m_b (kg), the translating mass, physics.md §3.1.
    pub fn translating_mass(&self) -> f64 {
        self.translating_mass
    }

    /// m_elbow = m_a + 2(1 − r_b) m_b (kg), the mass lumped at each elbow B_i, physics.md §3.1.
    pub fn elbow_mass(&self) -> f64 {
        self.elbow_mass
    }

    /// u_i = (cos φ_i, sin φ_i, 0) with φ_i = (i−1)·2π/3, physics.md §1.
    pub fn radial_directions(&self) -> &[Vector3<f64>; 3] {
        &self.radial
    }

    /// v_i = e_z × u_i, the motor axis directions, physics.md §1.
    pub fn axis_directions(&self) -> &[Vector3<f64>; 3] {
        &self.tangential
    }

    /// Elbow points B_i(θ_i) = (H + a cos θ_i) u_i − a sin θ_i e_z (m), physics.md §2.2.
    pub fn elbows(&self, theta: &Vector3<f64>) -> [Vector3<f64>; 3] {
        [0, 1, 2].map(|i| self.elbow(i, theta[i]))
    }

    /// Forearm vectors n_i = C_i − B_i = P + h u_i − B_i(θ_i) (m), physics.md §2.2.
    pub fn forearms(&self, theta: &Vector3<f64>, position: &Vector3<f64>) -> [Vector3<f64>; 3] {
        [0, 1, 2].map(|i| self.forearm(i, theta[i], position))
    }

    /// Constraint values Γ_i = |n_i|² − b² (m²), physics.md §2.2. Zero for a valid pose.
    pub fn constraint_residuals(
        &self,
        theta: &Vector3<f64>,
        position: &Vector3<f64>,
    ) -> Vector3<f64> {
        let b = self.params.forearm_length;
        Vector3::from(
            self.forearms(theta, position)
                .map(|n| n.norm_squared() - b * b),
        )
    }

    /// Errors with [`DeltaError::InconsistentPose`] if some |Γ_i| / b² exceeds [`POSE_TOLERANCE`],
    /// given the joint sines and cosines; returns the forearm vectors it computed (the same as
    /// [`Delta::forearms`]).
    #[inline]
    pub(crate) fn check_pose_trig(
        &self,
        theta: &Vector3<f64>,
        position: &Vector3<f64>,
        trig: &Trig,
    ) -> Result<[Vector3<f64>; 3], DeltaError> {
        check_finite("joint angles theta", theta)?;
        check_finite("platform position P", position)?;
        let forearms = self.forearms_trig(trig, position);
        let b = self.params.forearm_length;
        let b2 = b.powi(2);
        for (i, n) in forearms.iter().enumerate() {
            let r = n.norm_squared() - b * b;
            if r.abs() / b2 > POSE_TOLERANCE {
                return Err(DeltaError::InconsistentPose {
                    theta: (*theta).into(),
                    position: (*position).into(),
                    limb: i + 1,
                    residual: r / b2,
                });
            }
        }
        Ok(forearms)
    }

    /// B_i(θ_i), physics.md §2.2. `limb` is 0-based and always < 3 (internal use).
    pub(crate) fn elbow(&self, limb: usize, theta: f64) -> Vector3<f64> {
        self.elbow_cs(limb, theta.cos(), theta.sin())
    }

    /// [`Delta::elbow`] from cos θ_i and sin θ_i.
    #[inline]
    pub(crate) fn elbow_cs(&self, limb: usize, cos: f64, sin: f64) -> Vector3<f64> {
        let (a, base) = (self.params.arm_length, self.params.base_radius);
        self.radial[limb] * (base + a * cos) - Vector3::z() * (a * sin)
    }

    /// ∂B_i/∂θ_i = −a (sin θ_i u_i + cos θ_i e_z), physics.md §2.5.
    #[cfg(test)]
    pub(crate) fn elbow_tangent(&self, limb: usize, theta: f64) -> Vector3<f64> {
        self.elbow_tangent_cs(limb, theta.cos(), theta.sin())
    }

    /// [`Delta::elbow_tangent`] from cos θ_i and sin θ_i.
    #[inline]
    pub(crate) fn elbow_tangent_cs(&self, limb: usize, cos: f64, sin: f64) -> Vector3<f64> {
        -(self.radial[limb] * sin + Vector3::z() * cos) * self.params.arm_length
    }

    /// ∂²B_i/∂θ_i² = a (−cos θ_i u_i + sin θ_i e_z), physics.md §2.5.
    #[cfg(test)]
    pub(crate) fn elbow_curvature(&self, limb: usize, theta: f64) -> Vector3<f64> {
        self.elbow_curvature_cs(limb, theta.cos(), theta.sin())
    }

    /// [`Delta::elbow_curvature`] from cos θ_i and sin θ_i.
    #[inline]
    pub(crate) fn elbow_curvature_cs(&self, limb: usize, cos: f64, sin: f64) -> Vector3<f64> {
        (Vector3::z() * sin - self.radial[limb] * cos) * self.params.arm_length
    }

    /// n_i = P + h u_i − B_i(θ_i), physics.md §2.2.
    pub(crate) fn forearm(&self, limb: usize, theta: f64, position: &Vector3<f64>) -> Vector3<f64> {
        self.forearm_cs(limb, theta.cos(), theta.sin(), position)
    }

    /// [`Delta::forearm`] from cos θ_i and sin θ_i.
    #[inline]
    pub(crate) fn forearm_cs(
        &self,
        limb: usize,
        cos: f64,
        sin: f64,
        position: &Vector3<f64>,
    ) -> Vector3<f64> {
        position + self.radial[limb] * self.params.platform_radius - self.elbow_cs(limb, cos, sin)
    }

    /// The three forearm vectors from precomputed joint sines and cosines.
    #[inline]
    pub(crate) fn forearms_trig(&self, trig: &Trig, position: &Vector3<f64>) -> [Vector3<f64>; 3] {
        let forearm = |i: usize| self.forearm_cs(i, trig.cos[i], trig.sin[i], position);
        [forearm(0), forearm(1), forearm(2)]
    }
}

/// cos θ_i and sin θ_i of the three joints, evaluated once per pose and shared by FK, the
/// Jacobian, the acceleration term and gravity (the same values the per-limb helpers compute).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Trig {
    pub(crate) cos: [f64; 3],
    pub(crate) sin: [f64; 3],
}

impl Trig {
    #[inline]
    pub(crate) fn new(theta: &Vector3<f64>) -> Self {
        let [s0, s1, s2] = [theta[0].sin(), theta[1].sin(), theta[2].sin()];
        let [c0, c1, c2] = [theta[0].cos(), theta[1].cos(), theta[2].cos()];
        Self {
            cos: [c0, c1, c2],
            sin: [s0, s1, s2],
        }
    }
}

/// φ_i = (i−1)·2π/3, physics.md §1 (A).
fn limb_angles() -> [f64; 3] {
    [0.0, 2.0 * PI / 3.0, 4.0 * PI / 3.0]
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn derived_constants_follow_section_3_1() -> Result<(), DeltaError> {
        let delta = DeltaParams::default().validate()?;
        // I_a = 0.01 + (0.4 + 0.15)·0.09, m_eq = 1 + 3·0.15
        assert_relative_eq!(delta.arm_inertia(), 0.0595, max_relative = 1e-15);
        assert_relative_eq!(delta.translating_mass(), 1.45, max_relative = 1e-15);
        assert_relative_eq!(delta.elbow_mass(), 0.55, max_relative = 1e-15);
        let split = DeltaParams {
            forearm_split: 1.0,
            ..DeltaParams::default()
        }
        .validate()?;
        assert_relative_eq!(split.translating_mass(), 1.9, max_relative = 1e-15);
        assert_relative_eq!(split.elbow_mass(), 0.4, max_relative = 1e-15);
        Ok(())
    }

    #[test]
    fn bad_parameters_are_errors_naming_the_field() {
        let cases: [(&str, DeltaParams); 6] = [
            (
                "forearm_length",
                DeltaParams {
                    forearm_length: 0.0,
                    ..DeltaParams::default()
                },
            ),
            (
                "arm_length",
                DeltaParams {
                    arm_length: -0.3,
                    ..DeltaParams::default()
                },
            ),
            (
                "platform_mass",
                DeltaParams {
                    platform_mass: f64::NAN,
                    ..DeltaParams::default()
                },
            ),
            (
                "forearm_split",
                DeltaParams {
                    forearm_split: 1.5,
                    ..DeltaParams::default()
                },
            ),
            (
                "half_forearm_mass",
                DeltaParams {
                    half_forearm_mass: 0.0,
                    ..DeltaParams::default()
                },
            ),
            (
                "hard_stops.upper",
                DeltaParams {
                    hard_stops: Some(JointStops {
                        lower: 0.5,
                        upper: 0.2,
                    }),
                    ..DeltaParams::default()
                },
            ),
        ];
        for (field, params) in cases {
            match Delta::new(params) {
                Err(DeltaError::InvalidParameter { name, .. }) => assert_eq!(name, field),
                other => panic!("{field}: expected InvalidParameter, got {other:?}"),
            }
        }
    }

    #[test]
    fn unreachable_home_is_an_error_with_the_values() {
        let params = DeltaParams {
            home: Vector3::new(0.0, 0.0, -2.0),
            ..DeltaParams::default()
        };
        let err = Delta::new(params).err();
        match &err {
            Some(DeltaError::InvalidHome { home, reason }) => {
                assert_eq!(*home, [0.0, 0.0, -2.0]);
                assert!(matches!(**reason, DeltaError::Unreachable { limb: 1, .. }));
            }
            other => panic!("expected InvalidHome, got {other:?}"),
        }
        let message = err.map(|e| e.to_string()).unwrap_or_default();
        assert!(message.contains("-2.0"), "{message}");
    }

    #[test]
    fn home_in_the_upper_assembly_mode_is_an_error() {
        let params = DeltaParams {
            home: Vector3::new(0.0, 0.0, 0.5),
            ..DeltaParams::default()
        };
        match Delta::new(params) {
            Err(DeltaError::InvalidHome { reason, .. }) => match *reason {
                DeltaError::UpperAssemblyMode { assembled, .. } => assert!(assembled[2] < 0.5),
                other => panic!("expected UpperAssemblyMode, got {other:?}"),
            },
            other => panic!("expected InvalidHome, got {other:?}"),
        }
    }

    #[test]
    fn elbow_derivatives_match_finite_differences() -> Result<(), DeltaError> {
        let delta = DeltaParams::default().validate()?;
        let eps = 1e-6;
        for limb in 0..3 {
            let theta = 0.3 + 0.2 * limb as f64;
            let fd =
                (delta.elbow(limb, theta + eps) - delta.elbow(limb, theta - eps)) / (2.0 * eps);
            assert!((fd - delta.elbow_tangent(limb, theta)).norm() < 1e-9);
            let fd2 = (delta.elbow_tangent(limb, theta + eps)
                - delta.elbow_tangent(limb, theta - eps))
                / (2.0 * eps);
            assert!((fd2 - delta.elbow_curvature(limb, theta)).norm() < 1e-9);
        }
        Ok(())
    }
}
