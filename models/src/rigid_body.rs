//! Rigid body on SO(3) with an optional torsion spring, its left-invariant Levi-Civita
//! connection and curvature, and the Lie-group integrators Lie–Euler and RKMK4
//! (physics.md §4.2, §4.3, §4.4).
//!
//! The integrators step any number of coupled bodies at once ([`step_coupled`]): the true
//! body and observers whose right-hand side reads the true body's R share every RKMK4 stage.

use crate::so3::{bjorck, dexp_inv, exp, vee_skew};
use nalgebra::{Matrix3, Vector3};

/// Relative tolerance for the symmetry of an inertia matrix.
const SYMMETRY_TOLERANCE: f64 = 1e-12;
/// Tolerance on `|RᵀR − 𝟙|` for a matrix accepted as a rotation.
pub const ROTATION_TOLERANCE: f64 = 1e-6;

/// A rejected parameter or input of the rigid body (physics.md §4.2).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RigidBodyError {
    /// An inertia entry is NaN or infinite.
    #[error("inertia entry ({row},{col}) must be finite but was {value}")]
    NonFiniteInertia {
        /// Row of the entry.
        row: usize,
        /// Column of the entry.
        col: usize,
        /// Offending value.
        value: f64,
    },
    /// The inertia matrix is not symmetric.
    #[error("inertia must be symmetric but I({row},{col}) - I({col},{row}) = {difference}")]
    AsymmetricInertia {
        /// Row of the entry.
        row: usize,
        /// Column of the entry.
        col: usize,
        /// `I(row,col) − I(col,row)`.
        difference: f64,
    },
    /// The inertia matrix is not positive definite.
    #[error("inertia must be positive definite but its smallest eigenvalue is {min_eigenvalue}")]
    NotPositiveDefinite {
        /// Smallest eigenvalue found.
        min_eigenvalue: f64,
    },
    /// Principal moments I1, I2, I3 that give no valid inertia ([`RigidBody::principal`]).
    #[error("inertia = ({}, {}, {}) is not valid: {source}", moments[0], moments[1], moments[2])]
    InvalidPrincipalMoments {
        /// I1, I2, I3 as given.
        moments: [f64; 3],
        /// Why the diagonal inertia is rejected.
        source: Box<RigidBodyError>,
    },
    /// The spring stiffness is negative or not finite.
    #[error("spring stiffness k_s must be finite and >= 0 but was {0}")]
    InvalidSpringStiffness(f64),
    /// A matrix meant to be a rotation is not one.
    #[error(
        "{name} must be a rotation (|RᵀR − 1| <= {ROTATION_TOLERANCE:e}, det > 0) but |RᵀR − 1| = {defect:e}, det = {determinant}"
    )]
    NotARotation {
        /// Which matrix.
        name: &'static str,
        /// Largest entry of `RᵀR − 𝟙` (NaN if an entry is not finite).
        defect: f64,
        /// Its determinant.
        determinant: f64,
    },
    /// A vector input is NaN or infinite.
    #[error("{name} must be finite but was ({}, {}, {})", value.x, value.y, value.z)]
    NonFiniteVector {
        /// Which vector.
        name: &'static str,
        /// Offending value.
        value: Vector3<f64>,
    },
    /// A step size is not positive and finite, or the substep count is zero.
    #[error(
        "step size h must be finite and > 0 with at least one substep but was h = {h}, substeps = {substeps}"
    )]
    InvalidStep {
        /// Requested step.
        h: f64,
        /// Requested substeps.
        substeps: usize,
    },
}

/// Checks that `r` is finite, orthogonal to [`ROTATION_TOLERANCE`] and proper.
pub fn check_rotation(name: &'static str, r: &Matrix3<f64>) -> Result<(), RigidBodyError> {
    let defect = if r.iter().all(|x| x.is_finite()) {
        crate::so3::orthogonality_error(r)
    } else {
        f64::NAN
    };
    let determinant = r.determinant();
    if defect <= ROTATION_TOLERANCE && determinant > 0.0 {
        Ok(())
    } else {
        Err(RigidBodyError::NotARotation {
            name,
            defect,
            determinant,
        })
    }
}

