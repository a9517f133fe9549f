//! attitude_controller: geometric attitude control (PD regulation or PD + feed-forward
//! tracking) with a Luenberger or Riemannian angular-velocity observer.
//!
//! - Inputs: `R_m[i,j]` (measured attitude, row-major), `omega_m[1..3]` (rad/s), `R_target[i,j]`.
//! - Outputs at t: `tau[1..3]` (N.m, held over the step; depends on every input),
//!   `e_R = |log(R_mᵀR̂)|` (depends on R_m), `e_track_R = |e_R|` of the control law (depends
//!   on R_m, R_target) and `e_track_omega = |e_ω|` (depends on every input); observer state
//!   `R_hat[i,j]`, `omega_hat[1..3]` (no direct feedthrough).
//! - Periodic: `period` (s, default 1 ms), its own tick clock; any communication step (fmu-kit).
//! - `gains`: 0 = k_P, k_D as given (K = k 1); 1 = Riccati-optimal from q_R, q_omega, r, gamma
//!   (physics.md §11, K = k I), computed at initialisation; 2 = k_P, k_D as given with K = k I.
//!   Outputs `K_P_gain`, `K_D_gain`: the k in use.
//!
//! Output equations at t, with ω = ω̂ (observer 1, 2) or ω_m (observer 0), models::attitude:
//! - mode 0: τ = 0; errors of regulation to R_d;
//! - mode 1: τ = −k_P vee(log(R_dᵀR_m)) − k_D ω − τ_s(R_m), R_d = exp(r_d^) (physics.md §4.5);
//! - mode 2: τ = τ_PD + τ_FF − τ_s(R_m) tracking R_ref (physics.md §4.6), feed-forward variant
//!   `feedforward`; ω_ref(t) = (A1 sin wt, A2 cos wt, A3), R_ref(t0) = 1;
//! - mode 3: mode 1 with R_d = the input R_target at t (hit_controller's R_d, physics.md §9.1).
//!
//! Update over [t, t+h] (R_m and τ held): the observer (physics.md §4.7, models::observer) in
//! `observer_substeps` RKMK4 steps, its force using τ; observer 0 latches (R̂, ω̂) = (R_m, ω_m)
//! of t. R_ref by RKMK4 of Ṙ_ref = R_ref ω_ref(t)^ in steps of at most 1e-4 s.

use fmu_kit::{Model, ModelError, ModelInfo, Unit, Value, Values, Variable, export_fmi2, read};
use models::attitude::{ControlOutput, FeedForward, GeometricController, SinusoidalReference};
use models::observer::{Observer, attitude_error, observer_from_codes};
use models::optimal_gains::gains_for_mode;
use models::rigid_body::{BodyState, RigidBody, check_rotation};
use models::so3::exp;
use nalgebra::{Matrix3, Vector3};

const IDENTITY: &[f64] = &[1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0];

