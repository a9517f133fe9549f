//! A tolerant reader of FMI 2.0 `modelDescription.xml` (FMI 3.0: `model_description3.rs`) (fmi-notes.md §1 "Model description").
//!
//! Unlike the `fmi` crate's strict schema it accepts `xmlns:xsi`, vendor attributes, unknown
//! elements and `<Annotations>` inside variables; it keeps units, and it keeps an absent
//! `dependencies` attribute (= depends on every known) apart from `dependencies=""` (= none).
//! Every attribute is read as text and parsed here, so a bad value is an error naming the
//! element, never a silent `None`.

use std::collections::HashMap;
use std::path::{Path, PathBuf};

pub use super::model_description3::Fmi3Description;
use crate::rational::Rational;
use crate::system::VarType;
use crate::xml::{XmlError, parse_xml_in_order, read_xml_file};

/// Most ScalarVariables a model description may declare (docs/reliability.md, "Bounds":
/// reading 100 000 takes about 110 MB in a debug build).
pub const MAX_VARIABLES: usize = 200_000;

/// Why a modelDescription.xml could not be read. Every message names the file and the element.
#[derive(Debug, thiserror::Error)]
pub enum ModelDescriptionError {
    /// Unreadable, or not well-formed XML.
    #[error(transparent)]
    Xml(#[from] XmlError),
    /// fmiVersion is not 2.0.
    #[error("{}: {}", file.display(), match found { Some(v) => format!("fmiVersion=\"{v}\": mrsim imports FMI 2.0 and 3.0 only"), None => "attribute fmiVersion is missing (is this an FMI 2.0 modelDescription.xml?)".into() })]
    FmiVersion {
        /// The modelDescription.xml.
        file: PathBuf,
        /// The version found.
        found: Option<String>,
    },
    /// An element is missing or has a bad value.
    #[error("{}: {}: {message}", file.display(), crate::text::shorten(element))]
    Invalid {
        /// The modelDescription.xml.
        file: PathBuf,
        /// Element (e.g. `ScalarVariable 3 \`x\``).
        element: String,
        /// What is wrong.
        message: String,
    },
}

/// FMI 2.0 causality.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    /// parameter.
    Parameter,
    /// calculatedParameter.
    CalculatedParameter,
    /// input.
    Input,
    /// output.
    Output,
    /// local (the default).
    Local,
    /// independent.
    Independent,
    /// structuralParameter (FMI 3.0): fixed at its start value by mrsim.
    StructuralParameter,
}

/// FMI 2.0 variability.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    /// constant.
    Constant,
    /// fixed.
    Fixed,
    /// tunable.
    Tunable,
    /// discrete.
    Discrete,
    /// continuous (the default).
    Continuous,
}

/// FMI 2.0 initial.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Initial {
    /// exact.
    Exact,
    /// approx.
    Approx,
    /// calculated.
    Calculated,
}

/// One ScalarVariable.
#[derive(Debug, Clone, PartialEq)]
pub struct ScalarVariable {
    /// Name (`theta[1]`).
    pub name: String,
    /// Value reference.
    pub vr: u32,
    /// Description, if any.
    pub description: Option<String>,
    /// Causality.
    pub causality: Causality,
    /// Variability.
    pub variability: Variability,
    /// Initial, if given.
    pub initial: Option<Initial>,
    /// Type (Enumeration reads as Integer).
    pub ty: VarType,
    /// Start value as written.
    pub start: Option<String>,
    /// Unit: the variable's own, else its declared type's.
    pub unit: Option<String>,
    /// declaredType, if any.
    pub declared_type: Option<String>,
}

/// The CoSimulation element's attributes that mrsim uses.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct CoSimulation {
    /// Library name without extension.
    pub model_identifier: String,
    /// canHandleVariableCommunicationStepSize.
    pub can_handle_variable_communication_step_size: bool,
    /// canGetAndSetFMUstate.
    pub can_get_and_set_fmu_state: bool,
    /// canBeInstantiatedOnlyOncePerProcess.
    pub can_be_instantiated_only_once_per_process: bool,
    /// needsExecutionTool.
    pub needs_execution_tool: bool,
    /// canInterpolateInputs.
    pub can_interpolate_inputs: bool,
    /// maxOutputDerivativeOrder.
    pub max_output_derivative_order: u32,
}

