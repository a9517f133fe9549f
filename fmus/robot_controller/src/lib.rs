//! robot_controller: the controller chain of `fmus/systems/robotenis.ssd` as ONE FMI 3.0
//! Scheduled Execution FMU (FMI 3.0 §5), the case SE exists for: one controller, two rates.
//!
//! - Inputs (from delta_robot and ball): `theta[1..3]` (rad), `dtheta[1..3]` (rad/s), `P[1..3]`
//!   (m), `p_ball[1..3]` (m).
//! - Partition `visual_clock`, 1/120 s, priority 0: camera -> visual_controller -> planner.
//! - Partition `joint_clock`, 1/2000 s, priority 1: encoders -> joint_controller.
//! - Outputs: every output of the five FMUs, named `<component>.<output>` after the
//!   components of robotenis.ssd (`joint_controller.tau[1]`, `planner.p_ref[2]`, ...), each
//!   clocked by its partition. `joint_controller.tau` drives the plant.
//! - Parameter `visual_controller.p_star[1..3]` (the one robotenis.ssd binds); every other
//!   parameter is its FMU's start value.
//!
//! The five models are the FMU crates' own `Model`s, compiled in from their sources (one
//! implementation, as fmu-kit asks), each with its own knowns. An activation runs each model
//! as mrsim's sample-and-hold runs the Co-Simulation chain at that instant: each model's
//! outputs from inputs set from its sources, in the chain's feedthrough order (the planner
//! twice: its reference before the visual controller, its segment after), then every model's
//! step from t over one interval. The
//! planner's segment crosses from the visual partition to the joint partition (FMI 3.0 §5.1:
//! a clocked variable of one partition read by another): the joint partition reads the value
//! of the planner's last activation. At an instant where both clocks tick, the visual
//! partition goes first (priority 0), as the planner precedes the joint controller in the
//! chain's feedthrough order, so the joint controller sees the segment planned at that
//! instant. The result is the Co-Simulation chain's, bit for bit
//! (master/tests/scheduled_execution.rs).

use fmu_kit::compose::{Ins, Link, Outs, Part, links_in};
use fmu_kit::{Model, ModelError, ModelInfo, Partition, Value, Values, Variable};

// The five FMU crates' models, compiled in from their `model.rs` (their `lib.rs` only
// exports them, which would clash with this FMU's own fmi2*/fmi3* symbols).
#[allow(dead_code)]
#[path = "../../camera/src/model.rs"]
mod camera;
#[allow(dead_code)]
#[path = "../../encoders/src/model.rs"]
mod encoders;
#[allow(dead_code)]
#[path = "../../joint_controller/src/model.rs"]
mod joint_controller;
#[allow(dead_code)]
#[path = "../../trajectory_planner/src/model.rs"]
mod trajectory_planner;
#[allow(dead_code)]
#[path = "../../visual_controller/src/model.rs"]
mod visual_controller;

/// θ_i = IK(home) of the default robot (physics.md §2.1), the start of the theta inputs.
const THETA_HOME: f64 = 0.27373707754004495;

