//! fmu-kit: FMI 2.0 Co-Simulation export, written once.
#![warn(missing_docs)]