fmu_kit::table! { TABLE {
    PERIOD = real("period", 0).parameter().start(1e-3).unit("s").desc("Controller period (> 0); it samples on this clock whatever the communication step");
    MODE = integer("mode", 1).parameter().start_int(2).desc("0 = observer only (tau = 0), 1 = PD regulation to R_d, 2 = PD+FF tracking, 3 = PD regulation to the input R_target");
    OBSERVER = integer("observer", 2).parameter().start_int(0).desc("0 = none (use omega_m), 1 = Luenberger, 2 = Riemannian");
    CURVATURE_SIGN = integer("curvature_sign", 3).parameter().start_int(-1).desc("Sign of the curvature term of the Riemannian observer: -1 (correct), +1");
    FEEDFORWARD = integer("feedforward", 4).parameter().start_int(0).desc("0 = [S1] form, 1 = Lee, 2 = E67 I-scaled, 3 = E67 literal, 4 = none");
    K_P = real("k_P", 5).parameter().start(4.0).unit("N.m/rad").desc("Proportional gain (>= 0)");
    K_D = real("k_D", 6).parameter().start(4.0).unit("N.m.s/rad").desc("Derivative gain (>= 0)");
    INERTIA = real("inertia", 7).vector(3).parameter().starts(&[1.125e-4, 1.125e-4, 2.25e-4]).unit("kg.m2").desc("Model principal moment I{i} (> 0)");
    K_S = real("k_s", 10).parameter().start(0.0).unit("N.m/rad").desc("Model spring towards 1 (>= 0), cancelled by the control");
    R_D = real("r_d", 11).vector(3).parameter().start(0.0).unit("rad").desc("Regulation target R_d = exp(r_d^)");
    REF_AMPLITUDE = real("ref_amplitude", 14).vector(3).parameter().starts(&[0.5, 0.3, 0.2]).unit("rad/s").descs(&["omega_ref[1] = A1 sin(w t)", "omega_ref[2] = A2 cos(w t)", "omega_ref[3] = A3"]);
    REF_FREQUENCY = real("ref_frequency", 17).parameter().start(1.0).unit("rad/s").desc("Reference angular frequency w");
    R_HAT0 = real("r_hat0", 18).vector(3).parameter().starts(&[0.8, -0.5, 0.6]).unit("rad").desc("Initial estimate R_hat(t0) = exp(r_hat0^)");
    OMEGA_HAT0 = real("omega_hat0", 21).vector(3).parameter().start(0.0).unit("rad/s").desc("Initial estimate omega_hat(t0)");
    OBSERVER_SUBSTEPS = integer("observer_substeps", 24).parameter().start_int(1).desc("RKMK4 steps of the observer per period (>= 1)");
    GAINS = integer("gains", 25).parameter().start_int(0).desc("0 = k_P, k_D as given (K = k 1), 1 = Riccati-optimal (K = k I, physics.md §11), 2 = k_P, k_D with K = k I");
    Q_R = real("q_R", 26).parameter().start(8.1e5).unit("1/s4").desc("Riccati attitude weight (> 0; gains = 1)");
    Q_OMEGA = real("q_omega", 27).parameter().start(1800.0).unit("1/s2").desc("Riccati rate weight (> 0)");
    R_WEIGHT = real("r", 28).parameter().start(1.0).unit("1").desc("Riccati control weight (> 0)");
    GAMMA = real("gamma", 29).parameter().start(0.0).unit("1/s").desc("Riccati discount (>= 0)");
    R_M = real("R_m", 30).matrix(3, 3).input().starts(IDENTITY).zero_is_unset().unit("1").desc("Measured attitude R_m");
    OMEGA_M = real("omega_m", 39).vector(3).input().start(0.0).unit("rad/s").desc("Measured angular velocity");
    TAU = real("tau", 50).vector(3).sampled().depends_on(&[R_M, OMEGA_M, R_TARGET]).unit("N.m").desc("Control torque, held over the step");
    R_HAT = real("R_hat", 53).matrix(3, 3).sampled().no_feedthrough().unit("1").desc("Observer attitude estimate R_hat");
    OMEGA_HAT = real("omega_hat", 62).vector(3).sampled().no_feedthrough().unit("rad/s").desc("Observer angular-velocity estimate");
    E_R = real("e_R", 65).sampled().depends_on(&[R_M]).unit("rad").desc("Observer attitude error |log(R_m^T R_hat)|");
    E_TRACK_R = real("e_track_R", 66).sampled().depends_on(&[R_M, R_TARGET]).unit("rad").desc("Norm of the control attitude error e_R");
    E_TRACK_OMEGA = real("e_track_omega", 67).sampled().depends_on(&[R_M, OMEGA_M, R_TARGET]).unit("rad/s").desc("Norm of the control velocity error e_omega");
    K_P_GAIN = real("K_P_gain", 68).sampled().no_feedthrough().desc("k_P in use (N.m/rad; 1/s2 per unit inertia when gains = 1, 2)");
    K_D_GAIN = real("K_D_gain", 69).sampled().no_feedthrough().desc("k_D in use (N.m.s/rad; 1/s per unit inertia when gains = 1, 2)");
    R_TARGET = real("R_target", 70).matrix(3, 3).input().starts(IDENTITY).zero_is_unset().unit("1").desc("Regulation target of mode 3");
}}

/// The controller, its observer and its reference.
#[derive(Clone, Debug)]
pub struct AttitudeController {
    mode: i32,
    controller: GeometricController,
    observer: Option<Observer>,
    latched: BodyState,
    substeps: usize,
    r_d: Matrix3<f64>,
    reference: SinusoidalReference,
    r_ref: Matrix3<f64>,
    t: f64,
    out: Option<ControlOutput>,
    e_r: f64,
}

impl AttitudeController {
    fn estimate(&self) -> BodyState {
        self.observer.map_or(self.latched, |o| *o.estimate())
    }

    /// R_d: exp(r_d^) (mode 1) or the input R_target (mode 3, physics.md §9.1).
    fn target(&self, p: &Values) -> Result<Matrix3<f64>, String> {
        let r = p.matrix3(R_TARGET);
        if self.mode != 3 {
            return Ok(self.r_d);
        }
        check_rotation("input R_target", &r).map_err(|e| format!("{e} at t = {}", self.t))?;
        Ok(r)
    }