/// Checks that every component of `v` is finite.
pub fn check_finite(name: &'static str, v: &Vector3<f64>) -> Result<(), RigidBodyError> {
    if v.iter().all(|x| x.is_finite()) {
        Ok(())
    } else {
        Err(RigidBodyError::NonFiniteVector { name, value: *v })
    }
}

/// Symmetric positive-definite inertia in body coordinates (kg·m²) with its inverse; it
/// defines the left-invariant metric `⟨X,Y⟩ = XᵀIY` of physics.md §4.4.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Inertia {
    matrix: Matrix3<f64>,
    inverse: Matrix3<f64>,
}

impl Inertia {
    /// Validates a full inertia matrix: finite, symmetric (1e-12 relative), positive definite.
    pub fn new(matrix: Matrix3<f64>) -> Result<Self, RigidBodyError> {
        for ((row, col), value) in (0..3)
            .flat_map(|c| (0..3).map(move |r| (r, c)))
            .zip(matrix.iter())
        {
            if !value.is_finite() {
                return Err(RigidBodyError::NonFiniteInertia {
                    row,
                    col,
                    value: *value,
                });
            }
        }
        let scale = matrix.amax().max(f64::MIN_POSITIVE);
        for (row, col) in [(0, 1), (0, 2), (1, 2)] {
            let difference = matrix[(row, col)] - matrix[(col, row)];
            if difference.abs() > SYMMETRY_TOLERANCE * scale {
                return Err(RigidBodyError::AsymmetricInertia {
                    row,
                    col,
                    difference,
                });
            }
        }
        let symmetric = (matrix + matrix.transpose()) * 0.5;
        let min_eigenvalue = symmetric.symmetric_eigenvalues().min();
        if min_eigenvalue <= 0.0 {
            return Err(RigidBodyError::NotPositiveDefinite { min_eigenvalue });
        }
        let inverse = symmetric
            .try_inverse()
            .ok_or(RigidBodyError::NotPositiveDefinite { min_eigenvalue })?;
        Ok(Self {
            matrix: symmetric,
            inverse,
        })
    }

    /// Principal inertia `diag(i1, i2, i3)`, validated as in [`Inertia::new`].
    pub fn diagonal(i1: f64, i2: f64, i3: f64) -> Result<Self, RigidBodyError> {
        Self::new(Matrix3::from_diagonal(&Vector3::new(i1, i2, i3)))
    }

    /// The matrix I.
    pub fn matrix(&self) -> &Matrix3<f64> {
        &self.matrix
    }

    /// The matrix I⁻¹.
    pub fn inverse(&self) -> &Matrix3<f64> {
        &self.inverse
    }

    /// Levi-Civita connection of the left-invariant metric on body vectors (physics.md §4.4):
    /// `∇_X Y = ½ X×Y − ½ I⁻¹(IX×Y + IY×X)`.
    pub fn connection(&self, x: &Vector3<f64>, y: &Vector3<f64>) -> Vector3<f64> {
        let ix = self.matrix * x;
        let iy = self.matrix * y;
        x.cross(y) * 0.5 - self.inverse * (ix.cross(y) + iy.cross(x)) * 0.5
    }

    /// Riemann curvature, \[S1\] E35 convention (physics.md §4.4):
    /// `𝓡(X,Y)Z = ∇_X(∇_Y Z) − ∇_Y(∇_X Z) − ∇_{X×Y} Z`.
    pub fn curvature(&self, x: &Vector3<f64>, y: &Vector3<f64>, z: &Vector3<f64>) -> Vector3<f64> {
        self.connection(x, &self.connection(y, z))
            - self.connection(y, &self.connection(x, z))
            - self.connection(&x.cross(y), z)
    }
}

