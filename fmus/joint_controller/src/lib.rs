//! joint_controller: computed-torque feed-forward + PD joint control of the delta robot.
//!
//! - Inputs: the planner segment `t0` (s), `duration` T (s), `p_i[1..3]` (m), `v_i[1..3]` (m/s),
//!   `a_m[1..3]` (m/s²) (physics.md §5), and the measured joints `theta_m[1..3]` (rad),
//!   `dtheta_m[1..3]` (rad/s).
//! - Outputs at the communication point t (direct feedthrough): `tau[1..3]` (N·m) and
//!   `saturated` depend on every input; `P_d[1..3]` (m) and `theta_d[1..3]` (rad) depend on the
//!   segment inputs only.
//! - Periodic, Δ = 1/2000 s (physics.md §7); the master holds `tau` over the step.
//!
//! Output equations (physics.md §7, §3.3, F = 0), with the reference the segment at t
//! (τ = (t − t0)/T, §5): `(P_d, Ṗ_d, P̈_d) = segment(t)`, `θ_d = IK(P_d)`,
//! `θ̇_d = J⁻¹(θ_d) Ṗ_d`, `τ_ff = ID(P_d, Ṗ_d, P̈_d)` (0 when `feedforward` is false),
//! `tau = sat_{±tau_max}(τ_ff + K_p (θ_d − theta_m) + K_d (θ̇_d − dtheta_m))`,
//! `saturated` = some |τ_i| reached tau_max (a flag, not an error).
//! The robot model (H … r_b) has the names and defaults of delta_robot.
//! Errors: an unreachable or singular P_d, a segment duration ≤ 0, invalid gains or robot.

use fmu_kit::{
    Model, ModelError, ModelInfo, StateReader, StateWriter, Values, Variability, Variable,
    export_fmi2,
};
use fmu_support::robot;
use models::delta::Delta;
use models::joint_control::{JointCommand, JointController, JointGains};
use models::planner::Segment;
use nalgebra::Vector3;

// Value references 0..=10 are the robot parameters H … r_b (`fmu_support::robot`).
const K_P: u32 = 11;
const K_D: u32 = 12;
const TAU_MAX: u32 = 13;
const FEEDFORWARD: u32 = 14;
const T0: u32 = 15;
const DURATION: u32 = 16;
const P_I: [u32; 3] = [17, 18, 19];
const V_I: [u32; 3] = [20, 21, 22];
const A_M: [u32; 3] = [23, 24, 25];
const THETA_M: [u32; 3] = [26, 27, 28];
const DTHETA_M: [u32; 3] = [29, 30, 31];
const TAU: [u32; 3] = [32, 33, 34];
const P_D: [u32; 3] = [35, 36, 37];
const THETA_D: [u32; 3] = [38, 39, 40];
const SATURATED: u32 = 41;

#[rustfmt::skip]
const SEGMENT: &[&str] = &[
    "t0", "duration", "p_i[1]", "p_i[2]", "p_i[3]", "v_i[1]", "v_i[2]", "v_i[3]",
    "a_m[1]", "a_m[2]", "a_m[3]",
];
#[rustfmt::skip]
const ALL: &[&str] = &[
    "t0", "duration", "p_i[1]", "p_i[2]", "p_i[3]", "v_i[1]", "v_i[2]", "v_i[3]",
    "a_m[1]", "a_m[2]", "a_m[3]",
    "theta_m[1]", "theta_m[2]", "theta_m[3]", "dtheta_m[1]", "dtheta_m[2]", "dtheta_m[3]",
];

/// The controller: robot model, gains, the time of the current communication point and the
/// command computed there (no other memory: the torque hold is the master's).
#[derive(Clone, Debug)]
pub struct JointControl {
    delta: Delta,
    ctrl: JointController,
    t: f64,
    cmd: Option<JointCommand>,
}

/// A Real parameter with a start value, unit and description.
const fn param(name: &'static str, vr: u32, start: f64, unit: &'static str) -> Variable {
    Variable::real(name, vr).parameter().start(start).unit(unit)
}

