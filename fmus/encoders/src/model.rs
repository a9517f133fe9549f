//! encoders: the joint encoders (resolvers) of the delta robot, sampled at the joint rate.
//!
//! - Inputs: `theta[1..3]` (rad), `dtheta[1..3]` (rad/s): the plant's joint state.
//! - Outputs, sampled at the communication point t (direct feedthrough):
//!   `theta_m[i]` depends on `theta[i]` only, `dtheta_m[i]` on `dtheta[i]` only.
//! - Periodic, Δ = 1/2000 s (physics.md §7); its own tick clock; any communication step (fmu-kit).
//! - Parameter `counts_per_rev` (0 = exact, the default; physics.md §7 option: 2^16).
//!
//! Output equations, with q = 2π / counts_per_rev (physics.md §7, resolver quantisation):
//! `theta_m = round(theta / q) q` (or `theta_m = theta` when counts_per_rev = 0),
//! `dtheta_m = dtheta`. The model has no state: its outputs are the held samples of the inputs.

use fmu_kit::{Model, ModelError, ModelInfo, Value, Values, Variable, read};
use std::f64::consts::PI;

fmu_kit::table! { TABLE {
    COUNTS_PER_REV = integer("counts_per_rev", 0).parameter().start_int(0)
        .desc("Encoder counts per revolution; 0 = no quantisation (physics.md §7 option: 65536)");
    THETA = real("theta", 1).vector(3).input().start(0.0).unit("rad").desc("Joint angle {i} of the plant");
    DTHETA = real("dtheta", 4).vector(3).input().start(0.0).unit("rad/s").desc("Joint rate {i} of the plant");
    THETA_M = real("theta_m", 7).vector(3).sampled().unit("rad").depends_elementwise(&THETA).desc("Measured joint angle {i}");
    DTHETA_M = real("dtheta_m", 10).vector(3).sampled().unit("rad/s").depends_elementwise(&DTHETA).desc("Measured joint rate {i}");
}}

/// The encoders: the quantum q (0 = exact) and the last sample.
#[derive(Clone, Debug)]
pub struct Encoders {
    quantum: f64,
    theta_m: [f64; 3],
    dtheta_m: [f64; 3],
}

impl Model for Encoders {
    const INFO: ModelInfo = ModelInfo::periodic(
        "encoders",
        "Delta joint encoders at 2 kHz, optional quantisation to counts_per_rev (physics.md §7).",
        1,
        2000,
    )
    .stop_time(1.0);

    const VARIABLES: &'static [Variable] = fmu_kit::variables![TABLE];

    fn new(v: &Values) -> Result<Self, ModelError> {
        let counts = v.integer(COUNTS_PER_REV);
        if counts < 0 {
            return Err(ModelError::new(format!(
                "counts_per_rev must be >= 0 (0 = no quantisation), but was {counts}"
            )));
        }
        let quantum = if counts == 0 {
            0.0
        } else {
            2.0 * PI / f64::from(counts)
        };
        Ok(Encoders {
            quantum,
            theta_m: [0.0; 3],
            dtheta_m: [0.0; 3],
        })
    }

    fn outputs(&mut self, v: &Values, _: f64) -> Result<(), ModelError> {
        let q = self.quantum;
        self.theta_m = v
            .reals(THETA)
            .map(|x| if q > 0.0 { (x / q).round() * q } else { x });
        self.dtheta_m = v.reals(DTHETA);
        Ok(())
    }

    fn get(&self, vr: u32) -> Option<Value> {
        read!(vr; THETA_M => self.theta_m, DTHETA_M => self.dtheta_m)
    }

    // Stateless: the outputs are recomputed from the inputs, which the kit saves.
    fmu_kit::state!();
}
