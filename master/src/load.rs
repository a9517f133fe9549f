//! `load`: a .ssd, .ssp or single .fmu -> a validated [`System`] plus one instantiated
//! [`Unit`] per component. `validate` does the same without loading any binary.
//!
//! Parameter precedence: FMU start < .ssd ParameterBindings < `--param`.
//!
//! Rate of a component (`component_rate`, the one place for these rules), the first that
//! applies:
//! 1. an explicit rate in the .ssd: its `org.delta-cosim.rate` annotation, else libcosim's
//!    `osp:StepSizeHint` (recovered with [`Rational::from_f64`]);
//! 2. the effective value of the parameter that the FMU's
//!    `<VendorAnnotations><Tool name="delta-cosim">` names as setting its period
//!    (`parameter="period"`, seconds; recovered with [`Rational::from_f64`], or exact when
//!    `--param` writes it as a fraction such as `1/125`);
//! 3. that annotation's `period`;
//! 4. DefaultExperiment stepSize when the FMU says
//!    `canHandleVariableCommunicationStepSize="false"`;
//! 5. continuous.
//!
//! An explicit .ssd rate that differs from the parameter's effective value, and a parameter
//! value that is not a positive finite period, are errors (bad input): the FMU would tick at
//! one rate while mrsim steps it at another.

use std::collections::HashMap;
use std::fmt;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use crate::archive::{ArchiveError, Limits};
use crate::fmu::model_description::{Causality, ModelDescription, Variability};
use crate::fmu::{Fmu, FmuError, Interface, ModelDescriptionError};
use crate::rational::Rational;
use crate::ssp::{self, Ssd, SsdComponent, SspError};
use crate::system::{Component, Connection, Port, Rate, System, Value, VarType};
use crate::unit::Unit;

/// Largest denominator tried when a float period is turned into a fraction.
const MAX_PERIOD_DEN: i64 = 1_000_000_000;

/// Why a file could not be loaded. Every message names the file and the element, component
/// or variable concerned. The lower layers' errors are wrapped as they are (an archive error
/// is [`LoadError::Archive`] whether it came from a .fmu or an .ssp).
#[derive(Debug, thiserror::Error)]
pub enum LoadError {
    /// An archive (.fmu or .ssp) could not be extracted.
    #[error(transparent)]
    Archive(#[from] ArchiveError),
    /// A modelDescription.xml is missing, unreadable or invalid.
    #[error(transparent)]
    ModelDescription(#[from] ModelDescriptionError),
    /// An FMU binary is missing, did not load, or did not instantiate.
    #[error(transparent)]
    Fmu(FmuError),
    /// An .ssd, .ssp or .ssv could not be read.
    #[error(transparent)]
    Ssp(SspError),
    /// Not a .ssd, .ssp or .fmu.
    #[error("{}: not a .ssd, .ssp or .fmu file", path.display())]
    UnsupportedFile {
        /// The file.
        path: PathBuf,
    },
    /// An isolated unit (`--isolate`) could not be started or did not instantiate.
    #[error("{message}")]
    Isolation {
        /// What went wrong (for an FMU that did not instantiate, its host's message, which
        /// names the FMU and the component).
        message: String,
    },
    /// A .ssd/.ssv element is missing, malformed or unsupported.
    #[error("{}: {}: {message}", file.display(), crate::text::shorten(element))]
    Ssd {
        /// The .ssd (or .ssv).
        file: PathBuf,
        /// The element.
        element: String,
        /// What is wrong.
        message: String,
    },
    /// A connection names a component that does not exist.
    #[error("{}: {}: unknown component `{}`", file.display(), crate::text::shorten(element), crate::text::shorten(component))]
    UnknownComponent {
        /// The .ssd.
        file: PathBuf,
        /// The connection.
        element: String,
        /// The name used.
        component: String,
    },
    /// A connection or connector names a variable the FMU does not have.
    #[error("{}: {}: component `{}` has no variable `{}`", file.display(), crate::text::shorten(element), crate::text::shorten(component), crate::text::shorten(connector))]
    UnknownConnector {
        /// The .ssd.
        file: PathBuf,
        /// The connection or connector.
        element: String,
        /// The component.
        component: String,
        /// The name used.
        connector: String,
    },
    /// A connection does not go from an output to an input.
    #[error("{}: {}: causality mismatch: {message}", file.display(), crate::text::shorten(element))]
    Causality {
        /// The .ssd.
        file: PathBuf,
        /// The connection.
        element: String,
        /// What is connected to what.
        message: String,
    },
    /// A connection joins variables of different types.
    #[error("{}: {}: type mismatch: {message}", file.display(), crate::text::shorten(element))]
    TypeMismatch {
        /// The .ssd.
        file: PathBuf,
        /// The connection.
        element: String,
        /// The two types.
        message: String,
    },
    /// Two connections end at the same input.
    #[error("{}: {}: input `{}` already has a source ({first})", file.display(), crate::text::shorten(element), crate::text::shorten(input))]
    DoubleConnection {
        /// The .ssd.
        file: PathBuf,
        /// The second connection.
        element: String,
        /// `component.variable`.
        input: String,
        /// The first connection.
        first: String,
    },
    /// A period that is not a positive number, or a fixed-step FMU without one.
    #[error("{}: component `{}`: {message}", file.display(), crate::text::shorten(component))]
    BadPeriod {
        /// The .ssd or .fmu.
        file: PathBuf,
        /// The component.
        component: String,
        /// What is wrong.
        message: String,
    },
    /// stopTime < startTime.
    #[error("{}: stop time {stop} s is before start time {start} s", file.display())]
    StopBeforeStart {
        /// The file.
        file: PathBuf,
        /// Start, s.
        start: Rational,
        /// Stop, s.
        stop: Rational,
    },
    /// A parameter binding or `--param` names a variable that does not exist.
    #[error("{}: {}: unknown parameter `{}.{}`", file.display(), crate::text::shorten(origin), crate::text::shorten(component), crate::text::shorten(variable))]
    UnknownParameter {
        /// The system file.
        file: PathBuf,
        /// Where the value came from.
        origin: String,
        /// The component.
        component: String,
        /// The variable.
        variable: String,
    },
    /// `--interface` names no component, or one whose FMU does not offer that interface.
    #[error("{}: --interface `{}`: {message}", file.display(), crate::text::shorten(choice))]
    Interface {
        /// The system file.
        file: PathBuf,
        /// The choice as given (`camera=scheduled-execution`).
        choice: String,
        /// What is wrong, naming the component and what its FMU offers.
        message: String,
    },
    /// A parameter value that cannot be applied (wrong type, not settable, bad text).
    #[error("{}: {}: parameter `{}`: {message}", file.display(), crate::text::shorten(origin), crate::text::shorten(target))]
    BadParameter {
        /// The system file.
        file: PathBuf,
        /// Where the value came from.
        origin: String,
        /// `component.variable`.
        target: String,
        /// What is wrong.
        message: String,
    },
}

impl From<FmuError> for LoadError {
    fn from(e: FmuError) -> Self {
        match e {
            FmuError::Archive(e) => Self::Archive(e),
            FmuError::ModelDescription(e) => Self::ModelDescription(e),
            e => Self::Fmu(e),
        }
    }
}

impl From<SspError> for LoadError {
    fn from(e: SspError) -> Self {
        match e {
            SspError::Archive(e) => Self::Archive(e),
            e => Self::Ssp(e),
        }
    }
}

/// `--param component.variable=value`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ParamOverride {
    /// Component name (text before the first `.`).
    pub component: String,
    /// Variable name (the rest; may itself contain dots).
    pub variable: String,
    /// Value as written after the `=`; parsed once the variable's type is known (a String
    /// variable takes it exactly, the other types ignore surrounding spaces).
    pub value: String,
}

impl fmt::Display for ParamOverride {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}.{}={}", self.component, self.variable, self.value)
    }
}