/// State of one body: attitude R (body to world) and body angular velocity ω (rad/s).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BodyState {
    /// Attitude R ∈ SO(3).
    pub attitude: Matrix3<f64>,
    /// Body angular velocity ω.
    pub angular_velocity: Vector3<f64>,
}

/// Right-hand side of one body for the Lie-group integrators: `Ṙ = R ξ^` and `ω̇`
/// (physics.md §4.3). For a physical body ξ = ω; for an observer ξ̂ = ω̂ − 2c or ω̂ − 2ζ.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BodyRate {
    /// Body velocity ξ that moves the attitude.
    pub body_velocity: Vector3<f64>,
    /// Time derivative of the angular-velocity slot.
    pub angular_acceleration: Vector3<f64>,
}

/// Lie-group integrator (physics.md §4.3).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Integrator {
    /// First order: `R ← R exp(hξ^)`, `ω ← ω + h ω̇`, both evaluated at the step start.
    LieEuler,
    /// Fourth-order Runge–Kutta–Munthe-Kaas with the truncated dexp⁻¹ (the default).
    #[default]
    Rkmk4,
}

/// How [`step_coupled`] advances: which integrator and whether one Björck step follows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct StepConfig {
    /// Integrator (default RKMK4).
    pub integrator: Integrator,
    /// One Björck re-orthonormalisation after each step (default on, physics.md §4.3).
    pub reorthonormalize: bool,
}

impl Default for StepConfig {
    fn default() -> Self {
        Self {
            integrator: Integrator::Rkmk4,
            reorthonormalize: true,
        }
    }
}

/// Advances N coupled bodies over one step [t, t+h] (physics.md §4.3).
///
/// `rate(t_stage, stage_states)` returns every body's (ξ, ω̇) from all stage states, so an
/// observer can read the true body's stage attitude. RKMK4 writes `R(t) = R_k exp(Θ^)` per
/// body, applies classical RK4 to (Θ, ω) from Θ = 0 with `Θ̇ = dexp⁻¹_{−Θ}(ξ)`, then sets
/// `R_{k+1} = R_k exp(Θ_{k+1}^)`. Inputs are not checked; callers validate.
pub fn step_coupled<const N: usize, F>(
    states: &mut [BodyState; N],
    t: f64,
    h: f64,
    config: StepConfig,
    mut rate: F,
) where
    F: FnMut(f64, &[BodyState; N]) -> [BodyRate; N],
{
    match config.integrator {
        Integrator::LieEuler => {
            let rates = rate(t, states);
            for (state, r) in states.iter_mut().zip(rates.iter()) {
                state.attitude *= exp(&(r.body_velocity * h));
                state.angular_velocity += r.angular_acceleration * h;
            }
        }
        Integrator::Rkmk4 => {
            let start = *states;
            let mut theta_sum = [Vector3::zeros(); N];
            let mut omega_sum = [Vector3::zeros(); N];
            let mut theta_slope = [Vector3::zeros(); N];
            let mut omega_slope = [Vector3::zeros(); N];
            let mut stage = start;
            // Classical RK4 tableau: stage offsets and weights.
            for (stage_index, (offset, weight)) in [(0.0, 1.0), (0.5, 2.0), (0.5, 2.0), (1.0, 1.0)]
                .into_iter()
                .enumerate()
            {
                if stage_index > 0 {
                    for j in 0..N {
                        let theta = theta_slope[j] * (offset * h);
                        stage[j].attitude = start[j].attitude * exp(&theta);
                        stage[j].angular_velocity =
                            start[j].angular_velocity + omega_slope[j] * (offset * h);
                    }
                }
                let rates = rate(t + offset * h, &stage);
                for j in 0..N {
                    let theta = theta_slope[j] * (offset * h);
                    theta_slope[j] = if stage_index == 0 {
                        rates[j].body_velocity
                    } else {
                        dexp_inv(&theta, &rates[j].body_velocity)
                    };
                    omega_slope[j] = rates[j].angular_acceleration;
                    theta_sum[j] += theta_slope[j] * weight;
                    omega_sum[j] += omega_slope[j] * weight;
                }
            }
            for j in 0..N {
                states[j].attitude = start[j].attitude * exp(&(theta_sum[j] * (h / 6.0)));
                states[j].angular_velocity = start[j].angular_velocity + omega_sum[j] * (h / 6.0);
            }
        }
    }
    if config.reorthonormalize {
        for state in states.iter_mut() {
            state.attitude = bjorck(&state.attitude);
        }
    }
}

