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

use fmu_kit::{
    Model, ModelError, ModelInfo, StateReader, StateWriter, Values, Variability, Variable,
    export_fmi2,
};
use std::f64::consts::PI;

const COUNTS_PER_REV: u32 = 0;
const THETA: [u32; 3] = [1, 2, 3];
const DTHETA: [u32; 3] = [4, 5, 6];
const THETA_M: [u32; 3] = [7, 8, 9];
const DTHETA_M: [u32; 3] = [10, 11, 12];

/// The encoders: the quantum q (0 = exact) and the last sample.
#[derive(Clone, Debug)]
pub struct Encoders {
    quantum: f64,
    theta_m: [f64; 3],
    dtheta_m: [f64; 3],
}

/// A sampled Real output of a periodic FMU.
const fn sample(
    name: &'static str,
    vr: u32,
    unit: &'static str,
    input: &'static [&'static str],
) -> Variable {
    Variable::real(name, vr)
        .output()
        .variability(Variability::Discrete)
        .unit(unit)
        .depends_on(input)
}

impl Model for Encoders {
    const INFO: ModelInfo = ModelInfo::periodic(
        "encoders",
        "Delta joint encoders at 2 kHz, optional quantisation to counts_per_rev (physics.md §7).",
        1,
        2000,
    )
    .stop_time(1.0);

    #[rustfmt::skip]
    const VARIABLES: &'static [Variable] = &[
        Variable::integer("counts_per_rev", COUNTS_PER_REV).parameter().start_int(0)
            .desc("Encoder counts per revolution; 0 = no quantisation (physics.md §7 option: 65536)"),
        Variable::real("theta[1]", THETA[0]).input().start(0.0).unit("rad").desc("Joint angle 1 of the plant"),
        Variable::real("theta[2]", THETA[1]).input().start(0.0).unit("rad").desc("Joint angle 2 of the plant"),
        Variable::real("theta[3]", THETA[2]).input().start(0.0).unit("rad").desc("Joint angle 3 of the plant"),
        Variable::real("dtheta[1]", DTHETA[0]).input().start(0.0).unit("rad/s").desc("Joint rate 1 of the plant"),
        Variable::real("dtheta[2]", DTHETA[1]).input().start(0.0).unit("rad/s").desc("Joint rate 2 of the plant"),
        Variable::real("dtheta[3]", DTHETA[2]).input().start(0.0).unit("rad/s").desc("Joint rate 3 of the plant"),
        sample("theta_m[1]", THETA_M[0], "rad", &["theta[1]"]).desc("Measured joint angle 1"),
        sample("theta_m[2]", THETA_M[1], "rad", &["theta[2]"]).desc("Measured joint angle 2"),
        sample("theta_m[3]", THETA_M[2], "rad", &["theta[3]"]).desc("Measured joint angle 3"),
        sample("dtheta_m[1]", DTHETA_M[0], "rad/s", &["dtheta[1]"]).desc("Measured joint rate 1"),
        sample("dtheta_m[2]", DTHETA_M[1], "rad/s", &["dtheta[2]"]).desc("Measured joint rate 2"),
        sample("dtheta_m[3]", DTHETA_M[2], "rad/s", &["dtheta[3]"]).desc("Measured joint rate 3"),
    ];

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

    fn step(&mut self, _v: &Values, _t: f64, _h: f64) -> Result<(), ModelError> {
        Ok(())
    }

    fn outputs(&mut self, v: &Values) -> Result<(), ModelError> {
        let q = self.quantum;
        self.theta_m = v
            .reals(THETA)
            .map(|x| if q > 0.0 { (x / q).round() * q } else { x });
        self.dtheta_m = v.reals(DTHETA);
        Ok(())
    }

    fn get_real(&self, vr: u32) -> Option<f64> {
        let pick = |vrs: [u32; 3], x: &[f64; 3]| vrs.iter().position(|&r| r == vr).map(|i| x[i]);
        pick(THETA_M, &self.theta_m).or_else(|| pick(DTHETA_M, &self.dtheta_m))
    }

    // Stateless: the outputs are recomputed from the inputs, which the kit saves.
    fn save_state(&self, _w: &mut StateWriter) {}

    fn load_state(&mut self, _r: &mut StateReader<'_>) -> Result<(), ModelError> {
        Ok(())
    }
}

export_fmi2!(Encoders);