fmu_kit::table! { TABLE {
    THETA = real("theta", 0).vector(3).input().start(THETA_HOME).unit("rad").desc("Joint angle {i} of the plant");
    DTHETA = real("dtheta", 3).vector(3).input().start(0.0).unit("rad/s").desc("Joint rate {i} of the plant");
    P = real("P", 6).vector(3).input().starts(&[0.0, 0.0, -0.75]).unit("m").desc("Platform position {x}");
    P_BALL = real("p_ball", 9).vector(3).input().starts(&[0.0, 0.0, -1.15]).unit("m").desc("Ball position {x}");
    P_STAR = real("visual_controller.p_star", 12).vector(3).parameter().starts(&[0.0, 0.0, 0.35]).unit("m")
        .desc("Visual controller target ^C p* {x} (camera frame)");
    ENC_THETA_M = real("encoders.theta_m", 15).vector(3).sampled().unit("rad").desc("Measured joint angle {i}");
    ENC_DTHETA_M = real("encoders.dtheta_m", 18).vector(3).sampled().unit("rad/s").desc("Measured joint rate {i}");
    JC_TAU = real("joint_controller.tau", 21).vector(3).sampled().unit("N.m").desc("Joint torque command {i}");
    JC_P_D = real("joint_controller.P_d", 24).vector(3).sampled().unit("m").desc("Desired platform position {x}");
    JC_THETA_D = real("joint_controller.theta_d", 27).vector(3).sampled().unit("rad").desc("Desired joint angle {i}");
    JC_SATURATED = boolean("joint_controller.saturated", 30).sampled().desc("Some |tau_i| reached tau_max");
    CAM_U = real("camera.u", 31).sampled().unit("px").desc("Column of the ball centre in the released frame");
    CAM_V = real("camera.v", 32).sampled().unit("px").desc("Row of the ball centre");
    CAM_D = real("camera.d", 33).sampled().unit("px").desc("Apparent ball diameter");
    CAM_VALID = boolean("camera.valid", 34).sampled().desc("Ball in front of the lens and inside the image");
    CAM_T_CAPTURE = real("camera.t_capture", 35).sampled().unit("s").desc("Capture time of the released frame");
    CAM_FRAME = integer("camera.frame", 36).sampled().desc("Index of the released frame (-1 before the first)");
    VC_P_F = real("visual_controller.p_f", 37).vector(3).sampled().unit("m").desc("Planner target {x}");
    VC_U_CMD = real("visual_controller.u_cmd", 40).vector(3).sampled().unit("m/s").desc("Camera velocity command {x}");
    VC_E_HAT = real("visual_controller.e_hat", 43).vector(3).sampled().unit("m").desc("Delay-compensated error {x}");
    VC_N = integer("visual_controller.n", 46).sampled().desc("n of lambda = 1/(nT)");
    VC_STATUS = integer("visual_controller.status", 47).sampled().desc("Visual controller status code");
    VC_HOLD = boolean("visual_controller.hold", 48).sampled().desc("u = 0 this tick");
    PL_T0 = real("planner.t0", 49).sampled().unit("s").desc("Start time of the segment");
    PL_DURATION = real("planner.duration", 50).sampled().unit("s").desc("Segment duration T");
    PL_P_I = real("planner.p_i", 51).vector(3).sampled().unit("m").desc("Segment initial position {x}");
    PL_V_I = real("planner.v_i", 54).vector(3).sampled().unit("m/s").desc("Segment initial velocity {x}");
    PL_A_M = real("planner.a_m", 57).vector(3).sampled().unit("m/s2").desc("Segment peak acceleration {x}");
    PL_SATURATED = boolean("planner.saturated", 60).sampled().desc("Some axis was clamped");
    PL_P_REF = real("planner.p_ref", 61).vector(3).sampled().unit("m").desc("Reference position {x} now");
    PL_V_REF = real("planner.v_ref", 64).vector(3).sampled().unit("m/s").desc("Reference velocity {x} now");
}}

const VISUAL: usize = 0;
const JOINT: usize = 1;
const PARTITIONS: &[Partition] = &[
    Partition::new(
        "visual_clock",
        "Camera, visual controller and planner: one activation per frame",
        1,
        120,
        0,
        &[
            CAM_U,
            CAM_V,
            CAM_D,
            CAM_VALID,
            CAM_T_CAPTURE,
            CAM_FRAME,
            VC_P_F,
            VC_U_CMD,
            VC_E_HAT,
            VC_N,
            VC_STATUS,
            VC_HOLD,
            PL_T0,
            PL_DURATION,
            PL_P_I,
            PL_V_I,
            PL_A_M,
            PL_SATURATED,
            PL_P_REF,
            PL_V_REF,
        ],
    ),
    Partition::new(
        "joint_clock",
        "Encoders and joint controller: one activation per joint-loop tick",
        1,
        2000,
        1,
        &[
            ENC_THETA_M,
            ENC_DTHETA_M,
            JC_TAU,
            JC_P_D,
            JC_THETA_D,
            JC_SATURATED,
        ],
    ),
];

