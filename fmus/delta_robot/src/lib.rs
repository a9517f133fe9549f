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
//! of §2.6 or κ > kappa_max, E = T + V (§3.1).
//! Errors: parameters that make the robot impossible (fmi2ExitInitializationMode), no FK
//! solution or a singular Jacobian during a step. FMU state get/set/serialize: supported.

use fmu_kit::{
    Model, ModelError, ModelInfo, StateReader, StateWriter, Unit, Values, Variable, export_fmi2,
};
use models::delta::{Delta, DeltaError, DeltaParams, DeltaState, JointStops};
use nalgebra::Vector3;

// Value references 0..=10 are the robot parameters H, h, a, b, m_p, m_a, m_b, I_m, b_v, g, r_b.
const P0: [u32; 3] = [11, 12, 13];
const MAX_STEP: u32 = 14;
const HARD_STOPS: u32 = 15;
const THETA_MIN: u32 = 16;
const THETA_MAX: u32 = 17;
const EPS_S: u32 = 18;
const EPS_N: u32 = 19;
const KAPPA_MAX: u32 = 20;
const TAU: [u32; 3] = [21, 22, 23];
const F_EXT: [u32; 3] = [24, 25, 26];
const THETA: [u32; 3] = [27, 28, 29];
const DTHETA: [u32; 3] = [30, 31, 32];
const P: [u32; 3] = [33, 34, 35];
const DP: [u32; 3] = [36, 37, 38];
const KAPPA: u32 = 39;
const SINGULAR: u32 = 40;
const ENERGY: u32 = 41;

/// The plant: the validated robot, its state x = (θ, θ̇) and the outputs derived from x.
#[derive(Clone, Debug)]
pub struct DeltaRobot {
    delta: Delta,
    max_step: f64,
    x: DeltaState,
    out: Outputs,
}

#[derive(Clone, Copy, Debug)]
struct Outputs {
    p: Vector3<f64>,
    dp: Vector3<f64>,
    kappa: f64,
    singular: bool,
    energy: f64,
}

fn observe(delta: &Delta, x: &DeltaState) -> Result<Outputs, DeltaError> {
    let (p, dp) = delta.platform_motion(x)?;
    let s = delta.singularity(&x.theta, &p)?;
    let energy = delta.energy(x)?;
    let (kappa, singular) = (s.kappa, s.refuses_motion());
    Ok(Outputs {
        p,
        dp,
        kappa,
        singular,
        energy,
    })
}

/// The robot parameters at value references 0..=10 (physics.md §2.1, §3.1).
fn robot_params(v: &Values) -> DeltaParams {
    let [base, platform, a, b, m_p, m_a, m_b, i_m, b_v, g, r_b] =
        v.reals([0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10]);
    DeltaParams {
        base_radius: base,
        platform_radius: platform,
        arm_length: a,
        forearm_length: b,
        platform_mass: m_p,
        half_arm_mass: m_a,
        half_forearm_mass: m_b,
        motor_inertia: i_m,
        viscous_friction: b_v,
        gravity: g,
        forearm_split: r_b,
        ..DeltaParams::default()
    }
}

