//! encoders as an FMU: [`Encoders`], the adapter in `model.rs` (its doc gives the ports, period
//! and equations), which fmus/robot_controller compiles in too.

mod model;
pub use model::*;

fmu_kit::export_fmi2!(Encoders);