/// `--interface component=scheduled-execution|co-simulation`: the FMI 3.0 interface one
/// component runs with, for an FMU that offers both (FMI 3.0 §4, §5).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct InterfaceChoice {
    /// Component name.
    pub component: String,
    /// The interface.
    pub interface: Interface,
}

impl fmt::Display for InterfaceChoice {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}={}", self.component, self.interface)
    }
}

impl std::str::FromStr for InterfaceChoice {
    type Err = String;

    fn from_str(text: &str) -> Result<Self, String> {
        let (component, interface) = text.split_once('=').ok_or_else(|| {
            "expected component=scheduled-execution or component=co-simulation".to_string()
        })?;
        let component = component.trim();
        if component.is_empty() {
            return Err("empty component name".into());
        }
        Ok(Self {
            component: component.to_string(),
            interface: interface.parse()?,
        })
    }
}

/// How a component's [`Unit`] is made once the system is resolved: in this process over the
/// FMU's library ([`InProcess`]), or in a process of its own (`--isolate`,
/// [`crate::isolate::Isolated`]). Isolation is just another way to make a unit (libcosim's
/// proxy model resolver); the loader's instantiate loop is the same for both.
pub trait UnitFactory {
    /// Whether units need the FMU libraries loaded in this process (checked before any unit
    /// is made, so a missing symbol is a load error naming the library).
    fn loads_libraries(&self) -> bool;
    /// One instance for `component`.
    fn instantiate(&self, component: &ComponentInfo) -> Result<Box<dyn Unit>, LoadError>;
}

/// Units in this process: [`FmuUnit`] over the FMU's library.
#[derive(Debug, Clone, Copy, Default)]
pub struct InProcess {
    /// Print fmi2OK-level FMU messages and turn the FMUs' debug logging on.
    pub verbose: bool,
}

impl UnitFactory for InProcess {
    fn loads_libraries(&self) -> bool {
        true
    }

    fn instantiate(&self, component: &ComponentInfo) -> Result<Box<dyn Unit>, LoadError> {
        Ok(crate::fmu::instantiate(
            &component.fmu,
            &component.name,
            self.verbose,
            &component.clock_intervals,
        )?)
    }
}

/// What `mrsim info` shows about one component.
#[derive(Debug, Clone)]
pub struct ComponentInfo {
    /// Component name (same index as in `System::components`).
    pub name: String,
    /// The FMU (path, model description with variables and units).
    pub fmu: Arc<Fmu>,
    /// Where the rate came from (e.g. "dc:Rate annotation", "parameter `period`, --param
    /// camera.period=0.008").
    pub rate_source: String,
    /// An FMI 3.0 FMU's clock intervals as scheduled, one per clock of its description (a
    /// fixed clock set by a parameter takes the parameter's effective value); empty otherwise.
    pub clock_intervals: Vec<Rational>,
}

/// A resolved system without instances (`mrsim validate`, `mrsim info`).
#[derive(Debug)]
pub struct Validated {
    /// The system.
    pub system: System,
    /// Per component, in the order of `system.components`.
    pub components: Vec<ComponentInfo>,
    /// Non-fatal findings (unconnected inputs, ...), one sentence each.
    pub warnings: Vec<String>,
    /// The file given.
    pub file: PathBuf,
}

/// A loaded system: instantiated. The parameter values are resolved here (FMU start < .ssd
/// < `--param`) into `system.components[..].parameters`, and set in one place: the runner,
/// before initialisation.
///
/// Drop order is field order: units (fmi2FreeInstance) first; each unit holds the `Arc<Fmu>`
/// that owns its library and extraction folder, so those go last whatever the caller does.
pub struct Loaded {
    /// One instance per component, same order as `system.components`.
    pub units: Vec<Box<dyn Unit>>,
    /// The system.
    pub system: System,
    /// Per component, in the order of `system.components`.
    pub components: Vec<ComponentInfo>,
    /// Non-fatal findings, one sentence each.
    pub warnings: Vec<String>,
    /// The file given.
    pub file: PathBuf,
}

impl fmt::Debug for Loaded {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Loaded")
            .field("system", &self.system)
            .field("units", &self.units.len())
            .field("warnings", &self.warnings)
            .finish_non_exhaustive()
    }
}

/// Loads and instantiates `path` (.ssd, .ssp or .fmu) in this process, default limits.
pub fn load(path: &Path, overrides: &[ParamOverride]) -> Result<Loaded, LoadError> {
    load_with(
        path,
        overrides,
        &[],
        &Limits::default(),
        &InProcess::default(),
    )
}

/// Loads `path`, each component with the interface `interfaces` chooses (else its FMU's
/// default), and makes one unit per component with `factory`.
pub fn load_with(
    path: &Path,
    overrides: &[ParamOverride],
    interfaces: &[InterfaceChoice],
    limits: &Limits,
    factory: &dyn UnitFactory,
) -> Result<Loaded, LoadError> {
    // Each ComponentInfo (and later each in-process unit) holds its Arc<Fmu>.
    let (v, _fmus, archive) = resolve_file(
        path,
        overrides,
        interfaces,
        limits,
        factory.loads_libraries(),
    )?;
    // An .ssp's FMU files live in its extraction folder: it stays until every unit is made
    // (an isolated one opens its .fmu in its own process, and waits for the instance).
    let units = v
        .components
        .iter()
        .map(|c| factory.instantiate(c))
        .collect::<Result<Vec<_>, _>>()?;
    drop(archive);
    Ok(Loaded {
        units,
        system: v.system,
        components: v.components,
        warnings: v.warnings,
        file: v.file,
    })
}