/// Runs `steps` coupled steps from t0 with time `t0 + n h` (never accumulated), calling
/// `after_step(n, t_n, states)` after each step n = 1..=steps (physics.md §4.3).
pub fn integrate_coupled<const N: usize, F, G>(
    states: &mut [BodyState; N],
    t0: f64,
    h: f64,
    steps: usize,
    config: StepConfig,
    mut rate: F,
    mut after_step: G,
) where
    F: FnMut(f64, &[BodyState; N]) -> [BodyRate; N],
    G: FnMut(usize, f64, &[BodyState; N]),
{
    for n in 0..steps {
        step_coupled(states, t0 + n as f64 * h, h, config, &mut rate);
        after_step(n + 1, t0 + (n + 1) as f64 * h, states);
    }
}

/// Physical rigid body: inertia, torsion spring `k_s` towards `R_n` (physics.md §4.2).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RigidBody {
    inertia: Inertia,
    spring_stiffness: f64,
    spring_rest: Matrix3<f64>,
}

/// Which garbled reading of the seed's initial vectors to use (physics.md §4.2, §4.7, §9.3).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum SeedReading {
    /// `(0.8, −0.5, 0.6)` (minus sign restored).
    #[default]
    Primary,
    /// `(0.8, 0.5, 0.6)` (as extracted).
    Alternative,
}

impl SeedReading {
    /// The seed vector `(0.8, ∓0.5, 0.6)` used for ω(0) and for log R̂(0) (physics.md §4.2, §4.7).
    pub fn vector(self) -> Vector3<f64> {
        match self {
            Self::Primary => Vector3::new(0.8, -0.5, 0.6),
            Self::Alternative => Vector3::new(0.8, 0.5, 0.6),
        }
    }
}

impl RigidBody {
    /// Validates k_s (finite, ≥ 0) and R_n (a rotation) (physics.md §4.2).
    pub fn new(
        inertia: Inertia,
        spring_stiffness: f64,
        spring_rest: Matrix3<f64>,
    ) -> Result<Self, RigidBodyError> {
        if !(spring_stiffness.is_finite() && spring_stiffness >= 0.0) {
            return Err(RigidBodyError::InvalidSpringStiffness(spring_stiffness));
        }
        check_rotation("spring rest attitude R_n", &spring_rest)?;
        Ok(Self {
            inertia,
            spring_stiffness,
            spring_rest,
        })
    }

    /// The body of principal moments `moments` = (I1, I2, I3) (kg·m²) with the spring `k_s`
    /// towards R_n = 𝟙, as an FMU's parameters `inertia[1..3]`, `k_s` give it (physics.md §4.2).
    pub fn principal(moments: [f64; 3], k_s: f64) -> Result<Self, RigidBodyError> {
        let [i1, i2, i3] = moments;
        let inertia =
            Inertia::diagonal(i1, i2, i3).map_err(|e| RigidBodyError::InvalidPrincipalMoments {
                moments,
                source: Box::new(e),
            })?;
        Self::new(inertia, k_s, Matrix3::identity())
    }

    /// A body without spring (physics.md §4.2, torque-free when τ = 0).
    pub fn free(inertia: Inertia) -> Self {
        Self {
            inertia,
            spring_stiffness: 0.0,
            spring_rest: Matrix3::identity(),
        }
    }

