//! visual_controller: position-based visual servoing with delay compensation (physics.md
//! §6.2–§6.5), on the delta robot.
//!
//! - Inputs at t_k: the frame the camera releases, `u`, `v`, `d` (px), `valid`, `t_capture` (s);
//!   the joint angles `theta[1..3]` at t_k (rad, wired from delta_robot's theta, as
//!   `VcJointSource::Plant` in `models::closed_loop`); the planner reference at t_k,
//!   `p_ref[1..3]` (m), `v_ref[1..3]` (m/s).
//! - Outputs at t_k (direct feedthrough): `p_f[1..3]` the planner target (m), `u_cmd[1..3]` the
//!   camera velocity command (m/s), `status` (code below) and `hold` depend on every input;
//!   `n` (λ = 1/(nT)) and `e_hat[1..3]` (m, 0 without an estimate) on the frame and theta only.
//! - Periodic: `period` T (s, default 1/120; its own tick clock; any communication step, fmu-kit). `^W R_C` = diag(1, −1, −1); the robot (H … r_b, eps_s, eps_N,
//!   kappa_max) and the camera (f … offset) have the names and defaults of delta_robot and camera.
//!
//! Output equations (`models::visual_control::VisualController::step`): `^W p_C(t_k) = FK(θ) +
//! offset` joins a pose buffer; the frame's world position uses the pose at t_capture;
//! `v̂` by first difference (estimator 0) or α–β (1); `p̂_pred = p̂ + (t_k − t_capture) v̂`,
//! `ê = p*(k) − ^C R_W (p̂_pred − ^W p_C(t_k))`, `u = v̂ − ^W R_C (ê/(nT) + v*)` with the smallest
//! admissible n in [n_min, n_max] (§6.3); `p_f = p_ref + (T/2)(v_ref + u)` (interface 0, §6.5) or
//! `p_ref + T u` (1); u = 0 when p_f leaves the workspace, is unreachable, singular or κ > kappa_max.
//! Update: the pose buffer, the estimator and (law 1) `p*(k+1) = p*(k) + T v*` advance.
//! status: 0 waiting, 1 tracking, 2 scaled, 10 no estimate, 11 workspace, 12 unreachable,
//! 13 singular, 14 ill-conditioned (`VcStatus::code`). `latency` r (1..=15, the pose buffer) is the
//! camera's; the compensation uses each frame's own age t_k − t_capture, rT in the loop.
//! Tick k is at t_k = t_start + k T, tick k of `fmu_support::TickClock` (t_start + (k p)/q with
//! T = p/q, rounded once as the master's rational clock is; k·T when T has no such fraction).
//! Errors: period ≤ 0, and the ranges of `models::visual_control::VcConfig::validate`.
//! Outputs read with inputs that give no tick (the frame of the previous tick again, as an
//! importer sees that reads right after fmi2DoStep) stay those of the last tick computed.
//! FMU state (bounded, no history): the start time, the tick count, the controller's
//! `models::visual_control::VcState` (target p*, estimator, the at most 16 poses of the pose
//! buffer, physics.md §6.2–§6.4) and the last outputs; at most 835 bytes for any run length.

use fmu_kit::{
    Model, ModelError, ModelInfo, StateReader, StateWriter, Values, Variability, Variable,
    export_fmi2,
};
use fmu_support::{TickClock, camera, invalid as bad, pick, robot, variable_name};
use models::camera::{CameraError, CameraParams, Frame, Measurement};
use models::delta::{Delta, DeltaParams};
use models::visual_control::{
    Law, POSE_BUFFER_LEN, PlannerInterface, VcConfig, VcError, VcInput, VcOutput, VcState,
    VcStatus, VelocityEstimator, VisualController, Workspace,
};
use nalgebra::Vector3;