/// Parses and resolves `path` without loading any FMU binary (their presence is checked).
pub fn validate(path: &Path, overrides: &[ParamOverride]) -> Result<Validated, LoadError> {
    validate_choosing(path, overrides, &[])
}

/// [`validate`], each component with the interface `interfaces` chooses (as [`load_with`]).
pub fn validate_choosing(
    path: &Path,
    overrides: &[ParamOverride],
    interfaces: &[InterfaceChoice],
) -> Result<Validated, LoadError> {
    resolve_file(path, overrides, interfaces, &Limits::default(), false).map(|(v, ..)| v)
}

/// The FMUs opened, and an .ssp's extraction folder (`None` for a .ssd or .fmu).
type Resolved = (Validated, Vec<Arc<Fmu>>, Option<ssp::SspArchive>);

fn resolve_file(
    path: &Path,
    overrides: &[ParamOverride],
    interfaces: &[InterfaceChoice],
    limits: &Limits,
    load_binaries: bool,
) -> Result<Resolved, LoadError> {
    let ext = path
        .extension()
        .map(|e| e.to_string_lossy().to_ascii_lowercase())
        .unwrap_or_default();
    match ext.as_str() {
        "fmu" => {
            let fmu = Fmu::open(path, limits)?;
            let name = fmu.model.model_name.clone();
            let chosen = choices(path, std::slice::from_ref(&name), interfaces)?;
            let mut fmu = reopen_for(path, fmu, &name, chosen[0], limits)?;
            if load_binaries {
                fmu.load_library()?;
            }
            let md = &fmu.model;
            let de = md.default_experiment.clone().unwrap_or_default();
            let time = |x: Option<f64>, what: &str| -> Result<Option<Rational>, LoadError> {
                x.map(|x| {
                    Rational::from_f64(x, MAX_PERIOD_DEN).map_err(|e| {
                        ModelDescriptionError::Invalid {
                            file: path.join("modelDescription.xml"),
                            element: "DefaultExperiment".into(),
                            message: format!("{what}: {e}"),
                        }
                        .into()
                    })
                })
                .transpose()
            };
            let ssd = Ssd {
                file: path.to_path_buf(),
                shown: path.to_path_buf(),
                name: md.model_name.clone(),
                components: vec![SsdComponent {
                    name: md.model_name.clone(),
                    source: path.display().to_string(),
                    source_path: path.to_path_buf(),
                    connectors: Vec::new(),
                    rate: None,
                    step_size_hint: None,
                    parameters: Vec::new(),
                }],
                connections: Vec::new(),
                start_time: time(de.start_time, "startTime")?,
                stop_time: time(de.stop_time, "stopTime")?,
                parameters: Vec::new(),
            };
            let fmus = vec![Arc::new(fmu)];
            resolve(&ssd, fmus, overrides).map(|(v, f)| (v, f, None))
        }
        "ssd" => {
            let ssd = ssp::read_ssd(path)?;
            let fmus = open_fmus(&ssd, interfaces, limits, load_binaries)?;
            resolve(&ssd, fmus, overrides).map(|(v, f)| (v, f, None))
        }
        "ssp" => {
            // In-process units need the archive's folder only until its FMUs are extracted
            // themselves; isolated ones until each has opened its FMU (see `load_with`).
            let archive = ssp::read_ssp(path, limits)?;
            let fmus = open_fmus(&archive.ssd, interfaces, limits, load_binaries)?;
            let mut ssd = archive.ssd.clone();
            ssd.file = path.to_path_buf();
            resolve(&ssd, fmus, overrides).map(|(v, f)| (v, f, Some(archive)))
        }
        _ => Err(LoadError::UnsupportedFile {
            path: path.to_path_buf(),
        }),
    }
    .map(|(mut v, f, a)| {
        v.file = path.to_path_buf();
        (v, f, a)
    })
}

/// Per component (`names`, in order), the interface `interfaces` chooses for it; a choice that
/// names no component, or two different choices for one, is an error.
fn choices(
    file: &Path,
    names: &[String],
    interfaces: &[InterfaceChoice],
) -> Result<Vec<Option<Interface>>, LoadError> {
    let mut out = vec![None; names.len()];
    for c in interfaces {
        let bad = |message: String| LoadError::Interface {
            file: file.to_path_buf(),
            choice: c.to_string(),
            message,
        };
        let Some(ci) = names.iter().position(|n| *n == c.component) else {
            return Err(bad(format!(
                "no component `{}` in the system (components: {})",
                crate::text::shorten(&c.component),
                crate::text::shorten(&names.join(", "))
            )));
        };
        match out[ci] {
            Some(i) if i != c.interface => {
                return Err(bad(format!(
                    "component `{}` is also chosen as {i}",
                    crate::text::shorten(&c.component)
                )));
            }
            _ => out[ci] = Some(c.interface),
        }
    }
    Ok(out)
}

/// `fmu` (opened for its default interface) as component `name` runs it with `chosen`: the
/// same FMU when that is its default, else the archive opened again for `chosen`. An FMI 2.0
/// FMU or one that does not offer `chosen` is an error saying what it offers.
fn reopen_for(
    file: &Path,
    fmu: Fmu,
    name: &str,
    chosen: Option<Interface>,
    limits: &Limits,
) -> Result<Fmu, LoadError> {
    let Some(want) = chosen else {
        return Ok(fmu);
    };
    let bad = |message: String| LoadError::Interface {
        file: file.to_path_buf(),
        choice: format!("{name}={want}"),
        message,
    };
    let Some(d) = fmu.model.fmi3.as_deref() else {
        return Err(bad(format!(
            "component `{}` is an FMI 2.0 FMU ({}), which offers Co-Simulation only; \
             the interface is chosen for FMI 3.0 FMUs",
            crate::text::shorten(name),
            fmu.shown.display()
        )));
    };
    if !d.offers.contains(&want) {
        return Err(bad(format!(
            "component `{}`: its FMU ({}) offers {} only, not {}",
            crate::text::shorten(name),
            fmu.shown.display(),
            crate::fmu::model_description3::offered(&d.offers),
            want.title()
        )));
    }
    let default = match d.scheduled {
        true => Interface::ScheduledExecution,
        false => Interface::CoSimulation,
    };
    if want == default {
        return Ok(fmu);
    }
    Ok(Fmu::open_for(&fmu.path, &fmu.shown, limits, Some(want))?)
}

