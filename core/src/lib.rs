//! mrsim-core: the pure execution side of mrsim (architecture.md, "mrsim").
//!
//! A validated [`system::System`] and its rates go into [`schedule::Schedule`] (exact event
//! times, pure); [`runner::Runner`] drives one [`unit::Unit`] per component through it and
//! hands every recorded instant to a [`recorder::Recorder`]. Nothing here knows FMI, zip or
//! XML: the `mrsim` crate loads systems and makes units, and re-exports these modules.
#![warn(missing_docs)]

pub mod rational;
pub mod recorder;
pub mod runner;
pub mod schedule;
pub mod system;
pub mod unit;
