//! Tool regulation under constraints on the delta robot (physics.md §10; \[S1\] E43, E45–E51).
//!
//! The joint space q = θ carries the metric ⟨w₁, w₂⟩ = w₁ᵀM(θ)w₂ of §3.4. The torque
//! `τ = M u − G_tot` with `G_tot = G(θ) − m_eq g Jᵀe_z` gives `Dθ̇/Dt = u` (exact gravity
//! compensation; the law assumes F = 0 and b_v = 0, as §10 does). Two laws regulate the tool
//! x = P = FK(θ) to a target x_d:
//! - [`ToolLaw::Free`], E47: `u = −grad V − kθ̇`, V = ½k_x|P − x_d|².
//! - [`ToolLaw::Constrained`], E50–E51 with the projection P_N: the tool stays on the safety
//!   surface S = Φ⁻¹(0) of a [`SafetySphere`] while it moves along the gradient flow of V|_S;
//!   an optional [`Baumgarte`] term holds it on S under the sampled (zero-order-hold) law.
//!
//! [`ToolRegulator::evaluate`] returns τ with E, Φ, Ψ̇, Hess Ψ(θ̇, θ̇) and |grad Ψ|².
//! [`feedback_rk4_step`] integrates the plant of §3.4 with the law evaluated at every RK4
//! stage (the continuous law; h may be negative, for the central differences of T-C4).

use crate::delta::{Delta, DeltaError, DeltaState, Jacobian};
use nalgebra::{Matrix3, Vector3};

/// Largest |Φ(x_d)| (m) for which a target counts as on the safety surface.
pub const SURFACE_TOLERANCE: f64 = 1e-9;

/// Smallest accepted `|grad Ψ|² / tr(Λ⁻¹) = νᵀΛ⁻¹ν / tr(JM⁻¹Jᵀ)`: below it the tool cannot
/// move normal to S (a near-singular J), and the constrained law would divide by ≈ 0.
pub const GRADIENT_TOLERANCE: f64 = 1e-9;

/// Largest |FK(IK(x_d)) − x_d| (m) for which the target is a pose of the lower assembly mode.
const TARGET_ROUND_TRIP: f64 = 1e-9;

/// A rejected parameter, target or state of the tool regulator (physics.md §10).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ToolRegulationError {
    /// A scalar parameter is out of its range.
    #[error("tool regulation parameter {name} = {value} is invalid: it must be {requirement}")]
    InvalidParameter {
        /// `k_x`, `k`, `rho_S`, `omega_c`, `zeta_c` or `step h`.
        name: &'static str,
        /// Offending value.
        value: f64,
        /// What the value must satisfy.
        requirement: &'static str,
    },
    /// A vector parameter has a NaN or infinite component.
    #[error("tool regulation parameter {name} = {value:?} has a non-finite component")]
    NonFiniteParameter {
        /// `target x_d` or `surface centre c_S`.
        name: &'static str,
        /// The vector as given.
        value: [f64; 3],
    },
    /// The target is not a regular pose the tool can reach (IK fails, upper assembly mode, or
    /// a singular Jacobian there).
    #[error("tool regulation target x_d = {target:?} m cannot be reached by the tool: {reason}")]
    TargetUnreachable {
        /// x_d (m).
        target: [f64; 3],
        /// What the delta model reported.
        #[source]
        reason: Box<DeltaError>,
    },
    /// The constrained law's target is not on the safety surface.
    #[error(
        "tool regulation target x_d = {target:?} m is not on the safety surface S: Φ(x_d) = {residual:e} m (|Φ| must be <= {SURFACE_TOLERANCE:e})"
    )]
    TargetOffSurface {
        /// x_d (m).
        target: [f64; 3],
        /// Φ(x_d) (m).
        residual: f64,
    },
    /// A state that must lie on S (the start of a constrained run) does not.
    #[error(
        "tool regulation state theta = {theta:?} rad puts the tool off the safety surface S: Ψ = {residual:e} m (|Ψ| must be <= {tolerance:e})"
    )]
    StateOffSurface {
        /// θ (rad).
        theta: [f64; 3],
        /// Ψ(θ) = Φ(FK(θ)) (m).
        residual: f64,
        /// The tolerance asked for (m).
        tolerance: f64,
    },
    /// The tool is at the surface centre c_S, where ν = (P − c_S)/|P − c_S| is undefined.
    #[error("tool regulation: the tool P = {position:?} m is at the safety-surface centre c_S")]
    AtSurfaceCentre {
        /// P (m).
        position: [f64; 3],
    },
    /// |grad Ψ| ≈ 0: the tool cannot move normal to S at this pose.
    #[error(
        "tool regulation: |grad Ψ|² = νᵀΛ⁻¹ν = {norm_sq:e} at theta = {theta:?} rad is ≈ 0 (relative {relative:e} < {GRADIENT_TOLERANCE:e}): the tool cannot move normal to the safety surface"
    )]
    DegenerateSurfaceGradient {
        /// θ (rad).
        theta: [f64; 3],
        /// νᵀΛ⁻¹ν.
        norm_sq: f64,
        /// νᵀΛ⁻¹ν / tr(Λ⁻¹).
        relative: f64,
    },
    /// A kinematic or dynamic failure of the delta model.
    #[error(transparent)]
    Delta(#[from] DeltaError),
}