/// Opens every distinct FMU file once per interface, in component order (one Arc per
/// component), each as `interfaces` chooses.
fn open_fmus(
    ssd: &Ssd,
    interfaces: &[InterfaceChoice],
    limits: &Limits,
    load_binaries: bool,
) -> Result<Vec<Arc<Fmu>>, LoadError> {
    let names: Vec<String> = ssd.components.iter().map(|c| c.name.clone()).collect();
    let chosen = choices(&ssd.shown, &names, interfaces)?;
    let mut by_file: HashMap<(PathBuf, Option<Interface>), Arc<Fmu>> = HashMap::new();
    let mut out = Vec::with_capacity(ssd.components.len());
    for (c, &want) in ssd.components.iter().zip(&chosen) {
        let key = c.source_path.canonicalize().map_err(|e| LoadError::Ssd {
            file: ssd.shown.clone(),
            element: format!("ssd:Component `{}`", c.name),
            message: format!("source `{}`: {}: {e}", c.source, c.source_path.display()),
        })?;
        let key = (key, want);
        let fmu = match by_file.get(&key) {
            Some(f) => Arc::clone(f),
            None => {
                // Inside an .ssp the FMU is named `x.ssp!/resources/c.fmu`, not by its
                // temporary path.
                let shown = match ssd.shown.to_string_lossy().split_once("!/") {
                    Some((archive, _)) => PathBuf::from(format!("{archive}!/{}", c.source)),
                    None => c.source_path.clone(),
                };
                let fmu = Fmu::open_as(&c.source_path, &shown, limits)?;
                let mut fmu = reopen_for(&ssd.shown, fmu, &c.name, want, limits)?;
                if load_binaries {
                    fmu.load_library()?;
                }
                let fmu = Arc::new(fmu);
                by_file.insert(key, Arc::clone(&fmu));
                fmu
            }
        };
        out.push(fmu);
    }
    Ok(out)
}

fn port(md: &ModelDescription, i: usize) -> Port {
    let v = &md.variables[i];
    Port {
        name: v.name.clone(),
        vr: v.vr,
        ty: v.ty,
        unit: v.unit.clone(),
    }
}

fn type_name(t: VarType) -> &'static str {
    match t {
        VarType::Real => "Real",
        VarType::Integer => "Integer",
        VarType::Boolean => "Boolean",
        VarType::String => "String",
    }
}

/// Per component: variable indices of its inputs and outputs.
struct Io {
    inputs: Vec<usize>,
    outputs: Vec<usize>,
}

