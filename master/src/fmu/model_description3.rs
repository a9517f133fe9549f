//! A tolerant reader of FMI 3.0 `modelDescription.xml` (FMI 3.0 §2.4), beside the FMI 2.0 one
//! and on the same XML layer ([`crate::xml`]).
//!
//! The result is two views of one file:
//! - [`Fmi3Description`]: the FMI 3.0 variables as declared (types, `<Dimension>`s, `clocks`),
//!   the input clocks with exact rational intervals, and the CoSimulation flags the FMI 3.0 unit
//!   needs;
//! - the common [`ModelDescription`] the loader, the schedule and the recorder use: every array
//!   element is a variable of its own, named as the structured naming convention writes it
//!   (FMI 3.0 §2.4.7.5: `x[1]`, `R[1,2]`, 1-based, row-major as FMI 3.0 §2.2.6.1 serializes), with
//!   a value reference of mrsim's own (its index in the flattened list, which the FMI 3.0 unit
//!   maps back to the FMU's value reference and the element's offset).
//!
//! What mrsim's value model has no place for is refused with the file, the variable and the
//! reason: Binary inputs, outputs and parameters, clocks that are not time-based periodic input
//! clocks, output clocks.

use std::collections::HashMap;
use std::path::Path;

use super::model_description::{
    Causality, CoSimulation, Initial, MAX_VARIABLES, ModelDescription, ModelDescriptionError,
    OutputDependency, ScalarVariable, Variability,
};
use crate::rational::Rational;
use crate::system::VarType;
use crate::xml::parse_xml_in_order;

/// Largest denominator tried when a decimal clock interval is turned into a fraction (as for
/// stepSize, `load.rs`).
pub(crate) const MAX_DEN: i64 = 1_000_000_000;

/// The `type` of this project's annotations in an FMI 3.0 description (FMI 3.0 §2.4.1,
/// reverse domain notation).
pub const TOOL_ANNOTATION: &str = "org.delta-cosim";

/// FMI 3.0 variable types (FMI 3.0 §2.4.7.1).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Fmi3Type {
    /// Float32 (read and written as f64; f32 to f64 is exact).
    Float32,
    /// Float64.
    Float64,
    /// Int8.
    Int8,
    /// UInt8.
    UInt8,
    /// Int16.
    Int16,
    /// UInt16.
    UInt16,
    /// Int32.
    Int32,
    /// UInt32 (values beyond i32 are a runtime error).
    UInt32,
    /// Int64 (values beyond i32 are a runtime error).
    Int64,
    /// UInt64 (values beyond i32 are a runtime error).
    UInt64,
    /// Boolean.
    Boolean,
    /// String.
    String,
    /// Enumeration (fmi3GetInt64/fmi3SetInt64, FMI 3.0 §2.2.6.2).
    Enumeration,
    /// Binary: not in mrsim's value model.
    Binary,
    /// Clock.
    Clock,
}

impl Fmi3Type {
    /// mrsim's type for it (`None`: Binary and Clock).
    pub fn var_type(self) -> Option<VarType> {
        Some(match self {
            Self::Float32 | Self::Float64 => VarType::Real,
            Self::Int8
            | Self::UInt8
            | Self::Int16
            | Self::UInt16
            | Self::Int32
            | Self::UInt32
            | Self::Int64
            | Self::UInt64
            | Self::Enumeration => VarType::Integer,
            Self::Boolean => VarType::Boolean,
            Self::String => VarType::String,
            Self::Binary | Self::Clock => return None,
        })
    }
}

impl std::fmt::Display for Fmi3Type {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{self:?}")
    }
}

/// One FMI 3.0 variable as declared.
#[derive(Debug, Clone, PartialEq)]
pub struct Variable3 {
    /// Name (`R`, not `R[1,1]`).
    pub name: String,
    /// The FMU's value reference.
    pub vr: u32,
    /// Type.
    pub ty: Fmi3Type,
    /// Causality.
    pub causality: Causality,
    /// Dimension sizes (empty: a scalar).
    pub dims: Vec<usize>,
    /// Value references of the clocks it belongs to (`clocks="..."`).
    pub clocks: Vec<u32>,
}

impl Variable3 {
    /// Number of elements (1 for a scalar).
    pub fn len(&self) -> usize {
        self.dims.iter().product()
    }

    /// Whether it has no element (never: dimensions are positive).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// One flattened element: which FMI 3.0 variable, and where in its row-major serialization.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Element {
    /// Index into [`Fmi3Description::variables`].
    pub var: usize,
    /// Offset in the variable's serialized values.
    pub offset: usize,
}

/// A time-based periodic input clock (FMI 3.0 §2.2.8.3), its timing exact.
#[derive(Debug, Clone, PartialEq)]
pub struct Clock3 {
    /// Name.
    pub name: String,
    /// The FMU's value reference.
    pub vr: u32,
    /// Interval between activations, s (intervalCounter/resolution, or intervalDecimal
    /// recovered as a fraction).
    pub interval: Rational,
    /// Delay of the first activation after the start time, s.
    pub shift: Rational,
    /// Where `interval` came from, for `mrsim info` (`intervalCounter/resolution = 1/120`).
    pub source: String,
    /// A fixed clock without an interval in the description (FMI 3.0 §2.2.8.3, "fixed
    /// periodic Clock": it depends on fixed parameters and the importer gets it with
    /// fmi3GetInterval* in Initialization Mode): the Real parameter the FMU names as setting
    /// it (`<Annotation type="org.delta-cosim"><Interval parameter="period"/>`), by index in
    /// [`ModelDescription::variables`]. `interval` is then that parameter's start value; the
    /// loader schedules its effective value.
    pub parameter: Option<usize>,
    /// supportsFraction: fmi3GetIntervalFraction may be called.
    pub supports_fraction: bool,
    /// priority (FMI 3.0 §2.4.7.5: required for Scheduled Execution; smaller first).
    pub priority: Option<u32>,
}

/// An array variable, for whole-array connections.
#[derive(Debug, Clone, PartialEq)]
pub struct Array {
    /// Name.
    pub name: String,
    /// Dimension sizes.
    pub dims: Vec<usize>,
    /// Index in [`ModelDescription::variables`] of its first element; the others follow.
    pub first: usize,
}

/// What the FMI 3.0 unit needs beyond the common [`ModelDescription`].
#[derive(Debug, Clone, PartialEq)]
pub struct Fmi3Description {
    /// Every variable, in file order.
    pub variables: Vec<Variable3>,
    /// Per element of [`ModelDescription::variables`] (same index).
    pub elements: Vec<Element>,
    /// The array variables that the flattened list holds element by element.
    pub arrays: Vec<Array>,
    /// Input clocks, all time-based periodic.
    pub clocks: Vec<Clock3>,
    /// CoSimulation hasEventMode.
    pub has_event_mode: bool,
    /// CoSimulation canSerializeFMUState.
    pub can_serialize_fmu_state: bool,
    /// mrsim runs the FMU as Scheduled Execution: it instantiates it with
    /// fmi3InstantiateScheduledExecution and activates its model partitions (FMI 3.0 §5). By
    /// default when it offers nothing else; an FMU that offers both runs as Co-Simulation
    /// unless the component chooses Scheduled Execution ([`Interface`]).
    pub scheduled: bool,
    /// The interfaces the description offers (FMI 3.0 §2.4.1: a CoSimulation and a
    /// ScheduledExecution element), in that order.
    pub offers: Vec<Interface>,
}

