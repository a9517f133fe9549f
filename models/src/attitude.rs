//! Geometric attitude control: PD regulation and PD + feed-forward tracking
//! (physics.md §4.5, §4.6; \[S1\] E61–E62, E65–E67; Bullo–Murray 1999; Lee et al. 2010).
//!
//! The controller holds a model of the plant (inertia and spring, [`RigidBody`]) and cancels
//! the model's spring torque. It returns the torque with the errors e_R and e_ω.

use crate::rigid_body::{
    BodyRate, BodyState, RigidBody, StepConfig, check_finite, check_rotation, integrate_coupled,
};
use crate::so3::log;
use nalgebra::{Matrix3, Vector3};

/// A rejected controller parameter or input (physics.md §4.5, §4.6).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum AttitudeError {
    /// A gain is negative or not finite.
    #[error("gain {name} must be finite and >= 0 but was {value}")]
    InvalidGain {
        /// `k_P` or `k_D`.
        name: &'static str,
        /// Offending value.
        value: f64,
    },
    /// An input (attitude or vector) is not valid.
    #[error(transparent)]
    Input(#[from] crate::rigid_body::RigidBodyError),
}

/// Proportional and derivative gains (physics.md §4.5, §11).
///
/// Scalar (the default, [`PdGains::new`]): `K_P = k_P 𝟙` (N·m/rad), `K_D = k_D 𝟙` (N·m·s/rad).
/// Inertia-scaled ([`PdGains::inertia_scaled`]): `K_P = k_P I`, `K_D = k_D I` with k_P in s⁻²
/// and k_D in s⁻¹, the form in which the Riccati gains of §11 are optimal for any I.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PdGains {
    k_p: f64,
    k_d: f64,
    inertia_scaled: bool,
}

impl PdGains {
    /// Validates k_P, k_D ≥ 0 and finite. Seed tests use k_P = k_D = 4 (physics.md §4.5).
    pub fn new(k_p: f64, k_d: f64) -> Result<Self, AttitudeError> {
        for (name, value) in [("k_P", k_p), ("k_D", k_d)] {
            if !(value.is_finite() && value >= 0.0) {
                return Err(AttitudeError::InvalidGain { name, value });
            }
        }
        Ok(Self {
            k_p,
            k_d,
            inertia_scaled: false,
        })
    }

    /// Inertia-scaled gains `K_P = k_P I`, `K_D = k_D I` (physics.md §11, E65), e.g. from
    /// [`crate::optimal_gains::discounted_gains`]. Validates k_P, k_D ≥ 0 and finite.
    pub fn inertia_scaled(k_p: f64, k_d: f64) -> Result<Self, AttitudeError> {
        Ok(Self {
            inertia_scaled: true,
            ..Self::new(k_p, k_d)?
        })
    }

    /// Whether the gains multiply the inertia (`K = k I`) rather than the identity.
    pub fn is_inertia_scaled(&self) -> bool {
        self.inertia_scaled
    }

    /// k_P.
    pub fn k_p(&self) -> f64 {
        self.k_p
    }

    /// k_D.
    pub fn k_d(&self) -> f64 {
        self.k_d
    }
}

/// Feed-forward variant of the tracking controller (physics.md §4.6 table).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum FeedForward {
    /// \[S1\] E61 in body form: `τ_FF = I(ω̇_r + ∇_ω ω_r)` (default).
    #[default]
    S1,
    /// Lee et al.: `τ_FF = ω × Iω + I ω̇_r`, closed loop `I ė_ω = τ_PD`.
    Lee,
    /// E67 without ω̇_r, I-scaled: `τ_FF = I ∇_ω ω_r` (does not converge).
    E67InertiaScaled,
    /// E67 as extracted: `τ_FF = ∇_ω ω_r` (negative control, does not converge).
    E67Literal,
    /// No feed-forward: `τ_FF = 0` (negative control).
    None,
}

impl FeedForward {
    /// The variant of its parameter code: 0 \[S1\], 1 Lee, 2 E67 I-scaled, 3 E67 literal, 4 none.
    pub fn from_code(code: i32) -> Option<Self> {
        use FeedForward as F;
        const BY_CODE: [FeedForward; 5] =
            [F::S1, F::Lee, F::E67InertiaScaled, F::E67Literal, F::None];
        usize::try_from(code)
            .ok()
            .and_then(|k| BY_CODE.get(k).copied())
    }
}

