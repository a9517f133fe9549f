//! summing_lag: a first-order lag of the sum of ten inputs. It exists for the scaling
//! benchmarks (`cargo xtask bench`, part (d): a random DAG with up to ten connections into
//! each component) and as a many-input test FMU.
//!
//! - Inputs: `u[1]` .. `u[10]` (held over each step). Output: `y` (state: no direct feedthrough).
//! - Parameters: `T_c` [s] > 0, `y0` (y at the start time).
//! - Continuous: any communication step size.
//!
//! y' = (S - y) / T_c with S = u[1] + ... + u[10], discretised exactly for S held over
//! [t, t + h]: y(t + h) = S + (y(t) - S) exp(-h / T_c).

use fmu_kit::{Model, ModelError, ModelInfo, Value, Values, Variable, export_fmi2, read};

fmu_kit::table! { TABLE {
    T_C = real("T_c", 0).parameter().start(1.0).unit("s").desc("Time constant (> 0)");
    Y0 = real("y0", 1).parameter().start(0.0).desc("Initial output");
    Y = real("y", 2).output().no_feedthrough().desc("Output (the state)");
    U = real("u", 3).vector(10).input().start(0.0).desc("Input, held over each step");
}}

/// The summing lag.
#[derive(Clone, Debug)]
pub struct SummingLag {
    t_c: f64,
    y: f64,
}

impl Model for SummingLag {
    const INFO: ModelInfo = ModelInfo::continuous(
        "summing_lag",
        "First-order lag of the sum of ten inputs, y' = (u[1] + ... + u[10] - y)/T_c, exact \
         discretisation with the inputs held over each step.",
    )
    .step_hint(1e-3);

    const VARIABLES: &'static [Variable] = fmu_kit::variables![TABLE];

    fn new(p: &Values) -> Result<Self, ModelError> {
        let t_c = p.real(T_C);
        if !(t_c > 0.0 && t_c.is_finite()) {
            return Err(ModelError::new(format!(
                "T_c must be > 0 and finite, but was {t_c}"
            )));
        }
        Ok(SummingLag { t_c, y: p.real(Y0) })
    }

    fn step(&mut self, p: &Values, _t: f64, h: f64) -> Result<(), ModelError> {
        let s: f64 = p.reals::<10>(U).iter().sum();
        self.y = s + (self.y - s) * (-h / self.t_c).exp();
        Ok(())
    }

    fn get(&self, vr: u32) -> Option<Value> {
        read!(vr; Y => self.y)
    }

    fmu_kit::state!(y: f64);
}

export_fmi2!(SummingLag);
