//! ball: the table-tennis ball in flight (physics.md §6.1).
//!
//! - Inputs: none. Outputs, all state (no direct feedthrough): `p[1..3]` (m), `v[1..3]` (m/s).
//! - Continuous: any communication step h, split into n = ⌈h / max_step⌉ equal RK4 sub-steps
//!   (`models::ball::Ball::step`), so one step of 1/120 s equals fifty of 1/6000 s.
//! - `mode`: 0 = full flight `v̇ = g_vec − k_D |v| v + k_M ω_s × v`; 1 = constant velocity
//!   (g_vec = 0, no drag); 2 = kinematic circle in the horizontal plane
//!   `p(t) = c + ρ (cos φ, sin φ, 0)`, `φ = circle_phase + (circle_speed/ρ) t` (exact in t; p0 and
//!   v0 are ignored); 3 = ballistic without drag.
//!
//! Initialise: p = p0, v = v0 at the start time (the circle: its state at the start time).
//! Errors: an unknown mode, k_D < 0, max_step ≤ 0, circle_radius ≤ 0 (at
//! fmi2ExitInitializationMode); a non-finite state during a step.

use fmu_kit::{
    Model, ModelError, ModelInfo, StateReader, StateWriter, Unit, Values, Variable, export_fmi2,
};
use models::ball::{Ball, BallError, BallMode, BallParams, Circle, H_MAX_DEFAULT};
use nalgebra::Vector3;
use std::f64::consts::PI;

const MODE: u32 = 0;
const P0: [u32; 3] = [1, 2, 3];
const V0: [u32; 3] = [4, 5, 6];
const K_D: u32 = 7;
const K_M: u32 = 8;
const SPIN: [u32; 3] = [9, 10, 11];
const G: u32 = 12;
const CENTER: [u32; 3] = [13, 14, 15];
const RADIUS: u32 = 16;
const SPEED: u32 = 17;
const PHASE: u32 = 18;
const MAX_STEP: u32 = 19;
const SPIN_UP: u32 = 26;
const P: [u32; 3] = [20, 21, 22];
const V: [u32; 3] = [23, 24, 25];

/// k_D = ½ ρ_air C_D π ρ_b² / m with 1.20 kg/m³, 0.45, 0.020 m, 2.7 g (physics.md §6.1).
const K_D_DEFAULT: f64 = 0.5 * 1.20 * 0.45 * PI * 0.020 * 0.020 / 0.0027;

/// The ball: its flight model and state.
#[derive(Clone, Debug)]
pub struct BallFmu {
    ball: Ball,
    t: f64,
}

fn vec3(v: &Values, vrs: [u32; 3]) -> Vector3<f64> {
    Vector3::from(v.reals(vrs))
}

fn param_error(e: BallError) -> ModelError {
    const NAMES: [(&str, &str); 5] = [
        ("k_d", "k_D"),
        ("k_m", "k_M"),
        ("h_max", "max_step"),
        ("circle radius", "circle_radius"),
        ("circle angular_rate", "circle_speed / circle_radius"),
    ];
    match e {
        BallError::BadParameter { name, value, why } => {
            let var = NAMES.iter().find(|(f, _)| *f == name).map_or(name, |n| n.1);
            ModelError::new(format!(
                "parameter {var} = {value} is invalid: it must be {why}"
            ))
        }
        other => ModelError::new(other.to_string()),
    }
}

/// The ball of the parameters at time `t0` (physics.md §6.1).
fn build(v: &Values, t0: f64) -> Result<Ball, ModelError> {
    let params = BallParams {
        g: v.real(G),
        k_d: v.real(K_D),
        k_m: v.real(K_M),
        spin: vec3(v, SPIN),
        h_max: v.real(MAX_STEP),
        ..BallParams::default()
    };
    let radius = v.real(RADIUS);
    let mode = match v.integer(MODE) {
        0 => BallMode::Full,
        1 => BallMode::ConstantVelocity,
        2 => BallMode::Circle(Circle {
            center: vec3(v, CENTER),
            radius,
            angular_rate: v.real(SPEED) / radius,
            e1: Vector3::x(),
            e2: Vector3::y(),
            phase0: v.real(PHASE),
            spin_up: v.real(SPIN_UP),
        }),
        3 => BallMode::Ballistic,
        m => {
            return Err(ModelError::new(format!(
                "parameter mode = {m} is invalid: it must be 0 (full), 1 (constant velocity), 2 (circle) or 3 (ballistic)"
            )));
        }
    };
    Ball::new(mode, params, t0, vec3(v, P0), vec3(v, V0)).map_err(param_error)
}

impl Model for BallFmu {
    const INFO: ModelInfo = ModelInfo::continuous(
        "ball",
        "Ball flight (physics.md §6.1): drag, Magnus, constant-velocity, ballistic and circle modes, RK4.",
    )
    .step_hint(1.0 / 6000.0)
    .stop_time(1.0)
    .units(&[Unit::si("1/m", [0, -1, 0, 0, 0, 0, 0, 0])]);

