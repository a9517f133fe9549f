//! visual_controller: position-based visual servoing with delay compensation (physics.md
//! §6.2–§6.5), on the delta robot.
//!
//! - Inputs at t_k: the frame the camera releases, `u`, `v`, `d` (px), `valid`, `t_capture` (s);
//!   the joint angles `theta[1..3]` at t_k (rad, from delta_robot, as `VcJointSource::Plant` in
//!   `models::closed_loop`); the planner reference `p_ref[1..3]` (m), `v_ref[1..3]` (m/s).
//! - Outputs at t_k (direct feedthrough): `p_f[1..3]` the planner target (m), `u_cmd[1..3]` the
//!   camera velocity command (m/s), `status` and `hold` depend on every input; `n` (λ = 1/(nT))
//!   and `e_hat[1..3]` (m, 0 without an estimate) on the frame and theta only.
//! - Periodic: `period` T (s, default 1/120), tick k at t_start + k T (`fmu_kit::TickClock`).
//!   `^W R_C` = diag(1, −1, −1); robot and camera parameters: names and defaults of their FMUs.
//!
//! Output equations: `models::visual_control::VisualController::step`, physics.md §6.2 (pose
//! buffer, frame position at t_capture), §6.3 (estimate predicted to t_k, `ê`, `u` with the
//! smallest admissible n), §6.4 (law 1, `p*(k+1) = p*(k) + T v*`), §6.5 (`p_f`, interface 0 or 1);
//! u = 0 when p_f leaves the workspace, is unreachable, singular or κ > kappa_max.
//! status: 0 waiting, 1 tracking, 2 scaled, 10 no estimate, 11 workspace, 12 unreachable,
//! 13 singular, 14 ill-conditioned (`VcStatus::code`). `latency` r (1..=15) is the camera's; the
//! compensation uses each frame's own age t_k − t_capture. Errors: period ≤ 0 and the ranges of
//! `VcConfig::validate`. FMU state: `VcState` (p*, estimator, ≤ 16 poses) and the outputs shown,
//! at most 712 bytes (the kit saves the start time and the tick count).

use fmu_kit::{Model, ModelError, ModelInfo, Value, Values, Variable, read};
use fmu_support::{camera, invalid as bad, robot, variable_name};
use models::camera::{CameraError, CameraParams, Frame, Measurement};
use models::delta::{Delta, DeltaParams};
use models::visual_control::{
    Law, PlannerInterface, VcConfig, VcError, VcInput, VcState, VcStatus, VelocityEstimator,
    VisualController, Workspace, count,
};

