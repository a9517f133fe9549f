//! One instance per fmi2Instantiate, holding everything (no globals): the state machine, the
//! known values, the model, time, logger. FMU state get/set/serialize live here too.
//! Everything here is safe Rust on slices; `export.rs` turns C pointers into those slices.

use crate::log::{Level, Logger};
use crate::model::{Model, StateReader, StateWriter, Values};
use crate::state::State;
use crate::sys;
use crate::table::{Causality, Value, VarType, Variability, Variable};

pub(crate) type Status = sys::fmi2Status;
pub(crate) const OK: Status = sys::fmi2Status_fmi2OK;
pub(crate) const DISCARD: Status = sys::fmi2Status_fmi2Discard;
pub(crate) const ERROR: Status = sys::fmi2Status_fmi2Error;
pub(crate) const FATAL: Status = sys::fmi2Status_fmi2Fatal;

/// Relative tolerance on the step size of periodic models and on the communication point.
pub const TIME_TOLERANCE: f64 = 1e-9;

const STATE_MAGIC: &[u8; 8] = b"DCFMUKIT";
const STATE_FORMAT: u64 = 1;

/// `%.17g` of C: 17 significant digits, trailing zeros removed.
pub fn g17(x: f64) -> String {
    if !x.is_finite() {
        return format!("{x}");
    }
    let trim = |s: &str| {
        if s.contains('.') {
            s.trim_end_matches('0').trim_end_matches('.').to_owned()
        } else {
            s.to_owned()
        }
    };
    // C's rule: the exponent X of the %e form at precision 16 picks fixed or exponent form.
    let e_form = format!("{x:.16e}");
    let (mant, exp) = e_form.split_once('e').unwrap_or((&e_form, "0"));
    let exp: i32 = exp.parse().unwrap_or(0);
    if (-4..17).contains(&exp) {
        trim(&format!("{:.*}", (16 - exp) as usize, x))
    } else {
        format!(
            "{}e{}{:02}",
            trim(mant),
            if exp < 0 { '-' } else { '+' },
            exp.abs()
        )
    }
}

fn type_name(t: VarType) -> &'static str {
    match t {
        VarType::Real => "Real",
        VarType::Integer => "Integer",
        VarType::Boolean => "Boolean",
    }
}

fn causality_name(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "a parameter",
        Causality::CalculatedParameter => "a calculated parameter",
        Causality::Input => "an input",
        Causality::Output => "an output",
        Causality::Local => "a local variable",
        Causality::Independent => "the independent variable",
    }
}

fn value_text(v: Value) -> String {
    match v {
        Value::Real(x) => g17(x),
        Value::Integer(i) => i.to_string(),
        Value::Boolean(b) => b.to_string(),
    }
}

/// Saved FMU state (fmi2GetFMUstate). `tag` identifies the model type.
#[derive(Clone)]
pub(crate) struct Snapshot<M> {
    tag: u64,
    state: State,
    time: f64,
    start_time: f64,
    stop_time: Option<f64>,
    values: Values,
    model: Option<M>,
}

/// One FMU instance.
pub(crate) struct Instance<M: Model> {
    pub(crate) log: Logger,
    pub(crate) state: State,
    tag: u64,
    time: f64,
    start_time: f64,
    stop_time: Option<f64>,
    values: Values,
    model: Option<M>,
    outputs_dirty: bool,
    /// Table position by value reference (`usize::MAX`: unknown).
    index: Vec<usize>,
}

impl<M: Model> Instance<M> {
    pub(crate) fn new(log: Logger, tag: u64) -> Self {
        let vars = M::VARIABLES;
        let len = vars.iter().map(|v| v.vr as usize + 1).max().unwrap_or(0);
        let mut index = vec![usize::MAX; len];
        for (i, v) in vars.iter().enumerate() {
            index[v.vr as usize] = i;
        }
        Instance {
            log,
            state: State::Instantiated,
            tag,
            time: M::INFO.start_time,
            start_time: M::INFO.start_time,
            stop_time: None,
            values: Values::from_starts(vars),
            model: None,
            outputs_dirty: true,
            index,
        }
    }

    /// Log an error and return fmi2Error.
    pub(crate) fn fail(&self, msg: impl AsRef<str>) -> Status {
        self.log.log(Level::Error, msg.as_ref());
        ERROR
    }

    /// Log an OK-level message (only shown with debug logging on).
    pub(crate) fn info(&self, msg: impl AsRef<str>) {
        self.log.log(Level::Ok, msg.as_ref());
    }

    /// A model error after initialisation: the instance moves to state error.
    fn model_failed(&mut self, msg: String) -> Status {
        self.state = State::Error;
        self.fail(format!("{msg} (the instance is now in state error)"))
    }