    /// Seed example E5–E6: I = diag(2, 2, 8), R_n = 𝟙, spring k_s (1 in the seed; 0 gives the
    /// free body) (physics.md §4.2). A purely numerical body: 8 > 2 + 2 (§4.1).
    pub fn seed(spring_stiffness: f64) -> Result<Self, RigidBodyError> {
        Self::new(
            Inertia::diagonal(2.0, 2.0, 8.0)?,
            spring_stiffness,
            Matrix3::identity(),
        )
    }

    /// Seed initial state: `R(0) = exp([0.82, 0.21, 0.73]^)`, ω(0) from `reading` (physics.md §4.2).
    pub fn seed_initial_state(reading: SeedReading) -> BodyState {
        BodyState {
            attitude: exp(&Vector3::new(0.82, 0.21, 0.73)),
            angular_velocity: reading.vector(),
        }
    }

    /// Inertia.
    pub fn inertia(&self) -> &Inertia {
        &self.inertia
    }

    /// Spring stiffness k_s (N·m/rad).
    pub fn spring_stiffness(&self) -> f64 {
        self.spring_stiffness
    }

    /// Spring rest attitude R_n.
    pub fn spring_rest(&self) -> &Matrix3<f64> {
        &self.spring_rest
    }

    /// Spring torque `τ_s(R) = −2 k_s vee(Skew(R_nᵀR))` (physics.md §4.2).
    pub fn spring_torque(&self, attitude: &Matrix3<f64>) -> Vector3<f64> {
        if self.spring_stiffness == 0.0 {
            return Vector3::zeros();
        }
        vee_skew(&(self.spring_rest.transpose() * attitude)) * (-2.0 * self.spring_stiffness)
    }

    /// Euler's equation `ω̇ = I⁻¹((Iω)×ω + τ_s(R) + τ)` (physics.md §4.2).
    pub fn angular_acceleration(
        &self,
        attitude: &Matrix3<f64>,
        angular_velocity: &Vector3<f64>,
        torque: &Vector3<f64>,
    ) -> Vector3<f64> {
        let momentum = self.inertia.matrix * angular_velocity;
        self.inertia.inverse
            * (momentum.cross(angular_velocity) + self.spring_torque(attitude) + torque)
    }

    /// Right-hand side (ξ = ω, ω̇) for [`step_coupled`] (physics.md §4.2).
    pub fn rate(&self, state: &BodyState, torque: &Vector3<f64>) -> BodyRate {
        BodyRate {
            body_velocity: state.angular_velocity,
            angular_acceleration: self.angular_acceleration(
                &state.attitude,
                &state.angular_velocity,
                torque,
            ),
        }
    }

    /// Energy `E = ½ωᵀIω + k_s tr(𝟙 − R_nᵀR)` (J), conserved for τ = 0 (physics.md §4.2).
    pub fn energy(&self, state: &BodyState) -> f64 {
        let kinetic = 0.5
            * state
                .angular_velocity
                .dot(&(self.inertia.matrix * state.angular_velocity));
        let potential =
            self.spring_stiffness * (3.0 - (self.spring_rest.transpose() * state.attitude).trace());
        kinetic + potential
    }

    /// Spatial angular momentum `L = R I ω`, conserved for k_s = 0, τ = 0 (physics.md §4.2).
    pub fn spatial_momentum(&self, state: &BodyState) -> Vector3<f64> {
        state.attitude * (self.inertia.matrix * state.angular_velocity)
    }