fn check_vector(name: &'static str, value: &Vector3<f64>) -> Result<(), ToolRegulationError> {
    if value.iter().all(|x| x.is_finite()) {
        Ok(())
    } else {
        Err(ToolRegulationError::NonFiniteParameter {
            name,
            value: (*value).into(),
        })
    }
}

fn check_scalar(name: &'static str, value: f64, positive: bool) -> Result<(), ToolRegulationError> {
    let ok = value.is_finite() && if positive { value > 0.0 } else { value >= 0.0 };
    if ok {
        Ok(())
    } else {
        Err(ToolRegulationError::InvalidParameter {
            name,
            value,
            requirement: if positive {
                "finite and > 0"
            } else {
                "finite and >= 0"
            },
        })
    }
}

/// Safety surface S = Φ⁻¹(0), `Φ(x) = |x − c_S| − ρ_S` (physics.md §10).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SafetySphere {
    centre: Vector3<f64>,
    radius: f64,
}

impl SafetySphere {
    /// Validates c_S finite and ρ_S finite and > 0.
    pub fn new(centre: Vector3<f64>, radius: f64) -> Result<Self, ToolRegulationError> {
        check_vector("surface centre c_S", &centre)?;
        check_scalar("rho_S", radius, true)?;
        Ok(Self { centre, radius })
    }

    /// The §10 default, a bowl through home: c_S = (0, 0, −0.35) m, ρ_S = 0.40 m (A).
    pub fn bowl() -> Self {
        Self {
            centre: Vector3::new(0.0, 0.0, -0.35),
            radius: 0.40,
        }
    }

    /// c_S (m).
    pub fn centre(&self) -> &Vector3<f64> {
        &self.centre
    }

    /// ρ_S (m).
    pub fn radius(&self) -> f64 {
        self.radius
    }

    /// Φ(x) = |x − c_S| − ρ_S (m).
    pub fn residual(&self, x: &Vector3<f64>) -> f64 {
        (x - self.centre).norm() - self.radius
    }
}

/// Baumgarte stabilisation of the sampled law (physics.md §10): β += (2ζ_cω_cΨ̇ + ω_c²Ψ)/(νᵀΛ⁻¹ν).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Baumgarte {
    /// ω_c (rad/s), default 200 (A).
    pub natural_frequency: f64,
    /// ζ_c, default 1 (A).
    pub damping_ratio: f64,
}

impl Default for Baumgarte {
    fn default() -> Self {
        Self {
            natural_frequency: 200.0,
            damping_ratio: 1.0,
        }
    }
}

/// Which regulation law (physics.md §10).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ToolLaw {
    /// E47: `τ = −k_xJᵀ(P − x_d) − kMθ̇ − G_tot`. The tool cuts straight through S.
    Free,
    /// E50–E51 with P_N: `τ = Jᵀ[−k_x(P − x_d) + (α − β)ν] − kMθ̇ − G_tot`, the tool on S.
    Constrained {
        /// The safety surface S.
        surface: SafetySphere,
        /// The Baumgarte term for the sampled law (None for the continuous law).
        baumgarte: Option<Baumgarte>,
    },
}

/// Parameters of [`ToolRegulator`] (physics.md §10).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ToolRegulationParams {
    /// Target x_d (m).
    pub target: Vector3<f64>,
    /// Tool stiffness k_x (N/m), default 200 (A; \[S1\]: 1).
    pub stiffness: f64,
    /// Damping k (1/s), default 20 (A).
    pub damping: f64,
    /// The law.
    pub law: ToolLaw,
}

impl ToolRegulationParams {
    /// The §10 defaults (k_x = 200 N/m, k = 20 s⁻¹) for `target` and `law`.
    pub fn new(target: Vector3<f64>, law: ToolLaw) -> Self {
        Self {
            target,
            stiffness: 200.0,
            damping: 20.0,
            law,
        }
    }
}

/// What [`ToolRegulator::evaluate`] computes at one state (physics.md §10).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ToolOutput {
    /// Joint torque τ (N·m).
    pub torque: Vector3<f64>,
    /// Tool position P = FK(θ) (m).
    pub position: Vector3<f64>,
    /// Tool velocity Ṗ = Jθ̇ (m/s).
    pub velocity: Vector3<f64>,
    /// E = ½θ̇ᵀMθ̇ + ½k_x|P − x_d|² (J), non-increasing (E49).
    pub energy: f64,
    /// The surface terms, for the constrained law.
    pub surface: Option<SurfaceTerms>,
}

/// The constraint quantities of physics.md §10 at one state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SurfaceTerms {
    /// Ψ = Φ(P) (m).
    pub residual: f64,
    /// Ψ̇ = ν·Ṗ (m/s).
    pub rate: f64,
    /// ν = (P − c_S)/|P − c_S|.
    pub normal: Vector3<f64>,
    /// Hess Ψ(θ̇, θ̇) = Ṗᵀ∇²ΦṖ + νᵀ(𝟙 − m_eqΛ⁻¹)a_c (m/s²).
    pub hessian: f64,
    /// |grad Ψ|² = νᵀΛ⁻¹ν, Λ⁻¹ = JM⁻¹Jᵀ.
    pub gradient_norm_sq: f64,
    /// ∂Ψ/∂θ = Jᵀν (m/rad).
    pub differential: Vector3<f64>,
    /// α = k_x(P − x_d)ᵀΛ⁻¹ν/(νᵀΛ⁻¹ν) (N).
    pub alpha: f64,
    /// β = Hess Ψ(θ̇,θ̇)/(νᵀΛ⁻¹ν), plus the Baumgarte term if set (N).
    pub beta: f64,
}