    /// (R_m, ω_m, control output) at `self.t` from the current inputs.
    fn control(
        &self,
        p: &Values,
    ) -> Result<(Matrix3<f64>, Vector3<f64>, ControlOutput), ModelError> {
        let r_m = p.matrix3(R_M);
        check_rotation("input R_m", &r_m).map_err(|e| format!("{e} at t = {}", self.t))?;
        let omega_m = p.vector(OMEGA_M);
        #[rustfmt::skip]
        let omega = self.observer.map_or(omega_m, |o| o.estimate().angular_velocity);
        let c = &self.controller;
        let out = match self.mode {
            0 => ControlOutput {
                torque: Vector3::zeros(),
                ..c.regulate(&r_m, &omega, &self.r_d)
            },
            1 | 3 => c.regulate(&r_m, &omega, &self.target(p)?),
            _ => c.track(&r_m, &omega, &self.reference.at(self.r_ref, self.t)),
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
    .period_parameter("period")
    .units(&[Unit::si("1/s2", [0, 0, -2, 0, 0, 0, 0, 0]), Unit::si("1/s4", [0, 0, -4, 0, 0, 0, 0, 0])]);

    const VARIABLES: &'static [Variable] = fmu_kit::variables![TABLE];

    /// (t, R_ref, R̂, ω̂).
    type State = (f64, Matrix3<f64>, Matrix3<f64>, Vector3<f64>);

    fn new(p: &Values) -> Result<Self, ModelError> {
        let period = p.real(PERIOD);
        if period <= 0.0 {
            return Err(format!("period must be > 0, but was {period} s").into());
        }
        let mode = p.integer(MODE);
        if !(0..=3).contains(&mode) {
            return Err(format!("mode must be 0, 1, 2 or 3, but was {mode}").into());
        }
        let model =
            RigidBody::principal(p.reals(INERTIA), p.real(K_S)).map_err(|e| e.to_string())?;
        let (k_p, k_d, weights) = (
            p.real(K_P),
            p.real(K_D),
            [Q_R, Q_OMEGA, R_WEIGHT].map(|w| p.real(w)),
        );
        let gains = gains_for_mode(p.integer(GAINS), k_p, k_d, weights, p.real(GAMMA));
        let gains = gains.map_err(|e| e.to_string())?;
        let k = p.integer(FEEDFORWARD);
        let ff = FeedForward::from_code(k)
            .ok_or_else(|| format!("feedforward must be 0..=4, but was {k}"))?;
        let substeps = p.integer(OBSERVER_SUBSTEPS);
        if substeps < 1 {
            return Err(format!("observer_substeps must be >= 1, but was {substeps}").into());
        }
        let initial = BodyState {
            attitude: exp(&p.vector(R_HAT0)),
            angular_velocity: p.vector(OMEGA_HAT0),
        };
        let (kind, sign) = (p.integer(OBSERVER), p.integer(CURVATURE_SIGN));
        let observer = observer_from_codes(kind, sign, model, initial)?;
        Ok(AttitudeController {
            mode,
            controller: GeometricController::new(model, gains, ff),
            observer,
            latched: initial,
            substeps: substeps as usize,
            r_d: exp(&p.vector(R_D)),
            reference: SinusoidalReference {
                amplitude: p.vector(REF_AMPLITUDE),
                frequency: p.real(REF_FREQUENCY),
            },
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
            #[rustfmt::skip]
            None => self.latched = BodyState { attitude: r_m, angular_velocity: omega_m },
        }
        self.r_ref = self.reference.advance(self.r_ref, t, h);
        self.t = t + h;
        Ok(())
    }

    fn outputs(&mut self, p: &Values, _: f64) -> Result<(), ModelError> {
        let (r_m, _, out) = self.control(p)?;
        self.e_r = attitude_error(&r_m, &self.estimate().attitude);
        self.out = Some(out);
        Ok(())
    }

    fn get(&self, vr: u32) -> Option<Value> {
        let (out, est) = (self.out.as_ref()?, self.estimate());
        read!(vr;
            TAU => out.torque,
            R_HAT => est.attitude,
            OMEGA_HAT => est.angular_velocity,
            E_R => self.e_r,
            E_TRACK_R => out.attitude_error.norm(),
            E_TRACK_OMEGA => out.velocity_error.norm(),
            K_P_GAIN => self.controller.gains().k_p(),
            K_D_GAIN => self.controller.gains().k_d(),
        )
    }

    fn state(&self) -> Self::State {
        let est = self.estimate();
        (self.t, self.r_ref, est.attitude, est.angular_velocity)
    }

    fn restore(
        &mut self,
        (t, r_ref, attitude, angular_velocity): Self::State,
    ) -> Result<(), ModelError> {
        (self.t, self.r_ref) = (t, r_ref);
        #[rustfmt::skip]
        let est = BodyState { attitude, angular_velocity };
        self.latched = est;
        if let Some(o) = self.observer.as_mut() {
            *o = Observer::new(*o.dynamics(), est).map_err(|e| e.to_string())?;
        }
        Ok(())
    }
}

export_fmi2!(AttitudeController);