/// The periodic test reference of physics.md §4.6: `ω_ref(t) = (A1 sin wt, A2 cos wt, A3)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SinusoidalReference {
    /// Amplitudes (A1, A2, A3) (rad/s).
    pub amplitude: Vector3<f64>,
    /// Angular frequency w (rad/s).
    pub frequency: f64,
}

impl SinusoidalReference {
    /// Largest internal step of [`SinusoidalReference::advance`] (s).
    pub const MAX_STEP: f64 = 1e-4;

    /// ω_ref(t) and ω̇_ref(t).
    pub fn rates(&self, t: f64) -> (Vector3<f64>, Vector3<f64>) {
        let (a, w) = (self.amplitude, self.frequency);
        let (s, c) = (w * t).sin_cos();
        (
            Vector3::new(a.x * s, a.y * c, a.z),
            Vector3::new(a.x * w * c, -a.y * w * s, 0.0),
        )
    }

    /// The reference at t whose attitude is `attitude` = R_ref(t).
    pub fn at(&self, attitude: Matrix3<f64>, t: f64) -> AttitudeReference {
        let (angular_velocity, angular_acceleration) = self.rates(t);
        AttitudeReference {
            attitude,
            angular_velocity,
            angular_acceleration,
        }
    }

    /// R_ref(t + h) from R_ref(t) = `attitude`: RKMK4 of `Ṙ_ref = R_ref ω_ref(t)^` in the
    /// fewest equal steps of at most [`SinusoidalReference::MAX_STEP`] (physics.md §4.3).
    pub fn advance(&self, attitude: Matrix3<f64>, t: f64, h: f64) -> Matrix3<f64> {
        let n = ((h / Self::MAX_STEP - 1e-9).ceil() as usize).max(1);
        let mut r = [BodyState {
            attitude,
            angular_velocity: Vector3::zeros(),
        }];
        let rate = |ts: f64, _: &[BodyState; 1]| {
            [BodyRate {
                body_velocity: self.rates(ts).0,
                angular_acceleration: Vector3::zeros(),
            }]
        };
        let config = StepConfig::default();
        integrate_coupled(&mut r, t, h / n as f64, n, config, rate, |_, _, _| {});
        r[0].attitude
    }
}

/// Reference attitude motion with `Ṙ_ref = R_ref ω_ref^` (physics.md §4.6).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AttitudeReference {
    /// R_ref.
    pub attitude: Matrix3<f64>,
    /// ω_ref, body angular velocity of the reference (rad/s).
    pub angular_velocity: Vector3<f64>,
    /// ω̇_ref (rad/s²).
    pub angular_acceleration: Vector3<f64>,
}

/// Controller output: torque and the errors it was computed from (physics.md §4.5, §4.6).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ControlOutput {
    /// Torque τ (N·m), spring cancellation included.
    pub torque: Vector3<f64>,
    /// `e_R = vee(log(R_refᵀR))` (rad).
    pub attitude_error: Vector3<f64>,
    /// `e_ω = ω − ω_r` (ω for regulation) (rad/s).
    pub velocity_error: Vector3<f64>,
}

/// Geometric PD / PD+FF attitude controller on a plant model (physics.md §4.5, §4.6).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GeometricController {
    model: RigidBody,
    gains: PdGains,
    feed_forward: FeedForward,
}

impl GeometricController {
    /// A controller for `model` (its inertia is used by the feed-forward, its spring is
    /// cancelled) with `gains` and the tracking `feed_forward` variant.
    pub fn new(model: RigidBody, gains: PdGains, feed_forward: FeedForward) -> Self {
        Self {
            model,
            gains,
            feed_forward,
        }
    }

    /// The plant model.
    pub fn model(&self) -> &RigidBody {
        &self.model
    }

    /// The gains.
    pub fn gains(&self) -> &PdGains {
        &self.gains
    }

    /// The feed-forward variant.
    pub fn feed_forward(&self) -> FeedForward {
        self.feed_forward
    }

    /// `−K_P e_R − K_D e_ω`, with K = k 𝟙 or, for inertia-scaled gains, K = k I (§4.5, §11).
    fn pd_torque(
        &self,
        attitude_error: &Vector3<f64>,
        velocity_error: &Vector3<f64>,
    ) -> Vector3<f64> {
        let scalar = -attitude_error * self.gains.k_p - velocity_error * self.gains.k_d;
        if self.gains.inertia_scaled {
            self.model.inertia().matrix() * scalar
        } else {
            scalar
        }
    }

