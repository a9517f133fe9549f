//! delta_robot: the delta robot plant (physics.md §2–§3: rigid links, lumped masses).
//!
//! - Inputs: `tau[1..3]` joint torques (N·m) and `F_ext[1..3]`, the external force ON the
//!   platform (N); both are held over each communication step.
//! - Outputs, all state (no direct feedthrough): `theta[1..3]`, `dtheta[1..3]`, `P[1..3]`,
//!   `dP[1..3]`, `kappa`, `singular`, `energy`.
//! - Continuous: any communication step h, split into n = ceil(h / max_step − 1e-9) equal RK4
//!   sub-steps.
//!
//! Initialise: θ = IK(P0) (§2.3), θ̇ = 0. Update (§3.4), x = (θ, θ̇), τ and F held:
//! `M(θ) θ̈ = τ + G(θ) − b_v θ̇ − Jᵀ [m_eq (a_c + g e_z) − F]`, classical RK4 with FK re-solved
//! at every stage, then the optional inelastic hard stops [theta_min, theta_max].
//! Output: P = FK(θ) (§2.4), Ṗ = J θ̇ (§2.5), κ(J) (§2.6), `singular` = inverse or direct flag
//! of §2.6 or κ > kappa_max, E = T + V (§3.1); κ, `singular` and E are computed from x when read.
//! Errors: parameters that make the robot impossible (fmi2ExitInitializationMode), no FK
//! solution or a singular Jacobian during a step. FMU state get/set/serialize: supported.

use fmu_kit::{Model, ModelError, ModelInfo, Unit, Value, Values, Variable, export_fmi2, read};
use fmu_support::robot;
use models::delta::{Delta, DeltaState, JointStops};
use nalgebra::Vector3;

// Value references 0..=10 are the robot parameters H … r_b (`fmu_support::robot`), 18..=20
// the thresholds eps_s, eps_N, kappa_max.
const EPS_S: u32 = 18;
fmu_kit::table! { PARAMETERS {
    P0 = real("P0", 11).vector(3).parameter().starts(&[0.0, 0.0, -0.75]).unit("m")
        .descs(&["Initial platform position x (theta0 = IK(P0))", "Initial platform position y", "Initial platform position z"]);
    MAX_STEP = real("max_step", 14).parameter().start(1.0 / 6000.0).unit("s").desc("Largest RK4 sub-step (physics.md §3.4)");
    HARD_STOPS = boolean("hard_stops", 15).parameter().start_bool(false).desc("Inelastic joint hard stops on (physics.md §3.4)");
    THETA_MIN = real("theta_min", 16).parameter().start(-1.2).unit("rad").desc("Lower hard stop");
    THETA_MAX = real("theta_max", 17).parameter().start(1.55).unit("rad").desc("Upper hard stop");
}}
fmu_kit::table! { PORTS {
    TAU = real("tau", 21).vector(3).input().start(0.0).unit("N.m")
        .descs(&["Joint torque 1, held over the step", "Joint torque 2", "Joint torque 3"]);
    F_EXT = real("F_ext", 24).vector(3).input().start(0.0).unit("N").descs(&[
        "External force on the platform x, held", "External force on the platform y", "External force on the platform z"]);
    THETA = real("theta", 27).vector(3).output().no_feedthrough().unit("rad").desc("Joint angle {i}");
    DTHETA = real("dtheta", 30).vector(3).output().no_feedthrough().unit("rad/s").desc("Joint rate {i}");
    P = real("P", 33).vector(3).output().no_feedthrough().unit("m")
        .descs(&["Platform position x = FK(theta)", "Platform position y", "Platform position z"]);
    DP = real("dP", 36).vector(3).output().no_feedthrough().unit("m/s")
        .descs(&["Platform velocity x = (J dtheta)_1", "Platform velocity y", "Platform velocity z"]);
    KAPPA = real("kappa", 39).output().no_feedthrough().unit("1").desc("Condition number of J");
    SINGULAR = boolean("singular", 40).output().no_feedthrough().desc("Inverse or direct singularity flag, or kappa > kappa_max");
    ENERGY = real("energy", 41).output().no_feedthrough().unit("J").desc("Total energy T + V");
}}

/// The plant: the validated robot, its state x = (θ, θ̇) and (P, Ṗ) at x. κ, `singular` and E
/// are computed from x only when read.
#[derive(Clone, Debug)]
pub struct DeltaRobot {
    delta: Delta,
    max_step: f64,
    x: DeltaState,
    motion: (Vector3<f64>, Vector3<f64>),
}

