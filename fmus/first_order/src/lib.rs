//! first_order: a first-order lag, the kit's reference FMU.
//!
//! - Input: `u` (held over each step). Output: `y` (state: no direct feedthrough).
//! - Parameters: `T_c` [s] > 0, `y0` (y at the start time), and `debug_panic_at_step`
//!   (k > 0: panic inside the k-th step, to test the kit's panic handling; 0 = never).
//! - Continuous: any communication step size.
//!
//! y' = (u - y) / T_c, discretised exactly for u held over [t, t + h]:
//! y(t + h) = u + (y(t) - u) exp(-h / T_c).

use fmu_kit::{Model, ModelError, ModelInfo, Value, Values, Variable, export_fmi2, read};

fmu_kit::table! { TABLE {
    T_C = real("T_c", 0).parameter().start(1.0).unit("s").desc("Time constant (> 0)");
    Y0 = real("y0", 1).parameter().start(0.0).desc("Initial output");
    U = real("u", 2).input().start(0.0).desc("Input, held over each step");
    Y = real("y", 3).output().no_feedthrough().desc("Output (the state)");
    DEBUG_PANIC_AT_STEP = integer("debug_panic_at_step", 4).parameter().start_int(0)
        .desc("Test hook: panic inside step number k (0 = never)");
}}

/// The first-order lag.
#[derive(Clone, Debug)]
pub struct FirstOrder {
    t_c: f64,
    y: f64,
    steps: i64,
    panic_at: i32,
}

impl Model for FirstOrder {
    const INFO: ModelInfo = ModelInfo::continuous(
        "first_order",
        "First-order lag y' = (u - y)/T_c, exact discretisation with u held over each step.",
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
        Ok(FirstOrder {
            t_c,
            y: p.real(Y0),
            steps: 0,
            panic_at: p.integer(DEBUG_PANIC_AT_STEP),
        })
    }

    fn step(&mut self, p: &Values, t: f64, h: f64) -> Result<(), ModelError> {
        self.steps += 1;
        if self.panic_at > 0 && self.steps == i64::from(self.panic_at) {
            panic!("debug_panic_at_step = {} reached at t = {t}", self.panic_at);
        }
        let u = p.real(U);
        self.y = u + (self.y - u) * (-h / self.t_c).exp();
        Ok(())
    }

    fn get(&self, vr: u32) -> Option<Value> {
        read!(vr; Y => self.y)
    }

    fmu_kit::state!(y: f64, steps: i64);
}

export_fmi2!(FirstOrder);
