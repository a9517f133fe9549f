//! What several FMU crates of the delta-robot loop declare and convert alike: the robot
//! parameter block (H … r_b) and the singularity thresholds (physics.md §2.1, §2.6), the camera
//! intrinsics block (f … offset, §6.2), the renaming of model field names to variable names in
//! errors, the period parameter and the exact tick clock. A plain library: no `export_fmi2!`,
//! no FMI types; every block takes its first value reference, so each FMU keeps its own.
//!
//! A table is written as parts joined by [`variables!`]:
//!
//! ```
//! use fmu_kit::Variable;
//! const TABLE: &[Variable] = fmu_support::variables![
//!     &fmu_support::robot::variables(0),
//!     &[Variable::real("K_p", 11).parameter().start(600.0).unit("N.m/rad")],
//! ];
//! assert_eq!((TABLE.len(), TABLE[0].name, TABLE[11].vr), (12, "H", 11));
//! ```

#![warn(missing_docs)]

pub mod camera;
pub mod robot;

pub use fmu_kit::{TickClock, exact_fraction};

use fmu_kit::{ModelError, Values};

/// The parts (each a `&[Variable]`, e.g. `&robot::variables(0)` or `&[ … ]`), in order, as one
/// `&'static [Variable]` for `Model::VARIABLES`.
#[macro_export]
macro_rules! variables {
    ($($part:expr),* $(,)?) => {{
        const PARTS: &[&[$crate::Variable]] = &[$($part),*];
        &$crate::join::<{ $crate::total(PARTS) }>(PARTS)
    }};
}

#[doc(hidden)]
pub use fmu_kit::Variable;

/// The number of variables in `parts` (for [`variables!`]).
#[doc(hidden)]
pub const fn total(parts: &[&[Variable]]) -> usize {
    let (mut n, mut i) = (0, 0);
    while i < parts.len() {
        n += parts[i].len();
        i += 1;
    }
    n
}

/// The `N` variables of `parts`, in order (for [`variables!`]).
#[doc(hidden)]
pub const fn join<const N: usize>(parts: &[&[Variable]]) -> [Variable; N] {
    assert!(total(parts) == N, "join: N is not the number of variables");
    let mut out = [Variable::real("", 0); N];
    let (mut k, mut i) = (0, 0);
    while i < parts.len() {
        let mut j = 0;
        while j < parts[i].len() {
            out[k] = parts[i][j];
            (k, j) = (k + 1, j + 1);
        }
        i += 1;
    }
    out
}

/// A Real parameter with a start value and unit.
const fn param(name: &'static str, vr: u32, start: f64, unit: &'static str) -> Variable {
    Variable::real(name, vr).parameter().start(start).unit(unit)
}

/// "parameter {var} = {value} is invalid: it must be {why}" (style.md §1).
pub fn invalid(var: &str, value: impl std::fmt::Display, why: &str) -> ModelError {
    ModelError::new(format!(
        "parameter {var} = {value} is invalid: it must be {why}"
    ))
}

/// The variable name of a `models` parameter field (`base_radius` → `H`, `focal` → `f`, …),
/// for the robot, singularity and camera blocks; other names are returned unchanged.
pub fn variable_name(field: &str) -> &str {
    robot::NAMES
        .iter()
        .chain(camera::NAMES)
        .find(|(f, _)| *f == field)
        .map_or(field, |n| n.1)
}

/// Component i of `x` if `vr` is `vrs[i]` (for `get_real` of a vector output).
pub fn pick(vr: u32, vrs: [u32; 3], x: &nalgebra::Vector3<f64>) -> Option<f64> {
    vrs.iter().position(|&r| r == vr).map(|i| x[i])
}

/// The Real parameter `period` at `vr` (s), which must be finite and > 0.
pub fn period(v: &Values, vr: u32) -> Result<f64, ModelError> {
    let period = v.real(vr);
    if period.is_finite() && period > 0.0 {
        Ok(period)
    } else {
        Err(invalid("period", period, "finite and > 0 s"))
    }
}
