//! mrsim: an exact multi-rate FMI 2.0 co-simulation master (architecture.md, "mrsim").
//!
//! Data flows one way: `ssp`/`fmu` load a [`system::System`] and its [`unit::Unit`]s,
//! `schedule` turns the rates into exact event times (pure), `runner` drives the units and
//! hands samples to a `recorder`; `cli` only parses and reports.
#![warn(missing_docs)]

pub mod cli;
pub mod fmu;
pub mod isolate;
pub mod load;
pub mod plot;
pub mod rational;
pub mod recorder;
pub mod runner;
pub mod schedule;
pub mod simulate;
pub mod ssp;
pub mod system;
pub mod unit;