fn resolve(
    ssd: &Ssd,
    fmus: Vec<Arc<Fmu>>,
    overrides: &[ParamOverride],
) -> Result<(Validated, Vec<Arc<Fmu>>), LoadError> {
    let file = &ssd.shown;
    let mut warnings = Vec::new();

    // Names unique.
    let mut index: HashMap<&str, usize> = HashMap::new();
    for (i, c) in ssd.components.iter().enumerate() {
        if index.insert(c.name.as_str(), i).is_some() {
            return Err(LoadError::Ssd {
                file: file.clone(),
                element: format!("ssd:Component `{}`", c.name),
                message: "duplicate component name".into(),
            });
        }
    }

    // FMUs that forbid a second instance.
    for (i, fmu) in fmus.iter().enumerate() {
        let cs = &fmu.model.co_simulation;
        if cs.can_be_instantiated_only_once_per_process
            && let Some(j) = (0..i).find(|&j| Arc::ptr_eq(&fmus[j], fmu))
        {
            return Err(LoadError::Ssd {
                file: file.clone(),
                element: format!("ssd:Component `{}`", ssd.components[i].name),
                message: format!(
                    "{} says canBeInstantiatedOnlyOncePerProcess, and component `{}` already uses it",
                    fmu.shown.display(),
                    ssd.components[j].name
                ),
            });
        }
        if cs.needs_execution_tool && !(0..i).any(|j| Arc::ptr_eq(&fmus[j], fmu)) {
            warnings.push(format!(
                "{}: needsExecutionTool=\"true\": it may need another tool installed",
                fmu.shown.display()
            ));
        }
    }

    let mut components = Vec::with_capacity(ssd.components.len());
    let mut infos = Vec::with_capacity(ssd.components.len());
    let mut ios = Vec::with_capacity(ssd.components.len());
    for (sc, fmu) in ssd.components.iter().zip(&fmus) {
        let md = &fmu.model;
        let el = format!("ssd:Component `{}`", sc.name);
        // Declared connectors must exist in the FMU.
        for con in &sc.connectors {
            if md
                .fmi3
                .as_deref()
                .is_some_and(|d| d.array(&con.name).is_some())
            {
                continue;
            }
            let Some(vi) = md.variable_index(&con.name) else {
                return Err(LoadError::UnknownConnector {
                    file: file.clone(),
                    element: format!("{el}, ssd:Connector `{}`", con.name),
                    component: sc.name.clone(),
                    connector: con.name.clone(),
                });
            };
            let v = &md.variables[vi];
            if let Some(t) = con.ty
                && t != v.ty
            {
                warnings.push(format!(
                    "{}: {el}: connector `{}` is declared {} but the FMU variable is {}",
                    file.display(),
                    con.name,
                    type_name(t),
                    type_name(v.ty)
                ));
            }
        }
        let inputs: Vec<usize> = (0..md.variables.len())
            .filter(|&i| md.variables[i].causality == Causality::Input)
            .collect();
        let outputs: Vec<usize> = (0..md.variables.len())
            .filter(|&i| md.variables[i].causality == Causality::Output)
            .collect();
        // Indexed, so a model of n outputs is resolved in O(n), not O(n^2) (issue 18).
        let mut declared: HashMap<usize, &Option<Vec<usize>>> = HashMap::new();
        for d in &md.outputs {
            declared.entry(d.index).or_insert(&d.dependencies);
        }
        let input_position: HashMap<usize, usize> =
            inputs.iter().enumerate().map(|(k, &i)| (i, k)).collect();
        let output_dependencies = outputs
            .iter()
            .map(|&o| {
                declared.get(&o).and_then(|d| d.as_ref()).map(|deps| {
                    deps.iter()
                        .filter_map(|dv| input_position.get(dv).copied())
                        .collect()
                })
            })
            .collect();
        components.push(Component {
            name: sc.name.clone(),
            // Set with the parameters below: the rate may depend on one.
            rate: Rate::Continuous,
            inputs: inputs.iter().map(|&i| port(md, i)).collect(),
            outputs: outputs.iter().map(|&i| port(md, i)).collect(),
            output_dependencies,
            parameters: Vec::new(),
            clocks: Vec::new(),
        });
        infos.push(ComponentInfo {
            name: sc.name.clone(),
            fmu: Arc::clone(fmu),
            rate_source: String::new(),
            clock_intervals: Vec::new(),
        });
        ios.push(Io { inputs, outputs });
    }

    // Connections; one between two FMI 3.0 arrays is one per element.
    let expanded = expand_arrays(file, &ssd.connections, &index, &fmus)?;
    let mut connections = Vec::with_capacity(expanded.len());
    let mut source_of: HashMap<(usize, usize), &str> = HashMap::new();
    for c in &expanded {
        let comp = |name: &str| {
            index
                .get(name)
                .copied()
                .ok_or_else(|| LoadError::UnknownComponent {
                    file: file.clone(),
                    element: c.element.clone(),
                    component: name.to_string(),
                })
        };
        let (a, b) = (comp(&c.start_element)?, comp(&c.end_element)?);
        let var = |ci: usize, name: &str| {
            fmus[ci]
                .model
                .variable_index(name)
                .ok_or_else(|| LoadError::UnknownConnector {
                    file: file.clone(),
                    element: c.element.clone(),
                    component: ssd.components[ci].name.clone(),
                    connector: name.to_string(),
                })
        };
        let (va, vb) = (var(a, &c.start_connector)?, var(b, &c.end_connector)?);
        let (ma, mb) = (&fmus[a].model, &fmus[b].model);
        let causality_name = |cz: Causality| format!("{cz:?}").to_lowercase();
        let (ca, cb) = (ma.variables[va].causality, mb.variables[vb].causality);
        if ca != Causality::Output || cb != Causality::Input {
            return Err(LoadError::Causality {
                file: file.clone(),
                element: c.element.clone(),
                message: format!(
                    "`{}.{}` is {} and `{}.{}` is {}; a connection goes from an output to an input",
                    c.start_element,
                    c.start_connector,
                    causality_name(ca),
                    c.end_element,
                    c.end_connector,
                    causality_name(cb)
                ),
            });
        }
        let (ta, tb) = (ma.variables[va].ty, mb.variables[vb].ty);
        if ta != tb {
            return Err(LoadError::TypeMismatch {
                file: file.clone(),
                element: c.element.clone(),
                message: format!("{} output to {} input", type_name(ta), type_name(tb)),
            });
        }
        let from_idx = ios[a].outputs.iter().position(|&i| i == va);
        let to_idx = ios[b].inputs.iter().position(|&i| i == vb);
        let (Some(from_idx), Some(to_idx)) = (from_idx, to_idx) else {
            continue; // unreachable: causality checked above
        };
        if let Some(first) = source_of.insert((b, to_idx), c.element.as_str()) {
            return Err(LoadError::DoubleConnection {
                file: file.clone(),
                element: c.element.clone(),
                input: format!("{}.{}", c.end_element, c.end_connector),
                first: first.to_string(),
            });
        }
        let (ua, ub) = (&ma.variables[va].unit, &mb.variables[vb].unit);
        if let (Some(ua), Some(ub)) = (ua, ub)
            && ua != ub
        {
            warnings.push(format!(
                "{}: {}: units differ ({ua} -> {ub}); values are passed unconverted",
                file.display(),
                c.element
            ));
        }
        connections.push(Connection {
            from: (a, from_idx),
            to: (b, to_idx),
        });
    }
    for (ci, comp) in components.iter().enumerate() {
        // An FMI 3.0 array none of whose elements is connected is named once.
        let arrays = fmus[ci].model.fmi3.as_deref().map(|d| &d.arrays);
        let array_of = |vi: usize| {
            arrays.and_then(|a| {
                a.iter()
                    .find(|a| vi >= a.first && vi < a.first + a.dims.iter().product::<usize>())
            })
        };
        let mut named_whole: Vec<&str> = Vec::new();
        let mut scalars: Vec<&str> = Vec::new();
        for (ii, p) in comp.inputs.iter().enumerate() {
            if source_of.contains_key(&(ci, ii)) || ssd.components.len() < 2 {
                continue;
            }
            let whole = array_of(ios[ci].inputs[ii]).filter(|a| {
                (a.first..a.first + a.dims.iter().product::<usize>()).all(|vi| {
                    ios[ci]
                        .inputs
                        .iter()
                        .position(|&x| x == vi)
                        .is_none_or(|k| !source_of.contains_key(&(ci, k)))
                })
            });
            let what = match whole {
                Some(a) if named_whole.contains(&a.name.as_str()) => continue,
                Some(a) => {
                    named_whole.push(&a.name);
                    format!(
                        "array input `{}` (all {} elements) is not connected; they keep their \
                         start values",
                        a.name,
                        a.dims.iter().product::<usize>()
                    )
                }
                None => {
                    scalars.push(p.name.as_str());
                    continue;
                }
            };
            warnings.push(format!(
                "{}: component `{}`: {what}",
                file.display(),
                comp.name
            ));
        }
        if let Some(what) = unconnected_scalars(&scalars, &comp.inputs) {
            warnings.push(format!(
                "{}: component `{}`: {what}",
                file.display(),
                comp.name
            ));
        }
    }

    // Parameters: .ssd component bindings, then .ssd system bindings, then --param.
    let mut params: Vec<Vec<Bound>> = vec![Vec::new(); components.len()];
    let mut apply =
        |ci: usize, var: &str, value: ParamText<'_>, origin: &str| -> Result<(), LoadError> {
            let md = &fmus[ci].model;
            let cname = &ssd.components[ci].name;
            let vi = md
                .variable_index(var)
                .ok_or_else(|| LoadError::UnknownParameter {
                    file: file.clone(),
                    origin: origin.to_string(),
                    component: cname.clone(),
                    variable: var.to_string(),
                })?;
            let v = &md.variables[vi];
            let bad = |message: String| LoadError::BadParameter {
                file: file.clone(),
                origin: origin.to_string(),
                target: format!("{cname}.{var}"),
                message,
            };
            if !matches!(v.causality, Causality::Parameter | Causality::Input) {
                return Err(bad(format!(
                    "causality is {}; only parameters and inputs can be set",
                    format!("{:?}", v.causality).to_lowercase()
                )));
            }
            if v.variability == Variability::Constant {
                return Err(bad("the variable is a constant".into()));
            }
            // A fraction `a/b` for a Real is kept exact (a period may come from it).
            let exact = match value {
                ParamText::Text(t) if v.ty == VarType::Real && t.contains('/') => {
                    Rational::parse(t).ok()
                }
                _ => None,
            };
            let value = value.typed(v.ty).map_err(bad)?;
            let list = &mut params[ci];
            list.retain(|b| b.var != vi);
            list.push(Bound {
                var: vi,
                value,
                origin: origin.to_string(),
                exact,
            });
            Ok(())
        };
    for (ci, sc) in ssd.components.iter().enumerate() {
        for p in &sc.parameters {
            apply(ci, &p.name, ParamText::Value(&p.value), &p.origin)?;
        }
    }
    for p in &ssd.parameters {
        let (ci, var) = split_target(&index, &p.name).ok_or_else(|| LoadError::BadParameter {
            file: file.clone(),
            origin: p.origin.clone(),
            target: p.name.clone(),
            message:
                "a system-level parameter is named component.variable, and no component matches"
                    .into(),
        })?;
        apply(ci, var, ParamText::Value(&p.value), &p.origin)?;
    }
    for o in overrides {
        let origin = format!("--param {o}");
        let full = format!("{}.{}", o.component, o.variable);
        // The longest component name before a dot, so `--param a.b.x=1` reaches a
        // component named `a.b` (docs/mrsim.md).
        let (ci, var) = match split_target_longest(&index, &full) {
            Some(found) => found,
            // A single FMU: `var=value` style names with a dot are tried whole.
            None if components.len() == 1 && fmus[0].model.variable_index(&full).is_some() => {
                (0, full.as_str())
            }
            None => {
                return Err(LoadError::UnknownParameter {
                    file: file.clone(),
                    origin,
                    component: o.component.clone(),
                    variable: o.variable.clone(),
                });
            }
        };
        apply(ci, var, ParamText::Text(&o.value), &origin)?;
    }
    for (ci, list) in params.into_iter().enumerate() {
        let (rate, source, intervals) =
            component_rate(file, &ssd.components[ci], &fmus[ci], &list)?;
        components[ci].rate = rate;
        infos[ci].rate_source = source;
        // Scheduled Execution: the unit is stepped at its partitions' ticks only.
        if fmus[ci].model.fmi3.as_ref().is_some_and(|d| d.scheduled) {
            components[ci].clocks = intervals.clone();
        }
        infos[ci].clock_intervals = intervals;
        components[ci].parameters = list
            .into_iter()
            .map(|b| (port(&fmus[ci].model, b.var), b.value))
            .collect();
    }

    let start_time = ssd.start_time.unwrap_or(Rational::integer(0));
    if let Some(stop) = ssd.stop_time
        && stop < start_time
    {
        return Err(LoadError::StopBeforeStart {
            file: file.clone(),
            start: start_time,
            stop,
        });
    }

    let system = System {
        name: ssd.name.clone(),
        components,
        connections,
        start_time,
        stop_time: ssd.stop_time,
    };
    Ok((
        Validated {
            system,
            components: infos,
            warnings,
            file: file.clone(),
        },
        fmus,
    ))
}

