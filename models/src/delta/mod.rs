//! Delta robot: geometry, kinematics, dynamics (physics.md §2, §3).
//!
//! SI units, angles in rad, θ_i measured from the base plane and positive downwards.
//!
//! # API in brief
//! - [`DeltaParams`] (defaults of §2.1/§3.1, `Default`) → [`DeltaParams::validate`] or
//!   [`Delta::new`] → [`Delta`], or a [`DeltaError`] naming the field and value.
//! - Kinematics (§2.3–§2.6), all on `&Delta`:
//!   - `ik(&P) -> Result<θ>` closed form, elbow-out; unreachable P is an error, never clamped.
//!   - `fk(&θ) -> Result<P>` three-sphere intersection, lower assembly mode.
//!   - `jacobian(&θ, &P) -> Result<Jacobian>` with fields `n, n_inv, s, j, j_inv`
//!     (Ṗ = J θ̇, θ̇ = J⁻¹ Ṗ) and methods `condition_number()`, `singular_values()`.
//!     Exactly singular N or S (below [`SINGULAR_TOLERANCE`]) and a (θ, P) pair that breaks
//!     the constraints are errors; near-singular poses are *flagged* by `singularity`.
//!   - `accel_term(&Jacobian, &θ̇, &Ṗ) -> a_c` (P̈ = J θ̈ + a_c).
//!   - `singularity(&θ, &P) -> Result<Singularity>`: inverse / direct / combined flags, κ,
//!     det N/b³, s_i/(ab), θ_2i, θ_3i; `refuses_motion()` applies the §2.6 runtime rule.
//!   - `passive_angles`, `constraint_matrices`, `constraint_residuals`, `elbows`, `forearms`.
//! - Dynamics (§3), all on `&Delta`:
//!   - `inverse_dynamics(&P_d, &Ṗ_d, &P̈_d, &F) -> Result<InverseDynamics>` (τ, θ_d, θ̇_d, θ̈_d,
//!     λ) by Lagrange multipliers; `inverse_dynamics_virtual_work` gives τ by virtual work.
//!   - `mass_matrix(&θ)`, `gravity_torque(&θ)`, `forward_dynamics(&θ, &θ̇, &τ, &F) -> θ̈`.
//!   - `rk4_step(&DeltaState, &τ, &F, h) -> Result<DeltaState>` (τ held, any h > 0, optional
//!     inelastic hard stops), `platform_motion(&DeltaState) -> (P, Ṗ)`, `energy(&DeltaState)`.
//!
//! ```
//! use models::delta::DeltaParams;
//! use nalgebra::Vector3;
//! let delta = DeltaParams::default().validate()?;
//! let p = Vector3::new(0.1, -0.05, -0.7);
//! let theta = delta.ik(&p)?;
//! let jacobian = delta.jacobian(&theta, &p)?;
//! let dtheta = jacobian.j_inv * Vector3::new(1.0, 0.5, -0.3);
//! assert!((jacobian.j * dtheta - Vector3::new(1.0, 0.5, -0.3)).norm() < 1e-12);
//! # Ok::<(), models::delta::DeltaError>(())
//! ```

mod dynamics;
mod geometry;
mod kinematics;

pub use dynamics::{DeltaState, InverseDynamics};
pub use geometry::{
    Delta, DeltaError, DeltaParams, JointStops, POSE_TOLERANCE, SINGULAR_TOLERANCE,
};
pub use kinematics::{Jacobian, Singularity};
