//! The trait an FMU crate implements, the values the kit hands it, and the byte layer of
//! FMU-state serialisation (values go through [`crate::Persist`]).

use crate::persist::Persist;
use crate::table::{ModelInfo, Value, VarType, Variable};

/// Something that names a value reference: a table entry (the handle) or a plain `u32`.
pub trait Vr: Copy {
    /// The value reference (of the first element, for an array entry).
    fn vr(self) -> u32;
}

impl Vr for u32 {
    #[inline]
    fn vr(self) -> u32 {
        self
    }
}

impl Vr for Variable {
    #[inline]
    fn vr(self) -> u32 {
        self.vr
    }
}

/// `N` value references: `[u32; N]` or an array entry of `N` elements.
pub trait Vrs<const N: usize>: Copy {
    /// The value references, in element order.
    fn vrs(self) -> [u32; N];
}

impl<const N: usize> Vrs<N> for [u32; N] {
    #[inline]
    fn vrs(self) -> [u32; N] {
        self
    }
}

impl<const N: usize> Vrs<N> for Variable {
    #[inline]
    fn vrs(self) -> [u32; N] {
        assert!(
            self.len() as usize == N,
            "Values: {} has {} elements, not {N}",
            self.name,
            self.len()
        );
        std::array::from_fn(|k| self.vr + k as u32)
    }
}

/// A model error: one sentence naming the variable, the value and the time
/// ("T_c must be > 0 and finite, but was -1."). The kit logs it with the instance name and
/// returns fmi2Error.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ModelError(pub String);

impl ModelError {
    /// An error with this message.
    pub fn new(msg: impl Into<String>) -> Self {
        ModelError(msg.into())
    }
}

impl std::fmt::Display for ModelError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for ModelError {}

impl From<String> for ModelError {
    fn from(s: String) -> Self {
        ModelError(s)
    }
}

impl From<&str> for ModelError {
    fn from(s: &str) -> Self {
        ModelError(s.to_owned())
    }
}

/// Current values of the knowns (parameters and inputs), indexed by value reference.
/// The kit owns them: it fills them from the start values, applies every fmi2Set*, and hands
/// them to the model in `new`, `step`, `outputs` and `tune`.
#[derive(Clone, Debug, PartialEq)]
pub struct Values {
    slots: Vec<Option<Value>>,
}

impl Values {
    /// The start values of every parameter and input of `vars`.
    pub fn from_starts(vars: &[Variable]) -> Self {
        let len = vars.iter().map(|v| v.vr as usize + 1).max().unwrap_or(0);
        let mut slots = vec![None; len];
        for v in vars.iter().filter(|v| v.is_settable()) {
            slots[v.vr as usize] = v.start;
        }
        Values { slots }
    }

    /// The value stored for `vr`, if it is a known.
    #[inline]
    pub fn get(&self, vr: u32) -> Option<Value> {
        self.slots.get(vr as usize).copied().flatten()
    }

    /// Sets known `vr` to `v` (ignored beyond the table): for a model that feeds the inputs
    /// of models it is made of (a Scheduled Execution FMU chaining other FMUs' models).
    #[inline]
    pub fn set(&mut self, vr: u32, v: Value) {
        if let Some(slot) = self.slots.get_mut(vr as usize) {
            *slot = Some(v);
        }
    }

    /// The slot of `vr` (`None` beyond the table).
    #[inline]
    pub(crate) fn slot_mut(&mut self, vr: u32) -> Option<&mut Option<Value>> {
        self.slots.get_mut(vr as usize)
    }

    pub(crate) fn slots(&self) -> &[Option<Value>] {
        &self.slots
    }

    pub(crate) fn from_slots(slots: Vec<Option<Value>>) -> Self {
        Values { slots }
    }

    #[cold]
    #[inline(never)]
    fn wrong(&self, vr: u32, ty: VarType) -> ! {
        // A model bug (a value reference constant that does not match the table); the kit
        // turns the panic into fmi2Fatal with this message.
        panic!("Values: vr {vr} is not a {ty:?} parameter or input of the table")
    }

    /// Real parameter or input `vr`. Panics (-> fmi2Fatal) if the table has no such known.
    #[inline]
    pub fn real(&self, var: impl Vr) -> f64 {
        let vr = var.vr();
        match self.get(vr) {
            Some(Value::Real(x)) => x,
            _ => self.wrong(vr, VarType::Real),
        }
    }