const CAMERA_OUT: Outs = &[
    (CAM_U, "u"),
    (CAM_V, "v"),
    (CAM_D, "d"),
    (CAM_VALID, "valid"),
    (CAM_T_CAPTURE, "t_capture"),
    (CAM_FRAME, "frame"),
];
const CAMERA_IN: Ins = &[("P", P), ("p_ball", P_BALL)];
const VC_OUT: Outs = &[
    (VC_P_F, "p_f"),
    (VC_U_CMD, "u_cmd"),
    (VC_E_HAT, "e_hat"),
    (VC_N, "n"),
    (VC_STATUS, "status"),
    (VC_HOLD, "hold"),
];
const VC_IN: Ins = &[
    ("u", CAM_U),
    ("v", CAM_V),
    ("d", CAM_D),
    ("valid", CAM_VALID),
    ("t_capture", CAM_T_CAPTURE),
    ("theta", THETA),
    ("p_ref", PL_P_REF),
    ("v_ref", PL_V_REF),
];
const PLANNER_OUT: Outs = &[
    (PL_T0, "t0"),
    (PL_DURATION, "duration"),
    (PL_P_I, "p_i"),
    (PL_V_I, "v_i"),
    (PL_A_M, "a_m"),
    (PL_SATURATED, "saturated"),
    (PL_P_REF, "p_ref"),
    (PL_V_REF, "v_ref"),
];
/// The planner's P_meas; its reference (p_ref, v_ref) depends on nothing else.
const PLANNER_MEAS: Ins = &[("P_meas", P)];
/// The planner's target, known once the visual controller ran.
const PLANNER_TARGET: Ins = &[("p_f", VC_P_F)];
const ENC_OUT: Outs = &[(ENC_THETA_M, "theta_m"), (ENC_DTHETA_M, "dtheta_m")];
const ENC_IN: Ins = &[("theta", THETA), ("dtheta", DTHETA)];
const JC_OUT: Outs = &[
    (JC_TAU, "tau"),
    (JC_P_D, "P_d"),
    (JC_THETA_D, "theta_d"),
    (JC_SATURATED, "saturated"),
];
const JC_IN: Ins = &[
    ("t0", PL_T0),
    ("duration", PL_DURATION),
    ("p_i", PL_P_I),
    ("v_i", PL_V_I),
    ("a_m", PL_A_M),
    ("theta_m", ENC_THETA_M),
    ("dtheta_m", ENC_DTHETA_M),
];

/// The input links of each model, resolved once.
#[derive(Clone, Debug)]
struct Wiring {
    camera: Vec<Link>,
    vc: Vec<Link>,
    planner_meas: Vec<Link>,
    planner_target: Vec<Link>,
    encoders: Vec<Link>,
    joint: Vec<Link>,
}

/// The five models, their wiring and the outputs shown (by our value reference).
#[derive(Clone, Debug)]
pub struct RobotController {
    camera: Part<camera::CameraFmu>,
    vc: Part<visual_controller::VisualControllerFmu>,
    planner: Part<trajectory_planner::TrajectoryPlanner>,
    encoders: Part<encoders::Encoders>,
    joint: Part<joint_controller::JointControl>,
    wiring: Wiring,
    shown: Vec<Option<Value>>,
}

impl RobotController {
    /// The visual partition at tick t (see the crate doc for the order).
    fn visual(&mut self, values: &Values, t: f64, h: f64) -> Result<(), ModelError> {
        let w = &self.wiring;
        let shown = &mut self.shown;
        // The camera's outputs are its state: the frame released before this capture.
        self.camera.show(t, shown)?;
        self.planner.feed(&w.planner_meas, values, shown);
        self.planner.show(t, shown)?;
        self.vc.feed(&w.vc, values, shown);
        self.vc.show(t, shown)?;
        self.planner.feed(&w.planner_target, values, shown);
        self.planner.show(t, shown)?;
        self.camera.feed(&w.camera, values, shown);
        self.camera.step(t, h)?;
        self.vc.step(t, h)?;
        self.planner.step(t, h)
    }

    /// The joint partition at tick t: encoders, then the joint controller on the segment the
    /// planner showed last.
    fn joint(&mut self, values: &Values, t: f64, h: f64) -> Result<(), ModelError> {
        let w = &self.wiring;
        let shown = &mut self.shown;
        self.encoders.feed(&w.encoders, values, shown);
        self.encoders.show(t, shown)?;
        self.joint.feed(&w.joint, values, shown);
        self.joint.show(t, shown)?;
        self.encoders.step(t, h)?;
        self.joint.step(t, h)
    }
}

