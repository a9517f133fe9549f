//! rigid_body: a rigid body on SO(3) with a torsion spring towards R_n = 1 (the paddle).
//!
//! - Input: `tau[1..3]` (N.m, body frame), held over each communication step.
//! - Outputs (state, no direct feedthrough): `R[i,j]` (attitude, body to world, row-major),
//!   `omega[1..3]` (body angular velocity, rad/s), `energy` (J).
//! - Continuous: any communication step h, split into n = ceil(h/max_step - 1e-9) equal
//!   internal steps of RKMK4 (default) or Lie-Euler, one Björck step after each (default).
//!
//! Update (physics.md §4.2, §4.3), `models::rigid_body::RigidBody::advance`:
//! Ṙ = R ω^, I ω̇ = (Iω) × ω + τ_s(R) + τ with τ_s(R) = −2 k_s vee(Skew R).
//! Initial state: R(t0) = exp(r0^), ω(t0) = omega0. Output: E = ½ωᵀIω + k_s tr(1 − R).
//! Defaults: the paddle of physics.md §4.1, I = diag(1.125, 1.125, 2.25)·1e-4 kg.m2, no spring.

use fmu_kit::{Model, ModelError, ModelInfo, Unit, Value, Values, Variable, export_fmi2, read};
use models::rigid_body::{BodyState, Integrator, RigidBody, StepConfig};
use models::so3::exp;
use nalgebra::{Matrix3, Vector3};

fmu_kit::table! { TABLE {
    INERTIA = real("inertia", 0).vector(3).parameter().starts(&[1.125e-4, 1.125e-4, 2.25e-4]).unit("kg.m2")
        .desc("Principal moment I{i} (> 0)");
    K_S = real("k_s", 3).parameter().start(0.0).unit("N.m/rad").desc("Torsion spring towards R_n = 1 (>= 0)");
    R0 = real("r0", 4).vector(3).parameter().start(0.0).unit("rad").desc("Initial attitude R(t0) = exp(r0^)");
    OMEGA0 = real("omega0", 7).vector(3).parameter().start(0.0).unit("rad/s").desc("Initial body angular velocity");
    INTEGRATOR = integer("integrator", 10).parameter().start_int(0).desc("0 = RKMK4, 1 = Lie-Euler");
    REORTHONORMALIZE = boolean("reorthonormalize", 11).parameter().start_bool(true).desc("One Björck step after each internal step");
    MAX_STEP = real("max_step", 12).parameter().start(1e-3).unit("s").desc("Largest internal step (> 0)");
    TAU = real("tau", 20).vector(3).input().start(0.0).unit("N.m").desc("Applied torque, body frame");
    R = real("R", 30).matrix(3, 3).output().no_feedthrough().unit("1").desc("Attitude R (body to world), row-major");
    OMEGA = real("omega", 40).vector(3).output().no_feedthrough().unit("rad/s").desc("Body angular velocity");
    ENERGY = real("energy", 43).output().no_feedthrough().unit("J").desc("Kinetic plus spring energy");
}}

/// The rigid body and its state.
#[derive(Clone, Debug)]
pub struct RigidBodyFmu {
    body: RigidBody,
    config: StepConfig,
    max_step: f64,
    state: BodyState,
}

impl Model for RigidBodyFmu {
    const INFO: ModelInfo = ModelInfo::continuous(
        "rigid_body",
        "Rigid body on SO(3) with a torsion spring, RKMK4 or Lie-Euler (physics.md 4.2-4.3).",
    )
    .step_hint(1e-3)
    .units(&[Unit::si("J", [1, 2, -2, 0, 0, 0, 0, 0])]);

    const VARIABLES: &'static [Variable] = fmu_kit::variables![TABLE];

    /// (R, ω).
    type State = (Matrix3<f64>, Vector3<f64>);

    fn new(p: &Values) -> Result<Self, ModelError> {
        let body =
            RigidBody::principal(p.reals(INERTIA), p.real(K_S)).map_err(|e| e.to_string())?;
        let integrator = match p.integer(INTEGRATOR) {
            0 => Integrator::Rkmk4,
            1 => Integrator::LieEuler,
            k => {
                return Err(
                    format!("integrator must be 0 (RKMK4) or 1 (Lie-Euler), but was {k}").into(),
                );
            }
        };
        let max_step = p.real(MAX_STEP);
        if max_step <= 0.0 {
            return Err(format!("max_step must be > 0, but was {max_step}").into());
        }
        let state = BodyState {
            attitude: exp(&Vector3::from(p.reals(R0))),
            angular_velocity: Vector3::from(p.reals(OMEGA0)),
        };
        let config = StepConfig {
            integrator,
            reorthonormalize: p.boolean(REORTHONORMALIZE),
        };
        Ok(RigidBodyFmu {
            body,
            config,
            max_step,
            state,
        })
    }

    fn step(&mut self, p: &Values, t: f64, h: f64) -> Result<(), ModelError> {
        let substeps = ((h / self.max_step - 1e-9).ceil() as usize).max(1);
        let tau = Vector3::from(p.reals(TAU));
        self.state = self
            .body
            .advance(&self.state, &tau, t, h, substeps, self.config)
            .map_err(|e| e.to_string())?;
        Ok(())
    }

    fn get(&self, vr: u32) -> Option<Value> {
        let x = &self.state;
        read!(vr; R => x.attitude, OMEGA => x.angular_velocity, ENERGY => self.body.energy(x))
    }

    fn state(&self) -> Self::State {
        (self.state.attitude, self.state.angular_velocity)
    }

    fn restore(&mut self, (attitude, angular_velocity): Self::State) -> Result<(), ModelError> {
        self.state = BodyState {
            attitude,
            angular_velocity,
        };
        Ok(())
    }
}

export_fmi2!(RigidBodyFmu);