/// An FMI 3.0 interface mrsim runs (FMI 3.0 §4 Co-Simulation, §5 Scheduled Execution).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Interface {
    /// `co-simulation`.
    CoSimulation,
    /// `scheduled-execution`.
    ScheduledExecution,
}

impl Interface {
    /// The name `--interface` takes.
    pub fn name(self) -> &'static str {
        match self {
            Interface::CoSimulation => "co-simulation",
            Interface::ScheduledExecution => "scheduled-execution",
        }
    }

    /// As the standard names it (`mrsim info`).
    pub fn title(self) -> &'static str {
        match self {
            Interface::CoSimulation => "Co-Simulation",
            Interface::ScheduledExecution => "Scheduled Execution",
        }
    }
}

impl std::fmt::Display for Interface {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

impl std::str::FromStr for Interface {
    type Err = String;

    fn from_str(s: &str) -> Result<Self, String> {
        match s.trim() {
            "co-simulation" => Ok(Interface::CoSimulation),
            "scheduled-execution" => Ok(Interface::ScheduledExecution),
            o => Err(format!(
                "`{o}` is no interface (co-simulation or scheduled-execution)"
            )),
        }
    }
}

impl Fmi3Description {
    /// Whether mrsim instantiates with eventModeUsed = true: the FMU has clocks to activate and
    /// says hasEventMode (FMI 3.0 §4.2.1).
    pub fn event_mode_used(&self) -> bool {
        self.has_event_mode && !self.clocks.is_empty()
    }

    /// The array called `name`.
    pub fn array(&self, name: &str) -> Option<&Array> {
        self.arrays.iter().find(|a| a.name == name)
    }
}

/// The rate at which the FMU is stepped: the largest period on whose multiples of the start
/// every clock activation falls (gcd of every interval and non-zero shift); `None` without
/// clocks or when the gcd overflows.
pub fn clock_period(d: &Fmi3Description) -> Option<Rational> {
    let mut p: Option<Rational> = None;
    for c in &d.clocks {
        for x in [c.interval, c.shift] {
            if x.num() > 0 {
                p = Some(match p {
                    None => x,
                    Some(q) => q.gcd(x)?,
                });
            }
        }
    }
    p
}

/// The raw document, all attributes as text.
mod raw {
    use serde::Deserialize;

    #[derive(Debug, Deserialize)]
    pub struct Md {
        #[serde(rename = "@modelName")]
        pub model_name: Option<String>,
        #[serde(rename = "@instantiationToken")]
        pub instantiation_token: Option<String>,
        #[serde(rename = "@description")]
        pub description: Option<String>,
        #[serde(rename = "@generationTool")]
        pub generation_tool: Option<String>,
        #[serde(rename = "CoSimulation", default)]
        pub co_simulation: Vec<Cs>,
        #[serde(rename = "ModelExchange", default)]
        pub model_exchange: Vec<Ignored>,
        #[serde(rename = "ScheduledExecution", default)]
        pub scheduled_execution: Vec<Cs>,
        #[serde(rename = "UnitDefinitions")]
        pub unit_definitions: Option<UnitDefinitions>,
        #[serde(rename = "TypeDefinitions")]
        pub type_definitions: Option<TypeDefinitions>,
        #[serde(rename = "DefaultExperiment")]
        pub default_experiment: Option<super::super::model_description::RawDefaultExperiment>,
        #[serde(rename = "ModelVariables")]
        pub model_variables: Option<ModelVariables>,
        #[serde(rename = "ModelStructure")]
        pub model_structure: Option<ModelStructure>,
    }

    #[derive(Debug, Deserialize)]
    pub struct Ignored {}

    #[derive(Debug, Deserialize)]
    pub struct Cs {
        #[serde(rename = "@modelIdentifier")]
        pub model_identifier: Option<String>,
        #[serde(rename = "@canHandleVariableCommunicationStepSize")]
        pub can_handle_variable_communication_step_size: Option<String>,
        #[serde(rename = "@canGetAndSetFMUState")]
        pub can_get_and_set_fmu_state: Option<String>,
        #[serde(rename = "@canSerializeFMUState")]
        pub can_serialize_fmu_state: Option<String>,
        #[serde(rename = "@canBeInstantiatedOnlyOncePerProcess")]
        pub can_be_instantiated_only_once_per_process: Option<String>,
        #[serde(rename = "@needsExecutionTool")]
        pub needs_execution_tool: Option<String>,
        #[serde(rename = "@hasEventMode")]
        pub has_event_mode: Option<String>,
        #[serde(rename = "@maxOutputDerivativeOrder")]
        pub max_output_derivative_order: Option<String>,
    }

    #[derive(Debug, Deserialize)]
    pub struct UnitDefinitions {
        #[serde(rename = "Unit", default)]
        pub units: Vec<Named>,
    }

    #[derive(Debug, Deserialize)]
    pub struct Named {
        #[serde(rename = "@name")]
        pub name: Option<String>,
    }

    /// `<TypeDefinitions>`: Float64Type, ClockType, ... in any order.
    #[derive(Debug, Deserialize)]
    pub struct TypeDefinitions {
        #[serde(rename = "#content", default)]
        pub types: Vec<TypeDef>,
    }

    #[derive(Debug, Deserialize)]
    pub struct TypeDef {
        #[serde(rename = "@name")]
        pub name: Option<String>,
        #[serde(rename = "@unit")]
        pub unit: Option<String>,
        #[serde(rename = "@intervalVariability")]
        pub interval_variability: Option<String>,
        #[serde(rename = "@intervalDecimal")]
        pub interval_decimal: Option<String>,
        #[serde(rename = "@shiftDecimal")]
        pub shift_decimal: Option<String>,
        #[serde(rename = "@resolution")]
        pub resolution: Option<String>,
        #[serde(rename = "@supportsFraction")]
        pub supports_fraction: Option<String>,
        #[serde(rename = "@intervalCounter")]
        pub interval_counter: Option<String>,
        #[serde(rename = "@shiftCounter")]
        pub shift_counter: Option<String>,
    }

    #[derive(Debug, Deserialize)]
    pub struct ModelVariables {
        #[serde(rename = "#content", default)]
        pub variables: Vec<Var>,
    }

    /// One `<Float64>`, `<Int32>`, `<Clock>`, ... element; its element name is the type.
    #[derive(Debug, Deserialize)]
    pub enum Var {
        Float32(Variable),
        Float64(Variable),
        Int8(Variable),
        UInt8(Variable),
        Int16(Variable),
        UInt16(Variable),
        Int32(Variable),
        UInt32(Variable),
        Int64(Variable),
        UInt64(Variable),
        Boolean(Variable),
        String(Variable),
        Binary(Variable),
        Enumeration(Variable),
        Clock(Variable),
        #[serde(other)]
        Other,
    }

