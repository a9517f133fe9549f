//! A resolved system: what the loader hands to the scheduler and the runner.
//!
//! Plain data, built from an .ssd/.ssp (or a single .fmu) and the model descriptions of its
//! FMUs, already validated: every index is in range, every connection joins an output to an
//! input of the same type, every input has at most one source.

use crate::rational::Rational;

/// FMI 2.0 scalar types that mrsim connects and records.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum VarType {
    /// fmi2Real.
    Real,
    /// fmi2Integer (and Enumeration).
    Integer,
    /// fmi2Boolean.
    Boolean,
    /// fmi2String: connected String to String, recorded when named in `--signals`.
    String,
}

/// How a component advances.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Rate {
    /// Takes any communication step: stepped from event to event it takes part in.
    Continuous,
    /// Steps only by this period, s (exact).
    Periodic(Rational),
}

/// A variable of a component.
#[derive(Debug, Clone, PartialEq)]
pub struct Port {
    /// Variable name as in the model description (`theta[1]`).
    pub name: String,
    /// Value reference.
    pub vr: u32,
    /// Type.
    pub ty: VarType,
    /// Unit, if the model description declares one.
    pub unit: Option<String>,
}

/// A value bound to a parameter (or an input's start) before initialisation.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    /// Real.
    Real(f64),
    /// Integer.
    Integer(i32),
    /// Boolean.
    Boolean(bool),
    /// String.
    String(String),
}

impl Value {
    /// The type of the value.
    pub fn ty(&self) -> VarType {
        match self {
            Self::Real(_) => VarType::Real,
            Self::Integer(_) => VarType::Integer,
            Self::Boolean(_) => VarType::Boolean,
            Self::String(_) => VarType::String,
        }
    }
}

impl From<f64> for Value {
    fn from(v: f64) -> Self {
        Self::Real(v)
    }
}

impl From<i32> for Value {
    fn from(v: i32) -> Self {
        Self::Integer(v)
    }
}

impl From<bool> for Value {
    fn from(v: bool) -> Self {
        Self::Boolean(v)
    }
}

impl From<&str> for Value {
    fn from(v: &str) -> Self {
        Self::String(v.to_string())
    }
}

impl From<String> for Value {
    fn from(v: String) -> Self {
        Self::String(v)
    }
}

impl std::fmt::Display for VarType {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Self::Real => "Real",
            Self::Integer => "Integer",
            Self::Boolean => "Boolean",
            Self::String => "String",
        })
    }
}

/// One FMU instance of the system.
#[derive(Debug, Clone, PartialEq)]
pub struct Component {
    /// Instance name (unique in the system).
    pub name: String,
    /// How it advances.
    pub rate: Rate,
    /// Its inputs (causality = input).
    pub inputs: Vec<Port>,
    /// Its outputs (causality = output).
    pub outputs: Vec<Port>,
    /// For each output (same index as `outputs`): the indices into `inputs` it depends on at the
    /// same instant; `None` when the model description declares no `dependencies` (= all inputs).
    pub output_dependencies: Vec<Option<Vec<usize>>>,
    /// Parameter values to set before initialisation: (port, value). Overrides FMU start values.
    pub parameters: Vec<(Port, Value)>,
    /// FMI 3.0 Scheduled Execution: the intervals of its partition clocks, s (each a multiple
    /// of `rate`, the gcd). It then takes part at the ticks of each clock only, not at every
    /// multiple of its rate. Empty for every other component.
    pub clocks: Vec<Rational>,
}

/// output `(component, output index)` -> input `(component, input index)`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Connection {
    /// Source: component index and index into its `outputs`.
    pub from: (usize, usize),
    /// Destination: component index and index into its `inputs`.
    pub to: (usize, usize),
}

/// The whole system, validated.
#[derive(Debug, Clone, PartialEq)]
pub struct System {
    /// System name (from the .ssd, or the FMU's model name).
    pub name: String,
    /// Components in file order.
    pub components: Vec<Component>,
    /// Connections in file order.
    pub connections: Vec<Connection>,
    /// Start time, s (DefaultExperiment; 0 if absent).
    pub start_time: Rational,
    /// Stop time, s, if the file gives one.
    pub stop_time: Option<Rational>,
}
