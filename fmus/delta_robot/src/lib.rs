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

use fmu_kit::{
    Model, ModelError, ModelInfo, StateReader, StateWriter, Unit, Values, Variable, export_fmi2,
};
use fmu_support::robot;
use models::delta::{Delta, DeltaState, JointStops};
use nalgebra::Vector3;

// Value references 0..=10 are the robot parameters H … r_b (`fmu_support::robot`).
const P0: [u32; 3] = [11, 12, 13];
const MAX_STEP: u32 = 14;
const HARD_STOPS: u32 = 15;
const THETA_MIN: u32 = 16;
const THETA_MAX: u32 = 17;
const EPS_S: u32 = 18; // eps_s, eps_N, kappa_max
const TAU: [u32; 3] = [21, 22, 23];
const F_EXT: [u32; 3] = [24, 25, 26];
const THETA: [u32; 3] = [27, 28, 29];
const DTHETA: [u32; 3] = [30, 31, 32];
const P: [u32; 3] = [33, 34, 35];
const DP: [u32; 3] = [36, 37, 38];
const KAPPA: u32 = 39;
const SINGULAR: u32 = 40;
const ENERGY: u32 = 41;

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

    #[rustfmt::skip]
    const VARIABLES: &'static [Variable] = fmu_support::variables![&robot::variables(0), &[
        Variable::real("P0[1]", P0[0]).parameter().start(0.0).unit("m").desc("Initial platform position x (theta0 = IK(P0))"),
        Variable::real("P0[2]", P0[1]).parameter().start(0.0).unit("m").desc("Initial platform position y"),
        Variable::real("P0[3]", P0[2]).parameter().start(-0.75).unit("m").desc("Initial platform position z"),
        Variable::real("max_step", MAX_STEP).parameter().start(1.0 / 6000.0).unit("s").desc("Largest RK4 sub-step (physics.md §3.4)"),
        Variable::boolean("hard_stops", HARD_STOPS).parameter().start_bool(false).desc("Inelastic joint hard stops on (physics.md §3.4)"),
        Variable::real("theta_min", THETA_MIN).parameter().start(-1.2).unit("rad").desc("Lower hard stop"),
        Variable::real("theta_max", THETA_MAX).parameter().start(1.55).unit("rad").desc("Upper hard stop"),
    ], &robot::singularity_variables(EPS_S), &[
        Variable::real("tau[1]", TAU[0]).input().start(0.0).unit("N.m").desc("Joint torque 1, held over the step"),
        Variable::real("tau[2]", TAU[1]).input().start(0.0).unit("N.m").desc("Joint torque 2"),
        Variable::real("tau[3]", TAU[2]).input().start(0.0).unit("N.m").desc("Joint torque 3"),
        Variable::real("F_ext[1]", F_EXT[0]).input().start(0.0).unit("N").desc("External force on the platform x, held"),
        Variable::real("F_ext[2]", F_EXT[1]).input().start(0.0).unit("N").desc("External force on the platform y"),
        Variable::real("F_ext[3]", F_EXT[2]).input().start(0.0).unit("N").desc("External force on the platform z"),
        Variable::real("theta[1]", THETA[0]).output().no_feedthrough().unit("rad").desc("Joint angle 1"),
        Variable::real("theta[2]", THETA[1]).output().no_feedthrough().unit("rad").desc("Joint angle 2"),
        Variable::real("theta[3]", THETA[2]).output().no_feedthrough().unit("rad").desc("Joint angle 3"),
        Variable::real("dtheta[1]", DTHETA[0]).output().no_feedthrough().unit("rad/s").desc("Joint rate 1"),
        Variable::real("dtheta[2]", DTHETA[1]).output().no_feedthrough().unit("rad/s").desc("Joint rate 2"),
        Variable::real("dtheta[3]", DTHETA[2]).output().no_feedthrough().unit("rad/s").desc("Joint rate 3"),
        Variable::real("P[1]", P[0]).output().no_feedthrough().unit("m").desc("Platform position x = FK(theta)"),
        Variable::real("P[2]", P[1]).output().no_feedthrough().unit("m").desc("Platform position y"),
        Variable::real("P[3]", P[2]).output().no_feedthrough().unit("m").desc("Platform position z"),
        Variable::real("dP[1]", DP[0]).output().no_feedthrough().unit("m/s").desc("Platform velocity x = (J dtheta)_1"),
        Variable::real("dP[2]", DP[1]).output().no_feedthrough().unit("m/s").desc("Platform velocity y"),
        Variable::real("dP[3]", DP[2]).output().no_feedthrough().unit("m/s").desc("Platform velocity z"),
        Variable::real("kappa", KAPPA).output().no_feedthrough().unit("1").desc("Condition number of J"),
        Variable::boolean("singular", SINGULAR).output().no_feedthrough().desc("Inverse or direct singularity flag, or kappa > kappa_max"),
        Variable::real("energy", ENERGY).output().no_feedthrough().unit("J").desc("Total energy T + V"),
    ]];

    fn new(v: &Values) -> Result<Self, ModelError> {
        let mut params = robot::with_thresholds(robot::params(v, 0), v, EPS_S);
        params.home = Vector3::from(v.reals(P0));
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
        let (tau, force) = (Vector3::from(v.reals(TAU)), Vector3::from(v.reals(F_EXT)));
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

    fn get_real(&self, vr: u32) -> Option<f64> {
        let pick = |vrs, x| fmu_support::pick(vr, vrs, x);
        let (x, (p, dp)) = (&self.x, &self.motion);
        match vr {
            // (θ, P) passed the pose check of `platform_motion`, so these succeed.
            KAPPA => self.delta.singularity(&x.theta, p).ok().map(|s| s.kappa),
            ENERGY => self.delta.energy(x).ok(),
            _ => pick(THETA, &x.theta)
                .or_else(|| pick(DTHETA, &x.dtheta))
                .or_else(|| pick(P, p))
                .or_else(|| pick(DP, dp)),
        }
    }

    fn get_boolean(&self, vr: u32) -> Option<bool> {
        let singularity = || self.delta.singularity(&self.x.theta, &self.motion.0).ok();
        (vr == SINGULAR)
            .then(singularity)?
            .map(|s| s.refuses_motion())
    }

    fn save_state(&self, w: &mut StateWriter) {
        w.f64s(self.x.theta.as_slice());
        w.f64s(self.x.dtheta.as_slice());
    }

    fn load_state(&mut self, r: &mut StateReader<'_>) -> Result<(), ModelError> {
        r.f64s_into(self.x.theta.as_mut_slice())?;
        r.f64s_into(self.x.dtheta.as_mut_slice())?;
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
        assert_eq!(v.reals(P0), <[f64; 3]>::from(d.home));
        let stops = JointStops::default();
        assert_eq!(
            [v.real(THETA_MIN), v.real(THETA_MAX)],
            [stops.lower, stops.upper]
        );
        assert_eq!(v.boolean(HARD_STOPS), d.hard_stops.is_some());
    }
}

export_fmi2!(DeltaRobot);
