//! The delta-robot parameters (physics.md §2.1, §3.1) and singularity thresholds (§2.6) as
//! variable blocks, their conversion into [`DeltaParams`], and errors named as the variables.

use crate::{invalid, param, variable_name};
use fmu_kit::{ModelError, Values, Variable};
use models::delta::{Delta, DeltaError, DeltaParams};

/// `models` field → variable name, for every parameter the delta FMUs declare.
#[rustfmt::skip]
pub(crate) const NAMES: &[(&str, &str)] = &[
    ("base_radius", "H"), ("platform_radius", "h"), ("arm_length", "a"),
    ("forearm_length", "b"), ("platform_mass", "m_p"), ("half_arm_mass", "m_a"),
    ("half_forearm_mass", "m_b"), ("motor_inertia", "I_m"), ("viscous_friction", "b_v"),
    ("gravity", "g"), ("forearm_split", "r_b"), ("hard_stops.lower", "theta_min"),
    ("hard_stops.upper", "theta_max"), ("inverse_singularity_threshold", "eps_s"),
    ("direct_singularity_threshold", "eps_N"), ("condition_limit", "kappa_max"),
];

/// The 11 robot parameters H, h, a, b, m_p, m_a, m_b, I_m, b_v, g, r_b at `base..base + 11`,
/// with the defaults of [`DeltaParams::default`].
#[rustfmt::skip]
pub const fn variables(base: u32) -> [Variable; 11] {
    [
        param("H", base, 0.200, "m").desc("Base radius, O to motor axis (physics.md §2.1)"),
        param("h", base + 1, 0.050, "m").desc("Platform radius, P to forearm joint C_i"),
        param("a", base + 2, 0.300, "m").desc("Arm (input link) length"),
        param("b", base + 3, 0.800, "m").desc("Forearm (parallelogram) length"),
        param("m_p", base + 4, 1.00, "kg").desc("Platform + camera + paddle mass"),
        param("m_a", base + 5, 0.40, "kg").desc("Half of the arm mass (at A_i and B_i)"),
        param("m_b", base + 6, 0.15, "kg").desc("Half of the forearm-pair mass (at B_i and C_i)"),
        param("I_m", base + 7, 0.010, "kg.m2").desc("Motor + gearbox + shaft inertia at the joint"),
        param("b_v", base + 8, 0.0, "N.m.s/rad").desc("Joint viscous friction"),
        param("g", base + 9, 9.81, "m/s2").desc("Gravity, along -e_z"),
        param("r_b", base + 10, 0.5, "1").desc("Forearm mass fraction at the platform end (physics.md §3.1)"),
    ]
}

/// The singularity thresholds eps_s, eps_N, kappa_max (physics.md §2.6) at `base..base + 3`.
#[rustfmt::skip]
pub const fn singularity_variables(base: u32) -> [Variable; 3] {
    [
        param("eps_s", base, 0.05, "1").desc("Inverse-singularity threshold on |s_i|/(a b) (physics.md §2.6)"),
        param("eps_N", base + 1, 0.05, "1").desc("Direct-singularity threshold on |det N|/b^3"),
        param("kappa_max", base + 2, 10.0, "1").desc("Condition-number limit"),
    ]
}

/// The robot of the block at `base` ([`variables`]); every other field is the default.
pub fn params(v: &Values, base: u32) -> DeltaParams {
    let [
        base_radius,
        platform_radius,
        arm_length,
        forearm_length,
        platform_mass,
        half_arm_mass,
        half_forearm_mass,
        motor_inertia,
        viscous_friction,
        gravity,
        forearm_split,
    ] = v.reals(std::array::from_fn(|k| base + k as u32));
    DeltaParams {
        base_radius,
        platform_radius,
        arm_length,
        forearm_length,
        platform_mass,
        half_arm_mass,
        half_forearm_mass,
        motor_inertia,
        viscous_friction,
        gravity,
        forearm_split,
        ..DeltaParams::default()
    }
}

/// `params` with the thresholds of the block at `base` ([`singularity_variables`]).
pub fn with_thresholds(params: DeltaParams, v: &Values, base: u32) -> DeltaParams {
    let [eps_s, eps_n, kappa_max] = v.reals([base, base + 1, base + 2]);
    DeltaParams {
        inverse_singularity_threshold: eps_s,
        direct_singularity_threshold: eps_n,
        condition_limit: kappa_max,
        ..params
    }
}

/// A rejected robot parameter named as in the variable table; any other error (a home pose
/// the geometry cannot reach, …) as "{context}: {error}".
pub fn error(e: DeltaError, context: &str) -> ModelError {
    match e {
        DeltaError::InvalidParameter {
            name,
            value,
            requirement,
        } => invalid(variable_name(name), value, requirement),
        other => ModelError::new(format!("{context}: {other}")),
    }
}

/// The validated robot, errors as [`error`] ("the robot parameters give no usable robot").
pub fn delta(params: DeltaParams) -> Result<Delta, ModelError> {
    Delta::new(params).map_err(|e| error(e, "the robot parameters give no usable robot"))
}
