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

use fmu_kit::{Model, ModelError, ModelInfo, Value, Values, Variable, read};
use fmu_support::robot;
use models::delta::Delta;
use models::joint_control::{JointCommand, JointController, JointGains};
use models::planner::Segment;

/// θ_i = IK(home) of the default robot (physics.md §2.1), the start of the theta_m inputs.
const THETA_HOME: f64 = 0.27373707754004495;
const SEGMENT: &[Variable] = &[T0, DURATION, P_I, V_I, A_M];
const ALL: &[Variable] = &[T0, DURATION, P_I, V_I, A_M, THETA_M, DTHETA_M];

// Value references 0..=10 are the robot parameters H … r_b (`fmu_support::robot`).
fmu_kit::table! { TABLE {
    K_P = real("K_p", 11).parameter().start(600.0).unit("N.m/rad").desc("Proportional gain (physics.md §7)");
    K_D = real("K_d", 12).parameter().start(20.0).unit("N.m.s/rad").desc("Derivative gain");
    TAU_MAX = real("tau_max", 13).parameter().start(40.0).unit("N.m").desc("Joint torque limit (saturation)");
    FEEDFORWARD = boolean("feedforward", 14).parameter().start_bool(true).desc("Computed-torque feed-forward on");
    T0 = real("t0", 15).input().start(0.0).unit("s").desc("Segment start time");
    DURATION = real("duration", 16).input().start(1.0 / 120.0).zero_is_unset().unit("s").desc("Segment duration T (> 0)");
    P_I = real("p_i", 17).vector(3).input().starts(&[0.0, 0.0, -0.75]).unit("m").desc("Segment initial position {x}");
    V_I = real("v_i", 20).vector(3).input().start(0.0).unit("m/s").desc("Segment initial velocity {x}");
    A_M = real("a_m", 23).vector(3).input().start(0.0).unit("m/s2").desc("Segment peak acceleration {x}");
    THETA_M = real("theta_m", 26).vector(3).input().start(THETA_HOME).unit("rad")
        .descs(&["Measured joint angle 1 (start: IK of home)", "Measured joint angle 2", "Measured joint angle 3"]);
    DTHETA_M = real("dtheta_m", 29).vector(3).input().start(0.0).unit("rad/s").desc("Measured joint rate {i}");
    TAU = real("tau", 32).vector(3).sampled().unit("N.m").depends_on(ALL)
        .descs(&["Joint torque command 1, held over the step", "Joint torque command 2", "Joint torque command 3"]);
    P_D = real("P_d", 35).vector(3).sampled().unit("m").depends_on(SEGMENT)
        .descs(&["Desired platform position x (segment at t)", "Desired platform position y", "Desired platform position z"]);
    THETA_D = real("theta_d", 38).vector(3).sampled().unit("rad").depends_on(SEGMENT)
        .descs(&["Desired joint angle 1 = IK(P_d)", "Desired joint angle 2", "Desired joint angle 3"]);
    SATURATED = boolean("saturated", 41).output().depends_on(ALL).desc("Some |tau_i| reached tau_max");
}}

/// The controller: robot model, gains, the time of the current communication point and the
/// command computed there (no other memory: the torque hold is the master's).
#[derive(Clone, Debug)]
pub struct JointControl {
    delta: Delta,
    ctrl: JointController,
    t: f64,
    cmd: Option<JointCommand>,
}

impl Model for JointControl {
    const INFO: ModelInfo = ModelInfo::periodic(
        "joint_controller",
        "Delta joint controller at 2 kHz: computed-torque feed-forward + PD with saturation (physics.md §7).",
        1,
        2000,
    )
    .stop_time(1.0);

    const VARIABLES: &'static [Variable] = fmu_kit::variables![&robot::variables(0), TABLE];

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

    fn outputs(&mut self, v: &Values, _: f64) -> Result<(), ModelError> {
        let duration = v.real(DURATION);
        if duration <= 0.0 {
            return Err(ModelError::new(format!(
                "input duration must be > 0, but was {duration} s at t = {} s",
                self.t
            )));
        }
        let segment = Segment {
            t0: v.real(T0),
            duration,
            p_i: v.vector(P_I),
            v_i: v.vector(V_I),
            a_m: v.vector(A_M),
        };
        let (theta, dtheta) = (v.vector(THETA_M), v.vector(DTHETA_M));
        let cmd = self
            .ctrl
            .evaluate(&self.delta, &segment, self.t, &theta, &dtheta);
        self.cmd = Some(cmd.map_err(|e| ModelError::new(e.to_string()))?);
        Ok(())
    }

    fn get(&self, vr: u32) -> Option<Value> {
        let cmd = self.cmd.as_ref()?;
        read!(vr;
            TAU => cmd.tau,
            P_D => cmd.reference.p,
            THETA_D => cmd.theta_d,
            SATURATED => cmd.any_saturated(),
        )
    }

    // The command is recomputed at the restored time.
    fmu_kit::state!(t: f64; |m: &mut Self| m.cmd = None);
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
        assert_eq!(home, v.vector::<3>(THETA_M));
        assert_eq!(m.delta.params().home, v.vector::<3>(P_I));
    }
}