    /// PD regulation to R_d, \[S1\] E65 (physics.md §4.5):
    /// `τ = −k_P vee(log(R_dᵀR)) − k_D ω − τ_s(R)`. Inputs are not checked (see [`Self::checked_regulate`]).
    pub fn regulate(
        &self,
        attitude: &Matrix3<f64>,
        angular_velocity: &Vector3<f64>,
        desired: &Matrix3<f64>,
    ) -> ControlOutput {
        let attitude_error = log(&(desired.transpose() * attitude));
        let torque =
            self.pd_torque(&attitude_error, angular_velocity) - self.model.spring_torque(attitude);
        ControlOutput {
            torque,
            attitude_error,
            velocity_error: *angular_velocity,
        }
    }

    /// PD + feed-forward tracking (physics.md §4.6): `ω_r = RᵀR_ref ω_ref`,
    /// `e_R = vee(log(R_refᵀR))`, `e_ω = ω − ω_r`, `ω̇_r = −ω×ω_r + RᵀR_ref ω̇_ref`,
    /// `τ = −k_P e_R − k_D e_ω + τ_FF − τ_s(R)` with τ_FF per [`FeedForward`].
    /// Inputs are not checked (see [`Self::checked_track`]).
    pub fn track(
        &self,
        attitude: &Matrix3<f64>,
        angular_velocity: &Vector3<f64>,
        reference: &AttitudeReference,
    ) -> ControlOutput {
        let inertia = self.model.inertia();
        let i = inertia.matrix();
        let relative = attitude.transpose() * reference.attitude;
        let omega_r = relative * reference.angular_velocity;
        let omega_r_dot =
            -angular_velocity.cross(&omega_r) + relative * reference.angular_acceleration;
        let attitude_error = log(&(reference.attitude.transpose() * attitude));
        let velocity_error = angular_velocity - omega_r;
        let feed_forward = match self.feed_forward {
            FeedForward::S1 => i * (omega_r_dot + inertia.connection(angular_velocity, &omega_r)),
            FeedForward::Lee => angular_velocity.cross(&(i * angular_velocity)) + i * omega_r_dot,
            FeedForward::E67InertiaScaled => i * inertia.connection(angular_velocity, &omega_r),
            FeedForward::E67Literal => inertia.connection(angular_velocity, &omega_r),
            FeedForward::None => Vector3::zeros(),
        };
        let torque = self.pd_torque(&attitude_error, &velocity_error) + feed_forward
            - self.model.spring_torque(attitude);
        ControlOutput {
            torque,
            attitude_error,
            velocity_error,
        }
    }

    /// [`Self::regulate`] after checking that R and R_d are rotations and ω is finite.
    pub fn checked_regulate(
        &self,
        attitude: &Matrix3<f64>,
        angular_velocity: &Vector3<f64>,
        desired: &Matrix3<f64>,
    ) -> Result<ControlOutput, AttitudeError> {
        check_rotation("attitude R", attitude)?;
        check_rotation("desired attitude R_d", desired)?;
        check_finite("angular velocity omega", angular_velocity)?;
        Ok(self.regulate(attitude, angular_velocity, desired))
    }

    /// [`Self::track`] after checking every input.
    pub fn checked_track(
        &self,
        attitude: &Matrix3<f64>,
        angular_velocity: &Vector3<f64>,
        reference: &AttitudeReference,
    ) -> Result<ControlOutput, AttitudeError> {
        check_rotation("attitude R", attitude)?;
        check_rotation("reference attitude R_ref", &reference.attitude)?;
        check_finite("angular velocity omega", angular_velocity)?;
        check_finite(
            "reference angular velocity omega_ref",
            &reference.angular_velocity,
        )?;
        check_finite(
            "reference angular acceleration domega_ref",
            &reference.angular_acceleration,
        )?;
        Ok(self.track(attitude, angular_velocity, reference))
    }

