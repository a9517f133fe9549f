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

use fmu_kit::{
    Model, ModelError, ModelInfo, StateReader, StateWriter, Unit, Values, Variable, export_fmi2,
};
use models::rigid_body::{BodyState, Inertia, Integrator, RigidBody, StepConfig};
use models::so3::exp;
use nalgebra::{Matrix3, Vector3};

const INERTIA: [u32; 3] = [0, 1, 2];
const K_S: u32 = 3;
const R0: [u32; 3] = [4, 5, 6];
const OMEGA0: [u32; 3] = [7, 8, 9];
const INTEGRATOR: u32 = 10;
const REORTHONORMALIZE: u32 = 11;
const MAX_STEP: u32 = 12;
const TAU: [u32; 3] = [20, 21, 22];
/// `R[i,j]` has vr `R_FIRST + 3(i−1) + (j−1)`.
const R_FIRST: u32 = 30;
const OMEGA: [u32; 3] = [40, 41, 42];
const ENERGY: u32 = 43;

const fn attitude(name: &'static str, vr: u32) -> Variable {
    Variable::real(name, vr)
        .output()
        .no_feedthrough()
        .unit("1")
        .desc("Attitude R (body to world), row-major")
}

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

    #[rustfmt::skip]
    const VARIABLES: &'static [Variable] = &[
        Variable::real("inertia[1]", INERTIA[0]).parameter().start(1.125e-4).unit("kg.m2").desc("Principal moment I1 (> 0)"),
        Variable::real("inertia[2]", INERTIA[1]).parameter().start(1.125e-4).unit("kg.m2").desc("Principal moment I2 (> 0)"),
        Variable::real("inertia[3]", INERTIA[2]).parameter().start(2.25e-4).unit("kg.m2").desc("Principal moment I3 (> 0)"),
        Variable::real("k_s", K_S).parameter().start(0.0).unit("N.m/rad").desc("Torsion spring towards R_n = 1 (>= 0)"),
        Variable::real("r0[1]", R0[0]).parameter().start(0.0).unit("rad").desc("Initial attitude R(t0) = exp(r0^)"),
        Variable::real("r0[2]", R0[1]).parameter().start(0.0).unit("rad").desc("Initial attitude R(t0) = exp(r0^)"),
        Variable::real("r0[3]", R0[2]).parameter().start(0.0).unit("rad").desc("Initial attitude R(t0) = exp(r0^)"),
        Variable::real("omega0[1]", OMEGA0[0]).parameter().start(0.0).unit("rad/s").desc("Initial body angular velocity"),
        Variable::real("omega0[2]", OMEGA0[1]).parameter().start(0.0).unit("rad/s").desc("Initial body angular velocity"),
        Variable::real("omega0[3]", OMEGA0[2]).parameter().start(0.0).unit("rad/s").desc("Initial body angular velocity"),
        Variable::integer("integrator", INTEGRATOR).parameter().start_int(0).desc("0 = RKMK4, 1 = Lie-Euler"),
        Variable::boolean("reorthonormalize", REORTHONORMALIZE).parameter().start_bool(true).desc("One Björck step after each internal step"),
        Variable::real("max_step", MAX_STEP).parameter().start(1e-3).unit("s").desc("Largest internal step (> 0)"),
        Variable::real("tau[1]", TAU[0]).input().start(0.0).unit("N.m").desc("Applied torque, body frame"),
        Variable::real("tau[2]", TAU[1]).input().start(0.0).unit("N.m").desc("Applied torque, body frame"),
        Variable::real("tau[3]", TAU[2]).input().start(0.0).unit("N.m").desc("Applied torque, body frame"),
        attitude("R[1,1]", R_FIRST), attitude("R[1,2]", R_FIRST + 1), attitude("R[1,3]", R_FIRST + 2),
        attitude("R[2,1]", R_FIRST + 3), attitude("R[2,2]", R_FIRST + 4), attitude("R[2,3]", R_FIRST + 5),
        attitude("R[3,1]", R_FIRST + 6), attitude("R[3,2]", R_FIRST + 7), attitude("R[3,3]", R_FIRST + 8),
        Variable::real("omega[1]", OMEGA[0]).output().no_feedthrough().unit("rad/s").desc("Body angular velocity"),
        Variable::real("omega[2]", OMEGA[1]).output().no_feedthrough().unit("rad/s").desc("Body angular velocity"),
        Variable::real("omega[3]", OMEGA[2]).output().no_feedthrough().unit("rad/s").desc("Body angular velocity"),
        Variable::real("energy", ENERGY).output().no_feedthrough().unit("J").desc("Kinetic plus spring energy"),
    ];

    fn new(p: &Values) -> Result<Self, ModelError> {
        let [i1, i2, i3] = p.reals(INERTIA);
        let inertia = Inertia::diagonal(i1, i2, i3)
            .map_err(|e| format!("inertia = ({i1}, {i2}, {i3}) is not valid: {e}"))?;
        let body =
            RigidBody::new(inertia, p.real(K_S), Matrix3::identity()).map_err(|e| e.to_string())?;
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

    fn get_real(&self, vr: u32) -> Option<f64> {
        match vr {
            R_FIRST..=38 => {
                let k = (vr - R_FIRST) as usize;
                Some(self.state.attitude[(k / 3, k % 3)])
            }
            40..=42 => Some(self.state.angular_velocity[(vr - OMEGA[0]) as usize]),
            ENERGY => Some(self.body.energy(&self.state)),
            _ => None,
        }
    }

    fn save_state(&self, w: &mut StateWriter) {
        w.f64s(self.state.attitude.as_slice());
        w.f64s(self.state.angular_velocity.as_slice());
    }

    fn load_state(&mut self, r: &mut StateReader<'_>) -> Result<(), ModelError> {
        r.f64s_into(self.state.attitude.as_mut_slice())?;
        r.f64s_into(self.state.angular_velocity.as_mut_slice())
    }
}

export_fmi2!(RigidBodyFmu);