// Value references 0..=10 are the robot parameters H … r_b (`fmu_support::robot`).
const EPS_S: u32 = 11; // eps_s, eps_N, kappa_max
const P_STAR: [u32; 3] = [14, 15, 16];
const LAW: u32 = 17;
const V_STAR: [u32; 3] = [18, 19, 20];
const N_MIN: u32 = 21;
const N_MAX: u32 = 22;
const V_MAX: u32 = 23;
const QDOT_MAX: u32 = 24;
const LATENCY: u32 = 25;
const ESTIMATOR: u32 = 26;
const ALPHA: u32 = 27;
const BETA: u32 = 28;
const INTERFACE: u32 = 29;
const CAMERA: u32 = 30; // 30..=38: f … offset[3] (`fmu_support::camera`)
const WORKSPACE: u32 = 39;
const WS: [u32; 3] = [40, 41, 42];
const U: u32 = 43;
const V: u32 = 44;
const D: u32 = 45;
const VALID: u32 = 46;
const T_CAPTURE: u32 = 47;
const THETA: [u32; 3] = [48, 49, 50];
const P_REF: [u32; 3] = [51, 52, 53];
const V_REF: [u32; 3] = [54, 55, 56];
const P_F: [u32; 3] = [57, 58, 59];
const U_CMD: [u32; 3] = [60, 61, 62];
const N: u32 = 63;
const STATUS: u32 = 64;
const E_HAT: [u32; 3] = [65, 66, 67];
const HOLD: u32 = 68;
const PERIOD: u32 = 69;

const MEAS: &[&str] = &[
    "u",
    "v",
    "d",
    "valid",
    "t_capture",
    "theta[1]",
    "theta[2]",
    "theta[3]",
];
const ALL: &[&str] = &[
    "u",
    "v",
    "d",
    "valid",
    "t_capture",
    "theta[1]",
    "theta[2]",
    "theta[3]",
    "p_ref[1]",
    "p_ref[2]",
    "p_ref[3]",
    "v_ref[1]",
    "v_ref[2]",
    "v_ref[3]",
];
/// θ_i = IK(home) of the default robot (physics.md §2.1), the start of the theta inputs.
const THETA_HOME: f64 = 0.27373707754004495;

/// The controller: robot model, controller state before the current point, ticks so far.
#[derive(Clone, Debug)]
pub struct VisualControllerFmu {
    delta: Delta,
    vc: VisualController,
    v_star: Vector3<f64>,
    /// The time of tick n (the current point is tick `ticks`).
    clock: TickClock,
    /// Visual ticks stepped since `clock.t_start`.
    ticks: u64,
    out: Option<VcOutput>,
}

fn vec3(v: &Values, vrs: [u32; 3]) -> Vector3<f64> {
    Vector3::from(v.reals(vrs))
}

/// An Integer option: `choices[value]`, or an error listing the meanings.
fn choose<T: Copy>(
    v: &Values,
    vr: u32,
    var: &str,
    choices: &[T],
    meaning: &str,
) -> Result<T, ModelError> {
    let i = v.integer(vr);
    usize::try_from(i)
        .ok()
        .and_then(|i| choices.get(i).copied())
        .ok_or_else(|| bad(var, i, meaning))
}

fn renamed(name: &str) -> &str {
    match name {
        "workspace" => "workspace_radius, workspace_z_min < workspace_z_max",
        _ => variable_name(name),
    }
}

fn vc_error(e: VcError) -> ModelError {
    match e {
        VcError::BadConfig { name, value, why } => bad(renamed(name), value, why),
        VcError::Camera {
            source: CameraError::BadParameter { name, value, why },
            ..
        } => bad(renamed(name), value, why),
        other => ModelError::new(other.to_string()),
    }
}

/// The settings of the table (physics.md §2.1, §6.2–§6.5).
fn settings(v: &Values) -> Result<(DeltaParams, VcConfig), ModelError> {
    let robot = robot::with_thresholds(robot::params(v, 0), v, EPS_S);
    let r = v.integer(LATENCY);
    let latency = usize::try_from(r)
        .ok()
        .filter(|r| (1..=15).contains(r))
        .ok_or_else(|| bad("latency", r, "in 1..=15"))?;
    let [n_min, n_max] = [(N_MIN, "n_min"), (N_MAX, "n_max")]
        .map(|(vr, var)| u32::try_from(v.integer(vr)).map_err(|_| bad(var, v.integer(vr), ">= 1")));
    let estimator = [
        VelocityEstimator::FirstDifference,
        VelocityEstimator::AlphaBeta {
            alpha: v.real(ALPHA),
            beta: v.real(BETA),
        },
    ];
    let [radius, z_min, z_max] = v.reals(WS);
    let config = VcConfig {
        law: choose(
            v,
            LAW,
            "law",
            &[Law::Static, Law::Dynamic],
            "0 (static) or 1 (dynamic)",
        )?,
        p_star: vec3(v, P_STAR),
        n_min: n_min?,
        n_max: n_max?,
        v_max: v.real(V_MAX),
        qdot_max: v.real(QDOT_MAX),
        estimator: choose(
            v,
            ESTIMATOR,
            "estimator",
            &estimator,
            "0 (first difference) or 1 (alpha-beta)",
        )?,
        interface: choose(
            v,
            INTERFACE,
            "interface",
            &[PlannerInterface::HalfSum, PlannerInterface::Literal],
            "0 (half-sum) or 1 (literal)",
        )?,
        camera: CameraParams {
            latency,
            ..camera::params(v, CAMERA)
        },
        workspace: v.boolean(WORKSPACE).then_some(Workspace {
            radius,
            z_min,
            z_max,
        }),
        period: v.real(PERIOD),
    };
    Ok((robot, config))
}