/// DefaultExperiment; each value as a float and as written.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct DefaultExperiment {
    /// startTime, s.
    pub start_time: Option<f64>,
    /// stopTime, s.
    pub stop_time: Option<f64>,
    /// tolerance.
    pub tolerance: Option<f64>,
    /// stepSize, s.
    pub step_size: Option<f64>,
    /// stepSize as written (for an exact decimal reading).
    pub step_size_text: Option<String>,
}

/// One `ModelStructure/Outputs/Unknown`, with 0-based indices into `variables`.
#[derive(Debug, Clone, PartialEq)]
pub struct OutputDependency {
    /// The output variable.
    pub index: usize,
    /// `None`: attribute absent (depends on all knowns); `Some(vec![])`: `dependencies=""`.
    pub dependencies: Option<Vec<usize>>,
}

/// What mrsim reads from a modelDescription.xml.
#[derive(Debug, Clone, PartialEq)]
pub struct ModelDescription {
    /// fmiVersion (2.0).
    pub fmi_version: String,
    /// modelName.
    pub model_name: String,
    /// guid.
    pub guid: String,
    /// description, if any.
    pub description: Option<String>,
    /// generationTool, if any.
    pub generation_tool: Option<String>,
    /// CoSimulation.
    pub co_simulation: CoSimulation,
    /// Names of the UnitDefinitions.
    pub units: Vec<String>,
    /// DefaultExperiment, if present.
    pub default_experiment: Option<DefaultExperiment>,
    /// ModelVariables in file order (index + 1 = the FMI index).
    pub variables: Vec<ScalarVariable>,
    /// ModelStructure/Outputs.
    pub outputs: Vec<OutputDependency>,
    /// Exact period from `<VendorAnnotations><Tool name="delta-cosim">`, if given.
    pub period: Option<Rational>,
    /// The Real parameter (seconds) that sets the FMU's period, from the same annotation's
    /// `parameter` attribute: its index in `variables`.
    pub period_parameter: Option<usize>,
    /// An FMI 3.0 FMU's own view (`variables` is then its flattened elements).
    pub fmi3: Option<Box<Fmi3Description>>,
}

impl ModelDescription {
    /// Index of the variable called `name`.
    pub fn variable_index(&self, name: &str) -> Option<usize> {
        self.variables.iter().position(|v| v.name == name)
    }

    /// Reads and parses `path`.
    pub fn read(path: &Path) -> Result<Self, ModelDescriptionError> {
        let xml = read_xml_file(path)?;
        Self::parse(&xml, path)
    }

    /// Parses the text of a modelDescription.xml (FMI 2.0 or 3.0); `file` names it in errors.
    pub fn parse(xml: &str, file: &Path) -> Result<Self, ModelDescriptionError> {
        Self::parse_as(xml, file, None)
    }

    /// [`Self::parse`], an FMI 3.0 description read for the interface `interface` (`None`: its
    /// default, [`super::model_description3::Fmi3Description::scheduled`]); FMI 2.0 ignores it.
    pub fn parse_as(
        xml: &str,
        file: &Path,
        interface: Option<super::model_description3::Interface>,
    ) -> Result<Self, ModelDescriptionError> {
        if let Some(version) = fmi3_version(xml) {
            let count = xml.matches("valueReference=").count();
            if count > MAX_VARIABLES {
                return Err(XmlError::Malformed {
                    file: file.to_path_buf(),
                    message: format!("{count} variables, more than the limit of {MAX_VARIABLES}"),
                }
                .into());
            }
            return super::model_description3::parse(xml, file, version, interface);
        }
        // Counted before parsing: the reader's memory and time grow with the variables.
        let count = xml.matches("<ScalarVariable").count();
        if count > MAX_VARIABLES {
            return Err(XmlError::Malformed {
                file: file.to_path_buf(),
                message: format!("{count} ScalarVariables, more than the limit of {MAX_VARIABLES}"),
            }
            .into());
        }
        let raw: raw::Md = parse_xml_in_order(xml, file)?;
        convert(raw, file)
    }
}