    /// The clock attributes of a Clock or ClockType.
    #[derive(Debug, Default, Clone)]
    pub struct ClockAttrs {
        pub interval_variability: Option<String>,
        pub interval_decimal: Option<String>,
        pub shift_decimal: Option<String>,
        pub resolution: Option<String>,
        pub interval_counter: Option<String>,
        pub shift_counter: Option<String>,
        pub supports_fraction: Option<String>,
    }

    macro_rules! clock_attrs {
        ($t:ty) => {
            impl $t {
                pub fn clock(&self) -> ClockAttrs {
                    ClockAttrs {
                        interval_variability: self.interval_variability.clone(),
                        interval_decimal: self.interval_decimal.clone(),
                        shift_decimal: self.shift_decimal.clone(),
                        resolution: self.resolution.clone(),
                        interval_counter: self.interval_counter.clone(),
                        shift_counter: self.shift_counter.clone(),
                        supports_fraction: self.supports_fraction.clone(),
                    }
                }
            }
        };
    }
    clock_attrs!(TypeDef);
    clock_attrs!(Variable);

    #[derive(Debug, Deserialize)]
    pub struct Variable {
        #[serde(rename = "@name")]
        pub name: Option<String>,
        #[serde(rename = "@valueReference")]
        pub value_reference: Option<String>,
        #[serde(rename = "@description")]
        pub description: Option<String>,
        #[serde(rename = "@causality")]
        pub causality: Option<String>,
        #[serde(rename = "@variability")]
        pub variability: Option<String>,
        #[serde(rename = "@initial")]
        pub initial: Option<String>,
        #[serde(rename = "@start")]
        pub start: Option<String>,
        #[serde(rename = "@unit")]
        pub unit: Option<String>,
        #[serde(rename = "@declaredType")]
        pub declared_type: Option<String>,
        #[serde(rename = "@clocks")]
        pub clocks: Option<String>,
        #[serde(rename = "@intervalVariability")]
        pub interval_variability: Option<String>,
        #[serde(rename = "@intervalDecimal")]
        pub interval_decimal: Option<String>,
        #[serde(rename = "@shiftDecimal")]
        pub shift_decimal: Option<String>,
        #[serde(rename = "@resolution")]
        pub resolution: Option<String>,
        #[serde(rename = "@intervalCounter")]
        pub interval_counter: Option<String>,
        #[serde(rename = "@shiftCounter")]
        pub shift_counter: Option<String>,
        #[serde(rename = "@supportsFraction")]
        pub supports_fraction: Option<String>,
        #[serde(rename = "@priority")]
        pub priority: Option<String>,
        #[serde(rename = "Dimension", default)]
        pub dimensions: Vec<Dimension>,
        /// A variable's `<Annotations>` (a Clock's may name its interval parameter).
        #[serde(rename = "Annotations")]
        pub annotations: Option<Annotations>,
        /// String/Binary start values.
        #[serde(rename = "Start", default)]
        pub starts: Vec<StartValue>,
    }

    #[derive(Debug, Deserialize)]
    pub struct Annotations {
        #[serde(rename = "Annotation", default)]
        pub annotations: Vec<Annotation>,
    }

    /// `<Annotation type="org.delta-cosim"><Interval parameter="period"/></Annotation>`.
    #[derive(Debug, Deserialize)]
    pub struct Annotation {
        #[serde(rename = "@type")]
        pub kind: Option<String>,
        #[serde(rename = "Interval")]
        pub interval: Option<IntervalElem>,
    }

    #[derive(Debug, Deserialize)]
    pub struct IntervalElem {
        #[serde(rename = "@parameter")]
        pub parameter: Option<String>,
    }

    #[derive(Debug, Deserialize)]
    pub struct Dimension {
        #[serde(rename = "@start")]
        pub start: Option<String>,
        #[serde(rename = "@valueReference")]
        pub value_reference: Option<String>,
    }

    #[derive(Debug, Deserialize)]
    pub struct StartValue {
        #[serde(rename = "@value")]
        pub value: Option<String>,
    }

    #[derive(Debug, Deserialize)]
    pub struct ModelStructure {
        #[serde(rename = "Output", default)]
        pub outputs: Vec<Unknown>,
    }

    #[derive(Debug, Deserialize)]
    pub struct Unknown {
        #[serde(rename = "@valueReference")]
        pub value_reference: Option<String>,
        #[serde(rename = "@dependencies")]
        pub dependencies: Option<String>,
    }
}

/// Which element of `raw::Var` a variable came from.
fn split(v: raw::Var) -> Option<(Fmi3Type, raw::Variable)> {
    use raw::Var as V;
    Some(match v {
        V::Float32(x) => (Fmi3Type::Float32, x),
        V::Float64(x) => (Fmi3Type::Float64, x),
        V::Int8(x) => (Fmi3Type::Int8, x),
        V::UInt8(x) => (Fmi3Type::UInt8, x),
        V::Int16(x) => (Fmi3Type::Int16, x),
        V::UInt16(x) => (Fmi3Type::UInt16, x),
        V::Int32(x) => (Fmi3Type::Int32, x),
        V::UInt32(x) => (Fmi3Type::UInt32, x),
        V::Int64(x) => (Fmi3Type::Int64, x),
        V::UInt64(x) => (Fmi3Type::UInt64, x),
        V::Boolean(x) => (Fmi3Type::Boolean, x),
        V::String(x) => (Fmi3Type::String, x),
        V::Binary(x) => (Fmi3Type::Binary, x),
        V::Enumeration(x) => (Fmi3Type::Enumeration, x),
        V::Clock(x) => (Fmi3Type::Clock, x),
        V::Other => return None,
    })
}

struct Cx<'a> {
    file: &'a Path,
}

impl Cx<'_> {
    fn err(&self, element: impl Into<String>, message: impl Into<String>) -> ModelDescriptionError {
        ModelDescriptionError::Invalid {
            file: self.file.to_path_buf(),
            element: element.into(),
            message: message.into(),
        }
    }

    fn flag(
        &self,
        el: &str,
        attr: &str,
        v: &Option<String>,
    ) -> Result<bool, ModelDescriptionError> {
        match v.as_deref().map(str::trim) {
            None | Some("false" | "0") => Ok(false),
            Some("true" | "1") => Ok(true),
            Some(o) => Err(self.err(el, format!("{attr}=\"{o}\" is not a boolean (true/false)"))),
        }
    }
}