    /// Integer parameter or input `vr`.
    #[inline]
    pub fn integer(&self, var: impl Vr) -> i32 {
        let vr = var.vr();
        match self.get(vr) {
            Some(Value::Integer(x)) => x,
            _ => self.wrong(vr, VarType::Integer),
        }
    }

    /// Boolean parameter or input `vr`.
    #[inline]
    pub fn boolean(&self, var: impl Vr) -> bool {
        let vr = var.vr();
        match self.get(vr) {
            Some(Value::Boolean(x)) => x,
            _ => self.wrong(vr, VarType::Boolean),
        }
    }

    /// Several Reals at once, row-major for a matrix: `let tau: [f64; 3] = v.reals(TAU);`
    /// (an entry of 3 elements) or `v.reals([TAU1, TAU2, TAU3])`.
    pub fn reals<const N: usize>(&self, vrs: impl Vrs<N>) -> [f64; N] {
        vrs.vrs().map(|vr| self.real(vr))
    }

    /// A vector entry (or `N` value references) as an nalgebra vector: `v.vector(THETA)`.
    pub fn vector<const N: usize>(&self, vrs: impl Vrs<N>) -> nalgebra::SVector<f64, N> {
        self.reals(vrs).into()
    }

    /// A 3 x 3 matrix entry, read row-major as the table names `R[i,j]`.
    pub fn matrix3(&self, var: Variable) -> nalgebra::Matrix3<f64> {
        nalgebra::Matrix3::from_row_slice(&self.reals::<9>(var))
    }

    /// The choice for Integer parameter `var`: the `T` paired with its value, or `Err(value)`.
    pub fn choice<T: Copy>(&self, var: impl Vr, choices: &[(i32, T)]) -> Result<T, i32> {
        let k = self.integer(var);
        choices.iter().find(|c| c.0 == k).map(|c| c.1).ok_or(k)
    }
}

/// A co-simulation model. The kit calls it only with value references of the right type and
/// causality, in a legal order, with finite inputs; it never sees an FMI type.
///
/// Life cycle: `new(values)` and `initialize(values, t0)` at fmi2ExitInitializationMode (or
/// earlier, when the importer reads an output during initialisation mode; a later set in
/// initialisation mode throws that model away and the next read builds a new one). Then, per
/// communication step, `step(values, t, h)`: afterwards the state is valid at `t + h`.
/// `outputs(values)` is called before any read of an output when a known changed or a step
/// happened since the last call, so outputs with direct feedthrough see the newest inputs.
pub trait Model: Clone + Send + Sized + 'static {
    /// Model-level facts: name, description, rate, default experiment, extra units.
    const INFO: ModelInfo;
    /// The variable table.
    const VARIABLES: &'static [Variable];

    /// Build from the parameter and input values (start values overridden by fmi2Set*).
    /// A bad parameter gives `Err`, which becomes fmi2Error of fmi2ExitInitializationMode.
    fn new(values: &Values) -> Result<Self, ModelError>;

    /// Called once after `new`, with the start time given to fmi2SetupExperiment.
    fn initialize(&mut self, values: &Values, t0: f64) -> Result<(), ModelError> {
        let _ = (values, t0);
        Ok(())
    }

    /// Advance from `t` to `t + h` with the inputs in `values` (held over the step).
    /// Models without state of their own (outputs from the inputs only) leave the default.
    fn step(&mut self, values: &Values, t: f64, h: f64) -> Result<(), ModelError> {
        let _ = (values, t, h);
        Ok(())
    }

    /// Compute the outputs from the state and the current inputs (direct feedthrough) at the
    /// current point `t`: for a periodic model the time of its next tick, t_start + k T
    /// exactly ([`crate::TickClock`], the kit counts the ticks), else the FMU's time.
    /// Models whose outputs are pure state leave the default.
    fn outputs(&mut self, values: &Values, t: f64) -> Result<(), ModelError> {
        let _ = (values, t);
        Ok(())
    }

    /// FMI 3.0 Scheduled Execution (FMI 3.0 §5.2.2, fmi3ActivateModelPartition): run
    /// partition `partition` (index into `INFO.partitions`) at its tick `t`, over one
    /// interval `h`, with the inputs in `values`. Afterwards `get` shows the outputs of this
    /// activation; those of the other partitions stay as they were. Only models with
    /// partitions implement it.
    fn activate(
        &mut self,
        values: &Values,
        partition: usize,
        t: f64,
        h: f64,
    ) -> Result<(), ModelError> {
        let _ = (values, t, h);
        Err(ModelError::new(format!(
            "this model has no partition {partition}"
        )))
    }

    /// A tunable parameter `vr` was set between steps; `values` already holds the new value.
    /// `Err` rejects it (the kit restores the old value).
    fn tune(&mut self, values: &Values, vr: u32) -> Result<(), ModelError> {
        let _ = (values, vr);
        Ok(())
    }

    /// Value of output, local or calculated parameter `vr`, usually by [`crate::read!`]
    /// (`None`: the model does not know `vr`, which the kit reports as an error naming the
    /// variable; the kit asks only for variables of the table, and checks the type).
    fn get(&self, vr: u32) -> Option<Value> {
        let _ = vr;
        None
    }

    /// Every piece of state that `initialize`, `step`, `outputs` or `tune` change, as a value
    /// the kit serialises ([`Persist`]: numbers, arrays, tuples, `Option`, `Vec`, nalgebra
    /// matrices). Parameters and inputs are saved by the kit. `()` for a stateless model.
    type State: Persist;

    /// The state now.
    fn state(&self) -> Self::State;

    /// Put back what `state` returned, into a model fresh from `new` (same values).
    /// `Err` for a state this model cannot hold (the kit rejects the serialized bytes).
    fn restore(&mut self, state: Self::State) -> Result<(), ModelError>;
}