/// A model error for a rejected robot parameter, named as in the variable table.
fn param_error(e: DeltaError) -> ModelError {
    #[rustfmt::skip]
    const NAMES: [(&str, &str); 16] = [
        ("base_radius", "H"), ("platform_radius", "h"), ("arm_length", "a"),
        ("forearm_length", "b"), ("platform_mass", "m_p"), ("half_arm_mass", "m_a"),
        ("half_forearm_mass", "m_b"), ("motor_inertia", "I_m"), ("viscous_friction", "b_v"),
        ("gravity", "g"), ("forearm_split", "r_b"), ("hard_stops.lower", "theta_min"),
        ("hard_stops.upper", "theta_max"), ("inverse_singularity_threshold", "eps_s"),
        ("direct_singularity_threshold", "eps_N"), ("condition_limit", "kappa_max"),
    ];
    match e {
        DeltaError::InvalidParameter {
            name,
            value,
            requirement,
        } => {
            let var = NAMES
                .iter()
                .find(|(field, _)| *field == name)
                .map_or(name, |n| n.1);
            ModelError::new(format!(
                "parameter {var} = {value} is invalid: it must be {requirement}"
            ))
        }
        other => ModelError::new(format!(
            "P0 and the geometry give no usable initial pose: {other}"
        )),
    }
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
    const VARIABLES: &'static [Variable] = &[
        Variable::real("H", 0).parameter().start(0.200).unit("m").desc("Base radius, O to motor axis (physics.md §2.1)"),
        Variable::real("h", 1).parameter().start(0.050).unit("m").desc("Platform radius, P to forearm joint C_i"),
        Variable::real("a", 2).parameter().start(0.300).unit("m").desc("Arm (input link) length"),
        Variable::real("b", 3).parameter().start(0.800).unit("m").desc("Forearm (parallelogram) length"),
        Variable::real("m_p", 4).parameter().start(1.00).unit("kg").desc("Platform + camera + paddle mass"),
        Variable::real("m_a", 5).parameter().start(0.40).unit("kg").desc("Half of the arm mass (at A_i and B_i)"),
        Variable::real("m_b", 6).parameter().start(0.15).unit("kg").desc("Half of the forearm-pair mass (at B_i and C_i)"),
        Variable::real("I_m", 7).parameter().start(0.010).unit("kg.m2").desc("Motor + gearbox + shaft inertia at the joint"),
        Variable::real("b_v", 8).parameter().start(0.0).unit("N.m.s/rad").desc("Joint viscous friction"),
        Variable::real("g", 9).parameter().start(9.81).unit("m/s2").desc("Gravity, along -e_z"),
        Variable::real("r_b", 10).parameter().start(0.5).unit("1").desc("Forearm mass fraction at the platform end (physics.md §3.1)"),
        Variable::real("P0[1]", P0[0]).parameter().start(0.0).unit("m").desc("Initial platform position x (theta0 = IK(P0))"),
        Variable::real("P0[2]", P0[1]).parameter().start(0.0).unit("m").desc("Initial platform position y"),
        Variable::real("P0[3]", P0[2]).parameter().start(-0.75).unit("m").desc("Initial platform position z"),
        Variable::real("max_step", MAX_STEP).parameter().start(1.0 / 6000.0).unit("s").desc("Largest RK4 sub-step (physics.md §3.4)"),
        Variable::boolean("hard_stops", HARD_STOPS).parameter().start_bool(false).desc("Inelastic joint hard stops on (physics.md §3.4)"),
        Variable::real("theta_min", THETA_MIN).parameter().start(-1.2).unit("rad").desc("Lower hard stop"),
        Variable::real("theta_max", THETA_MAX).parameter().start(1.55).unit("rad").desc("Upper hard stop"),
        Variable::real("eps_s", EPS_S).parameter().start(0.05).unit("1").desc("Inverse-singularity threshold on |s_i|/(a b) (physics.md §2.6)"),
        Variable::real("eps_N", EPS_N).parameter().start(0.05).unit("1").desc("Direct-singularity threshold on |det N|/b^3"),
        Variable::real("kappa_max", KAPPA_MAX).parameter().start(10.0).unit("1").desc("Condition-number limit"),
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
    ];

    fn new(v: &Values) -> Result<Self, ModelError> {
        let mut params = robot_params(v);
        params.home = Vector3::from(v.reals(P0));
        params.hard_stops = v.boolean(HARD_STOPS).then(|| JointStops {
            lower: v.real(THETA_MIN),
            upper: v.real(THETA_MAX),
        });
        params.inverse_singularity_threshold = v.real(EPS_S);
        params.direct_singularity_threshold = v.real(EPS_N);
        params.condition_limit = v.real(KAPPA_MAX);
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
        let out = observe(&delta, &x).map_err(param_error)?;
        Ok(DeltaRobot {
            delta,
            max_step,
            x,
            out,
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
        self.out = observe(&self.delta, &x)
            .map_err(|e| ModelError::new(format!("outputs at t = {} s: {e}", t + h)))?;
        self.x = x;
        Ok(())
    }

    fn get_real(&self, vr: u32) -> Option<f64> {
        let pick =
            |vrs: [u32; 3], x: &Vector3<f64>| vrs.iter().position(|&r| r == vr).map(|i| x[i]);
        let (x, out) = (&self.x, &self.out);
        match vr {
            KAPPA => Some(out.kappa),
            ENERGY => Some(out.energy),
            _ => pick(THETA, &x.theta)
                .or_else(|| pick(DTHETA, &x.dtheta))
                .or_else(|| pick(P, &out.p))
                .or_else(|| pick(DP, &out.dp)),
        }
    }

    fn get_boolean(&self, vr: u32) -> Option<bool> {
        (vr == SINGULAR).then_some(self.out.singular)
    }

    fn save_state(&self, w: &mut StateWriter) {
        w.f64s(self.x.theta.as_slice());
        w.f64s(self.x.dtheta.as_slice());
    }

    fn load_state(&mut self, r: &mut StateReader<'_>) -> Result<(), ModelError> {
        r.f64s_into(self.x.theta.as_mut_slice())?;
        r.f64s_into(self.x.dtheta.as_mut_slice())?;
        self.out = observe(&self.delta, &self.x)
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
        let d = DeltaParams::default();
        assert_eq!(robot_params(&v), d);
        assert_eq!(v.reals(P0), <[f64; 3]>::from(d.home));
        let stops = JointStops::default();
        assert_eq!(
            [v.real(THETA_MIN), v.real(THETA_MAX)],
            [stops.lower, stops.upper]
        );
        assert_eq!(
            v.reals([EPS_S, EPS_N, KAPPA_MAX]),
            [
                d.inverse_singularity_threshold,
                d.direct_singularity_threshold,
                d.condition_limit
            ]
        );
        assert_eq!(v.boolean(HARD_STOPS), d.hard_stops.is_some());
    }
}

export_fmi2!(DeltaRobot);