impl VisualControllerFmu {
    /// The tick at t with the current inputs, from the state before t (physics.md §6.3–§6.5).
    fn tick(
        &self,
        v: &Values,
        t: f64,
    ) -> Result<(VisualController, VcInput, VcOutput), ModelError> {
        let [u, vv, d, t_capture] = v.reals([U, V, D, T_CAPTURE]);
        let measurement = Measurement {
            u,
            v: vv,
            d,
            valid: v.boolean(VALID),
        };
        let input = VcInput {
            t,
            frame: Some(Frame {
                index: 0,
                t_capture,
                measurement,
            }),
            theta: vec3(v, THETA),
            p_ref: vec3(v, P_REF),
            v_ref: vec3(v, V_REF),
            v_star: self.v_star,
        };
        let mut vc = self.vc.clone();
        let out = vc.step(&self.delta, &input).map_err(vc_error)?;
        Ok((vc, input, out))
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

    #[rustfmt::skip]
    const VARIABLES: &'static [Variable] = fmu_support::variables![
        &robot::variables(0), &robot::singularity_variables(EPS_S), &[
        Variable::real("p_star[1]", P_STAR[0]).parameter().start(0.0).unit("m").desc("Target ^C p* of the ball, camera frame x (initial, law 1)"),
        Variable::real("p_star[2]", P_STAR[1]).parameter().start(0.0).unit("m").desc("Target ^C p*, camera frame y"),
        Variable::real("p_star[3]", P_STAR[2]).parameter().start(0.35).unit("m").desc("Target ^C p*, camera frame z (depth)"),
        Variable::integer("law", LAW).parameter().start_int(0).desc("0 static (§6.3), 1 dynamic (§6.4)"),
        Variable::real("v_star[1]", V_STAR[0]).parameter().start(0.0).unit("m/s").desc("Relative target velocity ^C v* x (law 1)"),
        Variable::real("v_star[2]", V_STAR[1]).parameter().start(0.0).unit("m/s").desc("Relative target velocity ^C v* y"),
        Variable::real("v_star[3]", V_STAR[2]).parameter().start(0.0).unit("m/s").desc("Relative target velocity ^C v* z"),
        Variable::integer("n_min", N_MIN).parameter().start_int(1).desc("Smallest n of lambda = 1/(nT) (>= 1)"),
        Variable::integer("n_max", N_MAX).parameter().start_int(30).desc("Largest n (>= n_min)"),
        Variable::real("v_max", V_MAX).parameter().start(4.0).unit("m/s").desc("Velocity limit per axis for the n choice (> 0)"),
        Variable::real("qdot_max", QDOT_MAX).parameter().start(25.0).unit("rad/s").desc("Joint speed limit for the n choice (> 0)"),
        Variable::integer("latency", LATENCY).parameter().start_int(2).desc("Camera latency r in frames (1..=15)"),
        Variable::integer("estimator", ESTIMATOR).parameter().start_int(0).desc("Ball velocity: 0 first difference, 1 alpha-beta filter"),
        Variable::real("alpha", ALPHA).parameter().start(0.5).unit("1").desc("Alpha-beta position gain, (0, 1]"),
        Variable::real("beta", BETA).parameter().start(0.1).unit("1").desc("Alpha-beta velocity gain, (0, 2)"),
        Variable::integer("interface", INTERFACE).parameter().start_int(0).desc("p_f: 0 p_ref + (T/2)(v_ref + u) (§6.5), 1 p_ref + T u"),
    ], &camera::variables(CAMERA), &[
        Variable::boolean("workspace", WORKSPACE).parameter().start_bool(true).desc("Hold when p_f leaves the workspace cylinder (else reachability only)"),
        Variable::real("workspace_radius", WS[0]).parameter().start(0.30).unit("m").desc("Workspace cylinder radius (physics.md §2.1)"),
        Variable::real("workspace_z_min", WS[1]).parameter().start(-0.95).unit("m").desc("Workspace lowest z"),
        Variable::real("workspace_z_max", WS[2]).parameter().start(-0.55).unit("m").desc("Workspace highest z"),
        Variable::real("period", PERIOD).parameter().start(1.0 / 120.0).unit("s").desc("Visual period T (> 0); it samples on this clock whatever the communication step"),
        Variable::real("u", U).input().start(0.0).unit("px").desc("Released frame: column of the ball centre"),
        Variable::real("v", V).input().start(0.0).unit("px").desc("Released frame: row of the ball centre"),
        Variable::real("d", D).input().start(0.0).unit("px").desc("Released frame: apparent diameter"),
        Variable::boolean("valid", VALID).input().start_bool(false).desc("Released frame is valid"),
        Variable::real("t_capture", T_CAPTURE).input().start(0.0).unit("s").desc("Capture time of the released frame"),
        Variable::real("theta[1]", THETA[0]).input().start(THETA_HOME).unit("rad").desc("Joint angle 1 at t_k (start: IK of home)"),
        Variable::real("theta[2]", THETA[1]).input().start(THETA_HOME).unit("rad").desc("Joint angle 2 at t_k"),
        Variable::real("theta[3]", THETA[2]).input().start(THETA_HOME).unit("rad").desc("Joint angle 3 at t_k"),
        Variable::real("p_ref[1]", P_REF[0]).input().start(0.0).unit("m").desc("Planner reference position x at t_k"),
        Variable::real("p_ref[2]", P_REF[1]).input().start(0.0).unit("m").desc("Planner reference position y at t_k"),
        Variable::real("p_ref[3]", P_REF[2]).input().start(-0.75).unit("m").desc("Planner reference position z at t_k"),
        Variable::real("v_ref[1]", V_REF[0]).input().start(0.0).unit("m/s").desc("Planner reference velocity x at t_k"),
        Variable::real("v_ref[2]", V_REF[1]).input().start(0.0).unit("m/s").desc("Planner reference velocity y at t_k"),
        Variable::real("v_ref[3]", V_REF[2]).input().start(0.0).unit("m/s").desc("Planner reference velocity z at t_k"),
        Variable::real("p_f[1]", P_F[0]).output().depends_on(ALL).variability(Variability::Discrete).unit("m").desc("Planner target x"),
        Variable::real("p_f[2]", P_F[1]).output().depends_on(ALL).variability(Variability::Discrete).unit("m").desc("Planner target y"),
        Variable::real("p_f[3]", P_F[2]).output().depends_on(ALL).variability(Variability::Discrete).unit("m").desc("Planner target z"),
        Variable::real("u_cmd[1]", U_CMD[0]).output().depends_on(ALL).variability(Variability::Discrete).unit("m/s").desc("Camera velocity command x"),
        Variable::real("u_cmd[2]", U_CMD[1]).output().depends_on(ALL).variability(Variability::Discrete).unit("m/s").desc("Camera velocity command y"),
        Variable::real("u_cmd[3]", U_CMD[2]).output().depends_on(ALL).variability(Variability::Discrete).unit("m/s").desc("Camera velocity command z"),
        Variable::integer("n", N).output().depends_on(MEAS).desc("n of lambda = 1/(nT) (0 without an estimate)"),
        Variable::integer("status", STATUS).output().depends_on(ALL).desc("0 waiting, 1 tracking, 2 scaled, 10-14 hold (no estimate, workspace, unreachable, singular, ill-conditioned)"),
        Variable::real("e_hat[1]", E_HAT[0]).output().depends_on(MEAS).variability(Variability::Discrete).unit("m").desc("Delay-compensated error x, camera frame (0 without an estimate)"),
        Variable::real("e_hat[2]", E_HAT[1]).output().depends_on(MEAS).variability(Variability::Discrete).unit("m").desc("Delay-compensated error y"),
        Variable::real("e_hat[3]", E_HAT[2]).output().depends_on(MEAS).variability(Variability::Discrete).unit("m").desc("Delay-compensated error z"),
        Variable::boolean("hold", HOLD).output().depends_on(ALL).desc("u = 0 this tick (status >= 10)"),
    ]];

