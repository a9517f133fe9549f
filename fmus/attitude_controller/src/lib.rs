//! attitude_controller: geometric attitude control (PD regulation or PD + feed-forward
//! tracking) with a Luenberger or Riemannian angular-velocity observer.
//!
//! - Inputs: `R_m[i,j]` (measured attitude, row-major), `omega_m[1..3]` (measured ω, rad/s).
//! - Outputs at t: `tau[1..3]` (N.m, held over the step; depends on every input),
//!   `e_R = |log(R_mᵀR̂)|` (depends on R_m), `e_track_R = |e_R|` of the control law (depends
//!   on R_m) and `e_track_omega = |e_ω|` (depends on every input); observer state
//!   `R_hat[i,j]`, `omega_hat[1..3]` (no direct feedthrough).
//! - Periodic: `period` (s, default 1 ms), its own tick clock; any communication step (fmu-kit).
//!
//! Output equations at t, with ω = ω̂ (observer 1, 2) or ω_m (observer 0), models::attitude:
//! - mode 0: τ = 0; errors of regulation to R_d;
//! - mode 1: τ = −k_P vee(log(R_dᵀR_m)) − k_D ω − τ_s(R_m), R_d = exp(r_d^) (physics.md §4.5);
//! - mode 2: τ = τ_PD + τ_FF − τ_s(R_m) tracking R_ref (physics.md §4.6), feed-forward variant
//!   `feedforward`; ω_ref(t) = (A1 sin wt, A2 cos wt, A3), R_ref(t0) = 1.
//!
//! Update over [t, t+h] (R_m and τ held): the observer (physics.md §4.7, models::observer) in
//! `observer_substeps` RKMK4 steps, its force using τ; observer 0 latches (R̂, ω̂) = (R_m, ω_m)
//! of t. R_ref by RKMK4 of Ṙ_ref = R_ref ω_ref(t)^ in steps of at most 1e-4 s.

use fmu_kit::{
    Model, ModelError, ModelInfo, StateReader, StateWriter, Values, Variable, export_fmi2,
};
use models::attitude::{
    AttitudeReference, ControlOutput, FeedForward, GeometricController, PdGains,
};
use models::observer::{CurvatureSign, Observer, ObserverDynamics, ObserverKind, attitude_error};
use models::rigid_body::{
    BodyRate, BodyState, Inertia, RigidBody, StepConfig, check_rotation, integrate_coupled,
};
use models::so3::exp;
use nalgebra::{Matrix3, Vector3};

const PERIOD: u32 = 0;
const MODE: u32 = 1;
const OBSERVER: u32 = 2;
const CURVATURE_SIGN: u32 = 3;
const FEEDFORWARD: u32 = 4;
const K_P: u32 = 5;
const K_D: u32 = 6;
const INERTIA: [u32; 3] = [7, 8, 9];
const K_S: u32 = 10;
const R_D: [u32; 3] = [11, 12, 13];
const REF_AMPLITUDE: [u32; 3] = [14, 15, 16];
const REF_FREQUENCY: u32 = 17;
const R_HAT0: [u32; 3] = [18, 19, 20];
const OMEGA_HAT0: [u32; 3] = [21, 22, 23];
const OBSERVER_SUBSTEPS: u32 = 24;
/// `R_m[i,j]` has vr `R_M + 3(i−1) + (j−1)`; `R_hat[i,j]` likewise from `R_HAT`.
const R_M: u32 = 30;
const OMEGA_M: [u32; 3] = [39, 40, 41];
const TAU: u32 = 50;
const R_HAT: u32 = 53;
const OMEGA_HAT: u32 = 62;
const E_R: u32 = 65;
const E_TRACK_R: u32 = 66;
const E_TRACK_OMEGA: u32 = 67;
/// Largest internal step of the reference integration (s).
const REF_MAX_STEP: f64 = 1e-4;