/// Parses an FMI 3.0 modelDescription.xml (the caller checked fmiVersion 3.x); `interface`
/// chooses the one mrsim runs (`None`: Co-Simulation when offered, else Scheduled Execution).
pub(crate) fn parse(
    xml: &str,
    file: &Path,
    fmi_version: String,
    interface: Option<Interface>,
) -> Result<ModelDescription, ModelDescriptionError> {
    let raw: raw::Md = parse_xml_in_order(xml, file)?;
    let cx = Cx { file };
    let root = "fmiModelDescription";
    let model_name = raw
        .model_name
        .ok_or_else(|| cx.err(root, "attribute modelName is missing"))?;
    let guid = raw
        .instantiation_token
        .ok_or_else(|| cx.err(root, "attribute instantiationToken is missing"))?;
    let mut offers = Vec::new();
    if !raw.co_simulation.is_empty() {
        offers.push(Interface::CoSimulation);
    }
    if !raw.scheduled_execution.is_empty() {
        offers.push(Interface::ScheduledExecution);
    }
    // Co-Simulation when offered, else Scheduled Execution (FMI 3.0 §5), unless chosen.
    let scheduled = match interface {
        Some(i) if !offers.contains(&i) => {
            return Err(cx.err(
                root,
                format!(
                    "{} was chosen, but the FMU offers {}",
                    i.title(),
                    offered(&offers)
                ),
            ));
        }
        Some(i) => i == Interface::ScheduledExecution,
        None => raw.co_simulation.is_empty() && !raw.scheduled_execution.is_empty(),
    };
    let chosen = match scheduled {
        true => raw.scheduled_execution.into_iter().next(),
        false => raw.co_simulation.into_iter().next(),
    };
    let Some(cs) = chosen else {
        let what = match raw.model_exchange.is_empty() {
            false => "a Model Exchange-only FMU (no CoSimulation element)",
            true => "no CoSimulation element",
        };
        return Err(cx.err(
            root,
            format!(
                "{what}: mrsim runs FMI 3.0 Co-Simulation FMUs only, and Scheduled Execution ones (no ScheduledExecution element either)"
            ),
        ));
    };
    let e = if scheduled {
        "ScheduledExecution"
    } else {
        "CoSimulation"
    };
    let model_identifier = cs
        .model_identifier
        .clone()
        .filter(|s| !s.trim().is_empty())
        .ok_or_else(|| cx.err(e, "attribute modelIdentifier is missing"))?;
    if model_identifier.contains(['/', '\\', '\0']) || model_identifier.contains("..") {
        return Err(cx.err(
            e,
            format!("modelIdentifier `{model_identifier}` is not a plain file name"),
        ));
    }
    let has_event_mode = !scheduled && cx.flag(e, "hasEventMode", &cs.has_event_mode)?;
    let can_serialize_fmu_state =
        cx.flag(e, "canSerializeFMUState", &cs.can_serialize_fmu_state)?;
    let co_simulation = CoSimulation {
        model_identifier,
        // Scheduled Execution has no steps: time moves with the activations.
        can_handle_variable_communication_step_size: scheduled
            || cx.flag(
                e,
                "canHandleVariableCommunicationStepSize",
                &cs.can_handle_variable_communication_step_size,
            )?,
        can_get_and_set_fmu_state: cx.flag(
            e,
            "canGetAndSetFMUState",
            &cs.can_get_and_set_fmu_state,
        )?,
        can_be_instantiated_only_once_per_process: cx.flag(
            e,
            "canBeInstantiatedOnlyOncePerProcess",
            &cs.can_be_instantiated_only_once_per_process,
        )?,
        needs_execution_tool: cx.flag(e, "needsExecutionTool", &cs.needs_execution_tool)?,
        can_interpolate_inputs: false,
        max_output_derivative_order: match cs.max_output_derivative_order.as_deref() {
            None => 0,
            Some(s) => s.trim().parse().map_err(|_| {
                cx.err(
                    e,
                    format!("maxOutputDerivativeOrder=\"{s}\" is not an unsigned integer"),
                )
            })?,
        },
    };
    let units = raw
        .unit_definitions
        .map(|u| u.units.into_iter().filter_map(|n| n.name).collect())
        .unwrap_or_default();
    let types: HashMap<String, raw::TypeDef> = raw
        .type_definitions
        .map(|t| {
            t.types
                .into_iter()
                .filter_map(|d| Some((d.name.clone()?, d)))
                .collect()
        })
        .unwrap_or_default();
    let default_experiment = raw
        .default_experiment
        .map(|d| super::model_description::default_experiment(file, d))
        .transpose()?;

    // Pass 1: every variable with its attributes; dimensions need the whole list (a Dimension
    // may name a structural parameter declared after it).
    let raw_vars: Vec<(Fmi3Type, raw::Variable)> = raw
        .model_variables
        .map(|m| m.variables)
        .unwrap_or_default()
        .into_iter()
        .filter_map(split)
        .collect();
    let mut by_vr: HashMap<u32, usize> = HashMap::with_capacity(raw_vars.len());
    let mut by_name: HashMap<&str, usize> = HashMap::with_capacity(raw_vars.len());
    let mut vrs = Vec::with_capacity(raw_vars.len());
    for (i, (ty, v)) in raw_vars.iter().enumerate() {
        let name = v.name.as_deref().ok_or_else(|| {
            cx.err(
                format!("{ty} variable {}", i + 1),
                "attribute name is missing",
            )
        })?;
        let el = format!("{ty} `{name}`");
        let text = v
            .value_reference
            .as_deref()
            .ok_or_else(|| cx.err(&el, "attribute valueReference is missing"))?;
        let vr = text.trim().parse::<u32>().map_err(|_| {
            cx.err(
                &el,
                format!("valueReference `{text}` is not an unsigned 32-bit integer"),
            )
        })?;
        if let Some(j) = by_vr.insert(vr, i) {
            return Err(cx.err(
                &el,
                format!(
                    "valueReference {vr} is also that of `{}`",
                    raw_vars[j].1.name.as_deref().unwrap_or("")
                ),
            ));
        }
        if by_name.insert(name, i).is_some() {
            return Err(cx.err(&el, "duplicate variable name"));
        }
        vrs.push(vr);
    }
    let start_of = |j: usize| -> Option<&str> { raw_vars[j].1.start.as_deref() };

    let mut variables = Vec::with_capacity(raw_vars.len());
    let mut flat: Vec<ScalarVariable> = Vec::new();
    let mut elements = Vec::new();
    let mut arrays = Vec::new();
    let mut clocks = Vec::new();
    // Clocks whose interval a parameter sets: (index in `clocks`, element, parameter name).
    let mut pending: Vec<(usize, String, String)> = Vec::new();
    let mut first_of: Vec<usize> = Vec::with_capacity(raw_vars.len());
    for (i, (ty, v)) in raw_vars.iter().enumerate() {
        let name = v.name.clone().unwrap_or_default();
        let el = format!("{ty} `{name}`");
        let causality = match v.causality.as_deref().map(str::trim) {
            None | Some("local") => Causality::Local,
            Some("parameter") => Causality::Parameter,
            Some("calculatedParameter") => Causality::CalculatedParameter,
            Some("structuralParameter") => Causality::StructuralParameter,
            Some("input") => Causality::Input,
            Some("output") => Causality::Output,
            Some("independent") => Causality::Independent,
            Some(o) => return Err(cx.err(&el, format!("unknown causality `{o}`"))),
        };
        let variability = match v.variability.as_deref().map(str::trim) {
            Some("constant") => Variability::Constant,
            Some("fixed") => Variability::Fixed,
            Some("tunable") => Variability::Tunable,
            Some("discrete") => Variability::Discrete,
            Some("continuous") => Variability::Continuous,
            // FMI 3.0 §2.4.7.4: continuous for Float*, else discrete.
            None if matches!(ty, Fmi3Type::Float32 | Fmi3Type::Float64) => Variability::Continuous,
            None => Variability::Discrete,
            Some(o) => return Err(cx.err(&el, format!("unknown variability `{o}`"))),
        };
        let initial = match v.initial.as_deref().map(str::trim) {
            None => None,
            Some("exact") => Some(Initial::Exact),
            Some("approx") => Some(Initial::Approx),
            Some("calculated") => Some(Initial::Calculated),
            Some(o) => return Err(cx.err(&el, format!("unknown initial `{o}`"))),
        };
        let mut dims = Vec::with_capacity(v.dimensions.len());
        for (d, dim) in v.dimensions.iter().enumerate() {
            let del = format!("{el}, Dimension {}", d + 1);
            let size = match (&dim.start, &dim.value_reference) {
                (Some(s), None) => s.trim().parse::<u64>().map_err(|_| {
                    cx.err(&del, format!("start=\"{s}\" is not an unsigned integer"))
                })?,
                (None, Some(r)) => {
                    let r32 = r.trim().parse::<u32>().ok();
                    let j = r32.and_then(|r| by_vr.get(&r).copied()).ok_or_else(|| {
                        cx.err(
                            &del,
                            format!("valueReference=\"{r}\" is not a variable of this FMU"),
                        )
                    })?;
                    let (jt, jv) = &raw_vars[j];
                    let jn = jv.name.as_deref().unwrap_or("");
                    let structural = jv.causality.as_deref().map(str::trim)
                        == Some("structuralParameter")
                        || jv.variability.as_deref().map(str::trim) == Some("constant");
                    if *jt != Fmi3Type::UInt64 || !structural {
                        return Err(cx.err(
                            &del,
                            format!(
                                "valueReference {r} names `{jn}`, which is not a UInt64 \
                                 structural parameter or constant (FMI 3.0 §2.4.7.2)"
                            ),
                        ));
                    }
                    let s = start_of(j).unwrap_or("");
                    s.trim().parse::<u64>().map_err(|_| {
                        cx.err(
                            &del,
                            format!("`{jn}` (its size) has no unsigned start value: `{s}`"),
                        )
                    })?
                }
                _ => {
                    return Err(cx.err(
                        &del,
                        "a Dimension has either a start or a valueReference attribute",
                    ));
                }
            };
            if size == 0 {
                return Err(cx.err(&del, "a dimension size of 0 (FMI 3.0 §2.4.7.2: positive)"));
            }
            dims.push(usize::try_from(size).unwrap_or(usize::MAX));
        }
        let len = dims
            .iter()
            .try_fold(1usize, |a, &d| a.checked_mul(d))
            .filter(|&n| flat.len().saturating_add(n) <= MAX_VARIABLES)
            .ok_or_else(|| {
                cx.err(
                    &el,
                    format!("dimensions {dims:?}: more than the limit of {MAX_VARIABLES} elements"),
                )
            })?;
        let clock_refs = match v.clocks.as_deref() {
            None => Vec::new(),
            Some(list) => list
                .split_whitespace()
                .map(|s| {
                    s.parse::<u32>()
                        .ok()
                        .filter(|r| {
                            by_vr
                                .get(r)
                                .is_some_and(|&j| raw_vars[j].0 == Fmi3Type::Clock)
                        })
                        .ok_or_else(|| {
                            cx.err(
                                &el,
                                format!(
                                    "clocks=\"{list}\": `{s}` is not the valueReference of a Clock \
                                     of this FMU"
                                ),
                            )
                        })
                })
                .collect::<Result<_, _>>()?,
        };
        first_of.push(flat.len());
        variables.push(Variable3 {
            name: name.clone(),
            vr: vrs[i],
            ty: *ty,
            causality,
            dims: dims.clone(),
            clocks: clock_refs,
        });
        if *ty == Fmi3Type::Clock {
            if let Some((c, parameter)) = clock(&cx, &el, v, causality, &types)? {
                clocks.push(Clock3 {
                    name: name.clone(),
                    vr: vrs[i],
                    ..c
                });
                if let Some(p) = parameter {
                    pending.push((clocks.len() - 1, el.clone(), p));
                }
            }
            continue;
        }
        let Some(var_type) = ty.var_type() else {
            if matches!(
                causality,
                Causality::Input | Causality::Output | Causality::Parameter
            ) {
                return Err(cx.err(
                    &el,
                    format!(
                        "a {ty} {} is not in mrsim's value model (Real, Integer, Boolean, String)",
                        format!("{causality:?}").to_lowercase()
                    ),
                ));
            }
            continue;
        };
        let unit = v.unit.clone().or_else(|| {
            v.declared_type
                .as_ref()
                .and_then(|d| types.get(d))
                .and_then(|t| t.unit.clone())
        });
        // Start values: one per element, or one for all (FMI 3.0 §2.4.7.4, start).
        let starts: Vec<String> = if *ty == Fmi3Type::String {
            v.starts.iter().filter_map(|s| s.value.clone()).collect()
        } else {
            v.start
                .as_deref()
                .map(|s| s.split_whitespace().map(str::to_string).collect())
                .unwrap_or_default()
        };
        if starts.len() > 1 && starts.len() != len {
            return Err(cx.err(
                &el,
                format!("{} start values for {len} elements", starts.len()),
            ));
        }
        if !dims.is_empty() {
            arrays.push(Array {
                name: name.clone(),
                dims: dims.clone(),
                first: flat.len(),
            });
        }
        for offset in 0..len {
            elements.push(Element { var: i, offset });
            flat.push(ScalarVariable {
                name: element_name(&name, &dims, offset),
                // mrsim's own reference: the element's index (module doc).
                vr: u32::try_from(flat.len()).unwrap_or(u32::MAX),
                description: v.description.clone(),
                causality,
                variability,
                initial,
                ty: var_type,
                start: match starts.len() {
                    0 => None,
                    1 => Some(starts[0].clone()),
                    _ => Some(starts[offset].clone()),
                },
                unit: unit.clone(),
                declared_type: v.declared_type.clone(),
            });
        }
    }
    for (k, el, name) in pending {
        let found = flat.iter().position(|v| v.name == name).filter(|&j| {
            flat[j].ty == VarType::Real
                && flat[j].causality == Causality::Parameter
                && !arrays.iter().any(|a| a.first == j && a.name == name)
        });
        let Some(j) = found else {
            return Err(cx.err(
                &el,
                format!(
                    "its annotation names parameter=\"{name}\" as setting the interval, which \
                     is not a scalar Float64 parameter of this FMU"
                ),
            ));
        };
        // The start value stands until the loader applies the effective one.
        let start = flat[j].start.as_deref().unwrap_or("").trim().to_string();
        let interval = start
            .parse::<f64>()
            .ok()
            .filter(|x| x.is_finite() && *x > 0.0)
            .and_then(|x| Rational::from_f64(x, MAX_DEN).ok())
            .ok_or_else(|| {
                cx.err(
                    &el,
                    format!(
                        "parameter `{name}` sets the clock's interval, but its start value \
                         `{start}` is not a positive number of seconds"
                    ),
                )
            })?;
        clocks[k].interval = interval;
        clocks[k].parameter = Some(j);
        clocks[k].source = format!("fixed, interval = parameter `{name}`");
    }
    // ModelStructure/Output: value references -> flattened indices. Dependencies on clocks
    // are dropped (mrsim activates clocks itself, module doc).
    // Scheduled Execution: outputs are read after the activation, live like Event Mode's.
    let event_mode = (has_event_mode || scheduled) && !clocks.is_empty();
    if scheduled {
        if clocks.is_empty() {
            return Err(cx.err(
                "ScheduledExecution",
                "the FMU has no input clock, so no model partition to activate",
            ));
        }
        if let Some(c) = clocks.iter().find(|c| c.priority.is_none()) {
            return Err(cx.err(
                format!("Clock {}", c.name),
                "attribute priority is missing (FMI 3.0 §2.4.7.5: required for Scheduled Execution)",
            ));
        }
        if let Some(c) = clocks.iter().find(|c| c.shift.num() != 0) {
            return Err(cx.err(
                format!("Clock {}", c.name),
                "a shifted clock: mrsim's Scheduled Execution activates clocks from the start time",
            ));
        }
    }
    let elements_of = |vi: usize| {
        let n = variables[vi].len();
        let first = first_of[vi];
        first
            ..first
                + if variables[vi].ty.var_type().is_some() {
                    n
                } else {
                    0
                }
    };
    let mut outputs = Vec::new();
    for (k, u) in raw
        .model_structure
        .map(|m| m.outputs)
        .unwrap_or_default()
        .into_iter()
        .enumerate()
    {
        let el = format!("ModelStructure/Output {}", k + 1);
        let vr_of = |s: &str, what: &str| -> Result<usize, ModelDescriptionError> {
            s.trim()
                .parse::<u32>()
                .ok()
                .and_then(|r| by_vr.get(&r).copied())
                .ok_or_else(|| {
                    cx.err(
                        &el,
                        format!("{what} `{s}` is not a valueReference of this FMU"),
                    )
                })
        };
        let text = u
            .value_reference
            .as_deref()
            .ok_or_else(|| cx.err(&el, "attribute valueReference is missing"))?;
        let vi = vr_of(text, "valueReference")?;
        // In Step Mode an output read after fmi3Set without fmi3DoStep is not defined (FMI 3.0
        // §4.2.1): without Event Mode, outputs are read before the inputs are set, as if they
        // depended on none.
        let dependencies = if scheduled {
            // Scheduled Execution: one fmi3ActivateModelPartition both computes the outputs
            // and updates the state from the inputs (FMI 3.0 §5.2.2), so every input is set
            // before it: every output depends on every input, whatever ModelStructure says.
            None
        } else if event_mode {
            u.dependencies
                .as_deref()
                .map(|d| {
                    d.split_whitespace()
                        .map(|s| vr_of(s, "dependency").map(elements_of))
                        .collect::<Result<Vec<_>, _>>()
                        .map(|r| r.into_iter().flatten().collect::<Vec<usize>>())
                })
                .transpose()?
        } else {
            Some(Vec::new())
        };
        for index in elements_of(vi) {
            outputs.push(OutputDependency {
                index,
                dependencies: dependencies.clone(),
            });
        }
    }
    // Outputs that ModelStructure does not list: undeclared (all inputs) in Event Mode, none
    // in Step Mode.
    if !event_mode {
        let listed: std::collections::HashSet<usize> = outputs.iter().map(|o| o.index).collect();
        for (index, v) in flat.iter().enumerate() {
            if v.causality == Causality::Output && !listed.contains(&index) {
                outputs.push(OutputDependency {
                    index,
                    dependencies: Some(Vec::new()),
                });
            }
        }
    }

    Ok(ModelDescription {
        fmi_version,
        model_name,
        guid,
        description: raw.description,
        generation_tool: raw.generation_tool,
        co_simulation,
        units,
        default_experiment,
        variables: flat,
        outputs,
        period: None,
        period_parameter: None,
        fmi3: Some(Box::new(Fmi3Description {
            variables,
            elements,
            arrays,
            clocks,
            has_event_mode,
            can_serialize_fmu_state,
            scheduled,
            offers,
        })),
    })
}