    fn new(v: &Values) -> Result<Self, ModelError> {
        let clock = TickClock::new(fmu_support::period(v, PERIOD)?);
        let (robot, config) = settings(v)?;
        let delta = robot::delta(robot)?;
        let vc = VisualController::new(config).map_err(vc_error)?;
        let v_star = vec3(v, V_STAR);
        Ok(VisualControllerFmu {
            delta,
            vc,
            v_star,
            clock,
            ticks: 0,
            out: None,
        })
    }

    fn initialize(&mut self, _: &Values, t0: f64) -> Result<(), ModelError> {
        self.clock.t_start = t0;
        Ok(())
    }

    fn outputs(&mut self, v: &Values) -> Result<(), ModelError> {
        // The frame the last tick consumed, again (a Jacobi master reads right after
        // fmi2DoStep, before it sets new inputs): those are still that tick's outputs.
        if self.out.is_some() && v.boolean(VALID) && self.vc.is_last_frame(v.real(T_CAPTURE)) {
            return Ok(());
        }
        // The master's time k/R of this point exactly: n p/q is rounded once, as k/R is.
        match self.tick(v, self.clock.time(self.ticks)) {
            Ok((_, _, out)) => self.out = Some(out),
            // Inputs that give no tick yet (the last frame again, read right after a step):
            // keep the last outputs; fmi2DoStep reports the error if the inputs keep it.
            Err(_) if self.out.is_some() => {}
            Err(e) => return Err(e),
        }
        Ok(())
    }