    fn lookup(&self, func: &str, vr: u32, ty: VarType) -> Result<&'static Variable, String> {
        let var = self
            .index
            .get(vr as usize)
            .and_then(|&i| M::VARIABLES.get(i))
            .ok_or_else(|| format!("{func}: unknown value reference {vr}"))?;
        if var.ty != ty {
            return Err(format!(
                "{func}: variable {} (vr {vr}) is of type {}, not {}",
                var.name,
                type_name(var.ty),
                type_name(ty)
            ));
        }
        Ok(var)
    }

    fn build_model(&mut self, func: &str) -> Result<(), String> {
        let mut m = M::new(&self.values).map_err(|e| format!("{func}: {e}"))?;
        m.initialize(&self.values, self.start_time)
            .map_err(|e| format!("{func}: {e}"))?;
        self.model = Some(m);
        self.outputs_dirty = true;
        Ok(())
    }

    /// Make the model's outputs current (build it first when read during initialisation).
    fn refresh_outputs(&mut self, func: &str, var: &Variable) -> Result<(), (String, bool)> {
        if self.model.is_none() {
            if self.state != State::InitializationMode {
                return Err((
                    format!(
                        "{func}: variable {} has no value yet (no model was built)",
                        var.name
                    ),
                    false,
                ));
            }
            self.build_model(func).map_err(|e| (e, false))?;
        }
        if self.outputs_dirty
            && let Some(m) = self.model.as_mut()
        {
            m.outputs(&self.values)
                .map_err(|e| (format!("{func}: {e}"), true))?;
            self.outputs_dirty = false;
        }
        Ok(())
    }

    fn read(&mut self, func: &str, var: &Variable) -> Result<Value, (String, bool)> {
        match var.causality {
            Causality::Parameter | Causality::Input => self
                .values
                .get(var.vr)
                .ok_or_else(|| (format!("{func}: {} has no value", var.name), false)),
            Causality::Independent => Ok(Value::Real(self.time)),
            _ => {
                self.refresh_outputs(func, var)?;
                let m = self
                    .model
                    .as_ref()
                    .ok_or_else(|| (format!("{func}: no model"), false))?;
                let v = match var.ty {
                    VarType::Real => m.get_real(var.vr).map(Value::Real),
                    VarType::Integer => m.get_integer(var.vr).map(Value::Integer),
                    VarType::Boolean => m.get_boolean(var.vr).map(Value::Boolean),
                };
                v.ok_or_else(|| {
                    (
                        format!(
                            "{func}: the model gives no value for variable {} (vr {})",
                            var.name, var.vr
                        ),
                        false,
                    )
                })
            }
        }
    }

    /// fmi2Get*: `put(i, value)` stores the i-th result.
    pub(crate) fn get(
        &mut self,
        func: &str,
        ty: VarType,
        vrs: &[u32],
        mut put: impl FnMut(usize, Value),
    ) -> Status {
        for (i, &vr) in vrs.iter().enumerate() {
            let var = match self.lookup(func, vr, ty) {
                Ok(v) => v,
                Err(e) => return self.fail(e),
            };
            match self.read(func, var) {
                Ok(v) => put(i, v),
                Err((e, true)) => return self.model_failed(e),
                Err((e, false)) => return self.fail(e),
            }
        }
        OK
    }

    fn check_set(&self, func: &str, var: &Variable, v: Value) -> Result<(), String> {
        if !var.is_settable() {
            return Err(format!(
                "{func}: variable {} (vr {}) is {} and cannot be set",
                var.name,
                var.vr,
                causality_name(var.causality)
            ));
        }
        if self.state == State::StepComplete
            && var.causality == Causality::Parameter
            && var.variability == Variability::Fixed
        {
            return Err(format!(
                "{func}: variable {} (vr {}) is a fixed parameter and cannot be set after initialization (value {})",
                var.name,
                var.vr,
                value_text(v)
            ));
        }
        if let Value::Real(x) = v
            && !x.is_finite()
        {
            return Err(format!(
                "{func}: variable {} (vr {}): value {} is not finite",
                var.name,
                var.vr,
                g17(x)
            ));
        }
        Ok(())
    }

    /// fmi2Set*: all values are checked before any is applied.
    pub(crate) fn set(
        &mut self,
        func: &str,
        ty: VarType,
        vrs: &[u32],
        value: impl Fn(usize) -> Value,
    ) -> Status {
        // Two passes over the (cheap) lookup instead of collecting the variables, so a call
        // allocates nothing.
        for (i, &vr) in vrs.iter().enumerate() {
            let checked = self
                .lookup(func, vr, ty)
                .and_then(|var| self.check_set(func, var, value(i)));
            if let Err(e) = checked {
                return self.fail(e);
            }
        }
        for (i, &vr) in vrs.iter().enumerate() {
            let var = match self.lookup(func, vr, ty) {
                Ok(var) => var,
                Err(e) => return self.fail(e),
            };
            let old = self.values.get(var.vr);
            self.values.set(var.vr, value(i));
            self.outputs_dirty = true;
            match self.state {
                // Knowns changed: a model built early for reading outputs is stale.
                State::InitializationMode => self.model = None,
                State::StepComplete if var.causality == Causality::Parameter => {
                    let Some(m) = self.model.as_mut() else {
                        continue;
                    };
                    if let Err(e) = m.tune(&self.values, var.vr) {
                        if let Some(old) = old {
                            self.values.set(var.vr, old);
                        }
                        return self.fail(format!(
                            "{func}: variable {} rejected value {}: {e}",
                            var.name,
                            value_text(value(i))
                        ));
                    }
                }
                _ => {}
            }
        }
        OK
    }

    pub(crate) fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Status {
        if !start.is_finite() || stop.is_some_and(|s| !s.is_finite() || s < start) {
            return self.fail(format!(
                "fmi2SetupExperiment: need a finite startTime <= stopTime, got startTime {} and stopTime {}",
                g17(start),
                stop.map_or("undefined".to_owned(), g17)
            ));
        }
        self.start_time = start;
        self.time = start;
        self.stop_time = stop;
        OK
    }

    pub(crate) fn enter_initialization_mode(&mut self) -> Status {
        self.state = State::InitializationMode;
        OK
    }

    /// The model is built here (from the final parameter values) unless an output read in
    /// initialisation mode built it already; a bad parameter fails here with the model's
    /// message, and the instance stays in initialisation mode.
    pub(crate) fn exit_initialization_mode(&mut self) -> Status {
        if self.model.is_none()
            && let Err(e) = self.build_model("fmi2ExitInitializationMode")
        {
            return self.fail(e);
        }
        self.time = self.start_time;
        self.state = State::StepComplete;
        self.info(format!(
            "fmi2ExitInitializationMode: initialized at t = {}",
            g17(self.time)
        ));
        OK
    }

    pub(crate) fn terminate(&mut self) -> Status {
        self.state = State::Terminated;
        OK
    }

    pub(crate) fn reset(&mut self) -> Status {
        self.state = State::Instantiated;
        self.start_time = M::INFO.start_time;
        self.time = self.start_time;
        self.stop_time = None;
        self.values = Values::from_starts(M::VARIABLES);
        self.model = None;
        self.outputs_dirty = true;
        self.info("fmi2Reset: back to state instantiated");
        OK
    }

    pub(crate) fn do_step(&mut self, t: f64, h: f64) -> Status {
        let f = "fmi2DoStep";
        if !(h > 0.0 && h.is_finite()) {
            return self.fail(format!(
                "{f}: communication step size must be > 0 and finite, but was {}",
                g17(h)
            ));
        }
        if !t.is_finite() || (t - self.time).abs() > TIME_TOLERANCE * (1.0 + self.time.abs()) {
            return self.fail(format!(
                "{f}: communication point {} is not the current time {} of the FMU",
                g17(t),
                g17(self.time)
            ));
        }
        let Some(model) = self.model.as_mut() else {
            return self.fail(format!("{f}: no model (internal error)"));
        };
        if let Some(p) = model.period()
            && (h - p).abs() > TIME_TOLERANCE * p
        {
            return self.fail(format!(
                "{f}: communication step size {} differs from the period {} of this periodic FMU",
                g17(h),
                g17(p)
            ));
        }
        if let Err(e) = model.step(&self.values, t, h) {
            return self.model_failed(format!(
                "{f}: step from t = {} by h = {}: {e}",
                g17(t),
                g17(h)
            ));
        }
        // Time comes from the master's communication points, never accumulated here.
        self.time = t + h;
        self.outputs_dirty = true;
        OK
    }

    pub(crate) fn last_successful_time(&self) -> f64 {
        self.time
    }

    // ---- FMU state ----

    pub(crate) fn snapshot(&self) -> Snapshot<M> {
        Snapshot {
            tag: self.tag,
            state: self.state,
            time: self.time,
            start_time: self.start_time,
            stop_time: self.stop_time,
            values: self.values.clone(),
            model: self.model.clone(),
        }
    }

    pub(crate) fn restore(&mut self, s: &Snapshot<M>) -> Result<(), String> {
        if s.tag != self.tag {
            return Err("the FMU state belongs to a different FMU".to_owned());
        }
        self.state = s.state;
        self.time = s.time;
        self.start_time = s.start_time;
        self.stop_time = s.stop_time;
        self.values = s.values.clone();
        self.model = s.model.clone();
        self.outputs_dirty = true;
        Ok(())
    }

    pub(crate) fn serialize(&self, s: &Snapshot<M>) -> Vec<u8> {
        let mut w = StateWriter::new();
        w.bytes(STATE_MAGIC);
        w.u64(STATE_FORMAT);
        w.u64(s.tag);
        w.bytes(&[s.state.to_u8()]);
        w.f64(s.time);
        w.f64(s.start_time);
        w.bool(s.stop_time.is_some());
        w.f64(s.stop_time.unwrap_or(0.0));
        w.u64(s.values.slots().len() as u64);
        for slot in s.values.slots() {
            match *slot {
                None => w.bytes(&[0]),
                Some(Value::Real(x)) => {
                    w.bytes(&[1]);
                    w.f64(x)
                }
                Some(Value::Integer(i)) => {
                    w.bytes(&[2]);
                    w.i32(i)
                }
                Some(Value::Boolean(b)) => {
                    w.bytes(&[3]);
                    w.bool(b)
                }
            }
        }
        w.bool(s.model.is_some());
        if let Some(m) = &s.model {
            let mut mw = StateWriter::new();
            m.save_state(&mut mw);
            let bytes = mw.into_bytes();
            w.u64(bytes.len() as u64);
            w.bytes(&bytes);
        }
        w.into_bytes()
    }

    pub(crate) fn deserialize(&self, bytes: &[u8]) -> Result<Snapshot<M>, String> {
        let mut r = StateReader::new(bytes);
        let e = |e: crate::ModelError| e.0;
        if r.bytes(8).map_err(e)? != STATE_MAGIC {
            return Err("not a serialized delta-cosim FMU state".to_owned());
        }
        let format = r.u64().map_err(e)?;
        if format != STATE_FORMAT {
            return Err(format!(
                "serialized state format {format}, expected {STATE_FORMAT}"
            ));
        }
        let tag = r.u64().map_err(e)?;
        if tag != self.tag {
            return Err(
                "the serialized state belongs to a different FMU (GUID differs)".to_owned(),
            );
        }
        let b = r.bytes(1).map_err(e)?[0];
        let state = State::from_u8(b).ok_or_else(|| format!("bad state byte {b}"))?;
        let time = r.f64().map_err(e)?;
        let start_time = r.f64().map_err(e)?;
        let has_stop = r.bool().map_err(e)?;
        let stop = r.f64().map_err(e)?;
        let template = Values::from_starts(M::VARIABLES);
        let n = r.u64().map_err(e)?;
        if n != template.slots().len() as u64 {
            return Err(format!(
                "serialized state has {n} value slots, this FMU {}",
                template.slots().len()
            ));
        }
        let mut slots = Vec::with_capacity(template.slots().len());
        for want in template.slots() {
            let kind = r.bytes(1).map_err(e)?[0];
            let v = match kind {
                0 => None,
                1 => Some(Value::Real(r.f64().map_err(e)?)),
                2 => Some(Value::Integer(r.i32().map_err(e)?)),
                3 => Some(Value::Boolean(r.bool().map_err(e)?)),
                k => return Err(format!("bad value kind {k}")),
            };
            if v.map(|v| v.ty()) != want.map(|w| w.ty()) {
                return Err("serialized values do not match this FMU's variable table".to_owned());
            }
            slots.push(v);
        }
        let values = Values::from_slots(slots);
        let model = if r.bool().map_err(e)? {
            let len = r.u64().map_err(e)?;
            if len > r.remaining() as u64 {
                return Err(format!("model state of {len} bytes is truncated"));
            }
            let mut mr = StateReader::new(r.bytes(len as usize).map_err(e)?);
            let mut m = M::new(&values).map_err(e)?;
            m.load_state(&mut mr).map_err(e)?;
            if mr.remaining() != 0 {
                return Err(format!(
                    "{} unread bytes after the model state",
                    mr.remaining()
                ));
            }
            Some(m)
        } else {
            None
        };
        if r.remaining() != 0 {
            return Err(format!(
                "{} unread bytes after the FMU state",
                r.remaining()
            ));
        }
        Ok(Snapshot {
            tag,
            state,
            time,
            start_time,
            stop_time: has_stop.then_some(stop),
            values,
            model,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::g17;

    #[test]
    fn g17_matches_printf() {
        assert_eq!(g17(1.0 / 120.0), "0.0083333333333333332");
        assert_eq!(g17(0.01), "0.01");
        assert_eq!(g17(1.0), "1");
        assert_eq!(g17(0.0), "0");
        assert_eq!(g17(1e20), "1e+20");
        assert_eq!(g17(1.5e-7), "1.4999999999999999e-07");
        assert_eq!(g17(f64::NAN), "NaN");
        assert_eq!(g17(0.1), "0.10000000000000001");
        assert_eq!(g17(123.456), "123.456");
    }
}