    /// Lyapunov function `½ e_ωᵀ I e_ω + ½ k_P |e_R|²`: V of §4.5 for regulation, W of §4.6
    /// for tracking (physics.md §4.5, §4.6). For inertia-scaled gains the potential is
    /// `½ k_P e_Rᵀ I e_R`, the quadratic form of §11 (a Lyapunov function exactly only for
    /// isotropic I or a principal-axis error, since d/dt e_R = ω only there).
    pub fn lyapunov(&self, output: &ControlOutput) -> f64 {
        let i = self.model.inertia().matrix();
        let e_omega = output.velocity_error;
        let e_r = output.attitude_error;
        let potential = if self.gains.inertia_scaled {
            e_r.dot(&(i * e_r))
        } else {
            e_r.norm_squared()
        };
        0.5 * e_omega.dot(&(i * e_omega)) + 0.5 * self.gains.k_p * potential
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rigid_body::SeedReading;
    use approx::assert_relative_eq;

    const H: f64 = 1e-3;
    const STEPS_TO_20_S: usize = 20_000;

    fn seed_gains() -> PdGains {
        PdGains::new(4.0, 4.0).unwrap()
    }

    /// T-SO3-5: PD regulation of the seed body (spring k_s = 1, cancelled) to R_d = 𝟙.
    #[test]
    fn t_so3_5_pd_regulation() {
        let plant = RigidBody::seed(1.0).unwrap();
        let controller = GeometricController::new(plant, seed_gains(), FeedForward::default());
        let desired = Matrix3::identity();
        let mut states = [RigidBody::seed_initial_state(SeedReading::Primary)];
        let output = |s: &crate::rigid_body::BodyState| {
            controller.regulate(&s.attitude, &s.angular_velocity, &desired)
        };
        let v0 = controller.lyapunov(&output(&states[0]));
        let mut previous = v0;
        let mut worst_increase = f64::NEG_INFINITY;
        integrate_coupled(
            &mut states,
            0.0,
            H,
            STEPS_TO_20_S,
            StepConfig::default(),
            |_, s| [plant.rate(&s[0], &output(&s[0]).torque)],
            |_, _, s| {
                let v = controller.lyapunov(&output(&s[0]));
                worst_increase = worst_increase.max(v - previous);
                previous = v;
            },
        );
        let final_output = output(&states[0]);
        let log_norm = final_output.attitude_error.norm();
        let omega_norm = states[0].angular_velocity.norm();
        println!(
            "T-SO3-5: V(0) {v0:.4} (ref 4.8288), V(20) {previous:.4e} (ref 1.007e-4), |log R(20)| {log_norm:.5} (ref 0.00709), |ω(20)| {omega_norm:.2e} (ref 1.7e-4), max ΔV {worst_increase:.2e}"
        );
        assert!(worst_increase <= 1e-12);
        assert!(log_norm < 0.02 && omega_norm < 0.02 && previous < 1e-3);
        assert_relative_eq!(v0, 4.8288, max_relative = 1e-4);
        assert_relative_eq!(previous, 1.007e-4, max_relative = 1e-3);
        assert_relative_eq!(log_norm, 0.00709, max_relative = 1e-3);
        assert_relative_eq!(omega_norm, 1.7e-4, max_relative = 3e-2);
    }

    /// Reference of physics.md §4.6: ω_ref(t) = (0.5 sin t, 0.3 cos t, 0.2).
    fn reference_velocity(t: f64) -> (Vector3<f64>, Vector3<f64>) {
        (
            Vector3::new(0.5 * t.sin(), 0.3 * t.cos(), 0.2),
            Vector3::new(0.5 * t.cos(), -0.3 * t.sin(), 0.0),
        )
    }

    /// Tracks the §4.6 reference with `variant`; returns (|e_R(20)|, |e_ω(20)|, max ΔW).
    fn track_to_20_s(variant: FeedForward) -> (f64, f64, f64) {
        let plant = RigidBody::seed(0.0).unwrap();
        let controller = GeometricController::new(plant, seed_gains(), variant);
        let (omega_ref0, _) = reference_velocity(0.0);
        // State 0 is the plant, state 1 the reference R_ref (its ω slot carries ω_ref).
        let mut states = [
            RigidBody::seed_initial_state(SeedReading::Primary),
            crate::rigid_body::BodyState {
                attitude: Matrix3::identity(),
                angular_velocity: omega_ref0,
            },
        ];
        let output = |t: f64, s: &[crate::rigid_body::BodyState; 2]| {
            let (angular_velocity, angular_acceleration) = reference_velocity(t);
            let reference = AttitudeReference {
                attitude: s[1].attitude,
                angular_velocity,
                angular_acceleration,
            };
            controller.track(&s[0].attitude, &s[0].angular_velocity, &reference)
        };
        let mut previous = controller.lyapunov(&output(0.0, &states));
        let mut worst_increase = f64::NEG_INFINITY;
        integrate_coupled(
            &mut states,
            0.0,
            H,
            STEPS_TO_20_S,
            StepConfig::default(),
            |t, s| {
                let (omega_ref, omega_ref_dot) = reference_velocity(t);
                [
                    plant.rate(&s[0], &output(t, s).torque),
                    BodyRate {
                        body_velocity: omega_ref,
                        angular_acceleration: omega_ref_dot,
                    },
                ]
            },
            |_, t, s| {
                let w = controller.lyapunov(&output(t, s));
                worst_increase = worst_increase.max(w - previous);
                previous = w;
            },
        );
        let last = output(20.0, &states);
        (
            last.attitude_error.norm(),
            last.velocity_error.norm(),
            worst_increase,
        )
    }

    /// T-SO3-6: both correct FF variants converge with W non-increasing; E67 literal and no
    /// FF do not. Also the §4.6 table at t = 20.
    #[test]
    fn t_so3_6_pd_ff_tracking() {
        let table = [
            (FeedForward::S1, 0.00478, 0.00140),
            (FeedForward::Lee, 0.00655, 0.00026),
            (FeedForward::E67InertiaScaled, 0.237, 0.139),
            (FeedForward::E67Literal, 0.294, 0.244),
            (FeedForward::None, 0.367, 0.352),
        ];
        for (variant, ref_e_r, ref_e_omega) in table {
            let (e_r, e_omega, worst_increase) = track_to_20_s(variant);
            println!(
                "T-SO3-6 {variant:?}: |e_R(20)| {e_r:.5} (ref {ref_e_r}), |e_ω(20)| {e_omega:.5} (ref {ref_e_omega}), max ΔW {worst_increase:.2e}"
            );
            match variant {
                FeedForward::S1 | FeedForward::Lee => {
                    assert!(e_r < 0.02 && e_omega < 0.02);
                    assert!(
                        worst_increase <= 1e-12,
                        "{variant:?}: W rose by {worst_increase:e}"
                    );
                }
                FeedForward::E67Literal | FeedForward::None => assert!(e_r > 0.1),
                FeedForward::E67InertiaScaled => {}
            }
            // The printed refs have three significant digits.
            assert_relative_eq!(e_r, ref_e_r, max_relative = 2e-3);
            assert_relative_eq!(e_omega, ref_e_omega, max_relative = 5e-3);
        }
    }

    #[test]
    fn rejects_bad_gains_and_inputs() {
        assert!(matches!(
            PdGains::new(-1.0, 4.0),
            Err(AttitudeError::InvalidGain { name: "k_P", .. })
        ));
        assert!(matches!(
            PdGains::new(4.0, f64::NAN),
            Err(AttitudeError::InvalidGain { name: "k_D", .. })
        ));
        let controller =
            GeometricController::new(RigidBody::seed(0.0).unwrap(), seed_gains(), FeedForward::S1);
        let bad = Matrix3::identity() * f64::NAN;
        let result = controller.checked_regulate(&bad, &Vector3::zeros(), &Matrix3::identity());
        assert!(matches!(result, Err(AttitudeError::Input(_))));
        let message = result.unwrap_err().to_string();
        assert!(message.contains("attitude R"), "{message}");
    }

    #[test]
    fn feed_forward_codes_follow_the_parameter_table() {
        let codes: Vec<_> = (-1..=5).map(FeedForward::from_code).collect();
        use FeedForward as F;
        let expected = [None, Some(F::S1), Some(F::Lee), Some(F::E67InertiaScaled)];
        let expected = [&expected[..], &[Some(F::E67Literal), Some(F::None), None]].concat();
        assert_eq!(codes, expected);
    }

    /// With A1 = A2 = 0, ω_ref = (0, 0, A3) is constant: R_ref(t + h) = R_ref(t) exp(h A3 e_z^)
    /// (physics.md §4.6), over a span of many internal steps and one shorter than a step.
    #[test]
    fn sinusoidal_reference_with_a_constant_rate_rotates_about_z() {
        let reference = SinusoidalReference {
            amplitude: Vector3::new(0.0, 0.0, 0.7),
            frequency: 1.0,
        };
        let start = crate::so3::exp(&Vector3::new(0.3, -0.2, 0.1));
        for h in [0.0123, 3e-5] {
            let end = reference.advance(start, 0.4, h);
            let exact = start * crate::so3::exp(&Vector3::new(0.0, 0.0, 0.7 * h));
            assert_relative_eq!(end, exact, epsilon = 1e-12);
        }
        // ω̇_ref is the derivative of ω_ref (central difference, O(δ²)).
        let full = SinusoidalReference {
            amplitude: Vector3::new(0.5, 0.3, 0.2),
            frequency: 1.3,
        };
        let (t, delta) = (0.8, 1e-5);
        let slope = (full.rates(t + delta).0 - full.rates(t - delta).0) / (2.0 * delta);
        assert_relative_eq!(slope, full.rates(t).1, epsilon = 1e-8);
    }
}