/// The metric quantities of one state (θ, θ̇): P, Ṗ, J, M, M⁻¹Jᵀ, Λ⁻¹, a_c, G_tot.
struct Metric {
    position: Vector3<f64>,
    velocity: Vector3<f64>,
    jacobian: Jacobian,
    mass: Matrix3<f64>,
    lambda_inv: Matrix3<f64>,
    accel_term: Vector3<f64>,
    gravity: Vector3<f64>,
}

/// Tool regulator of physics.md §10 on a delta model.
///
/// # Example
/// At rest on S the constrained law keeps Ψ̈ = 0: it holds the tool's normal acceleration at 0.
/// ```
/// use models::delta::{DeltaParams, DeltaState};
/// use models::tool_regulation::{SafetySphere, ToolLaw, ToolRegulationParams, ToolRegulator};
/// use nalgebra::Vector3;
/// let delta = DeltaParams::default().validate()?;
/// let target = Vector3::new(0.10, 0.15, -0.35 - (0.16f64 - 0.0325).sqrt());
/// let law = ToolLaw::Constrained { surface: SafetySphere::bowl(), baumgarte: None };
/// let regulator = ToolRegulator::new(delta.clone(), ToolRegulationParams::new(target, law))?;
/// let start = Vector3::new(-0.20, 0.0, -0.35 - (0.12f64).sqrt());
/// let state = DeltaState { theta: delta.ik(&start)?, dtheta: Vector3::zeros() };
/// let output = regulator.evaluate(&state)?;
/// let accel = delta.forward_dynamics(&state.theta, &state.dtheta, &output.torque, &Vector3::zeros())?;
/// let normal = output.surface.unwrap().normal;
/// let jacobian = delta.jacobian(&state.theta, &output.position)?;
/// assert!(normal.dot(&(jacobian.j * accel)).abs() < 1e-12);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct ToolRegulator {
    delta: Delta,
    params: ToolRegulationParams,
}

impl ToolRegulator {
    /// Validates the parameters and the target: k_x > 0, k ≥ 0, ω_c > 0, ζ_c ≥ 0 (finite);
    /// x_d finite and a regular lower-mode pose ([`ToolRegulationError::TargetUnreachable`]);
    /// for the constrained law x_d on S ([`ToolRegulationError::TargetOffSurface`]; a surface
    /// the tool cannot reach has no such target) with |grad Ψ| > 0 there.
    pub fn new(delta: Delta, params: ToolRegulationParams) -> Result<Self, ToolRegulationError> {
        check_scalar("k_x", params.stiffness, true)?;
        check_scalar("k", params.damping, false)?;
        check_vector("target x_d", &params.target)?;
        let target = params.target;
        if let ToolLaw::Constrained { surface, baumgarte } = &params.law {
            SafetySphere::new(surface.centre, surface.radius)?;
            if let Some(b) = baumgarte {
                check_scalar("omega_c", b.natural_frequency, true)?;
                check_scalar("zeta_c", b.damping_ratio, false)?;
            }
            let residual = surface.residual(&target);
            if residual.abs() > SURFACE_TOLERANCE {
                return Err(ToolRegulationError::TargetOffSurface {
                    target: target.into(),
                    residual,
                });
            }
        }
        let unreachable = |reason: DeltaError| ToolRegulationError::TargetUnreachable {
            target: target.into(),
            reason: Box::new(reason),
        };
        let theta = delta.ik(&target).map_err(unreachable)?;
        let assembled = delta.fk(&theta).map_err(unreachable)?;
        if (assembled - target).norm() > TARGET_ROUND_TRIP {
            return Err(unreachable(DeltaError::UpperAssemblyMode {
                position: target.into(),
                assembled: assembled.into(),
            }));
        }
        let regulator = Self { delta, params };
        // A regular Jacobian and, on S, a non-degenerate grad Ψ at the target.
        regulator
            .evaluate(&DeltaState {
                theta,
                dtheta: Vector3::zeros(),
            })
            .map_err(|error| match error {
                ToolRegulationError::Delta(reason) => unreachable(reason),
                other => other,
            })?;
        Ok(regulator)
    }

    /// The delta model.
    pub fn delta(&self) -> &Delta {
        &self.delta
    }

    /// The parameters.
    pub fn params(&self) -> &ToolRegulationParams {
        &self.params
    }

    fn metric(&self, state: &DeltaState) -> Result<Metric, ToolRegulationError> {
        let delta = &self.delta;
        let position = delta.fk(&state.theta)?;
        let jacobian = delta.jacobian(&state.theta, &position)?;
        let j = jacobian.j;
        let velocity = j * state.dtheta;
        let accel_term = delta.accel_term(&jacobian, &state.dtheta, &velocity);
        let m_eq = delta.translating_mass();
        let mass = Matrix3::identity() * delta.arm_inertia() + j.transpose() * j * m_eq;
        let cholesky = mass.cholesky().ok_or(DeltaError::MassMatrixNotPositive {
            theta: state.theta.into(),
        })?;
        let lambda_inv = j * cholesky.solve(&j.transpose());
        let gravity = delta.gravity_torque(&state.theta)
            - j.transpose() * Vector3::z() * (m_eq * delta.params().gravity);
        Ok(Metric {
            position,
            velocity,
            jacobian,
            mass,
            lambda_inv,
            accel_term,
            gravity,
        })
    }