/// `fmiVersion` of the root element when it is 3.x (read before a full parse: the two
/// versions have different documents).
fn fmi3_version(xml: &str) -> Option<String> {
    #[derive(serde::Deserialize)]
    struct Root {
        #[serde(rename = "@fmiVersion")]
        fmi_version: Option<String>,
    }
    let start = xml.find("<fmiModelDescription")?;
    // The start tag's end: the first `>` outside a quoted attribute value.
    let mut quote = None;
    let end = start
        + xml[start..]
            .char_indices()
            .find_map(|(i, c)| match (quote, c) {
                (Some(q), c) if c == q => {
                    quote = None;
                    None
                }
                (Some(_), _) => None,
                (None, '"' | '\'') => {
                    quote = Some(c);
                    None
                }
                (None, '>') => Some(i),
                _ => None,
            })?;
    let head = &xml[start..=end];
    let head = format!("{}/>", head.trim_end_matches('>').trim_end_matches('/'));
    let root: Root = serde_xml_rs::from_str(&head).ok()?;
    let v = root.fmi_version?;
    (v.trim() == "3" || v.trim().starts_with("3.")).then_some(v)
}

/// The DefaultExperiment element of either version (the same attributes).
pub(crate) type RawDefaultExperiment = raw::DefaultExperiment;

/// DefaultExperiment, each number checked.
pub(crate) fn default_experiment(
    file: &Path,
    d: raw::DefaultExperiment,
) -> Result<DefaultExperiment, ModelDescriptionError> {
    let cx = Ctx { file };
    let e = "DefaultExperiment";
    Ok(DefaultExperiment {
        start_time: cx.f64_attr(e, "startTime", &d.start_time)?,
        stop_time: cx.f64_attr(e, "stopTime", &d.stop_time)?,
        tolerance: cx.f64_attr(e, "tolerance", &d.tolerance)?,
        step_size: cx.f64_attr(e, "stepSize", &d.step_size)?,
        step_size_text: d.step_size.map(|s| s.trim().to_string()),
    })
}

/// The raw document, all attributes as text (`@` prefix: serde-xml-rs 0.8 attribute keys).
mod raw {
    use serde::Deserialize;

    #[derive(Debug, Deserialize)]
    pub struct Md {
        #[serde(rename = "@fmiVersion")]
        pub fmi_version: Option<String>,
        #[serde(rename = "@modelName")]
        pub model_name: Option<String>,
        #[serde(rename = "@guid")]
        pub guid: Option<String>,
        #[serde(rename = "@description")]
        pub description: Option<String>,
        #[serde(rename = "@generationTool")]
        pub generation_tool: Option<String>,
        #[serde(rename = "CoSimulation", default)]
        pub co_simulation: Vec<Cs>,
        #[serde(rename = "UnitDefinitions")]
        pub unit_definitions: Option<UnitDefinitions>,
        #[serde(rename = "TypeDefinitions")]
        pub type_definitions: Option<TypeDefinitions>,
        #[serde(rename = "DefaultExperiment")]
        pub default_experiment: Option<DefaultExperiment>,
        #[serde(rename = "ModelVariables")]
        pub model_variables: Option<ModelVariables>,
        #[serde(rename = "ModelStructure")]
        pub model_structure: Option<ModelStructure>,
        #[serde(rename = "VendorAnnotations")]
        pub vendor_annotations: Option<VendorAnnotations>,
    }

    #[derive(Debug, Deserialize)]
    pub struct Cs {
        #[serde(rename = "@modelIdentifier")]
        pub model_identifier: Option<String>,
        #[serde(rename = "@canHandleVariableCommunicationStepSize")]
        pub can_handle_variable_communication_step_size: Option<String>,
        #[serde(rename = "@canGetAndSetFMUstate")]
        pub can_get_and_set_fmu_state: Option<String>,
        #[serde(rename = "@canBeInstantiatedOnlyOncePerProcess")]
        pub can_be_instantiated_only_once_per_process: Option<String>,
        #[serde(rename = "@needsExecutionTool")]
        pub needs_execution_tool: Option<String>,
        #[serde(rename = "@canInterpolateInputs")]
        pub can_interpolate_inputs: Option<String>,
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

    #[derive(Debug, Deserialize)]
    pub struct TypeDefinitions {
        #[serde(rename = "SimpleType", default)]
        pub types: Vec<SimpleType>,
    }

    #[derive(Debug, Deserialize)]
    pub struct SimpleType {
        #[serde(rename = "@name")]
        pub name: Option<String>,
        #[serde(rename = "Real")]
        pub real: Option<TypeElem>,
    }