    /// Advances one body over h with the torque held, in `substeps` equal internal steps
    /// at times `t0 + n h/substeps` (physics.md §4.3). Checks the state, torque and step.
    pub fn advance(
        &self,
        state: &BodyState,
        torque: &Vector3<f64>,
        t0: f64,
        h: f64,
        substeps: usize,
        config: StepConfig,
    ) -> Result<BodyState, RigidBodyError> {
        if !(h.is_finite() && h > 0.0 && t0.is_finite()) || substeps == 0 {
            return Err(RigidBodyError::InvalidStep { h, substeps });
        }
        check_rotation("attitude R", &state.attitude)?;
        check_finite("angular velocity omega", &state.angular_velocity)?;
        check_finite("torque tau", torque)?;
        let mut states = [*state];
        let h_internal = h / substeps as f64;
        integrate_coupled(
            &mut states,
            t0,
            h_internal,
            substeps,
            config,
            |_, s| [self.rate(&s[0], torque)],
            |_, _, _| {},
        );
        check_finite(
            "angular velocity omega after the step",
            &states[0].angular_velocity,
        )?;
        Ok(states[0])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn principal_moments_build_the_diagonal_body_or_name_the_moments() {
        let body = RigidBody::principal([1.0, 2.0, 3.0], 0.5).unwrap();
        let expected = Matrix3::from_diagonal(&Vector3::new(1.0, 2.0, 3.0));
        assert_eq!(body.inertia().matrix(), &expected);
        assert_eq!(body.spring_stiffness(), 0.5);
        let bad = RigidBody::principal([1.0, -2.0, 3.0], 0.0)
            .unwrap_err()
            .to_string();
        assert!(
            bad.starts_with("inertia = (1, -2, 3) is not valid: inertia must be positive definite"),
            "{bad}"
        );
        let spring = RigidBody::principal([1.0, 1.0, 1.0], -1.0).unwrap_err();
        assert_eq!(spring, RigidBodyError::InvalidSpringStiffness(-1.0));
    }
    use crate::so3::orthogonality_error;
    use approx::assert_relative_eq;

    const H: f64 = 1e-3;

    /// Max |ΔE| and |ΔL| over `steps` steps of one unforced body.
    fn drifts(body: &RigidBody, config: StepConfig, h: f64, steps: usize) -> (f64, f64, BodyState) {
        let mut states = [RigidBody::seed_initial_state(SeedReading::Primary)];
        let e0 = body.energy(&states[0]);
        let l0 = body.spatial_momentum(&states[0]);
        let (mut de, mut dl) = (0.0_f64, 0.0_f64);
        let zero = Vector3::zeros();
        integrate_coupled(
            &mut states,
            0.0,
            h,
            steps,
            config,
            |_, s| [body.rate(&s[0], &zero)],
            |_, _, s| {
                de = de.max((body.energy(&s[0]) - e0).abs());
                dl = dl.max((body.spatial_momentum(&s[0]) - l0).norm());
            },
        );
        (de, dl, states[0])
    }

    #[test]
    fn seed_energies() {
        let state = RigidBody::seed_initial_state(SeedReading::Primary);
        let free = RigidBody::seed(0.0).unwrap().energy(&state);
        let spring = RigidBody::seed(1.0).unwrap().energy(&state);
        println!("E(0) free {free:.10}, spring {spring:.10} (ref 2.33, 3.4546149681)");
        assert_relative_eq!(free, 2.33, max_relative = 1e-12);
        assert_relative_eq!(spring, 3.4546149681, max_relative = 1e-10);
        assert_relative_eq!(
            crate::so3::log(&state.attitude).norm(),
            1.117766,
            epsilon = 1e-6
        );
    }

    #[test]
    fn rejects_bad_parameters() {
        let asym = Matrix3::new(2.0, 0.1, 0.0, 0.0, 2.0, 0.0, 0.0, 0.0, 8.0);
        assert!(matches!(
            Inertia::new(asym),
            Err(RigidBodyError::AsymmetricInertia { row: 0, col: 1, .. })
        ));
        assert!(matches!(
            Inertia::diagonal(1.0, -1.0, 1.0),
            Err(RigidBodyError::NotPositiveDefinite { .. })
        ));
        assert!(matches!(
            Inertia::diagonal(1.0, f64::NAN, 1.0),
            Err(RigidBodyError::NonFiniteInertia { row: 1, col: 1, .. })
        ));
        let inertia = Inertia::diagonal(1.0, 2.0, 3.0).unwrap();
        assert!(matches!(
            RigidBody::new(inertia, -1.0, Matrix3::identity()),
            Err(RigidBodyError::InvalidSpringStiffness(_))
        ));
        assert!(matches!(
            RigidBody::new(inertia, 1.0, Matrix3::identity() * 2.0),
            Err(RigidBodyError::NotARotation { .. })
        ));
        let body = RigidBody::free(inertia);
        let state = RigidBody::seed_initial_state(SeedReading::Primary);
        let nan = Vector3::new(0.0, f64::NAN, 0.0);
        let config = StepConfig::default();
        assert!(matches!(
            body.advance(&state, &nan, 0.0, H, 1, config),
            Err(RigidBodyError::NonFiniteVector {
                name: "torque tau",
                ..
            })
        ));
        assert!(matches!(
            body.advance(&state, &Vector3::zeros(), 0.0, -H, 1, config),
            Err(RigidBodyError::InvalidStep { .. })
        ));
        let message = Inertia::diagonal(1.0, -1.0, 1.0).unwrap_err().to_string();
        assert!(message.contains("positive definite"), "{message}");
    }

    /// physics.md §4.4: torsion-free, metric-compatible, geodesics are Euler's equation, and
    /// for I = 𝟙 the sectional curvature is ¼.
    #[test]
    fn connection_and_curvature_identities() {
        let inertia =
            Inertia::new(Matrix3::new(2.0, 0.3, -0.1, 0.3, 3.0, 0.2, -0.1, 0.2, 5.0)).unwrap();
        let i = inertia.matrix();
        let (x, y, z) = (
            Vector3::new(0.3, -1.1, 0.7),
            Vector3::new(-0.4, 0.2, 0.9),
            Vector3::new(1.2, 0.5, -0.6),
        );
        let metric = |a: &Vector3<f64>, b: &Vector3<f64>| a.dot(&(i * b));
        let torsion = inertia.connection(&x, &y) - inertia.connection(&y, &x) - x.cross(&y);
        assert!(torsion.norm() < 1e-14);
        let compat =
            metric(&inertia.connection(&x, &y), &z) + metric(&y, &inertia.connection(&x, &z));
        assert!(compat.abs() < 1e-14);
        let geodesic = inertia.connection(&x, &x) + inertia.inverse() * (i * x).cross(&x);
        assert!(geodesic.norm() < 1e-14);
        let w = Vector3::new(0.1, 0.8, -0.3);
        let skew =
            metric(&inertia.curvature(&x, &y, &z), &w) + metric(&inertia.curvature(&x, &y, &w), &z);
        assert!(skew.abs() < 1e-13);
        let round = Inertia::diagonal(1.0, 1.0, 1.0).unwrap();
        let (e1, e2) = (Vector3::x(), Vector3::y());
        assert_relative_eq!(
            round.curvature(&e1, &e2, &e2).dot(&e1),
            0.25,
            epsilon = 1e-15
        );
    }

    /// T-SO3-2: without correction 10⁴ steps stay below 5e-12; with Björck 10⁶ below 1e-12.
    #[test]
    fn t_so3_2_orthogonality() {
        let body = RigidBody::seed(0.0).unwrap();
        let zero = Vector3::zeros();
        let run = |steps: usize, reorthonormalize: bool| {
            let mut states = [RigidBody::seed_initial_state(SeedReading::Primary)];
            let mut worst = 0.0_f64;
            let config = StepConfig {
                integrator: Integrator::Rkmk4,
                reorthonormalize,
            };
            integrate_coupled(
                &mut states,
                0.0,
                H,
                steps,
                config,
                |_, s| [body.rate(&s[0], &zero)],
                |_, _, s| worst = worst.max(orthogonality_error(&s[0].attitude)),
            );
            worst
        };
        let raw = run(10_000, false);
        let corrected = run(1_000_000, true);
        println!("T-SO3-2 max|RᵀR−1|: 1e4 steps raw {raw:.2e}, 1e6 steps Björck {corrected:.2e}");
        assert!(raw < 5e-12, "raw {raw:e}");
        assert!(corrected < 1e-12, "corrected {corrected:e}");
    }

    /// T-SO3-3: torque-free energy and momentum, RKMK4 h = 1e-3 over 100 s; Lie–Euler is O(h).
    #[test]
    fn t_so3_3_free_body_invariants() {
        let body = RigidBody::seed(0.0).unwrap();
        let (de, dl, _) = drifts(&body, StepConfig::default(), H, 100_000);
        let raw = StepConfig {
            integrator: Integrator::Rkmk4,
            reorthonormalize: false,
        };
        let (de_raw, dl_raw, _) = drifts(&body, raw, H, 100_000);
        println!(
            "T-SO3-3 RKMK4 100 s: |ΔE| {de:.2e} |ΔL| {dl:.2e} (Björck), |ΔE| {de_raw:.2e} |ΔL| {dl_raw:.2e} (raw); ref 1.7e-14, 6.7e-13 / 1.4e-11"
        );
        assert!(de < 1e-10 && dl < 1e-9);
        assert!(de_raw < 1e-10 && dl_raw < 1e-9);

        let euler = StepConfig {
            integrator: Integrator::LieEuler,
            reorthonormalize: true,
        };
        let (de_euler, _, _) = drifts(&body, euler, H, 20_000);
        let (de_euler_half, _, _) = drifts(&body, euler, H / 2.0, 40_000);
        println!(
            "T-SO3-3 Lie–Euler 20 s: |ΔE| {de_euler:.4} (ref 0.0596), h/2: {de_euler_half:.4}, ratio {:.2}",
            de_euler / de_euler_half
        );
        assert_relative_eq!(de_euler, 0.0596, max_relative = 5e-3);
        let ratio = de_euler / de_euler_half;
        assert!((1.7..2.3).contains(&ratio), "Lie–Euler ratio {ratio}");
    }

    /// T-SO3-4: energy with the seed spring, RKMK4 h = 1e-3 over 100 s.
    #[test]
    fn t_so3_4_spring_energy() {
        let body = RigidBody::seed(1.0).unwrap();
        let (de, _, _) = drifts(&body, StepConfig::default(), H, 100_000);
        let euler = StepConfig {
            integrator: Integrator::LieEuler,
            reorthonormalize: true,
        };
        let (de_euler, _, _) = drifts(&body, euler, H, 20_000);
        println!(
            "T-SO3-4 spring: RKMK4 |ΔE| {de:.2e} (ref 9.2e-14); Lie–Euler 20 s {de_euler:.4} (ref 0.0393)"
        );
        assert!(de < 1e-10);
        assert_relative_eq!(de_euler, 0.0393, max_relative = 5e-3);
    }

    /// RKMK4 is fourth order: halving h cuts the end-point error by about 16.
    #[test]
    fn rkmk4_is_fourth_order() {
        let body = RigidBody::seed(1.0).unwrap();
        let final_state =
            |h: f64| drifts(&body, StepConfig::default(), h, (2.0 / h).round() as usize).2;
        let reference = final_state(1e-3 / 8.0);
        let error = |h: f64| {
            let s = final_state(h);
            crate::so3::distance(&s.attitude, &reference.attitude)
                + (s.angular_velocity - reference.angular_velocity).norm()
        };
        let ratio = error(0.02) / error(0.01);
        println!("RKMK4 error ratio h = 0.02 / 0.01: {ratio:.2}");
        assert!((12.0..20.0).contains(&ratio), "ratio {ratio}");
    }

    #[test]
    fn advance_matches_integrate() {
        let body = RigidBody::seed(1.0).unwrap();
        let state = RigidBody::seed_initial_state(SeedReading::Primary);
        let torque = Vector3::new(0.1, -0.2, 0.05);
        let advanced = body
            .advance(&state, &torque, 0.0, 0.01, 10, StepConfig::default())
            .unwrap();
        let mut states = [state];
        integrate_coupled(
            &mut states,
            0.0,
            1e-3,
            10,
            StepConfig::default(),
            |_, s| [body.rate(&s[0], &torque)],
            |_, _, _| {},
        );
        assert_eq!(advanced, states[0]);
    }
}