fn param_error(e: models::delta::DeltaError) -> ModelError {
    robot::error(e, "P0 and the geometry give no usable initial pose")
}

impl Model for DeltaRobot {
    const INFO: ModelInfo = ModelInfo::continuous(
        "delta_robot",
        "Delta robot plant (physics.md §2-§3): RK4 forward dynamics, FK outputs, singularity flags.",
    )
    .step_hint(0.5e-3)
    .stop_time(1.0)
    .units(&[Unit::si("J", [1, 2, -2, 0, 0, 0, 0, 0])]);

    const VARIABLES: &'static [Variable] = fmu_kit::variables![
        &robot::variables(0),
        PARAMETERS,
        &robot::singularity_variables(EPS_S),
        PORTS,
    ];

    /// x = (θ, θ̇).
    type State = (Vector3<f64>, Vector3<f64>);

    fn new(v: &Values) -> Result<Self, ModelError> {
        let mut params = robot::with_thresholds(robot::params(v, 0), v, EPS_S);
        params.home = v.vector(P0);
        params.hard_stops = v.boolean(HARD_STOPS).then(|| JointStops {
            lower: v.real(THETA_MIN),
            upper: v.real(THETA_MAX),
        });
        let max_step = v.real(MAX_STEP);
        if !(max_step > 0.0 && max_step.is_finite()) {
            return Err(ModelError::new(format!(
                "max_step must be > 0 and finite, but was {max_step}"
            )));
        }
        let delta = Delta::new(params).map_err(param_error)?;
        let theta = delta.ik(&delta.params().home).map_err(param_error)?;
        let x = DeltaState {
            theta,
            dtheta: Vector3::zeros(),
        };
        let motion = delta.platform_motion(&x).map_err(param_error)?;
        Ok(DeltaRobot {
            delta,
            max_step,
            x,
            motion,
        })
    }

    fn step(&mut self, v: &Values, t: f64, h: f64) -> Result<(), ModelError> {
        let (tau, force) = (v.vector(TAU), v.vector(F_EXT));
        let n = (h / self.max_step - 1e-9).ceil().max(1.0) as u64;
        let mut x = self.x;
        for k in 0..n {
            x = self
                .delta
                .rk4_step(&x, &tau, &force, h / n as f64)
                .map_err(|e| {
                    ModelError::new(format!("RK4 sub-step {} of {n} (t = {t} s): {e}", k + 1))
                })?;
        }
        self.motion = self
            .delta
            .platform_motion(&x)
            .map_err(|e| ModelError::new(format!("outputs at t = {} s: {e}", t + h)))?;
        self.x = x;
        Ok(())
    }

    fn get(&self, vr: u32) -> Option<Value> {
        let (x, (p, dp)) = (&self.x, &self.motion);
        // (θ, P) passed the pose check of `platform_motion`, so these succeed.
        let singularity = || self.delta.singularity(&x.theta, p).ok();
        read!(vr;
            THETA => x.theta,
            DTHETA => x.dtheta,
            P => *p,
            DP => *dp,
            KAPPA => singularity().map(|s| s.kappa),
            SINGULAR => singularity().map(|s| s.refuses_motion()),
            ENERGY => self.delta.energy(x).ok(),
        )
    }

    fn state(&self) -> Self::State {
        (self.x.theta, self.x.dtheta)
    }

    fn restore(&mut self, (theta, dtheta): Self::State) -> Result<(), ModelError> {
        self.x = DeltaState { theta, dtheta };
        self.motion = self
            .delta
            .platform_motion(&self.x)
            .map_err(|e| ModelError::new(format!("restored state: {e}")))?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn start_values_are_the_models_defaults() {
        let v = Values::from_starts(DeltaRobot::VARIABLES);
        let d = models::delta::DeltaParams::default();
        assert_eq!(robot::with_thresholds(robot::params(&v, 0), &v, EPS_S), d);
        assert_eq!(v.vector::<3>(P0), d.home);
        let stops = JointStops::default();
        assert_eq!(
            [v.real(THETA_MIN), v.real(THETA_MAX)],
            [stops.lower, stops.upper]
        );
        assert_eq!(v.boolean(HARD_STOPS), d.hard_stops.is_some());
    }
}

export_fmi2!(DeltaRobot);