/// Little-endian byte writer of a serialized FMU state ([`crate::Persist`]).
#[derive(Default, Debug)]
pub struct StateWriter {
    buf: Vec<u8>,
}

impl StateWriter {
    /// An empty writer.
    pub fn new() -> Self {
        Self::default()
    }
    /// The bytes written so far.
    pub fn into_bytes(self) -> Vec<u8> {
        self.buf
    }
    /// Raw bytes.
    pub fn bytes(&mut self, b: &[u8]) {
        self.buf.extend_from_slice(b);
    }
    /// One f64 (bit-exact, NaN payloads included).
    pub fn f64(&mut self, x: f64) {
        self.bytes(&x.to_bits().to_le_bytes());
    }
    /// One u64.
    pub fn u64(&mut self, x: u64) {
        self.bytes(&x.to_le_bytes());
    }
    /// One i32.
    pub fn i32(&mut self, x: i32) {
        self.bytes(&x.to_le_bytes());
    }
    /// One bool.
    pub fn bool(&mut self, x: bool) {
        self.bytes(&[x as u8]);
    }
}

/// Reader matching [`StateWriter`]; every read fails cleanly on truncated input.
#[derive(Debug)]
pub struct StateReader<'a> {
    bytes: &'a [u8],
    pos: usize,
}

impl<'a> StateReader<'a> {
    /// Read from `bytes`.
    pub fn new(bytes: &'a [u8]) -> Self {
        StateReader { bytes, pos: 0 }
    }
    /// Bytes not read yet.
    pub fn remaining(&self) -> usize {
        self.bytes.len() - self.pos
    }
    /// `n` raw bytes.
    pub fn bytes(&mut self, n: usize) -> Result<&'a [u8], ModelError> {
        if self.remaining() < n {
            return Err(ModelError(format!(
                "serialized FMU state is truncated: needed {n} more bytes at offset {}, {} left",
                self.pos,
                self.remaining()
            )));
        }
        let b = &self.bytes[self.pos..self.pos + n];
        self.pos += n;
        Ok(b)
    }
    fn array<const N: usize>(&mut self) -> Result<[u8; N], ModelError> {
        let mut a = [0; N];
        a.copy_from_slice(self.bytes(N)?);
        Ok(a)
    }
    /// One f64.
    pub fn f64(&mut self) -> Result<f64, ModelError> {
        Ok(f64::from_bits(u64::from_le_bytes(self.array()?)))
    }
    /// One u64.
    pub fn u64(&mut self) -> Result<u64, ModelError> {
        Ok(u64::from_le_bytes(self.array()?))
    }
    /// One i32.
    pub fn i32(&mut self) -> Result<i32, ModelError> {
        Ok(i32::from_le_bytes(self.array()?))
    }
    /// One bool (a byte other than 0 or 1 is an error).
    pub fn bool(&mut self) -> Result<bool, ModelError> {
        match self.array::<1>()?[0] {
            0 => Ok(false),
            1 => Ok(true),
            b => Err(ModelError(format!(
                "serialized FMU state: bad bool byte {b}"
            ))),
        }
    }
}