    /// τ and the §10 quantities at `state` (physics.md §10). Errors: every delta failure
    /// (FK, singular N or S), and for the constrained law P = c_S or |grad Ψ| ≈ 0.
    pub fn evaluate(&self, state: &DeltaState) -> Result<ToolOutput, ToolRegulationError> {
        let metric = self.metric(state)?;
        let params = &self.params;
        let (k_x, k) = (params.stiffness, params.damping);
        let j_t = metric.jacobian.j.transpose();
        let error = metric.position - params.target;
        let mut force = -error * k_x;
        let surface = match &params.law {
            ToolLaw::Free => None,
            ToolLaw::Constrained { surface, baumgarte } => {
                let terms = self.surface_terms(state, &metric, surface, baumgarte.as_ref())?;
                force += terms.normal * (terms.alpha - terms.beta);
                Some(terms)
            }
        };
        let torque = j_t * force - metric.mass * state.dtheta * k - metric.gravity;
        let energy = 0.5 * state.dtheta.dot(&(metric.mass * state.dtheta))
            + 0.5 * k_x * error.norm_squared();
        Ok(ToolOutput {
            torque,
            position: metric.position,
            velocity: metric.velocity,
            energy,
            surface,
        })
    }

    fn surface_terms(
        &self,
        state: &DeltaState,
        metric: &Metric,
        surface: &SafetySphere,
        baumgarte: Option<&Baumgarte>,
    ) -> Result<SurfaceTerms, ToolRegulationError> {
        let offset = metric.position - surface.centre;
        let distance = offset.norm();
        if distance <= f64::EPSILON * surface.radius {
            return Err(ToolRegulationError::AtSurfaceCentre {
                position: metric.position.into(),
            });
        }
        let normal = offset / distance;
        let residual = distance - surface.radius;
        let velocity = metric.velocity;
        let rate = normal.dot(&velocity);
        let gradient_norm_sq = gradient_norm_sq(&metric.lambda_inv, &normal, &state.theta)?;
        // Ṗᵀ∇²ΦṖ with ∇²Φ = (𝟙 − ννᵀ)/|P − c_S|.
        let curvature = (velocity.norm_squared() - rate * rate) / distance;
        let m_eq = self.delta.translating_mass();
        let geodesic_accel = metric.accel_term - metric.lambda_inv * metric.accel_term * m_eq;
        let hessian = curvature + normal.dot(&geodesic_accel);
        let error = metric.position - self.params.target;
        let alpha =
            self.params.stiffness * error.dot(&(metric.lambda_inv * normal)) / gradient_norm_sq;
        let mut beta = hessian / gradient_norm_sq;
        if let Some(b) = baumgarte {
            let (omega, zeta) = (b.natural_frequency, b.damping_ratio);
            beta += (2.0 * zeta * omega * rate + omega * omega * residual) / gradient_norm_sq;
        }
        Ok(SurfaceTerms {
            residual,
            rate,
            normal,
            hessian,
            gradient_norm_sq,
            differential: metric.jacobian.j.transpose() * normal,
            alpha,
            beta,
        })
    }

    /// τ alone ([`Self::evaluate`]).
    pub fn torque(&self, state: &DeltaState) -> Result<Vector3<f64>, ToolRegulationError> {
        Ok(self.evaluate(state)?.torque)
    }

    /// The geodesic torque `τ = −G_tot(θ)` (u = 0, Dθ̇/Dt = 0), physics.md §10.
    pub fn geodesic_torque(&self, state: &DeltaState) -> Result<Vector3<f64>, ToolRegulationError> {
        Ok(-self.metric(state)?.gravity)
    }

    /// Checks that `state` puts the tool on S to `tolerance` (m), as a constrained run that
    /// starts at rest must; the free law has no surface and always passes.
    pub fn check_on_surface(
        &self,
        state: &DeltaState,
        tolerance: f64,
    ) -> Result<(), ToolRegulationError> {
        if let ToolLaw::Constrained { surface, .. } = &self.params.law {
            let residual = surface.residual(&self.delta.fk(&state.theta)?);
            // Written so that a NaN residual or tolerance is refused too.
            let on_surface = residual.abs() <= tolerance;
            if !on_surface {
                return Err(ToolRegulationError::StateOffSurface {
                    theta: state.theta.into(),
                    residual,
                    tolerance,
                });
            }
        }
        Ok(())
    }
}

/// νᵀΛ⁻¹ν, refused when it is ≈ 0 relative to tr(Λ⁻¹) ([`GRADIENT_TOLERANCE`]).
fn gradient_norm_sq(
    lambda_inv: &Matrix3<f64>,
    normal: &Vector3<f64>,
    theta: &Vector3<f64>,
) -> Result<f64, ToolRegulationError> {
    let norm_sq = normal.dot(&(lambda_inv * normal));
    let relative = norm_sq / lambda_inv.trace();
    if relative.is_finite() && relative >= GRADIENT_TOLERANCE {
        Ok(norm_sq)
    } else {
        Err(ToolRegulationError::DegenerateSurfaceGradient {
            theta: (*theta).into(),
            norm_sq,
            relative,
        })
    }
}