// Value references: 0..=10 robot H … r_b, 11..=13 eps_s … kappa_max, 30..=38 camera f … offset.
const EPS_S: u32 = 11;
const CAMERA: u32 = 30;
const MEAS: &[Variable] = &[U, V, D, VALID, T_CAPTURE, THETA];
const ALL: &[Variable] = &[U, V, D, VALID, T_CAPTURE, THETA, P_REF, V_REF];
fmu_kit::table! { SETTINGS {
    P_STAR = real("p_star", 14).vector(3).parameter().starts(&[0.0, 0.0, 0.35]).unit("m")
        .descs(&["Target ^C p* of the ball, camera frame x (initial, law 1)", "Target ^C p*, camera frame y", "Target ^C p*, camera frame z (depth)"]);
    LAW = integer("law", 17).parameter().start_int(0).desc("0 static (§6.3), 1 dynamic (§6.4)");
    V_STAR = real("v_star", 18).vector(3).parameter().start(0.0).unit("m/s")
        .descs(&["Relative target velocity ^C v* x (law 1)", "Relative target velocity ^C v* y", "Relative target velocity ^C v* z"]);
    N_MIN = integer("n_min", 21).parameter().start_int(1).desc("Smallest n of lambda = 1/(nT) (>= 1)");
    N_MAX = integer("n_max", 22).parameter().start_int(30).desc("Largest n (>= n_min)");
    V_MAX = real("v_max", 23).parameter().start(4.0).unit("m/s").desc("Velocity limit per axis for the n choice (> 0)");
    QDOT_MAX = real("qdot_max", 24).parameter().start(25.0).unit("rad/s").desc("Joint speed limit for the n choice (> 0)");
    LATENCY = integer("latency", 25).parameter().start_int(2).desc("Camera latency r in frames (1..=15)");
    ESTIMATOR = integer("estimator", 26).parameter().start_int(0).desc("Ball velocity: 0 first difference, 1 alpha-beta filter");
    ALPHA = real("alpha", 27).parameter().start(0.5).unit("1").desc("Alpha-beta position gain, (0, 1]");
    BETA = real("beta", 28).parameter().start(0.1).unit("1").desc("Alpha-beta velocity gain, (0, 2)");
    INTERFACE = integer("interface", 29).parameter().start_int(0).desc("p_f: 0 p_ref + (T/2)(v_ref + u) (§6.5), 1 p_ref + T u");
}}
fmu_kit::table! { PORTS {
    WORKSPACE = boolean("workspace", 39).parameter().start_bool(true)
        .desc("Hold when p_f leaves the workspace cylinder (else reachability only)");
    WS_RADIUS = real("workspace_radius", 40).parameter().start(0.30).unit("m").desc("Workspace cylinder radius (physics.md §2.1)");
    WS_Z_MIN = real("workspace_z_min", 41).parameter().start(-0.95).unit("m").desc("Workspace lowest z");
    WS_Z_MAX = real("workspace_z_max", 42).parameter().start(-0.55).unit("m").desc("Workspace highest z");
    PERIOD = real("period", 69).parameter().start(1.0 / 120.0).unit("s")
        .desc("Visual period T (> 0); it samples on this clock whatever the communication step");
    U = real("u", 43).input().start(0.0).unit("px").desc("Released frame: column of the ball centre");
    V = real("v", 44).input().start(0.0).unit("px").desc("Released frame: row of the ball centre");
    D = real("d", 45).input().start(0.0).unit("px").desc("Released frame: apparent diameter");
    VALID = boolean("valid", 46).input().start_bool(false).desc("Released frame is valid");
    T_CAPTURE = real("t_capture", 47).input().start(0.0).unit("s").desc("Capture time of the released frame");
    THETA = real("theta", 48).vector(3).input().start(THETA_HOME).unit("rad")
        .descs(&["Joint angle 1 at t_k (start: IK of home)", "Joint angle 2 at t_k", "Joint angle 3 at t_k"]);
    P_REF = real("p_ref", 51).vector(3).input().starts(&[0.0, 0.0, -0.75]).unit("m").desc("Planner reference position {x} at t_k");
    V_REF = real("v_ref", 54).vector(3).input().start(0.0).unit("m/s").desc("Planner reference velocity {x} at t_k");
    P_F = real("p_f", 57).vector(3).sampled().depends_on(ALL).unit("m").desc("Planner target {x}");
    U_CMD = real("u_cmd", 60).vector(3).sampled().depends_on(ALL).unit("m/s").desc("Camera velocity command {x}");
    N = integer("n", 63).output().depends_on(MEAS).desc("n of lambda = 1/(nT) (0 without an estimate)");
    STATUS = integer("status", 64).output().depends_on(ALL)
        .desc("0 waiting, 1 tracking, 2 scaled, 10-14 hold (no estimate, workspace, unreachable, singular, ill-conditioned)");
    E_HAT = real("e_hat", 65).vector(3).sampled().depends_on(MEAS).unit("m")
        .descs(&["Delay-compensated error x, camera frame (0 without an estimate)", "Delay-compensated error y", "Delay-compensated error z"]);
    HOLD = boolean("hold", 68).output().depends_on(ALL).desc("u = 0 this tick (status >= 10)");
}}

/// θ_i = IK(home) of the default robot (physics.md §2.1), the start of the theta inputs.
const THETA_HOME: f64 = 0.27373707754004495;

/// The robot model, the controller state before the current point, what it shows.
#[derive(Clone, Debug)]
pub struct VisualControllerFmu {
    delta: Delta,
    vc: VisualController,
    v_star: V3,
    out: Option<Shown>,
}

/// What the FMU shows of a tick's `VcOutput`: p_f, u_cmd, e_hat (0 if none), n, status code.
type Shown = (V3, V3, V3, u32, i32);

/// A rejected setting named as in the variable table; any other error as is.
fn vc_error(e: VcError) -> ModelError {
    match e {
        VcError::BadConfig { name, value, why } => bad(variable_name(name), value, why),
        VcError::Camera {
            source: e @ CameraError::BadParameter { .. },
            ..
        } => camera::error(e),
        other => ModelError::new(other.to_string()),
    }
}

/// The settings of the table (physics.md §2.1, §6.2–§6.5), errors named by `models`.
fn settings(v: &Values) -> Result<(DeltaParams, VcConfig), VcError> {
    let robot = robot::with_thresholds(robot::params(v, 0), v, EPS_S);
    let latency = count("latency", v.integer(LATENCY), 1..=15, "in 1..=15")?;
    let [alpha, beta] = v.reals([ALPHA.vr, BETA.vr]);
    let config = VcConfig {
        law: Law::from_code(v.integer(LAW))?,
        estimator: VelocityEstimator::from_code(v.integer(ESTIMATOR), alpha, beta)?,
        interface: PlannerInterface::from_code(v.integer(INTERFACE))?,
        n_min: count("n_min", v.integer(N_MIN), 0..=u32::MAX, ">= 1")?,
        n_max: count("n_max", v.integer(N_MAX), 0..=u32::MAX, ">= 1")?,
        p_star: v.vector(P_STAR),
        v_max: v.real(V_MAX),
        qdot_max: v.real(QDOT_MAX),
        camera: CameraParams {
            latency,
            ..camera::params(v, CAMERA)
        },
        workspace: v.boolean(WORKSPACE).then_some(Workspace {
            radius: v.real(WS_RADIUS),
            z_min: v.real(WS_Z_MIN),
            z_max: v.real(WS_Z_MAX),
        }),
        period: v.real(PERIOD),
    };
    Ok((robot, config))
}