    #[rustfmt::skip]
    const VARIABLES: &'static [Variable] = &[
        Variable::integer("mode", MODE).parameter().start_int(0).desc("0 full flight, 1 constant velocity, 2 circle, 3 ballistic without drag"),
        Variable::real("p0[1]", P0[0]).parameter().start(0.0).unit("m").desc("Initial position x (modes 0, 1, 3)"),
        Variable::real("p0[2]", P0[1]).parameter().start(0.0).unit("m").desc("Initial position y"),
        Variable::real("p0[3]", P0[2]).parameter().start(-1.15).unit("m").desc("Initial position z (0.35 m below the camera at home)"),
        Variable::real("v0[1]", V0[0]).parameter().start(0.2).unit("m/s").desc("Initial velocity x (modes 0, 1, 3)"),
        Variable::real("v0[2]", V0[1]).parameter().start(-0.1).unit("m/s").desc("Initial velocity y"),
        Variable::real("v0[3]", V0[2]).parameter().start(0.05).unit("m/s").desc("Initial velocity z"),
        Variable::real("k_D", K_D).parameter().start(K_D_DEFAULT).unit("1/m").desc("Quadratic drag constant (>= 0, physics.md §6.1)"),
        Variable::real("k_M", K_M).parameter().start(0.0).unit("1").desc("Magnus constant"),
        Variable::real("spin[1]", SPIN[0]).parameter().start(0.0).unit("rad/s").desc("Spin omega_s x"),
        Variable::real("spin[2]", SPIN[1]).parameter().start(0.0).unit("rad/s").desc("Spin omega_s y"),
        Variable::real("spin[3]", SPIN[2]).parameter().start(0.0).unit("rad/s").desc("Spin omega_s z"),
        Variable::real("g", G).parameter().start(9.81).unit("m/s2").desc("Gravity, along -e_z"),
        Variable::real("circle_center[1]", CENTER[0]).parameter().start(0.0).unit("m").desc("Circle centre x (mode 2)"),
        Variable::real("circle_center[2]", CENTER[1]).parameter().start(0.0).unit("m").desc("Circle centre y"),
        Variable::real("circle_center[3]", CENTER[2]).parameter().start(-1.15).unit("m").desc("Circle centre z"),
        Variable::real("circle_radius", RADIUS).parameter().start(0.15).unit("m").desc("Circle radius (> 0)"),
        Variable::real("circle_speed", SPEED).parameter().start(1.0).unit("m/s").desc("Speed on the circle (> 0 counter-clockwise seen from +z)"),
        Variable::real("circle_phase", PHASE).parameter().start(0.0).unit("rad").desc("Angle on the circle at t = 0, from +x"),
        Variable::real("circle_spin_up", SPIN_UP).parameter().start(0.0).unit("s").desc("Time to ramp the angular rate linearly from 0 to full speed (0 = full speed at t = 0)"),
        Variable::real("max_step", MAX_STEP).parameter().start(H_MAX_DEFAULT).unit("s").desc("Largest RK4 sub-step (> 0)"),
        Variable::real("p[1]", P[0]).output().no_feedthrough().unit("m").desc("Ball position x"),
        Variable::real("p[2]", P[1]).output().no_feedthrough().unit("m").desc("Ball position y"),
        Variable::real("p[3]", P[2]).output().no_feedthrough().unit("m").desc("Ball position z"),
        Variable::real("v[1]", V[0]).output().no_feedthrough().unit("m/s").desc("Ball velocity x"),
        Variable::real("v[2]", V[1]).output().no_feedthrough().unit("m/s").desc("Ball velocity y"),
        Variable::real("v[3]", V[2]).output().no_feedthrough().unit("m/s").desc("Ball velocity z"),
    ];

    fn new(v: &Values) -> Result<Self, ModelError> {
        Ok(BallFmu {
            ball: build(v, 0.0)?,
            t: 0.0,
        })
    }

    fn initialize(&mut self, v: &Values, t0: f64) -> Result<(), ModelError> {
        (self.ball, self.t) = (build(v, t0)?, t0);
        Ok(())
    }

    fn step(&mut self, _: &Values, t: f64, h: f64) -> Result<(), ModelError> {
        self.ball
            .step(t, h)
            .map_err(|e| ModelError::new(e.to_string()))?;
        self.t = t + h;
        Ok(())
    }

    fn get_real(&self, vr: u32) -> Option<f64> {
        let pick = |vrs: [u32; 3], x: Vector3<f64>| vrs.iter().position(|&r| r == vr).map(|i| x[i]);
        pick(P, self.ball.position()).or_else(|| pick(V, self.ball.velocity()))
    }

    fn save_state(&self, w: &mut StateWriter) {
        w.f64(self.t);
        w.f64s(self.ball.position().as_slice());
        w.f64s(self.ball.velocity().as_slice());
    }

    fn load_state(&mut self, r: &mut StateReader<'_>) -> Result<(), ModelError> {
        let (t, mut p, mut v) = (r.f64()?, Vector3::zeros(), Vector3::zeros());
        r.f64s_into(p.as_mut_slice())?;
        r.f64s_into(v.as_mut_slice())?;
        let (mode, params) = (*self.ball.mode(), *self.ball.params());
        self.ball = Ball::new(mode, params, t, p, v).map_err(|e| ModelError::new(e.to_string()))?;
        self.t = t;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn start_values_are_the_models_defaults() {
        let v = Values::from_starts(BallFmu::VARIABLES);
        let b = build(&v, 0.0).expect("defaults are valid");
        assert_eq!(*b.params(), BallParams::default());
        assert_eq!(*b.mode(), BallMode::Full);
    }
}

export_fmi2!(BallFmu);