    #[derive(Debug, Deserialize)]
    pub struct DefaultExperiment {
        #[serde(rename = "@startTime")]
        pub start_time: Option<String>,
        #[serde(rename = "@stopTime")]
        pub stop_time: Option<String>,
        #[serde(rename = "@tolerance")]
        pub tolerance: Option<String>,
        #[serde(rename = "@stepSize")]
        pub step_size: Option<String>,
    }

    #[derive(Debug, Deserialize)]
    pub struct ModelVariables {
        #[serde(rename = "ScalarVariable", default)]
        pub variables: Vec<ScalarVariable>,
    }

    #[derive(Debug, Deserialize)]
    pub struct ScalarVariable {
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
        #[serde(rename = "Real")]
        pub real: Option<TypeElem>,
        #[serde(rename = "Integer")]
        pub integer: Option<TypeElem>,
        #[serde(rename = "Boolean")]
        pub boolean: Option<TypeElem>,
        #[serde(rename = "String")]
        pub string: Option<TypeElem>,
        #[serde(rename = "Enumeration")]
        pub enumeration: Option<TypeElem>,
    }

    #[derive(Debug, Deserialize)]
    pub struct TypeElem {
        #[serde(rename = "@start")]
        pub start: Option<String>,
        #[serde(rename = "@unit")]
        pub unit: Option<String>,
        #[serde(rename = "@declaredType")]
        pub declared_type: Option<String>,
    }

    #[derive(Debug, Deserialize)]
    pub struct ModelStructure {
        #[serde(rename = "Outputs")]
        pub outputs: Option<Unknowns>,
    }

    #[derive(Debug, Deserialize)]
    pub struct Unknowns {
        #[serde(rename = "Unknown", default)]
        pub unknowns: Vec<Unknown>,
    }

    #[derive(Debug, Deserialize)]
    pub struct Unknown {
        #[serde(rename = "@index")]
        pub index: Option<String>,
        #[serde(rename = "@dependencies")]
        pub dependencies: Option<String>,
    }

    #[derive(Debug, Deserialize)]
    pub struct VendorAnnotations {
        #[serde(rename = "Tool", default)]
        pub tools: Vec<Tool>,
    }

    /// `<Tool name="delta-cosim">` with the period on the Tool itself or on a child element
    /// `Rate`/`Period`/`dc:Rate`.
    #[derive(Debug, Deserialize)]
    pub struct Tool {
        #[serde(rename = "@name")]
        pub name: Option<String>,
        #[serde(rename = "@period")]
        pub period: Option<String>,
        #[serde(rename = "@parameter")]
        pub parameter: Option<String>,
        #[serde(rename = "Rate", alias = "dc:Rate", alias = "Period")]
        pub rate: Option<PeriodElem>,
    }

    #[derive(Debug, Deserialize)]
    pub struct PeriodElem {
        #[serde(rename = "@period", alias = "@value")]
        pub period: Option<String>,
        #[serde(rename = "@parameter")]
        pub parameter: Option<String>,
    }
}

/// The vendor-annotation tool name whose period mrsim reads.
pub const TOOL_NAME: &str = "delta-cosim";

struct Ctx<'a> {
    file: &'a Path,
}

impl Ctx<'_> {
    fn err(&self, element: impl Into<String>, message: impl Into<String>) -> ModelDescriptionError {
        ModelDescriptionError::Invalid {
            file: self.file.to_path_buf(),
            element: element.into(),
            message: message.into(),
        }
    }

    fn bool_attr(
        &self,
        element: &str,
        attr: &str,
        v: &Option<String>,
    ) -> Result<bool, ModelDescriptionError> {
        match v.as_deref().map(str::trim) {
            None => Ok(false),
            Some("true" | "1") => Ok(true),
            Some("false" | "0") => Ok(false),
            Some(other) => Err(self.err(
                element,
                format!("{attr}=\"{other}\" is not a boolean (true/false)"),
            )),
        }
    }

    fn f64_attr(
        &self,
        element: &str,
        attr: &str,
        v: &Option<String>,
    ) -> Result<Option<f64>, ModelDescriptionError> {
        v.as_deref()
            .map(|s| {
                s.trim()
                    .parse::<f64>()
                    .ok()
                    .filter(|x| x.is_finite())
                    .ok_or_else(|| {
                        self.err(element, format!("{attr}=\"{s}\" is not a finite number"))
                    })
            })
            .transpose()
    }
}