/// The connections with each one between two FMI 3.0 array variables replaced by one per
/// element (`x[1]` -> `u[1]`, ...); arrays of different dimensions are an error naming both.
fn expand_arrays(
    file: &Path,
    connections: &[ssp::SsdConnection],
    index: &HashMap<&str, usize>,
    fmus: &[Arc<Fmu>],
) -> Result<Vec<ssp::SsdConnection>, LoadError> {
    let array = |element: &str, connector: &str| {
        let ci = *index.get(element)?;
        let md = &fmus[ci].model;
        if md.variable_index(connector).is_some() {
            return None;
        }
        let a = md.fmi3.as_deref()?.array(connector)?;
        Some((a.dims.clone(), a.first, ci))
    };
    let dims_text = |d: &[usize]| {
        let d: Vec<String> = d.iter().map(usize::to_string).collect();
        format!("[{}]", d.join(","))
    };
    let mut out = Vec::with_capacity(connections.len());
    for c in connections {
        let a = array(&c.start_element, &c.start_connector);
        let b = array(&c.end_element, &c.end_connector);
        let (start, end) = (
            format!("{}.{}", c.start_element, c.start_connector),
            format!("{}.{}", c.end_element, c.end_connector),
        );
        match (a, b) {
            (None, None) => out.push(c.clone()),
            (Some((da, fa, ca)), Some((db, fb, cb))) => {
                if da != db {
                    return Err(LoadError::Ssd {
                        file: file.to_path_buf(),
                        element: c.element.clone(),
                        message: format!(
                            "array dimensions do not match: `{start}` is {} and `{end}` is {}",
                            dims_text(&da),
                            dims_text(&db)
                        ),
                    });
                }
                let n: usize = da.iter().product();
                let (va, vb) = (&fmus[ca].model.variables, &fmus[cb].model.variables);
                for k in 0..n {
                    out.push(ssp::SsdConnection {
                        element: c.element.clone(),
                        start_element: c.start_element.clone(),
                        start_connector: va[fa + k].name.clone(),
                        end_element: c.end_element.clone(),
                        end_connector: vb[fb + k].name.clone(),
                    });
                }
            }
            (Some((d, ..)), None) | (None, Some((d, ..))) => {
                let (arr, other) = if array(&c.start_element, &c.start_connector).is_some() {
                    (&start, &end)
                } else {
                    (&end, &start)
                };
                return Err(LoadError::Ssd {
                    file: file.to_path_buf(),
                    element: c.element.clone(),
                    message: format!(
                        "array dimensions do not match: `{arr}` is an array {} and `{other}` is \
                         not an array variable (connect its elements, `{arr}[1]`, ...)",
                        dims_text(&d)
                    ),
                });
            }
        }
    }
    Ok(out)
}

/// `comp.var` -> (component index, var), trying every dot (component names may contain dots).
fn split_target<'a>(index: &HashMap<&str, usize>, name: &'a str) -> Option<(usize, &'a str)> {
    name.match_indices('.')
        .find_map(|(i, _)| index.get(&name[..i]).map(|&c| (c, &name[i + 1..])))
}