    fn step(&mut self, v: &Values, t: f64, _: f64) -> Result<(), ModelError> {
        let (vc, _, out) = self.tick(v, t)?;
        self.vc = vc;
        // The last tick computed: what reads at t + h show until new inputs give a new tick
        // (a Jacobi master reads before it sets them; the frame is then the consumed one).
        self.out = Some(out);
        self.ticks += 1;
        Ok(())
    }

    fn get_real(&self, vr: u32) -> Option<f64> {
        let out = self.out.as_ref()?;
        let e_hat = out.e_hat.unwrap_or_default();
        pick(vr, P_F, &out.p_f)
            .or_else(|| pick(vr, U_CMD, &out.u))
            .or_else(|| pick(vr, E_HAT, &e_hat))
    }

    fn get_integer(&self, vr: u32) -> Option<i32> {
        let out = self.out.as_ref()?;
        match vr {
            N => i32::try_from(out.n).ok(),
            STATUS => Some(out.status.code()),
            _ => None,
        }
    }

    fn get_boolean(&self, vr: u32) -> Option<bool> {
        let out = self.out.as_ref()?;
        (vr == HOLD).then_some(matches!(out.status, VcStatus::Hold(_)))
    }

    fn period(&self) -> Option<f64> {
        Some(self.vc.config().period)
    }

    fn save_state(&self, w: &mut StateWriter) {
        w.f64(self.clock.t_start);
        w.u64(self.ticks);
        state_to(w, &self.vc.state());
        w.bool(self.out.is_some());
        if let Some(out) = &self.out {
            output_to(w, out);
        }
    }

    fn load_state(&mut self, r: &mut StateReader<'_>) -> Result<(), ModelError> {
        self.clock.t_start = r.f64()?;
        self.ticks = r.u64()?;
        let state = state_from(r)?;
        self.vc.restore(&state).map_err(vc_error)?;
        self.out = if r.bool()? {
            Some(output_from(r)?)
        } else {
            None
        };
        Ok(())
    }
}

fn vec_to(w: &mut StateWriter, x: &Vector3<f64>) {
    x.iter().for_each(|&x| w.f64(x));
}

fn vec_from(r: &mut StateReader<'_>) -> Result<Vector3<f64>, ModelError> {
    Ok(Vector3::new(r.f64()?, r.f64()?, r.f64()?))
}

/// A present flag, then the value if present.
fn opt_to<T>(w: &mut StateWriter, x: &Option<T>, put: impl Fn(&mut StateWriter, &T)) {
    w.bool(x.is_some());
    if let Some(x) = x {
        put(w, x);
    }
}