const R_M_NAMES: &[&str] = &[
    "R_m[1,1]", "R_m[1,2]", "R_m[1,3]", "R_m[2,1]", "R_m[2,2]", "R_m[2,3]", "R_m[3,1]", "R_m[3,2]",
    "R_m[3,3]",
];
const INPUTS: &[&str] = &[
    "R_m[1,1]",
    "R_m[1,2]",
    "R_m[1,3]",
    "R_m[2,1]",
    "R_m[2,2]",
    "R_m[2,3]",
    "R_m[3,1]",
    "R_m[3,2]",
    "R_m[3,3]",
    "omega_m[1]",
    "omega_m[2]",
    "omega_m[3]",
];

const fn par(
    name: &'static str,
    vr: u32,
    start: f64,
    unit: &'static str,
    desc: &'static str,
) -> Variable {
    Variable::real(name, vr)
        .parameter()
        .start(start)
        .unit(unit)
        .desc(desc)
}
const fn int(name: &'static str, vr: u32, start: i32, desc: &'static str) -> Variable {
    Variable::integer(name, vr)
        .parameter()
        .start_int(start)
        .desc(desc)
}
const fn r_in(name: &'static str, vr: u32) -> Variable {
    Variable::real(name, vr)
        .input()
        .start(if (vr - R_M).is_multiple_of(4) {
            1.0
        } else {
            0.0
        })
        .unit("1")
        .desc("Measured attitude R_m")
}
const fn out(
    name: &'static str,
    vr: u32,
    unit: &'static str,
    deps: &'static [&'static str],
    desc: &'static str,
) -> Variable {
    Variable::real(name, vr)
        .output()
        .depends_on(deps)
        .variability(fmu_kit::Variability::Discrete)
        .unit(unit)
        .desc(desc)
}
const fn r_hat(name: &'static str, vr: u32) -> Variable {
    out(name, vr, "1", &[], "Observer attitude estimate R_hat")
}

/// Reference angular velocity and its derivative at t (physics.md §4.6 test reference).
fn reference_rates(a: &Vector3<f64>, w: f64, t: f64) -> (Vector3<f64>, Vector3<f64>) {
    let (s, c) = (w * t).sin_cos();
    (
        Vector3::new(a.x * s, a.y * c, a.z),
        Vector3::new(a.x * w * c, -a.y * w * s, 0.0),
    )
}

/// The controller, its observer and its reference.
#[derive(Clone, Debug)]
pub struct AttitudeController {
    period: f64,
    mode: i32,
    controller: GeometricController,
    observer: Option<Observer>,
    latched: BodyState,
    substeps: usize,
    r_d: Matrix3<f64>,
    amplitude: Vector3<f64>,
    frequency: f64,
    r_ref: Matrix3<f64>,
    t: f64,
    out: Option<ControlOutput>,
    e_r: f64,
}

impl AttitudeController {
    fn estimate(&self) -> BodyState {
        self.observer.map_or(self.latched, |o| *o.estimate())
    }

    /// (R_m, ω_m, control output) at `self.t` from the current inputs.
    fn control(
        &self,
        p: &Values,
    ) -> Result<(Matrix3<f64>, Vector3<f64>, ControlOutput), ModelError> {
        let r_m = Matrix3::from_fn(|i, j| p.real(R_M + 3 * i as u32 + j as u32));
        check_rotation("input R_m", &r_m).map_err(|e| format!("{e} at t = {}", self.t))?;
        let omega_m = Vector3::from(p.reals(OMEGA_M));
        let omega = if self.observer.is_some() {
            self.estimate().angular_velocity
        } else {
            omega_m
        };
        let c = &self.controller;
        let out = match self.mode {
            0 => ControlOutput {
                torque: Vector3::zeros(),
                ..c.regulate(&r_m, &omega, &self.r_d)
            },
            1 => c.regulate(&r_m, &omega, &self.r_d),
            _ => {
                let (angular_velocity, angular_acceleration) =
                    reference_rates(&self.amplitude, self.frequency, self.t);
                c.track(
                    &r_m,
                    &omega,
                    &AttitudeReference {
                        attitude: self.r_ref,
                        angular_velocity,
                        angular_acceleration,
                    },
                )
            }
        };
        Ok((r_m, omega_m, out))
    }
}