/// One classical RK4 step of the plant of physics.md §3.4 (F = 0) over h with the torque
/// `law(stage state)` evaluated at every stage: the continuous law of §10 (T-C1, T-C2) or
/// the geodesic `τ = −G_tot` (T-C4). h may be negative (a backward step); it must be finite
/// and non-zero. Hard stops are not applied.
pub fn feedback_rk4_step<L>(
    delta: &Delta,
    state: &DeltaState,
    h: f64,
    mut law: L,
) -> Result<DeltaState, ToolRegulationError>
where
    L: FnMut(&DeltaState) -> Result<Vector3<f64>, ToolRegulationError>,
{
    if !(h.is_finite() && h != 0.0) {
        return Err(ToolRegulationError::InvalidParameter {
            name: "step h",
            value: h,
            requirement: "finite and non-zero",
        });
    }
    let mut derivative = |x: &DeltaState| -> Result<DeltaState, ToolRegulationError> {
        let tau = law(x)?;
        Ok(DeltaState {
            theta: x.dtheta,
            dtheta: delta.forward_dynamics(&x.theta, &x.dtheta, &tau, &Vector3::zeros())?,
        })
    };
    let advance = |k: &DeltaState, dt: f64| DeltaState {
        theta: state.theta + k.theta * dt,
        dtheta: state.dtheta + k.dtheta * dt,
    };
    let k1 = derivative(state)?;
    let k2 = derivative(&advance(&k1, h / 2.0))?;
    let k3 = derivative(&advance(&k2, h / 2.0))?;
    let k4 = derivative(&advance(&k3, h))?;
    Ok(DeltaState {
        theta: state.theta + (k1.theta + (k2.theta + k3.theta) * 2.0 + k4.theta) * (h / 6.0),
        dtheta: state.dtheta + (k1.dtheta + (k2.dtheta + k3.dtheta) * 2.0 + k4.dtheta) * (h / 6.0),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::delta::DeltaParams;
    use approx::assert_relative_eq;

    const TICKS_PER_SECOND: usize = 6000;
    const H: f64 = 1.0 / 6000.0;
    /// Joint period Δ = 0.5 ms = 3 ticks of 1/6000 s (physics.md §1).
    const JOINT_TICKS: usize = 3;

    /// x_a = (−0.20, 0, −0.6964101615), exactly on S: z = −0.35 − √(0.4² − 0.2²). The
    /// 10-digit print is 1.4e-11 m off S, which would dominate max|Φ| of T-C1.
    fn start() -> Vector3<f64> {
        Vector3::new(-0.20, 0.0, -0.35 - (0.16f64 - 0.04).sqrt())
    }

    /// x_b = (0.10, 0.15, −0.7070714214), exactly on S: z = −0.35 − √(0.4² − 0.1² − 0.15²).
    fn goal() -> Vector3<f64> {
        Vector3::new(0.10, 0.15, -0.35 - (0.16f64 - 0.01 - 0.0225).sqrt())
    }

    #[test]
    fn test_points_are_the_printed_ones_on_the_surface() {
        assert!((start().z - -0.6964101615).abs() < 5e-11);
        assert!((goal().z - -0.7070714214).abs() < 5e-11);
        let surface = SafetySphere::bowl();
        assert!(surface.residual(&start()).abs() < 1e-16);
        assert!(surface.residual(&goal()).abs() < 1e-16);
    }

    fn constrained(baumgarte: Option<Baumgarte>) -> ToolLaw {
        ToolLaw::Constrained {
            surface: SafetySphere::bowl(),
            baumgarte,
        }
    }

    fn regulator(law: ToolLaw) -> ToolRegulator {
        let delta = DeltaParams::default().validate().unwrap();
        ToolRegulator::new(delta, ToolRegulationParams::new(goal(), law)).unwrap()
    }

    /// What a 2 s run records, sampled after every plant step (and at t = 0).
    struct Run {
        /// |P − x_b| per tick (index = tick).
        error: Vec<f64>,
        /// Φ(P) per tick.
        phi: Vec<f64>,
        /// E per tick (with the τ of the law at that state).
        energy: Vec<f64>,
        max_rate_norm: f64,
        max_rate_component: f64,
        max_torque: f64,
    }

    impl Run {
        /// t_ε: the first tick after the last one with |P − x_d| ≥ ε, in s.
        fn settling_time(&self, epsilon: f64) -> f64 {
            let last = self.error.iter().rposition(|e| *e >= epsilon).unwrap();
            (last + 1) as f64 / TICKS_PER_SECOND as f64
        }

        fn at(&self, values: &[f64], t: f64) -> f64 {
            values[(t * TICKS_PER_SECOND as f64).round() as usize]
        }

        /// (max |Φ|, Φ there, its time).
        fn worst_phi(&self) -> (f64, f64, f64) {
            let (tick, phi) = self
                .phi
                .iter()
                .enumerate()
                .max_by(|a, b| a.1.abs().total_cmp(&b.1.abs()))
                .unwrap();
            (phi.abs(), *phi, tick as f64 / TICKS_PER_SECOND as f64)
        }

        fn max_energy_increase(&self) -> f64 {
            self.energy
                .windows(2)
                .map(|w| w[1] - w[0])
                .fold(f64::NEG_INFINITY, f64::max)
        }
    }

    /// 2 s from rest at x_a with RK4, h = 1/6000 s. `sampled`: τ from the state at the start
    /// of each 0.5 ms period and held (the plant's own RK4); else the law at every stage.
    fn run(law: ToolLaw, sampled: bool) -> Run {
        let regulator = regulator(law);
        let delta = regulator.delta().clone();
        let mut state = DeltaState {
            theta: delta.ik(&start()).unwrap(),
            dtheta: Vector3::zeros(),
        };
        regulator.check_on_surface(&state, 1e-9).unwrap();
        let surface = SafetySphere::bowl();
        let steps = 2 * TICKS_PER_SECOND;
        let mut out = Run {
            error: Vec::with_capacity(steps + 1),
            phi: Vec::with_capacity(steps + 1),
            energy: Vec::with_capacity(steps + 1),
            max_rate_norm: 0.0,
            max_rate_component: 0.0,
            max_torque: 0.0,
        };
        let mut held = Vector3::zeros();
        for tick in 0..=steps {
            let output = regulator.evaluate(&state).unwrap();
            out.error.push((output.position - goal()).norm());
            out.phi.push(surface.residual(&output.position));
            out.energy.push(output.energy);
            out.max_rate_norm = out.max_rate_norm.max(state.dtheta.norm());
            out.max_rate_component = out.max_rate_component.max(state.dtheta.amax());
            if tick == steps {
                break;
            }
            if sampled {
                if tick % JOINT_TICKS == 0 {
                    held = output.torque;
                    out.max_torque = out.max_torque.max(held.amax());
                }
                state = delta.rk4_step(&state, &held, &Vector3::zeros(), H).unwrap();
            } else {
                out.max_torque = out.max_torque.max(output.torque.amax());
                state = feedback_rk4_step(&delta, &state, H, |x| regulator.torque(x)).unwrap();
            }
        }
        out
    }

    fn report_settling(name: &str, run: &Run, epsilon: f64, reference: f64) {
        let measured = run.settling_time(epsilon);
        println!("{name}: t_{epsilon:e} {measured:.6} s (ref {reference})");
        // ±2 ticks (physics.md §10).
        assert!(
            (measured - reference).abs() <= 2.0 / TICKS_PER_SECOND as f64 + 1e-9,
            "{name}: t_{epsilon} = {measured} s vs ref {reference} s"
        );
    }

    /// T-C1: the continuous constrained law keeps the tool on S and regulates it to x_b.
    #[test]
    fn t_c1_continuous_law() {
        let run = run(constrained(None), false);
        let e0 = run.energy[0];
        let e_025 = run.at(&run.error, 0.25);
        let e_05 = run.at(&run.error, 0.5);
        let (max_phi, _, _) = run.worst_phi();
        let final_error = *run.error.last().unwrap();
        let rise = run.max_energy_increase();
        println!(
            "T-C1: E(0) {e0:.10} (ref 11.2613662463), |P−x_b|(0.25) {e_025:.10} (ref 0.0936780096), |P−x_b|(0.5) {e_05:.10} (ref 0.0090249331)"
        );
        println!(
            "T-C1: max|θ̇| {:.7} (largest component; max of the norm {:.7}) (ref 2.614453), max|Φ| {max_phi:.3e} (ref 1.29e-14), |P(2)−x_b| {final_error:.4e} (ref 1.3751e-9), max ΔE {rise:.2e}, max|τ| {:.2} (ref 16.26)",
            run.max_rate_component, run.max_rate_norm, run.max_torque
        );
        assert_relative_eq!(e0, 11.2613662463, max_relative = 1e-7);
        assert_relative_eq!(e_025, 0.0936780096, max_relative = 1e-7);
        assert_relative_eq!(e_05, 0.0090249331, max_relative = 1e-7);
        report_settling("T-C1", &run, 1e-3, 0.695500);
        report_settling("T-C1", &run, 1e-4, 0.863833);
        // |θ̇| is the largest joint rate, max_i |θ̇_i| (the Euclidean norm peaks at 3.10).
        // Six printed decimals: 1e-7 relative plus half a unit of the last digit.
        assert_relative_eq!(
            run.max_rate_component,
            2.614453,
            max_relative = 1e-7 + 0.5e-6 / 2.614453
        );
        assert!(max_phi < 1e-9, "max|Φ| = {max_phi:e}");
        // E49: Ė = −kθ̇ᵀMθ̇ ≤ 0; per step only round-off may show (E ~ 10 J).
        assert!(rise <= 1e-12, "E rose by {rise:e} J in one step");
        assert!(final_error < 1e-7);
        assert_relative_eq!(final_error, 1.3751e-9, max_relative = 1e-3);
        assert_relative_eq!(run.max_torque, 16.26, max_relative = 5e-4);
    }

    /// T-C2: E47 alone cuts inside the bowl (Φ < 0) on its way to x_b.
    #[test]
    fn t_c2_e47_only() {
        let run = run(ToolLaw::Free, false);
        let (max_phi, phi_there, t_there) = run.worst_phi();
        let phi_05 = run.at(&run.phi, 0.5);
        let phi_1 = run.at(&run.phi, 1.0);
        let rise = run.max_energy_increase();
        println!(
            "T-C2: max|Φ| {max_phi:.6e} at t = {t_there:.6} with Φ = {phi_there:.6e} (ref 3.403095e-2 at 0.167167, Φ < 0), Φ(0.5) {phi_05:.4e} (ref −7.0599e-3), Φ(1) {phi_1:.4e} (ref −7.6861e-4), max|τ| {:.2} (ref 24.02), max ΔE {rise:.2e}",
            run.max_torque
        );
        assert_relative_eq!(max_phi, 3.403095e-2, max_relative = 1e-6);
        assert!(phi_there < 0.0);
        assert!((t_there - 0.167167).abs() <= 2.0 / TICKS_PER_SECOND as f64);
        // Five printed digits.
        assert_relative_eq!(phi_05, -7.0599e-3, max_relative = 1e-4);
        assert_relative_eq!(phi_1, -7.6861e-4, max_relative = 1e-4);
        report_settling("T-C2", &run, 1e-3, 0.945333);
        assert!(rise <= 1e-12, "E rose by {rise:e} J in one step");
        assert_relative_eq!(run.max_torque, 24.02, max_relative = 5e-4);
    }

    /// T-C3: the sampled law (τ held 0.5 ms) drifts off S; the Baumgarte term holds it.
    #[test]
    fn t_c3_sampled_law() {
        let with = run(constrained(Some(Baumgarte::default())), true);
        let without = run(constrained(None), true);
        let (max_with, _, t_with) = with.worst_phi();
        let (max_without, _, t_without) = without.worst_phi();
        println!(
            "T-C3: with Baumgarte max|Φ| {max_with:.6e} at t = {t_with:.6} (ref 3.886848e-7 at 0.044667); without max|Φ| {max_without:.4e} at t = {t_without:.6} (ref 4.8277e-5)"
        );
        assert!(max_with < 1e-6);
        assert_relative_eq!(max_with, 3.886848e-7, max_relative = 1e-5);
        assert!((t_with - 0.044667).abs() <= 2.0 / TICKS_PER_SECOND as f64);
        report_settling("T-C3 with Baumgarte", &with, 1e-3, 0.696667);
        assert_relative_eq!(max_without, 4.8277e-5, max_relative = 1e-4);
        assert!(max_without > 100.0 * max_with);
    }

    /// T-C4: Hess Ψ(θ̇,θ̇) at (IK(x_a), (1, −0.5, 0.3)), against Ψ̈ along the geodesic
    /// (τ = −G_tot) by central differences; |grad Ψ|²; ∂Ψ/∂θ = Jᵀν.
    #[test]
    fn t_c4_hessian() {
        let regulator = regulator(constrained(None));
        let delta = regulator.delta().clone();
        let surface = SafetySphere::bowl();
        let state = DeltaState {
            theta: delta.ik(&start()).unwrap(),
            dtheta: Vector3::new(1.0, -0.5, 0.3),
        };
        let terms = regulator.evaluate(&state).unwrap().surface.unwrap();
        let psi = |s: &DeltaState| surface.residual(&delta.fk(&s.theta).unwrap());
        // Ψ(±h) along the geodesic, each in 50 RK4 substeps (truncation ≪ round-off / h²).
        let h = 5e-4;
        let geodesic = |sign: f64| {
            let mut s = state;
            for _ in 0..50 {
                s = feedback_rk4_step(&delta, &s, sign * h / 50.0, |x| {
                    regulator.geodesic_torque(x)
                })
                .unwrap();
            }
            psi(&s)
        };
        let second_difference = (geodesic(1.0) - 2.0 * psi(&state) + geodesic(-1.0)) / (h * h);
        // ∂Ψ/∂θ by central differences, ε = 1e-6 rad.
        let epsilon = 1e-6;
        let numeric = Vector3::from_fn(|i, _| {
            let mut plus = state;
            let mut minus = state;
            plus.theta[i] += epsilon;
            minus.theta[i] -= epsilon;
            (psi(&plus) - psi(&minus)) / (2.0 * epsilon)
        });
        let differential_error = (numeric - terms.differential).amax();
        println!(
            "T-C4: Hess Ψ(θ̇,θ̇) {:.12} (ref 0.299823909844), geodesic Ψ̈ {second_difference:.12} (diff {:.1e}, ref 4e-10), |grad Ψ|² {:.10} (ref 0.3373733980), |∂Ψ/∂θ − Jᵀν| {differential_error:.1e}",
            terms.hessian,
            (second_difference - terms.hessian).abs(),
            terms.gradient_norm_sq
        );
        assert!((terms.hessian - 0.299823909844).abs() < 1e-10);
        // The second difference has a truncation error h²Ψ⁽⁴⁾/12 ≈ −3.3e-10 (measured: −5.3e-9
        // at h = 2e-3, scaling as h²) and the round-off of Ψ (~1e-16 m) over h², ~4e-10:
        // the ref's 4e-10 is of that size, and 1e-9 bounds the sum.
        assert!((second_difference - terms.hessian).abs() < 1e-9);
        assert_relative_eq!(terms.gradient_norm_sq, 0.3373733980, max_relative = 1e-9);
        assert!(differential_error < 1e-9);
        // The geodesic torque makes u = 0: Ψ̈ = Hess Ψ + ⟨grad Ψ, u⟩ reduces to the Hessian.
        let output = regulator.evaluate(&state).unwrap();
        assert!(output.surface.unwrap().residual.abs() < 1e-9);
    }

    #[test]
    fn bad_targets_surfaces_and_gains_are_errors_naming_them() {
        let delta = DeltaParams::default().validate().unwrap();
        let make = |params: ToolRegulationParams| ToolRegulator::new(delta.clone(), params);
        let message = |e: ToolRegulationError| e.to_string();
        // Target off the surface.
        let off = make(ToolRegulationParams::new(
            Vector3::new(0.0, 0.0, -0.70),
            constrained(None),
        ))
        .unwrap_err();
        assert!(matches!(off, ToolRegulationError::TargetOffSurface { .. }));
        assert!(message(off).contains("target x_d"));
        // An unreachable target (above the workspace, §8 T-K5) for the free law.
        let far = make(ToolRegulationParams::new(
            Vector3::new(0.0, 0.0, -0.40),
            ToolLaw::Free,
        ))
        .unwrap_err();
        assert!(matches!(far, ToolRegulationError::TargetUnreachable { .. }));
        assert!(message(far).contains("target x_d"));
        // A surface the tool cannot reach: a small sphere around an unreachable point; its
        // targets are out of reach.
        let small = SafetySphere::new(Vector3::new(0.0, 0.0, -0.30), 0.05).unwrap();
        let unreachable_surface = make(ToolRegulationParams::new(
            Vector3::new(0.0, 0.0, -0.35),
            ToolLaw::Constrained {
                surface: small,
                baumgarte: None,
            },
        ))
        .unwrap_err();
        assert!(matches!(
            unreachable_surface,
            ToolRegulationError::TargetUnreachable { .. }
        ));
        // Parameters.
        for (params, name) in [
            (
                ToolRegulationParams {
                    stiffness: 0.0,
                    ..ToolRegulationParams::new(goal(), ToolLaw::Free)
                },
                "k_x",
            ),
            (
                ToolRegulationParams {
                    damping: f64::NAN,
                    ..ToolRegulationParams::new(goal(), ToolLaw::Free)
                },
                "k",
            ),
            (
                ToolRegulationParams::new(
                    goal(),
                    ToolLaw::Constrained {
                        surface: SafetySphere {
                            centre: Vector3::new(0.0, 0.0, -0.35),
                            radius: -0.4,
                        },
                        baumgarte: None,
                    },
                ),
                "rho_S",
            ),
            (
                ToolRegulationParams::new(
                    goal(),
                    constrained(Some(Baumgarte {
                        natural_frequency: 0.0,
                        damping_ratio: 1.0,
                    })),
                ),
                "omega_c",
            ),
        ] {
            let error = make(params).unwrap_err();
            assert!(
                matches!(error, ToolRegulationError::InvalidParameter { name: n, .. } if n == name),
                "{error}"
            );
        }
        let nan_target = make(ToolRegulationParams::new(
            Vector3::new(f64::NAN, 0.0, -0.7),
            ToolLaw::Free,
        ))
        .unwrap_err();
        assert!(message(nan_target).contains("target x_d"));
        assert!(SafetySphere::new(Vector3::new(0.0, f64::INFINITY, 0.0), 0.4).is_err());
        // A start off S is refused by the surface check.
        let regulator = make(ToolRegulationParams::new(goal(), constrained(None))).unwrap();
        let home = DeltaState {
            theta: delta.ik(&Vector3::new(0.0, 0.0, -0.70)).unwrap(),
            dtheta: Vector3::zeros(),
        };
        assert!(matches!(
            regulator.check_on_surface(&home, 1e-9),
            Err(ToolRegulationError::StateOffSurface { .. })
        ));
        // The tool at the surface centre (ν undefined).
        let at_centre = ToolRegulator {
            delta: delta.clone(),
            params: ToolRegulationParams::new(
                goal(),
                ToolLaw::Constrained {
                    surface: SafetySphere::new(Vector3::new(0.0, 0.0, -0.70), 0.1).unwrap(),
                    baumgarte: None,
                },
            ),
        };
        assert!(matches!(
            at_centre.evaluate(&home),
            Err(ToolRegulationError::AtSurfaceCentre { .. })
        ));
        // |grad Ψ| ≈ 0: a rank-deficient Λ⁻¹ with ν in its kernel.
        let lambda_inv = Matrix3::from_diagonal(&Vector3::new(1.0, 1.0, 1e-14));
        let degenerate = gradient_norm_sq(&lambda_inv, &Vector3::z(), &Vector3::zeros());
        assert!(matches!(
            degenerate,
            Err(ToolRegulationError::DegenerateSurfaceGradient { .. })
        ));
        assert!(gradient_norm_sq(&lambda_inv, &Vector3::x(), &Vector3::zeros()).is_ok());
        let zero_step = feedback_rk4_step(&delta, &home, 0.0, |x| regulator.torque(x));
        assert!(matches!(
            zero_step,
            Err(ToolRegulationError::InvalidParameter { name: "step h", .. })
        ));
    }
}