impl VisualControllerFmu {
    /// The tick at t with the current inputs, from the state before t (physics.md §6.3–§6.5).
    fn tick(&self, v: &Values, t: f64) -> Result<(VisualController, Shown), ModelError> {
        let [u, vv, d, t_capture] = v.reals([U.vr, V.vr, D.vr, T_CAPTURE.vr]);
        let valid = v.boolean(VALID);
        let input = VcInput {
            t,
            frame: Some(Frame {
                index: 0,
                t_capture,
                measurement: Measurement { u, v: vv, d, valid },
            }),
            theta: v.vector(THETA),
            p_ref: v.vector(P_REF),
            v_ref: v.vector(V_REF),
            v_star: self.v_star,
        };
        let mut vc = self.vc.clone();
        let o = vc.step(&self.delta, &input).map_err(vc_error)?;
        let e_hat = o.e_hat.unwrap_or_default();
        Ok((vc, (o.p_f, o.u, e_hat, o.n, o.status.code())))
    }
}

impl Model for VisualControllerFmu {
    const INFO: ModelInfo = ModelInfo::periodic(
        "visual_controller",
        "Static/dynamic position-based visual controller with delay compensation (physics.md §6.3-§6.5).",
        1,
        120,
    )
    .stop_time(1.0)
    .period_parameter("period");

    const VARIABLES: &'static [Variable] = fmu_kit::variables![
        &robot::variables(0),
        &robot::singularity_variables(EPS_S),
        SETTINGS,
        &camera::variables(CAMERA),
        PORTS,
    ];

    /// The controller's state and the outputs shown.
    type State = (SavedState, Option<Shown>);

    fn new(v: &Values) -> Result<Self, ModelError> {
        let (robot, config) = settings(v).map_err(vc_error)?;
        Ok(VisualControllerFmu {
            delta: robot::delta(robot)?,
            vc: VisualController::new(config).map_err(vc_error)?,
            v_star: v.vector(V_STAR),
            out: None,
        })
    }

    fn outputs(&mut self, v: &Values, t: f64) -> Result<(), ModelError> {
        // The frame the last tick consumed, again (a Jacobi master reads right after a step).
        if self.out.is_some() && v.boolean(VALID) && self.vc.is_last_frame(v.real(T_CAPTURE)) {
            return Ok(());
        }
        match self.tick(v, t) {
            Ok((_, out)) => self.out = Some(out),
            // Inputs that give no tick yet: fmi2DoStep reports the error if they stay.
            Err(_) if self.out.is_some() => {}
            Err(e) => return Err(e),
        }
        Ok(())
    }

    fn step(&mut self, v: &Values, t: f64, _: f64) -> Result<(), ModelError> {
        let (vc, out) = self.tick(v, t)?;
        self.vc = vc;
        // Shown at t + h until new inputs give a new tick (see `outputs`).
        self.out = Some(out);
        Ok(())
    }

    fn get(&self, vr: u32) -> Option<Value> {
        let (p_f, u, e_hat, n, status) = self.out?;
        read!(vr;
            P_F => p_f,
            U_CMD => u,
            N => i32::try_from(n).ok(),
            STATUS => status,
            E_HAT => e_hat,
            HOLD => matches!(VcStatus::from_code(status), Some(VcStatus::Hold(_))),
        )
    }

    fn state(&self) -> Self::State {
        (SavedState(self.vc.state()), self.out)
    }

    fn restore(&mut self, (state, out): Self::State) -> Result<(), ModelError> {
        self.vc.restore(&state.0).map_err(vc_error)?;
        if let Some((.., code)) = out
            && VcStatus::from_code(code).is_none()
        {
            return Err(format!("serialized FMU state: bad status {code}").into());
        }
        self.out = out;
        Ok(())
    }
}

fmu_kit::persist_fields! {
    /// `VcState` (physics.md §6.2–§6.4): p*, the last frame (t, p), the estimate (p̂, v̂), the
    /// poses (t, ^W p_C), started.
    pub SavedState(VcState) { p_star, last_frame, estimate, poses, started }
}
type V3 = nalgebra::Vector3<f64>;

#[cfg(test)]
#[path = "tests.rs"]
mod tests;