impl Model for RobotController {
    const INFO: ModelInfo = ModelInfo::scheduled(
        "robot_controller",
        "Robotenis controller as FMI 3.0 Scheduled Execution: camera, visual controller and planner at 1/120 s, encoders and joint controller at 1/2000 s (two model partitions).",
        PARTITIONS,
    )
    .stop_time(1.0);

    const VARIABLES: &'static [Variable] = fmu_kit::variables![TABLE];

    fn new(v: &Values) -> Result<Self, ModelError> {
        let wiring = Wiring {
            camera: links_in::<camera::CameraFmu>(CAMERA_IN)?,
            vc: links_in::<visual_controller::VisualControllerFmu>(VC_IN)?,
            planner_meas: links_in::<trajectory_planner::TrajectoryPlanner>(PLANNER_MEAS)?,
            planner_target: links_in::<trajectory_planner::TrajectoryPlanner>(PLANNER_TARGET)?,
            encoders: links_in::<encoders::Encoders>(ENC_IN)?,
            joint: links_in::<joint_controller::JointControl>(JC_IN)?,
        };
        let top = TABLE.iter().map(|v| v.vr + v.len()).max().unwrap_or(0);
        Ok(RobotController {
            camera: Part::new(v, &[], CAMERA_OUT)?,
            vc: Part::new(v, &[("p_star", P_STAR)], VC_OUT)?,
            planner: Part::new(v, &[], PLANNER_OUT)?,
            encoders: Part::new(v, &[], ENC_OUT)?,
            joint: Part::new(v, &[], JC_OUT)?,
            wiring,
            shown: vec![None; top as usize],
        })
    }

    /// Each model's `initialize`; the outputs shown before the first activation are each
    /// model's outputs from its start values (on a copy), as its FMU shows in
    /// initialisation mode.
    fn initialize(&mut self, _v: &Values, t0: f64) -> Result<(), ModelError> {
        fn init<M: Model>(
            s: &mut Part<M>,
            t0: f64,
            shown: &mut [Option<Value>],
        ) -> Result<(), ModelError> {
            s.initialize(t0)?;
            let mut copy = s.clone();
            copy.show(t0, shown)
        }
        let shown = &mut self.shown;
        init(&mut self.camera, t0, shown)?;
        init(&mut self.vc, t0, shown)?;
        init(&mut self.planner, t0, shown)?;
        init(&mut self.encoders, t0, shown)?;
        init(&mut self.joint, t0, shown)
    }

    fn activate(
        &mut self,
        values: &Values,
        partition: usize,
        t: f64,
        h: f64,
    ) -> Result<(), ModelError> {
        match partition {
            VISUAL => self.visual(values, t, h),
            JOINT => self.joint(values, t, h),
            p => Err(ModelError::new(format!("no partition {p}"))),
        }
    }

    fn get(&self, vr: u32) -> Option<Value> {
        self.shown.get(vr as usize).copied().flatten()
    }

    // FMI 3.0 Scheduled Execution declares canGetAndSetFMUState = false.
    fmu_kit::state!();
}

fmu_kit::export_fmi2!(RobotController);

#[cfg(test)]
mod tests {
    use super::*;

    /// Every partition output, and only those, is shown after the partition's first tick.
    #[test]
    fn an_activation_shows_its_partitions_outputs() {
        let v = Values::from_starts(RobotController::VARIABLES);
        let mut m = RobotController::new(&v).expect("defaults are valid");
        m.initialize(&v, 0.0).expect("initialize");
        m.activate(&v, VISUAL, 0.0, 1.0 / 120.0).expect("visual");
        m.activate(&v, JOINT, 0.0, 1.0 / 2000.0).expect("joint");
        for p in PARTITIONS {
            for o in p.outputs {
                for k in 0..o.len() {
                    assert!(m.get(o.vr + k).is_some(), "{} shown", o.name);
                }
            }
        }
        assert!(matches!(m.get(CAM_FRAME.vr), Some(Value::Integer(-1))));
        assert!(m.activate(&v, 2, 0.0, 1.0).is_err());
    }
}