fn opt_from<T>(
    r: &mut StateReader<'_>,
    get: impl Fn(&mut StateReader<'_>) -> Result<T, ModelError>,
) -> Result<Option<T>, ModelError> {
    if r.bool()? {
        get(r).map(Some)
    } else {
        Ok(None)
    }
}

fn timed_to(w: &mut StateWriter, (t, x): &(f64, Vector3<f64>)) {
    w.f64(*t);
    vec_to(w, x);
}

fn timed_from(r: &mut StateReader<'_>) -> Result<(f64, Vector3<f64>), ModelError> {
    Ok((r.f64()?, vec_from(r)?))
}

/// `VcState` (physics.md §6.2–§6.4): 3 + 4 + 6 + 4 × poses f64, three flags, the pose count.
fn state_to(w: &mut StateWriter, s: &VcState) {
    vec_to(w, &s.p_star);
    opt_to(w, &s.last_frame, timed_to);
    opt_to(w, &s.estimate, |w, (p, v)| {
        vec_to(w, p);
        vec_to(w, v);
    });
    w.u64(s.poses.len() as u64);
    s.poses.iter().for_each(|p| timed_to(w, p));
    w.bool(s.started);
}

fn state_from(r: &mut StateReader<'_>) -> Result<VcState, ModelError> {
    let p_star = vec_from(r)?;
    let last_frame = opt_from(r, timed_from)?;
    let estimate = opt_from(r, |r| Ok((vec_from(r)?, vec_from(r)?)))?;
    let n = r.u64()?;
    if n > POSE_BUFFER_LEN as u64 {
        return Err(ModelError::new(format!(
            "serialized FMU state: {n} poses, at most {POSE_BUFFER_LEN}"
        )));
    }
    let poses = (0..n).map(|_| timed_from(r)).collect::<Result<_, _>>()?;
    Ok(VcState {
        p_star,
        last_frame,
        estimate,
        poses,
        started: r.bool()?,
    })
}

/// The last outputs, every field (the kit may read them without a new tick).
fn output_to(w: &mut StateWriter, o: &VcOutput) {
    [o.p_f, o.u, o.p_star, o.camera_position]
        .iter()
        .for_each(|x| vec_to(w, x));
    w.u64(u64::from(o.n));
    w.i32(o.status.code());
    opt_to(w, &o.e_hat, vec_to);
    opt_to(w, &o.ball, timed_to);
    opt_to(w, &o.ball_velocity, vec_to);
}

fn output_from(r: &mut StateReader<'_>) -> Result<VcOutput, ModelError> {
    let [p_f, u, p_star, camera_position] =
        [vec_from(r)?, vec_from(r)?, vec_from(r)?, vec_from(r)?];
    let n = r.u64()?;
    let n = u32::try_from(n)
        .map_err(|_| ModelError::new(format!("serialized FMU state: bad n = {n}")))?;
    let code = r.i32()?;
    let status = VcStatus::from_code(code)
        .ok_or_else(|| ModelError::new(format!("serialized FMU state: bad status {code}")))?;
    Ok(VcOutput {
        p_f,
        u,
        n,
        status,
        e_hat: opt_from(r, vec_from)?,
        ball: opt_from(r, timed_from)?,
        ball_velocity: opt_from(r, vec_from)?,
        p_star,
        camera_position,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn start_values_are_the_models_defaults() {
        let (robot, config) =
            settings(&Values::from_starts(VisualControllerFmu::VARIABLES)).expect("valid");
        assert_eq!(robot, DeltaParams::default());
        assert_eq!(config, VcConfig::default());
        // Option A of physics.md §6.3 (not a field of the models' default).
        let ab = VelocityEstimator::AlphaBeta {
            alpha: 0.5,
            beta: 0.1,
        };
        let v = Values::from_starts(VisualControllerFmu::VARIABLES);
        assert_eq!(
            VelocityEstimator::AlphaBeta {
                alpha: v.real(ALPHA),
                beta: v.real(BETA)
            },
            ab
        );
        let delta = Delta::new(robot).expect("default robot");
        assert_eq!(
            delta
                .ik(&delta.params().home)
                .expect("home")
                .map(|x| x - THETA_HOME)
                .amax(),
            0.0
        );
    }
}

export_fmi2!(VisualControllerFmu);