/// What `offers` holds, in words: `Co-Simulation and Scheduled Execution`, `no interface mrsim runs`.
pub fn offered(offers: &[Interface]) -> String {
    match offers {
        [] => "no interface mrsim runs".into(),
        _ => offers
            .iter()
            .map(|i| i.title())
            .collect::<Vec<_>>()
            .join(" and "),
    }
}

/// `x[2]`, `R[1,3]`: 1-based indices of element `offset` in row-major order.
fn element_name(name: &str, dims: &[usize], offset: usize) -> String {
    if dims.is_empty() {
        return name.to_string();
    }
    let mut idx = vec![0usize; dims.len()];
    let mut rest = offset;
    for (k, &d) in dims.iter().enumerate().rev() {
        idx[k] = rest % d + 1;
        rest /= d;
    }
    let idx: Vec<String> = idx.iter().map(usize::to_string).collect();
    format!("{name}[{}]", idx.join(","))
}

/// A Clock variable: `Some` for a time-based periodic input clock, `None` for a local one
/// (never activated by mrsim), an error for any other.
fn clock(
    cx: &Cx<'_>,
    el: &str,
    v: &raw::Variable,
    causality: Causality,
    types: &HashMap<String, raw::TypeDef>,
) -> Result<Option<(Clock3, Option<String>)>, ModelDescriptionError> {
    let base = v
        .declared_type
        .as_ref()
        .and_then(|d| types.get(d))
        .map(raw::TypeDef::clock);
    let base = base.as_ref();
    let pick = |own: &Option<String>, inherited: fn(&raw::ClockAttrs) -> &Option<String>| {
        own.clone()
            .or_else(|| base.and_then(|b| inherited(b).clone()))
    };
    let a = &v.clock();
    let variability = pick(&a.interval_variability, |b| &b.interval_variability);
    let interval_decimal = pick(&a.interval_decimal, |b| &b.interval_decimal);
    let shift_decimal = pick(&a.shift_decimal, |b| &b.shift_decimal);
    let resolution = pick(&a.resolution, |b| &b.resolution);
    let interval_counter = pick(&a.interval_counter, |b| &b.interval_counter);
    let shift_counter = pick(&a.shift_counter, |b| &b.shift_counter);
    let supports_fraction = pick(&a.supports_fraction, |b| &b.supports_fraction)
        .is_some_and(|t| matches!(t.trim(), "true" | "1"));
    let priority = match v.priority.as_deref() {
        None => None,
        Some(t) => Some(
            t.trim()
                .parse::<u32>()
                .map_err(|_| cx.err(el, format!("priority=\"{t}\" is not an unsigned integer")))?,
        ),
    };
    // The parameter this FMU names as setting the clock's interval, if any.
    let parameter = v
        .annotations
        .iter()
        .flat_map(|a| &a.annotations)
        .filter(|a| a.kind.as_deref() == Some(TOOL_ANNOTATION))
        .find_map(|a| a.interval.as_ref().and_then(|i| i.parameter.clone()));
    match causality {
        Causality::Input => {}
        Causality::Local => return Ok(None),
        other => {
            return Err(cx.err(
                el,
                format!(
                    "a Clock with causality {}: mrsim activates time-based periodic input clocks \
                     only",
                    format!("{other:?}").to_lowercase()
                ),
            ));
        }
    }
    let variability = variability.unwrap_or_default();
    let variability = variability.trim();
    if !matches!(variability, "constant" | "fixed" | "tunable") {
        return Err(cx.err(
            el,
            format!(
                "intervalVariability=\"{variability}\": mrsim schedules time-based periodic \
                 clocks only (constant, fixed, or tunable with a declared interval)"
            ),
        ));
    }
    let count = |what: &str, s: &str| -> Result<i64, ModelDescriptionError> {
        s.trim()
            .parse::<u64>()
            .ok()
            .and_then(|n| i64::try_from(n).ok())
            .ok_or_else(|| {
                cx.err(
                    el,
                    format!("{what}=\"{s}\" is not an unsigned 64-bit integer"),
                )
            })
    };
    let decimal = |what: &str, s: &str| -> Result<f64, ModelDescriptionError> {
        s.trim()
            .parse::<f64>()
            .ok()
            .filter(|x| x.is_finite())
            .ok_or_else(|| cx.err(el, format!("{what}=\"{s}\" is not a finite number")))
    };
    let not_positive = |what: String| cx.err(el, format!("clock interval {what} is not positive"));
    let (interval, shift, source) = match (&interval_counter, &resolution) {
        (Some(c), Some(r)) => {
            let (c, r) = (count("intervalCounter", c)?, count("resolution", r)?);
            if c == 0 || r == 0 {
                return Err(not_positive(format!(
                    "intervalCounter/resolution = {c}/{r}"
                )));
            }
            let interval = Rational::new(c, r).map_err(|e| cx.err(el, e.to_string()))?;
            let s = match &shift_counter {
                Some(s) => count("shiftCounter", s)?,
                None => 0,
            };
            let shift = Rational::new(s, r).map_err(|e| cx.err(el, e.to_string()))?;
            (
                interval,
                shift,
                format!("intervalCounter/resolution = {c}/{r} s"),
            )
        }
        (Some(_), None) => {
            return Err(cx.err(el, "intervalCounter without resolution"));
        }
        _ => {
            let Some(text) = interval_decimal else {
                if variability == "fixed"
                    && let Some(name) = &parameter
                {
                    // Resolved once every variable is read (`interval` is set there).
                    return Ok(Some((
                        Clock3 {
                            name: String::new(),
                            vr: 0,
                            interval: Rational::integer(1),
                            shift: Rational::integer(0),
                            source: String::new(),
                            parameter: None,
                            supports_fraction,
                            priority,
                        },
                        Some(name.clone()),
                    )));
                }
                return Err(cx.err(
                    el,
                    format!(
                        "intervalVariability=\"{variability}\" without intervalDecimal or \
                         intervalCounter: mrsim needs the interval in the model description, or \
                         for a fixed clock the parameter that sets it (<Annotations><Annotation \
                         type=\"{TOOL_ANNOTATION}\"><Interval parameter=\"...\"/>)"
                    ),
                ));
            };
            let x = decimal("intervalDecimal", &text)?;
            if x <= 0.0 {
                return Err(not_positive(format!("intervalDecimal = {}", text.trim())));
            }
            let exact = |x: f64, what: &str| {
                Rational::from_f64(x, MAX_DEN).map_err(|e| cx.err(el, format!("{what}: {e}")))
            };
            let interval = exact(x, "intervalDecimal")?;
            let shift = match &shift_decimal {
                Some(s) => {
                    let y = decimal("shiftDecimal", s)?;
                    if y < 0.0 {
                        return Err(cx.err(el, format!("shiftDecimal={s} is negative")));
                    }
                    exact(y, "shiftDecimal")?
                }
                None => Rational::integer(0),
            };
            (
                interval,
                shift,
                format!("intervalDecimal = {} s, read as {interval} s", text.trim()),
            )
        }
    };
    Ok(Some((
        Clock3 {
            name: String::new(),
            vr: 0,
            interval,
            shift,
            source,
            parameter: None,
            supports_fraction,
            priority,
        },
        None,
    )))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn md(vars: &str, extra: &str) -> Result<ModelDescription, ModelDescriptionError> {
        let xml = format!(
            r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
    description="x -> y, 'a' > b" fmiVersion="3.0" modelName="m" instantiationToken="{{t}}">
  {extra}
  <ModelVariables>
    {vars}
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="2"/>
  </ModelStructure>
</fmiModelDescription>"#
        );
        ModelDescription::parse(&xml, Path::new("m.fmu/modelDescription.xml"))
    }

    const CS: &str = r#"<CoSimulation modelIdentifier="m" hasEventMode="true"/>"#;

    #[test]
    fn arrays_are_flattened_row_major_with_1_based_names() {
        let m = md(
            r#"<Float64 name="time" valueReference="0" causality="independent"/>
            <Int32 name="k" valueReference="1" causality="parameter" variability="fixed" start="4"/>
            <Float64 name="R" valueReference="2" causality="output" start="1 2 3 4 5 6">
              <Dimension start="2"/><Dimension valueReference="3"/>
            </Float64>
            <UInt64 name="n" valueReference="3" causality="structuralParameter" variability="fixed" start="3"/>"#,
            CS,
        )
        .unwrap();
        let names: Vec<&str> = m.variables.iter().map(|v| v.name.as_str()).collect();
        assert_eq!(
            names,
            [
                "time", "k", "R[1,1]", "R[1,2]", "R[1,3]", "R[2,1]", "R[2,2]", "R[2,3]", "n"
            ]
        );
        assert_eq!(m.variables[5].start.as_deref(), Some("4"));
        assert_eq!(m.variables[5].vr, 5);
        let f = m.fmi3.as_ref().unwrap();
        assert_eq!(f.elements[5], Element { var: 2, offset: 3 });
        assert_eq!(f.array("R").unwrap().dims, [2, 3]);
        // No event mode (no clock): outputs are read before inputs are set.
        assert!(m.outputs.iter().all(|o| o.dependencies == Some(vec![])));
        assert_eq!(m.outputs.len(), 6);
    }

    #[test]
    fn clocks_are_exact() {
        let m = md(
            r#"<Clock name="c" valueReference="1" causality="input" intervalVariability="constant"
                 intervalDecimal="0.008333333333333333" supportsFraction="true" intervalCounter="1" resolution="120"/>
            <Clock name="d" valueReference="5" causality="input" intervalVariability="fixed"
                 intervalDecimal="0.008333333333333333" shiftDecimal="0.0005"/>
            <Int32 name="count" valueReference="2" causality="output" clocks="1" start="0"/>"#,
            CS,
        )
        .unwrap();
        let f = m.fmi3.as_ref().unwrap();
        assert_eq!(f.clocks[0].interval, Rational::new(1, 120).unwrap());
        assert_eq!(f.clocks[1].interval, Rational::new(1, 120).unwrap());
        assert_eq!(f.clocks[1].shift, Rational::new(1, 2000).unwrap());
        assert!(f.event_mode_used());
        assert_eq!(f.variables[2].clocks, [1]);
        // Event mode: an output without dependencies depends on every input.
        assert_eq!(m.outputs[0].dependencies, None);
    }

    #[test]
    fn a_fixed_clock_without_interval_takes_the_parameter_it_names() {
        const NAMED: &str = r#"<Float64 name="period" valueReference="3" causality="parameter" variability="fixed" start="0.008333333333333333"/>
            <Clock name="c" valueReference="1" causality="input" intervalVariability="fixed" supportsFraction="true"><Annotations><Annotation type="org.delta-cosim"><Interval parameter="period"/></Annotation></Annotations></Clock>
            <Int32 name="count" valueReference="2" causality="output" clocks="1" start="0"/>"#;
        let m = md(NAMED, CS).unwrap();
        let f = m.fmi3.as_ref().unwrap();
        let c = &f.clocks[0];
        // The start value stands (exactly 1/120) until the loader applies the effective one.
        assert_eq!(c.interval, Rational::new(1, 120).unwrap());
        assert_eq!(c.parameter, m.variable_index("period"));
        assert!(c.supports_fraction);
        assert!(c.source.contains("parameter `period`"), "{}", c.source);

        // Without the annotation mrsim cannot schedule it: exit 2, naming the element.
        let bare = NAMED.replace(
            r#"><Annotations><Annotation type="org.delta-cosim"><Interval parameter="period"/></Annotation></Annotations></Clock>"#,
            "/>",
        );
        let e = md(&bare, CS).unwrap_err().to_string();
        assert!(
            e.contains("without intervalDecimal or intervalCounter"),
            "{e}"
        );
        assert!(e.contains("Interval parameter"), "{e}");
        // An annotation of another tool is ignored, so the same.
        let other = NAMED.replace("org.delta-cosim", "com.example");
        assert!(md(&other, CS).is_err());
        // A name that is no Float64 parameter.
        let wrong = NAMED.replace(r#"parameter="period""#, r#"parameter="count""#);
        let e = md(&wrong, CS).unwrap_err().to_string();
        assert!(
            e.contains(r#"parameter="count""#) && e.contains("not a scalar Float64 parameter"),
            "{e}"
        );
        // A start value that is no positive number of seconds.
        let zero = NAMED.replace(r#"start="0.008333333333333333""#, r#"start="0""#);
        let e = md(&zero, CS).unwrap_err().to_string();
        assert!(e.contains("not a positive number of seconds"), "{e}");
    }
    #[test]
    fn type_definitions_give_units_and_clock_timing() {
        let m = md(
            r#"<Clock name="c" valueReference="1" causality="input" declaredType="Tick"/>
            <Float32 name="y" valueReference="2" causality="output" declaredType="Angle"/>
            <Enumeration name="mode" valueReference="3" causality="parameter" variability="fixed" declaredType="Mode" start="2"/>
            <String name="labels" valueReference="4" causality="parameter" variability="fixed">
              <Dimension start="2"/><Start value="a, b"/><Start value="c"/>
            </String>"#,
            r#"<CoSimulation modelIdentifier="m" hasEventMode="true"/>
            <UnitDefinitions><Unit name="rad"/></UnitDefinitions>
            <TypeDefinitions>
              <Float64Type name="Angle" unit="rad"/>
              <EnumerationType name="Mode"><Item name="a" value="1"/><Item name="b" value="2"/></EnumerationType>
              <ClockType name="Tick" intervalVariability="constant" intervalCounter="1" resolution="2000" shiftCounter="3"/>
            </TypeDefinitions>"#,
        )
        .unwrap();
        let f = m.fmi3.as_ref().unwrap();
        assert_eq!(f.clocks[0].interval, Rational::new(1, 2000).unwrap());
        assert_eq!(f.clocks[0].shift, Rational::new(3, 2000).unwrap());
        assert_eq!(clock_period(f), Some(Rational::new(1, 2000).unwrap()));
        let v = |n: &str| &m.variables[m.variable_index(n).unwrap()];
        assert_eq!(v("y").unit.as_deref(), Some("rad"));
        assert_eq!(v("y").ty, VarType::Real);
        assert_eq!(
            (v("mode").ty, v("mode").start.as_deref()),
            (VarType::Integer, Some("2"))
        );
        assert_eq!(v("labels[1]").start.as_deref(), Some("a, b"));
        assert_eq!(v("labels[2]").start.as_deref(), Some("c"));
        assert_eq!(f.variables[1].ty, Fmi3Type::Float32);
    }

    #[test]
    fn bad_input_names_file_variable_and_reason() {
        let cases = [
            (
                r#"<Clock name="c" valueReference="1" causality="input" intervalVariability="constant" intervalDecimal="0"/>
                <Int32 name="y" valueReference="2" causality="output"/>"#,
                CS,
                "Clock `c`: clock interval intervalDecimal = 0 is not positive",
            ),
            (
                r#"<Clock name="c" valueReference="1" causality="input" intervalVariability="constant" intervalCounter="0" resolution="120"/>
                <Int32 name="y" valueReference="2" causality="output"/>"#,
                CS,
                "Clock `c`: clock interval intervalCounter/resolution = 0/120 is not positive",
            ),
            (
                r#"<Int32 name="y" valueReference="2" causality="output" clocks="7"/>"#,
                CS,
                "Int32 `y`: clocks=\"7\": `7` is not the valueReference of a Clock",
            ),
            (
                r#"<Int32 name="y" valueReference="2" causality="output"/>"#,
                r#"<ModelExchange modelIdentifier="m"/>"#,
                "a Model Exchange-only FMU (no CoSimulation element)",
            ),
            (
                r#"<Binary name="y" valueReference="2" causality="output"/>"#,
                CS,
                "Binary `y`: a Binary output is not in mrsim's value model",
            ),
            (
                r#"<Clock name="c" valueReference="1" causality="input" intervalVariability="triggered"/>
                <Int32 name="y" valueReference="2" causality="output"/>"#,
                CS,
                "intervalVariability=\"triggered\"",
            ),
            (
                r#"<Float64 name="y" valueReference="2" causality="output"><Dimension start="0"/></Float64>"#,
                CS,
                "Float64 `y`, Dimension 1: a dimension size of 0",
            ),
        ];
        for (vars, extra, want) in cases {
            let e = md(vars, extra).unwrap_err().to_string();
            assert!(e.starts_with("m.fmu/modelDescription.xml: "), "{e}");
            assert!(e.contains(want), "`{want}` not in: {e}");
        }
    }
}