/// As [`split_target`], but the longest component name wins (for `--param`).
fn split_target_longest<'a>(
    index: &HashMap<&str, usize>,
    name: &'a str,
) -> Option<(usize, &'a str)> {
    name.rmatch_indices('.')
        .find_map(|(i, _)| index.get(&name[..i]).map(|&c| (c, &name[i + 1..])))
}

/// A parameter value before its variable's type is known.
#[derive(Clone, Copy)]
enum ParamText<'a> {
    Value(&'a Value),
    Text(&'a str),
}

impl ParamText<'_> {
    fn typed(&self, ty: VarType) -> Result<Value, String> {
        match (self, ty) {
            (Self::Value(Value::Real(x)), VarType::Real) => Ok(Value::Real(*x)),
            (Self::Value(Value::Integer(n)), VarType::Real) => Ok(Value::Real(f64::from(*n))),
            (Self::Value(Value::Integer(n)), VarType::Integer) => Ok(Value::Integer(*n)),
            (Self::Value(Value::Boolean(b)), VarType::Boolean) => Ok(Value::Boolean(*b)),
            (Self::Value(Value::String(s)), VarType::String) => Ok(Value::String(s.clone())),
            (Self::Value(v), _) => Err(format!(
                "a {} value for a {} variable",
                match v {
                    Value::Real(_) => "Real",
                    Value::Integer(_) => "Integer",
                    Value::Boolean(_) => "Boolean",
                    Value::String(_) => "String",
                },
                type_name(ty)
            )),
            (Self::Text(t), VarType::String) => Ok(Value::String(t.to_string())),
            (Self::Text(t), _) if t.trim() != *t => Self::Text(t.trim()).typed(ty),
            (Self::Text(t), VarType::Real) => t
                .parse::<f64>()
                .ok()
                .or_else(|| {
                    Rational::parse(t)
                        .ok()
                        .filter(|_| t.contains('/'))
                        .map(Rational::to_f64)
                })
                .filter(|x| x.is_finite())
                .map(Value::Real)
                .ok_or_else(|| format!("`{t}` is not a finite real number or a fraction a/b")),
            (Self::Text(t), VarType::Integer) => t
                .parse::<i32>()
                .map(Value::Integer)
                .map_err(|_| format!("`{t}` is not a 32-bit integer")),
            (Self::Text(t), VarType::Boolean) => match *t {
                "true" | "1" => Ok(Value::Boolean(true)),
                "false" | "0" => Ok(Value::Boolean(false)),
                _ => Err(format!("`{t}` is not a boolean (true/false)")),
            },
        }
    }
}

/// A parameter value as applied: the variable, its value, where it came from, and the exact
/// fraction when `--param` wrote one (`1/125`).
#[derive(Debug, Clone)]
struct Bound {
    var: usize,
    value: Value,
    origin: String,
    exact: Option<Rational>,
}

/// `x` as the CSV writes it: shortest round trip, exponent form when tiny or huge.
fn num(x: f64) -> String {
    let mut s = String::new();
    crate::recorder::write_f64(&mut s, x);
    s
}

/// `1/125 s = 0.008 s`, `2 s`.
fn secs(r: Rational) -> String {
    if r.den() == 1 {
        format!("{r} s")
    } else {
        format!("{r} s = {} s", r.to_f64())
    }
}

/// The period set by the FMU's period parameter (index `vi`), from its effective value
/// (`bound` overrides the FMU's start value), and a description naming the parameter, the
/// value and where it came from.
fn parameter_period(
    bad: &dyn Fn(String) -> LoadError,
    component: &str,
    fmu: &Fmu,
    vi: usize,
    bound: &[Bound],
) -> Result<(Rational, String), LoadError> {
    let v = &fmu.model.variables[vi];
    let fmu_name = fmu.path.file_name().map_or_else(
        || fmu.path.display().to_string(),
        |n| n.to_string_lossy().into_owned(),
    );
    let (x, exact, origin) = match bound.iter().find(|b| b.var == vi) {
        Some(Bound {
            value: Value::Real(x),
            exact,
            origin,
            ..
        }) => (*x, *exact, origin.clone()),
        _ => {
            let start = v.start.as_deref().unwrap_or("");
            let x = start.trim().parse::<f64>().map_err(|_| {
                bad(format!(
                    "parameter `{}` sets this FMU's period, but its start value `{start}` in \
                     {fmu_name} is not a number; set it in the .ssd or with --param",
                    v.name
                ))
            })?;
            (x, None, format!("its start value in {fmu_name}"))
        }
    };
    if !(x.is_finite() && x > 0.0) {
        return Err(bad(format!(
            "parameter `{}` = {} s ({origin}) sets this FMU's period and is not a positive \
             finite number of seconds",
            v.name,
            num(x)
        )));
    }
    let p = match exact {
        Some(p) => p,
        None => Rational::from_f64(x, MAX_PERIOD_DEN).map_err(|e| {
            bad(format!(
                "parameter `{}` = {} s ({origin}) sets this FMU's period, which mrsim keeps \
                 exact: {e}; write it as a fraction, e.g. --param {component}.{}=1/125",
                v.name,
                num(x),
                v.name
            ))
        })?,
    };
    Ok((p, format!("parameter `{}` ({origin})", v.name)))
}