/// A Real output computed at the communication point from `deps`.
const fn out(
    name: &'static str,
    vr: u32,
    unit: &'static str,
    deps: &'static [&'static str],
) -> Variable {
    Variable::real(name, vr)
        .output()
        .variability(Variability::Discrete)
        .unit(unit)
        .depends_on(deps)
}

impl Model for JointControl {
    const INFO: ModelInfo = ModelInfo::periodic(
        "joint_controller",
        "Delta joint controller at 2 kHz: computed-torque feed-forward + PD with saturation (physics.md §7).",
        1,
        2000,
    )
    .stop_time(1.0);

    #[rustfmt::skip]
    const VARIABLES: &'static [Variable] = fmu_support::variables![&robot::variables(0), &[
        param("K_p", K_P, 600.0, "N.m/rad").desc("Proportional gain (physics.md §7)"),
        param("K_d", K_D, 20.0, "N.m.s/rad").desc("Derivative gain"),
        param("tau_max", TAU_MAX, 40.0, "N.m").desc("Joint torque limit (saturation)"),
        Variable::boolean("feedforward", FEEDFORWARD).parameter().start_bool(true).desc("Computed-torque feed-forward on"),
        Variable::real("t0", T0).input().start(0.0).unit("s").desc("Segment start time"),
        Variable::real("duration", DURATION).input().start(1.0 / 120.0).unit("s").desc("Segment duration T (> 0)"),
        Variable::real("p_i[1]", P_I[0]).input().start(0.0).unit("m").desc("Segment initial position x"),
        Variable::real("p_i[2]", P_I[1]).input().start(0.0).unit("m").desc("Segment initial position y"),
        Variable::real("p_i[3]", P_I[2]).input().start(-0.75).unit("m").desc("Segment initial position z"),
        Variable::real("v_i[1]", V_I[0]).input().start(0.0).unit("m/s").desc("Segment initial velocity x"),
        Variable::real("v_i[2]", V_I[1]).input().start(0.0).unit("m/s").desc("Segment initial velocity y"),
        Variable::real("v_i[3]", V_I[2]).input().start(0.0).unit("m/s").desc("Segment initial velocity z"),
        Variable::real("a_m[1]", A_M[0]).input().start(0.0).unit("m/s2").desc("Segment peak acceleration x"),
        Variable::real("a_m[2]", A_M[1]).input().start(0.0).unit("m/s2").desc("Segment peak acceleration y"),
        Variable::real("a_m[3]", A_M[2]).input().start(0.0).unit("m/s2").desc("Segment peak acceleration z"),
        Variable::real("theta_m[1]", THETA_M[0]).input().start(0.27373707754004495).unit("rad").desc("Measured joint angle 1 (start: IK of home)"),
        Variable::real("theta_m[2]", THETA_M[1]).input().start(0.27373707754004495).unit("rad").desc("Measured joint angle 2"),
        Variable::real("theta_m[3]", THETA_M[2]).input().start(0.27373707754004495).unit("rad").desc("Measured joint angle 3"),
        Variable::real("dtheta_m[1]", DTHETA_M[0]).input().start(0.0).unit("rad/s").desc("Measured joint rate 1"),
        Variable::real("dtheta_m[2]", DTHETA_M[1]).input().start(0.0).unit("rad/s").desc("Measured joint rate 2"),
        Variable::real("dtheta_m[3]", DTHETA_M[2]).input().start(0.0).unit("rad/s").desc("Measured joint rate 3"),
        out("tau[1]", TAU[0], "N.m", ALL).desc("Joint torque command 1, held over the step"),
        out("tau[2]", TAU[1], "N.m", ALL).desc("Joint torque command 2"),
        out("tau[3]", TAU[2], "N.m", ALL).desc("Joint torque command 3"),
        out("P_d[1]", P_D[0], "m", SEGMENT).desc("Desired platform position x (segment at t)"),
        out("P_d[2]", P_D[1], "m", SEGMENT).desc("Desired platform position y"),
        out("P_d[3]", P_D[2], "m", SEGMENT).desc("Desired platform position z"),
        out("theta_d[1]", THETA_D[0], "rad", SEGMENT).desc("Desired joint angle 1 = IK(P_d)"),
        out("theta_d[2]", THETA_D[1], "rad", SEGMENT).desc("Desired joint angle 2"),
        out("theta_d[3]", THETA_D[2], "rad", SEGMENT).desc("Desired joint angle 3"),
        Variable::boolean("saturated", SATURATED).output().depends_on(ALL).desc("Some |tau_i| reached tau_max"),
    ]];

    fn new(v: &Values) -> Result<Self, ModelError> {
        let gains = JointGains {
            kp: v.real(K_P),
            kd: v.real(K_D),
            tau_max: v.real(TAU_MAX),
            feed_forward: v.boolean(FEEDFORWARD),
        };
        let ctrl = JointController::new(gains).map_err(|e| ModelError::new(e.to_string()))?;
        Ok(JointControl {
            delta: robot::delta(robot::params(v, 0))?,
            ctrl,
            t: 0.0,
            cmd: None,
        })
    }

    fn initialize(&mut self, _v: &Values, t0: f64) -> Result<(), ModelError> {
        self.t = t0;
        Ok(())
    }

    fn step(&mut self, _v: &Values, t: f64, h: f64) -> Result<(), ModelError> {
        self.t = t + h;
        self.cmd = None;
        Ok(())
    }

    fn outputs(&mut self, v: &Values) -> Result<(), ModelError> {
        let duration = v.real(DURATION);
        if duration <= 0.0 {
            return Err(ModelError::new(format!(
                "input duration must be > 0, but was {duration} s at t = {} s",
                self.t
            )));
        }
        let vec = |vrs| Vector3::from(v.reals(vrs));
        let (p_i, v_i, a_m) = (vec(P_I), vec(V_I), vec(A_M));
        let segment = Segment {
            t0: v.real(T0),
            duration,
            p_i,
            v_i,
            a_m,
        };
        let (theta, dtheta) = (vec(THETA_M), vec(DTHETA_M));
        let cmd = self
            .ctrl
            .evaluate(&self.delta, &segment, self.t, &theta, &dtheta);
        self.cmd = Some(cmd.map_err(|e| ModelError::new(e.to_string()))?);
        Ok(())
    }

    fn get_real(&self, vr: u32) -> Option<f64> {
        let cmd = self.cmd.as_ref()?;
        let pick = |vrs, x| fmu_support::pick(vr, vrs, x);
        pick(TAU, &cmd.tau)
            .or_else(|| pick(P_D, &cmd.reference.p))
            .or_else(|| pick(THETA_D, &cmd.theta_d))
    }

    fn get_boolean(&self, vr: u32) -> Option<bool> {
        (vr == SATURATED).then(|| self.cmd.as_ref().map(JointCommand::any_saturated))?
    }

    fn save_state(&self, w: &mut StateWriter) {
        w.f64(self.t);
    }

    fn load_state(&mut self, r: &mut StateReader<'_>) -> Result<(), ModelError> {
        self.t = r.f64()?;
        self.cmd = None;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn start_values_are_the_models_defaults() {
        let v = Values::from_starts(JointControl::VARIABLES);
        let m = JointControl::new(&v).expect("defaults are valid");
        assert_eq!(m.delta.params(), &models::delta::DeltaParams::default());
        assert_eq!(m.ctrl.gains(), &JointGains::default());
        let home = m.delta.ik(&m.delta.params().home).expect("home");
        assert_eq!(<[f64; 3]>::from(home), v.reals(THETA_M));
        assert_eq!(<[f64; 3]>::from(m.delta.params().home), v.reals(P_I));
    }
}

export_fmi2!(JointControl);
