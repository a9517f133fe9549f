//! mrsim: an exact multi-rate FMI 2.0 and 3.0 co-simulation master (architecture.md, "mrsim").
//!
//! Data flows one way: `ssp`/`fmu` (over `archive`) are read by `load` into a validated
//! [`system::System`] and one [`unit::Unit`] per component (made in this process or, by
//! `isolate`, in one process each); the pure core, crate `mrsim-core` and re-exported here,
//! turns the rates into exact event times (`schedule`), drives the units (`runner`) and hands
//! samples to a `recorder`. [`Simulation`] is the front door over all of it; `cli` only parses
//! and reports.
#![warn(missing_docs)]

pub use mrsim_core::{rational, recorder, runner, schedule, system, unit};

pub mod archive;
pub mod cli;
pub mod fmu;
pub(crate) mod guard;
pub mod input;
pub(crate) mod isolate;
pub mod load;
pub mod parquet_file;
pub(crate) mod plot;
pub(crate) mod report;
pub mod results;
pub mod simulate;
pub mod simulation;
pub mod ssp;
pub mod sweep;
pub mod text;
pub(crate) mod xml;

pub use isolate::Isolated;
pub use simulation::{Error, Simulation, SimulationBuilder};

/// docs/mrsim.md, whose "Embedding mrsim in a Rust program" example runs as a doctest.
#[doc = include_str!("../../docs/mrsim.md")]
pub mod guide {}
