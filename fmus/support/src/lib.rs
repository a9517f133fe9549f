//! What several FMU crates of the delta-robot loop declare and convert alike: the robot
//! parameter block (H … r_b) and the singularity thresholds (physics.md §2.1, §2.6), the camera
//! intrinsics block (f … offset, §6.2), the renaming of model field names to variable names in
//! errors, the period parameter and the exact tick clock. A plain library: no `export_fmi2!`,
//! no FMI types; every block takes its first value reference, so each FMU keeps its own.
//!
//! A table is written as parts joined by [`fmu_kit::variables!`]:
//!
//! ```
//! use fmu_kit::Variable;
//! const K_P: Variable = Variable::real("K_p", 11).parameter().start(600.0).unit("N.m/rad");
//! const TABLE: &[Variable] = fmu_kit::variables![&fmu_support::robot::variables(0), &[K_P]];
//! assert_eq!((TABLE.len(), TABLE[0].name, TABLE[11].vr), (12, "H", 11));
//! ```

#![warn(missing_docs)]

pub mod camera;
pub mod robot;

pub use fmu_kit::{TickClock, exact_fraction};

use fmu_kit::{ModelError, Values, Variable, Vr};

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

/// The Real parameter `period` (s), which must be finite and > 0.
pub fn period(v: &Values, var: impl Vr) -> Result<f64, ModelError> {
    let period = v.real(var);
    if period.is_finite() && period > 0.0 {
        Ok(period)
    } else {
        Err(invalid("period", period, "finite and > 0 s"))
    }
}
