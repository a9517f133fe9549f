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

use fmu_kit::{
    Model, ModelError, ModelInfo, StateReader, StateWriter, Values, Variable, export_fmi2,
};

const T_C: u32 = 0;
const Y0: u32 = 1;
const Y: u32 = 2;
/// u[1] .. u[10] have value references 3 .. 12.
const U: [u32; 10] = [3, 4, 5, 6, 7, 8, 9, 10, 11, 12];

/// The summing lag.
#[derive(Clone, Debug)]
pub struct SummingLag {
    t_c: f64,
    y: f64,
}

const fn input(name: &'static str, vr: u32) -> Variable {
    Variable::real(name, vr)
        .input()
        .start(0.0)
        .desc("Input, held over each step")
}

impl Model for SummingLag {
    const INFO: ModelInfo = ModelInfo::continuous(
        "summing_lag",
        "First-order lag of the sum of ten inputs, y' = (u[1] + ... + u[10] - y)/T_c, exact \
         discretisation with the inputs held over each step.",
    )
    .step_hint(1e-3);

    const VARIABLES: &'static [Variable] = &[
        Variable::real("T_c", T_C)
            .parameter()
            .start(1.0)
            .unit("s")
            .desc("Time constant (> 0)"),
        Variable::real("y0", Y0)
            .parameter()
            .start(0.0)
            .desc("Initial output"),
        Variable::real("y", Y)
            .output()
            .no_feedthrough()
            .desc("Output (the state)"),
        input("u[1]", U[0]),
        input("u[2]", U[1]),
        input("u[3]", U[2]),
        input("u[4]", U[3]),
        input("u[5]", U[4]),
        input("u[6]", U[5]),
        input("u[7]", U[6]),
        input("u[8]", U[7]),
        input("u[9]", U[8]),
        input("u[10]", U[9]),
    ];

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
        let s: f64 = p.reals(U).iter().sum();
        self.y = s + (self.y - s) * (-h / self.t_c).exp();
        Ok(())
    }

    fn get_real(&self, vr: u32) -> Option<f64> {
        (vr == Y).then_some(self.y)
    }

    fn save_state(&self, w: &mut StateWriter) {
        w.f64(self.y);
    }

    fn load_state(&mut self, r: &mut StateReader<'_>) -> Result<(), ModelError> {
        self.y = r.f64()?;
        Ok(())
    }
}

export_fmi2!(SummingLag);