fn convert(raw: raw::Md, file: &Path) -> Result<ModelDescription, ModelDescriptionError> {
    let cx = Ctx { file };
    let root = "fmiModelDescription";
    let fmi_version = raw
        .fmi_version
        .ok_or_else(|| ModelDescriptionError::FmiVersion {
            file: file.to_path_buf(),
            found: None,
        })?;
    if !(fmi_version.trim() == "2.0" || fmi_version.trim().starts_with("2.0.")) {
        return Err(ModelDescriptionError::FmiVersion {
            file: file.to_path_buf(),
            found: Some(fmi_version),
        });
    }
    let model_name = raw
        .model_name
        .ok_or_else(|| cx.err(root, "attribute modelName is missing"))?;
    let guid = raw
        .guid
        .ok_or_else(|| cx.err(root, "attribute guid is missing"))?;

    let mut cs_list = raw.co_simulation.into_iter();
    let cs = cs_list.next().ok_or_else(|| {
        cx.err(
            root,
            "no CoSimulation element: mrsim runs FMI 2.0 Co-Simulation FMUs only",
        )
    })?;
    let e = "CoSimulation";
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
    let co_simulation = CoSimulation {
        model_identifier,
        can_handle_variable_communication_step_size: cx.bool_attr(
            e,
            "canHandleVariableCommunicationStepSize",
            &cs.can_handle_variable_communication_step_size,
        )?,
        can_get_and_set_fmu_state: cx.bool_attr(
            e,
            "canGetAndSetFMUstate",
            &cs.can_get_and_set_fmu_state,
        )?,
        can_be_instantiated_only_once_per_process: cx.bool_attr(
            e,
            "canBeInstantiatedOnlyOncePerProcess",
            &cs.can_be_instantiated_only_once_per_process,
        )?,
        needs_execution_tool: cx.bool_attr(e, "needsExecutionTool", &cs.needs_execution_tool)?,
        can_interpolate_inputs: cx.bool_attr(
            e,
            "canInterpolateInputs",
            &cs.can_interpolate_inputs,
        )?,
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

    let type_units: HashMap<String, String> = raw
        .type_definitions
        .map(|t| {
            t.types
                .into_iter()
                .filter_map(|s| Some((s.name?, s.real?.unit?)))
                .collect()
        })
        .unwrap_or_default();

    let default_experiment = raw
        .default_experiment
        .map(|d| default_experiment(file, d))
        .transpose()?;

    let raw_vars = raw.model_variables.map(|m| m.variables).unwrap_or_default();
    let mut variables = Vec::with_capacity(raw_vars.len());
    let mut names: HashMap<String, usize> = HashMap::with_capacity(raw_vars.len());
    for (i, v) in raw_vars.into_iter().enumerate() {
        let var = convert_variable(&cx, i, v, &type_units)?;
        if let Some(first) = names.insert(var.name.clone(), i) {
            return Err(cx.err(
                format!("ScalarVariable {} `{}`", i + 1, var.name),
                format!("duplicate variable name (also variable {})", first + 1),
            ));
        }
        variables.push(var);
    }

    let n = variables.len();
    let mut outputs = Vec::new();
    for (k, u) in raw
        .model_structure
        .and_then(|m| m.outputs)
        .map(|o| o.unknowns)
        .unwrap_or_default()
        .into_iter()
        .enumerate()
    {
        let el = format!("ModelStructure/Outputs/Unknown {}", k + 1);
        let index_in_range = |s: &str, what: &str| -> Result<usize, ModelDescriptionError> {
            match s.trim().parse::<usize>() {
                Ok(i) if (1..=n).contains(&i) => Ok(i - 1),
                _ => Err(cx.err(
                    &el,
                    format!("{what} `{s}` is not a variable index in 1..={n}"),
                )),
            }
        };
        let index = index_in_range(
            u.index
                .as_deref()
                .ok_or_else(|| cx.err(&el, "attribute index is missing"))?,
            "index",
        )?;
        let dependencies = u
            .dependencies
            .as_deref()
            .map(|d| {
                d.split_whitespace()
                    .map(|s| index_in_range(s, "dependency"))
                    .collect::<Result<Vec<_>, _>>()
            })
            .transpose()?;
        outputs.push(OutputDependency {
            index,
            dependencies,
        });
    }

    let (mut period, mut period_parameter) = (None, None);
    for tool in raw
        .vendor_annotations
        .map(|v| v.tools)
        .unwrap_or_default()
        .into_iter()
        .filter(|t| t.name.as_deref() == Some(TOOL_NAME))
    {
        let el = format!("VendorAnnotations/Tool[@name=\"{TOOL_NAME}\"]");
        let (rate_period, rate_parameter) =
            tool.rate.map_or((None, None), |r| (r.period, r.parameter));
        if let Some(text) = tool.period.or(rate_period) {
            let p = Rational::parse(&text).map_err(|e| cx.err(&el, format!("period: {e}")))?;
            if p.num() <= 0 {
                return Err(cx.err(&el, format!("period {p} is not positive")));
            }
            period = Some(p);
        }
        if let Some(name) = tool.parameter.or(rate_parameter) {
            let i = variables.iter().position(|v| v.name == name);
            let Some(i) = i.filter(|&i| {
                variables[i].ty == VarType::Real && variables[i].causality == Causality::Parameter
            }) else {
                return Err(cx.err(
                    &el,
                    format!(
                        "parameter=\"{name}\" does not name a Real variable with \
                         causality=\"parameter\" of this FMU"
                    ),
                ));
            };
            period_parameter = Some(i);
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
        variables,
        outputs,
        period,
        period_parameter,
        fmi3: None,
    })
}

fn convert_variable(
    cx: &Ctx<'_>,
    i: usize,
    v: raw::ScalarVariable,
    type_units: &HashMap<String, String>,
) -> Result<ScalarVariable, ModelDescriptionError> {
    let name = v.name.ok_or_else(|| {
        cx.err(
            format!("ScalarVariable {}", i + 1),
            "attribute name is missing",
        )
    })?;
    let el = format!("ScalarVariable {} `{}`", i + 1, name);
    let vr_text = v
        .value_reference
        .ok_or_else(|| cx.err(&el, "attribute valueReference is missing"))?;
    let vr = vr_text.trim().parse::<u32>().map_err(|_| {
        cx.err(
            &el,
            format!("valueReference `{vr_text}` is not an unsigned 32-bit integer"),
        )
    })?;
    let causality = match v.causality.as_deref().map(str::trim) {
        None | Some("local") => Causality::Local,
        Some("parameter") => Causality::Parameter,
        Some("calculatedParameter") => Causality::CalculatedParameter,
        Some("input") => Causality::Input,
        Some("output") => Causality::Output,
        Some("independent") => Causality::Independent,
        Some(o) => return Err(cx.err(&el, format!("unknown causality `{o}`"))),
    };
    let variability = match v.variability.as_deref().map(str::trim) {
        None | Some("continuous") => Variability::Continuous,
        Some("constant") => Variability::Constant,
        Some("fixed") => Variability::Fixed,
        Some("tunable") => Variability::Tunable,
        Some("discrete") => Variability::Discrete,
        Some(o) => return Err(cx.err(&el, format!("unknown variability `{o}`"))),
    };
    let initial = match v.initial.as_deref().map(str::trim) {
        None => None,
        Some("exact") => Some(Initial::Exact),
        Some("approx") => Some(Initial::Approx),
        Some("calculated") => Some(Initial::Calculated),
        Some(o) => return Err(cx.err(&el, format!("unknown initial `{o}`"))),
    };
    let typed = [
        (VarType::Real, v.real),
        (VarType::Integer, v.integer),
        (VarType::Boolean, v.boolean),
        (VarType::String, v.string),
        (VarType::Integer, v.enumeration),
    ];
    let mut found = typed.into_iter().filter_map(|(t, e)| Some((t, e?)));
    let (ty, elem) = found.next().ok_or_else(|| {
        cx.err(
            &el,
            "no type element (Real, Integer, Boolean, String or Enumeration)",
        )
    })?;
    if found.next().is_some() {
        return Err(cx.err(&el, "more than one type element"));
    }
    let unit = elem.unit.clone().or_else(|| {
        elem.declared_type
            .as_ref()
            .and_then(|d| type_units.get(d).cloned())
    });
    Ok(ScalarVariable {
        name,
        vr,
        description: v.description,
        causality,
        variability,
        initial,
        ty,
        start: elem.start,
        unit,
        declared_type: elem.declared_type,
    })
}

/// Path of `modelDescription.xml` in an extracted FMU.
pub(crate) fn path_in(dir: &Path) -> PathBuf {
    dir.join("modelDescription.xml")
}