impl Model for AttitudeController {
    const INFO: ModelInfo = ModelInfo::periodic(
        "attitude_controller",
        "Geometric PD / PD+FF attitude controller with Luenberger or Riemannian observer (physics.md 4.5-4.7).",
        1,
        1000,
    )
    .period_parameter("period");

    #[rustfmt::skip]
    const VARIABLES: &'static [Variable] = &[
        par("period", PERIOD, 1e-3, "s", "Controller period (> 0); it samples on this clock whatever the communication step"),
        int("mode", MODE, 2, "0 = observer only (tau = 0), 1 = PD regulation to R_d, 2 = PD+FF tracking"),
        int("observer", OBSERVER, 0, "0 = none (use omega_m), 1 = Luenberger, 2 = Riemannian"),
        int("curvature_sign", CURVATURE_SIGN, -1, "Sign of the curvature term of the Riemannian observer: -1 (correct), +1"),
        int("feedforward", FEEDFORWARD, 0, "0 = [S1] form, 1 = Lee, 2 = E67 I-scaled, 3 = E67 literal, 4 = none"),
        par("k_P", K_P, 4.0, "N.m/rad", "Proportional gain (>= 0)"),
        par("k_D", K_D, 4.0, "N.m.s/rad", "Derivative gain (>= 0)"),
        par("inertia[1]", INERTIA[0], 1.125e-4, "kg.m2", "Model principal moment I1 (> 0)"),
        par("inertia[2]", INERTIA[1], 1.125e-4, "kg.m2", "Model principal moment I2 (> 0)"),
        par("inertia[3]", INERTIA[2], 2.25e-4, "kg.m2", "Model principal moment I3 (> 0)"),
        par("k_s", K_S, 0.0, "N.m/rad", "Model spring towards 1 (>= 0), cancelled by the control"),
        par("r_d[1]", R_D[0], 0.0, "rad", "Regulation target R_d = exp(r_d^)"),
        par("r_d[2]", R_D[1], 0.0, "rad", "Regulation target R_d = exp(r_d^)"),
        par("r_d[3]", R_D[2], 0.0, "rad", "Regulation target R_d = exp(r_d^)"),
        par("ref_amplitude[1]", REF_AMPLITUDE[0], 0.5, "rad/s", "omega_ref[1] = A1 sin(w t)"),
        par("ref_amplitude[2]", REF_AMPLITUDE[1], 0.3, "rad/s", "omega_ref[2] = A2 cos(w t)"),
        par("ref_amplitude[3]", REF_AMPLITUDE[2], 0.2, "rad/s", "omega_ref[3] = A3"),
        par("ref_frequency", REF_FREQUENCY, 1.0, "rad/s", "Reference angular frequency w"),
        par("r_hat0[1]", R_HAT0[0], 0.8, "rad", "Initial estimate R_hat(t0) = exp(r_hat0^)"),
        par("r_hat0[2]", R_HAT0[1], -0.5, "rad", "Initial estimate R_hat(t0) = exp(r_hat0^)"),
        par("r_hat0[3]", R_HAT0[2], 0.6, "rad", "Initial estimate R_hat(t0) = exp(r_hat0^)"),
        par("omega_hat0[1]", OMEGA_HAT0[0], 0.0, "rad/s", "Initial estimate omega_hat(t0)"),
        par("omega_hat0[2]", OMEGA_HAT0[1], 0.0, "rad/s", "Initial estimate omega_hat(t0)"),
        par("omega_hat0[3]", OMEGA_HAT0[2], 0.0, "rad/s", "Initial estimate omega_hat(t0)"),
        int("observer_substeps", OBSERVER_SUBSTEPS, 1, "RKMK4 steps of the observer per period (>= 1)"),
        r_in("R_m[1,1]", R_M), r_in("R_m[1,2]", R_M + 1), r_in("R_m[1,3]", R_M + 2),
        r_in("R_m[2,1]", R_M + 3), r_in("R_m[2,2]", R_M + 4), r_in("R_m[2,3]", R_M + 5),
        r_in("R_m[3,1]", R_M + 6), r_in("R_m[3,2]", R_M + 7), r_in("R_m[3,3]", R_M + 8),
        Variable::real("omega_m[1]", OMEGA_M[0]).input().start(0.0).unit("rad/s").desc("Measured angular velocity"),
        Variable::real("omega_m[2]", OMEGA_M[1]).input().start(0.0).unit("rad/s").desc("Measured angular velocity"),
        Variable::real("omega_m[3]", OMEGA_M[2]).input().start(0.0).unit("rad/s").desc("Measured angular velocity"),
        out("tau[1]", TAU, "N.m", INPUTS, "Control torque, held over the step"),
        out("tau[2]", TAU + 1, "N.m", INPUTS, "Control torque, held over the step"),
        out("tau[3]", TAU + 2, "N.m", INPUTS, "Control torque, held over the step"),
        r_hat("R_hat[1,1]", R_HAT), r_hat("R_hat[1,2]", R_HAT + 1), r_hat("R_hat[1,3]", R_HAT + 2),
        r_hat("R_hat[2,1]", R_HAT + 3), r_hat("R_hat[2,2]", R_HAT + 4), r_hat("R_hat[2,3]", R_HAT + 5),
        r_hat("R_hat[3,1]", R_HAT + 6), r_hat("R_hat[3,2]", R_HAT + 7), r_hat("R_hat[3,3]", R_HAT + 8),
        out("omega_hat[1]", OMEGA_HAT, "rad/s", &[], "Observer angular-velocity estimate"),
        out("omega_hat[2]", OMEGA_HAT + 1, "rad/s", &[], "Observer angular-velocity estimate"),
        out("omega_hat[3]", OMEGA_HAT + 2, "rad/s", &[], "Observer angular-velocity estimate"),
        out("e_R", E_R, "rad", R_M_NAMES, "Observer attitude error |log(R_m^T R_hat)|"),
        out("e_track_R", E_TRACK_R, "rad", R_M_NAMES, "Norm of the control attitude error e_R"),
        out("e_track_omega", E_TRACK_OMEGA, "rad/s", INPUTS, "Norm of the control velocity error e_omega"),
    ];

    fn new(p: &Values) -> Result<Self, ModelError> {
        let period = p.real(PERIOD);
        if period <= 0.0 {
            return Err(format!("period must be > 0, but was {period} s").into());
        }
        let mode = p.integer(MODE);
        if !(0..=2).contains(&mode) {
            return Err(format!("mode must be 0, 1 or 2, but was {mode}").into());
        }
        let [i1, i2, i3] = p.reals(INERTIA);
        let inertia = Inertia::diagonal(i1, i2, i3)
            .map_err(|e| format!("inertia = ({i1}, {i2}, {i3}) is not valid: {e}"))?;
        let model =
            RigidBody::new(inertia, p.real(K_S), Matrix3::identity()).map_err(|e| e.to_string())?;
        let gains = PdGains::new(p.real(K_P), p.real(K_D)).map_err(|e| e.to_string())?;
        let ff = match p.integer(FEEDFORWARD) {
            0 => FeedForward::S1,
            1 => FeedForward::Lee,
            2 => FeedForward::E67InertiaScaled,
            3 => FeedForward::E67Literal,
            4 => FeedForward::None,
            k => return Err(format!("feedforward must be 0..=4, but was {k}").into()),
        };
        let sign = match p.integer(CURVATURE_SIGN) {
            -1 => CurvatureSign::Minus,
            1 => CurvatureSign::Plus,
            k => return Err(format!("curvature_sign must be -1 or +1, but was {k}").into()),
        };
        let substeps = p.integer(OBSERVER_SUBSTEPS);
        if substeps < 1 {
            return Err(format!("observer_substeps must be >= 1, but was {substeps}").into());
        }
        let initial = BodyState {
            attitude: exp(&Vector3::from(p.reals(R_HAT0))),
            angular_velocity: Vector3::from(p.reals(OMEGA_HAT0)),
        };
        let kind = match p.integer(OBSERVER) {
            0 => None,
            1 => Some(ObserverKind::Luenberger),
            2 => Some(ObserverKind::Riemannian),
            k => return Err(format!("observer must be 0, 1 or 2, but was {k}").into()),
        };
        let observer = kind
            .map(|k| {
                Observer::new(
                    ObserverDynamics::new(model, k).with_curvature_sign(sign),
                    initial,
                )
            })
            .transpose()
            .map_err(|e| e.to_string())?;
        Ok(AttitudeController {
            period,
            mode,
            controller: GeometricController::new(model, gains, ff),
            observer,
            latched: initial,
            substeps: substeps as usize,
            r_d: exp(&Vector3::from(p.reals(R_D))),
            amplitude: Vector3::from(p.reals(REF_AMPLITUDE)),
            frequency: p.real(REF_FREQUENCY),
            r_ref: Matrix3::identity(),
            t: 0.0,
            out: None,
            e_r: 0.0,
        })
    }

    fn initialize(&mut self, _: &Values, t0: f64) -> Result<(), ModelError> {
        self.t = t0;
        Ok(())
    }

    fn step(&mut self, p: &Values, t: f64, h: f64) -> Result<(), ModelError> {
        self.t = t;
        let (r_m, omega_m, out) = self.control(p)?;
        match self.observer.as_mut() {
            Some(o) => o
                .advance(&r_m, &out.torque, t, h, self.substeps)
                .map_err(|e| e.to_string())?,
            None => {
                self.latched = BodyState {
                    attitude: r_m,
                    angular_velocity: omega_m,
                }
            }
        }
        let n = ((h / REF_MAX_STEP - 1e-9).ceil() as usize).max(1);
        let (a, w) = (self.amplitude, self.frequency);
        let mut r = [BodyState {
            attitude: self.r_ref,
            angular_velocity: Vector3::zeros(),
        }];
        let rate = |ts: f64, _: &[BodyState; 1]| {
            [BodyRate {
                body_velocity: reference_rates(&a, w, ts).0,
                angular_acceleration: Vector3::zeros(),
            }]
        };
        integrate_coupled(
            &mut r,
            t,
            h / n as f64,
            n,
            StepConfig::default(),
            rate,
            |_, _, _| {},
        );
        self.r_ref = r[0].attitude;
        self.t = t + h;
        Ok(())
    }

    fn outputs(&mut self, p: &Values) -> Result<(), ModelError> {
        let (r_m, _, out) = self.control(p)?;
        self.e_r = attitude_error(&r_m, &self.estimate().attitude);
        self.out = Some(out);
        Ok(())
    }

    fn get_real(&self, vr: u32) -> Option<f64> {
        let (out, est) = (self.out.as_ref()?, self.estimate());
        match vr {
            TAU..R_HAT => Some(out.torque[(vr - TAU) as usize]),
            R_HAT..OMEGA_HAT => {
                Some(est.attitude[((vr - R_HAT) as usize / 3, (vr - R_HAT) as usize % 3)])
            }
            OMEGA_HAT..E_R => Some(est.angular_velocity[(vr - OMEGA_HAT) as usize]),
            E_R => Some(self.e_r),
            E_TRACK_R => Some(out.attitude_error.norm()),
            E_TRACK_OMEGA => Some(out.velocity_error.norm()),
            _ => None,
        }
    }

    fn period(&self) -> Option<f64> {
        Some(self.period)
    }

    fn save_state(&self, w: &mut StateWriter) {
        let est = self.estimate();
        w.f64(self.t);
        w.f64s(self.r_ref.as_slice());
        w.f64s(est.attitude.as_slice());
        w.f64s(est.angular_velocity.as_slice());
    }

    fn load_state(&mut self, r: &mut StateReader<'_>) -> Result<(), ModelError> {
        self.t = r.f64()?;
        r.f64s_into(self.r_ref.as_mut_slice())?;
        let mut est = BodyState {
            attitude: Matrix3::zeros(),
            angular_velocity: Vector3::zeros(),
        };
        r.f64s_into(est.attitude.as_mut_slice())?;
        r.f64s_into(est.angular_velocity.as_mut_slice())?;
        self.latched = est;
        if let Some(o) = self.observer.as_mut() {
            *o = Observer::new(*o.dynamics(), est).map_err(|e| e.to_string())?;
        }
        Ok(())
    }
}

export_fmi2!(AttitudeController);