/// The rate rules of the module doc, with where the rate came from; `bound` are the
/// component's parameter values from the .ssd and `--param`.
fn component_rate(
    file: &Path,
    sc: &SsdComponent,
    fmu: &Fmu,
    bound: &[Bound],
) -> Result<(Rate, String, Vec<Rational>), LoadError> {
    let md = &fmu.model;
    let bad = |message: String| LoadError::BadPeriod {
        file: file.to_path_buf(),
        component: sc.name.clone(),
        message,
    };
    let from_float = |x: f64, text: &str, what: &str| -> Result<Rational, LoadError> {
        if x <= 0.0 {
            return Err(bad(format!("{what} {text} is not positive")));
        }
        Rational::from_f64(x, MAX_PERIOD_DEN)
            .or_else(|_| Rational::parse(text))
            .map_err(|e| bad(format!("{what} {text}: {e}")))
    };
    let explicit = if let Some(p) = sc.rate {
        Some((p, "dc:Rate annotation"))
    } else if let Some((x, text)) = &sc.step_size_hint {
        Some((
            from_float(*x, text, "osp:StepSizeHint")?,
            "osp:StepSizeHint",
        ))
    } else {
        None
    };
    // FMI 3.0: the clocks fix the rate exactly (docs/mrsim.md, "FMI 3.0"); a fixed clock
    // whose interval a parameter sets takes that parameter's effective value, as rule 2.
    let mut d3 = md.fmi3.as_deref().cloned();
    if let Some(d) = d3.as_mut() {
        for c in &mut d.clocks {
            if let Some(vi) = c.parameter {
                let (p, from) = parameter_period(&bad, &sc.name, fmu, vi, bound)?;
                c.interval = p;
                c.source = format!("fixed, interval = {from}");
            }
        }
    }
    let clock_intervals: Vec<Rational> = d3
        .as_ref()
        .map(|d| d.clocks.iter().map(|c| c.interval).collect())
        .unwrap_or_default();
    if let Some(d) = d3.as_ref()
        && !d.clocks.is_empty()
        && crate::fmu::model_description3::clock_period(d).is_none()
    {
        return Err(bad(
            "the FMU's clock intervals and shifts have no common period that mrsim can count \
             (the gcd of their fractions overflows 64 bits)"
                .into(),
        ));
    }
    if let Some(d) = d3.as_ref()
        && let Some(p) = crate::fmu::model_description3::clock_period(d)
    {
        let clocks: Vec<String> = d
            .clocks
            .iter()
            .map(|c| format!("`{}` {}", c.name, c.source))
            .collect();
        let source = if d.scheduled {
            let parts: Vec<String> = d
                .clocks
                .iter()
                .map(|c| {
                    format!(
                        "`{}` {} priority {}",
                        c.name,
                        c.source,
                        c.priority.unwrap_or(0)
                    )
                })
                .collect();
            format!(
                "FMI 3.0 Scheduled Execution, model partitions {}; activated at each one's ticks",
                parts.join(", ")
            )
        } else {
            format!("FMI 3.0 clock {}", clocks.join(", "))
        };
        if let Some((q, from)) = explicit
            && q != p
        {
            return Err(bad(format!(
                "the .ssd's {from} gives period {}, but its {source} activates it every {}; \
                 remove the .ssd's rate",
                secs(q),
                secs(p)
            )));
        }
        return Ok((Rate::Periodic(p), source, clock_intervals));
    }
    let from_parameter = md
        .period_parameter
        .map(|vi| parameter_period(&bad, &sc.name, fmu, vi, bound))
        .transpose()?;
    let (p, source) = if let Some((p, source)) = explicit {
        match from_parameter {
            Some((q, from)) if q != p => {
                return Err(bad(format!(
                    "the .ssd's {source} gives period {}, but {from} sets this FMU's period \
                     (its delta-cosim vendor annotation says so) to {}; make them agree or \
                     remove one",
                    secs(p),
                    secs(q)
                )));
            }
            Some((_, from)) => (p, format!("{source}, agreeing with {from}")),
            None => (p, source.to_string()),
        }
    } else if let Some(from) = from_parameter {
        from
    } else if let Some(p) = md.period {
        (p, "FMU vendor annotation".to_string())
    } else if !md.co_simulation.can_handle_variable_communication_step_size {
        let de = md.default_experiment.as_ref();
        match de.and_then(|d| d.step_size.zip(d.step_size_text.clone())) {
            Some((x, text)) => (
                from_float(x, &text, "DefaultExperiment stepSize")?,
                "DefaultExperiment stepSize".to_string(),
            ),
            None => {
                return Err(bad(format!(
                    "the FMU cannot handle a variable communication step size and declares no \
                     DefaultExperiment stepSize; give its period in the .ssd \
                     (<ssc:Annotation type=\"{}\"><dc:Rate period=\"...\"/>)",
                    ssp::RATE_ANNOTATION
                )));
            }
        }
    } else {
        return Ok((
            Rate::Continuous,
            "continuous (variable step)".to_string(),
            Vec::new(),
        ));
    };
    if p.num() <= 0 {
        return Err(bad(format!("period {p} s ({source}) is not positive")));
    }
    Ok((Rate::Periodic(p), source, Vec::new()))
}

/// One warning for a component's unconnected scalar inputs, in input order. Elements named
/// `base[..]` (the FMI 2.0 names of an array) are shown as `base[*]` when none of `base` is
/// connected, so a 3x3 matrix input is one name, not nine lines.
fn unconnected_scalars(unconnected: &[&str], inputs: &[Port]) -> Option<String> {
    let base = |name: &str| -> Option<String> {
        name.strip_suffix(']')
            .and_then(|n| n.find('[').map(|i| name[..i].to_string()))
    };
    match unconnected {
        [] => None,
        [one] => Some(format!(
            "input `{one}` is not connected; it keeps its start value"
        )),
        _ => {
            let mut shown: Vec<String> = Vec::new();
            for name in unconnected {
                let whole = base(name).filter(|b| {
                    inputs
                        .iter()
                        .filter(|p| base(&p.name).as_deref() == Some(b.as_str()))
                        .all(|p| unconnected.contains(&p.name.as_str()))
                });
                let item = match whole {
                    Some(b) => format!("`{b}[*]`"),
                    None => format!("`{name}`"),
                };
                if !shown.contains(&item) {
                    shown.push(item);
                }
            }
            Some(format!(
                "inputs {} ({} values) are not connected; they keep their start values",
                shown.join(", "),
                unconnected.len()
            ))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn inputs(names: &[&str]) -> Vec<Port> {
        names
            .iter()
            .enumerate()
            .map(|(i, n)| Port {
                name: n.to_string(),
                vr: i as u32,
                ty: VarType::Real,
                unit: None,
            })
            .collect()
    }

    #[test]
    fn unconnected_inputs_are_one_line_per_component_arrays_shown_whole() {
        let all = inputs(&["P[1]", "P[2]", "R[1,1]", "R[1,2]", "gain", "u[1]", "u[2]"]);
        assert_eq!(unconnected_scalars(&[], &all), None);
        assert_eq!(
            unconnected_scalars(&["gain"], &all).unwrap(),
            "input `gain` is not connected; it keeps its start value"
        );
        // u[2] is connected, so u[1] is named alone; P and R are wholly unconnected.
        let some = ["P[1]", "P[2]", "R[1,1]", "R[1,2]", "gain", "u[1]"];
        assert_eq!(
            unconnected_scalars(&some, &all).unwrap(),
            "inputs `P[*]`, `R[*]`, `gain`, `u[1]` (6 values) are not connected; they keep their \
             start values"
        );
    }
}
