//! SSP 1.0 system descriptions: `.ssd` files, `.ssp` archives and `.ssv` parameter sets.
//!
//! This is the parsing half: the .ssd as written (names, sources, connections, bindings,
//! annotations), checked for shape only. `load` resolves it against the FMUs' model
//! descriptions into a [`crate::system::System`].
//!
//! Element names are matched with the standard prefixes (`ssd:`, `ssc:`, `ssv:`, as libcosim
//! does, fmi-notes.md §4) and also unprefixed (a default namespace); unknown elements and
//! attributes are ignored.
//!
//! Rate annotations on an `ssd:Component` (both optional, the first wins):
//! ```xml
//! <ssd:Annotations>
//!   <ssc:Annotation type="org.delta-cosim.rate"><dc:Rate period="1/120"/></ssc:Annotation>
//!   <ssc:Annotation type="com.opensimulationplatform"><osp:StepSizeHint value="0.008333333333333333"/></ssc:Annotation>
//! </ssd:Annotations>
//! ```

use std::path::{Component as PathPart, Path, PathBuf};

use tempfile::TempDir;

use crate::archive::{self, ArchiveError, Limits};
use crate::rational::Rational;
use crate::system::{Value, VarType};
use crate::xml::{XmlError, parse_xml, read_xml_file};

/// Why an .ssd, .ssp or .ssv could not be read. Every message names the file and the element.
#[derive(Debug, thiserror::Error)]
pub enum SspError {
    /// The .ssp archive could not be extracted.
    #[error(transparent)]
    Archive(#[from] ArchiveError),
    /// Unreadable, or not well-formed XML.
    #[error(transparent)]
    Xml(#[from] XmlError),
    /// A folder could not be read.
    #[error("{}: {source}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// The OS error.
        source: std::io::Error,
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
    /// A rate annotation that is not a number.
    #[error("{}: component `{}`: {message}", file.display(), crate::text::shorten(component))]
    BadPeriod {
        /// The .ssd.
        file: PathBuf,
        /// The component.
        component: String,
        /// What is wrong.
        message: String,
    },
}

/// Annotation type of mrsim's exact rate.
pub const RATE_ANNOTATION: &str = "org.delta-cosim.rate";
/// Annotation type of libcosim's step size hint.
pub const OSP_ANNOTATION: &str = "com.opensimulationplatform";
/// Name of the .ssd inside an .ssp (SSP 1.0 §3).
pub const SSD_IN_SSP: &str = "SystemStructure.ssd";

/// A parsed .ssd.
#[derive(Debug, Clone, PartialEq)]
pub struct Ssd {
    /// The .ssd file (inside the extraction folder for an .ssp).
    pub file: PathBuf,
    /// How the file is named in messages (`x.ssp!/SystemStructure.ssd` for an archive).
    pub shown: PathBuf,
    /// System name.
    pub name: String,
    /// Components in file order.
    pub components: Vec<SsdComponent>,
    /// Connections in file order.
    pub connections: Vec<SsdConnection>,
    /// DefaultExperiment startTime, s.
    pub start_time: Option<Rational>,
    /// DefaultExperiment stopTime, s.
    pub stop_time: Option<Rational>,
    /// System-level parameter values; names are `component.variable`.
    pub parameters: Vec<SsdParameter>,
}

/// An `ssd:Component`.
#[derive(Debug, Clone, PartialEq)]
pub struct SsdComponent {
    /// Instance name.
    pub name: String,
    /// The `source` attribute as written.
    pub source: String,
    /// The FMU file it names.
    pub source_path: PathBuf,
    /// Declared connectors.
    pub connectors: Vec<SsdConnector>,
    /// `dc:Rate period`, exact.
    pub rate: Option<Rational>,
    /// `osp:StepSizeHint value`, s, and the text.
    pub step_size_hint: Option<(f64, String)>,
    /// Parameter values bound to this component (names are variable names).
    pub parameters: Vec<SsdParameter>,
}

/// An `ssd:Connector`.
#[derive(Debug, Clone, PartialEq)]
pub struct SsdConnector {
    /// Name (= the FMU variable name).
    pub name: String,
    /// kind (input, output, parameter, ...), as written.
    pub kind: Option<String>,
    /// Type element, if any.
    pub ty: Option<VarType>,
}

/// An `ssd:Connection`.
#[derive(Debug, Clone, PartialEq)]
pub struct SsdConnection {
    /// Element description for messages (`ssd:Connection 2 (a.y -> b.u)`).
    pub element: String,
    /// startElement.
    pub start_element: String,
    /// startConnector.
    pub start_connector: String,
    /// endElement.
    pub end_element: String,
    /// endConnector.
    pub end_connector: String,
}

/// One parameter value from an `ssv:ParameterSet`.
#[derive(Debug, Clone, PartialEq)]
pub struct SsdParameter {
    /// Name after the binding's prefix was applied.
    pub name: String,
    /// Value.
    pub value: Value,
    /// Where it came from, for messages.
    pub origin: String,
}

/// An .ssp archive extracted, with its parsed .ssd. The folder lives as long as this value.
#[derive(Debug)]
pub struct SspArchive {
    /// The parsed SystemStructure.ssd (FMU paths point into `dir`).
    pub ssd: Ssd,
    /// The extraction folder.
    pub dir: TempDir,
}

/// Reads an .ssd file; FMU sources are resolved relative to its folder.
pub fn read_ssd(path: &Path) -> Result<Ssd, SspError> {
    parse_ssd_file(path, path, None)
}

/// Extracts an .ssp (safely, with `limits`) and reads its SystemStructure.ssd; sources must
/// stay inside the archive.
pub fn read_ssp(path: &Path, limits: &Limits) -> Result<SspArchive, SspError> {
    let dir = archive::extract(path, limits)?;
    let mut ssd_path = dir.path().join(SSD_IN_SSP);
    if !ssd_path.is_file() {
        // Tolerated: a single .ssd of another name at the root.
        let found: Vec<PathBuf> = std::fs::read_dir(dir.path())
            .map_err(|source| SspError::Io {
                path: path.to_path_buf(),
                source,
            })?
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| p.extension().is_some_and(|x| x.eq_ignore_ascii_case("ssd")))
            .collect();
        match found.as_slice() {
            [one] => ssd_path = one.clone(),
            _ => {
                return Err(SspError::Ssd {
                    file: path.to_path_buf(),
                    element: SSD_IN_SSP.into(),
                    message: format!(
                        "the archive has no {SSD_IN_SSP} at its root ({} other .ssd files)",
                        found.len()
                    ),
                });
            }
        }
    }
    let inner = ssd_path
        .strip_prefix(dir.path())
        .unwrap_or(&ssd_path)
        .to_path_buf();
    let shown = PathBuf::from(format!("{}!/{}", path.display(), inner.display()));
    let ssd = parse_ssd_file(&ssd_path, &shown, Some(dir.path()))?;
    Ok(SspArchive { ssd, dir })
}

/// Reads an external .ssv parameter set.
pub fn read_ssv(path: &Path, shown: &Path, prefix: &str) -> Result<Vec<SsdParameter>, SspError> {
    let xml = read_xml_file(path).map_err(|e| e.rename_file(shown))?;
    let set: raw::ParameterSet = parse_xml(&xml, shown)?;
    parameter_set(&set, shown, prefix, &format!("{}", shown.display()))
}

mod raw {
    use serde::Deserialize;

    #[derive(Debug, Deserialize)]
    pub struct Ssd {
        #[serde(rename = "@name")]
        pub name: Option<String>,
        #[serde(rename = "ssd:System", alias = "System")]
        pub system: Option<System>,
        #[serde(rename = "ssd:DefaultExperiment", alias = "DefaultExperiment")]
        pub default_experiment: Option<DefaultExperiment>,
    }

    #[derive(Debug, Deserialize)]
    pub struct DefaultExperiment {
        #[serde(rename = "@startTime")]
        pub start_time: Option<String>,
        #[serde(rename = "@stopTime")]
        pub stop_time: Option<String>,
    }

    #[derive(Debug, Deserialize)]
    pub struct System {
        #[serde(rename = "@name")]
        pub name: Option<String>,
        #[serde(rename = "ssd:Elements", alias = "Elements")]
        pub elements: Option<Elements>,
        #[serde(rename = "ssd:Connections", alias = "Connections")]
        pub connections: Option<Connections>,
        #[serde(rename = "ssd:ParameterBindings", alias = "ParameterBindings")]
        pub parameter_bindings: Option<ParameterBindings>,
    }

    #[derive(Debug, Deserialize)]
    pub struct Elements {
        #[serde(rename = "ssd:Component", alias = "Component", default)]
        pub components: Vec<Component>,
        #[serde(rename = "ssd:System", alias = "System", default)]
        pub systems: Vec<Named>,
    }

    #[derive(Debug, Deserialize)]
    pub struct Named {
        #[serde(rename = "@name")]
        pub name: Option<String>,
    }

    #[derive(Debug, Deserialize)]
    pub struct Component {
        #[serde(rename = "@name")]
        pub name: Option<String>,
        #[serde(rename = "@source")]
        pub source: Option<String>,
        #[serde(rename = "@type")]
        pub ty: Option<String>,
        #[serde(rename = "@implementation")]
        pub implementation: Option<String>,
        #[serde(rename = "ssd:Connectors", alias = "Connectors")]
        pub connectors: Option<Connectors>,
        #[serde(rename = "ssd:ParameterBindings", alias = "ParameterBindings")]
        pub parameter_bindings: Option<ParameterBindings>,
        #[serde(rename = "ssd:Annotations", alias = "Annotations")]
        pub annotations: Option<Annotations>,
    }

    #[derive(Debug, Deserialize)]
    pub struct Connectors {
        #[serde(rename = "ssd:Connector", alias = "Connector", default)]
        pub connectors: Vec<Connector>,
    }

    #[derive(Debug, Deserialize)]
    pub struct Connector {
        #[serde(rename = "@name")]
        pub name: Option<String>,
        #[serde(rename = "@kind")]
        pub kind: Option<String>,
        #[serde(rename = "ssc:Real", alias = "Real")]
        pub real: Option<serde::de::IgnoredAny>,
        #[serde(rename = "ssc:Integer", alias = "Integer")]
        pub integer: Option<serde::de::IgnoredAny>,
        #[serde(rename = "ssc:Boolean", alias = "Boolean")]
        pub boolean: Option<serde::de::IgnoredAny>,
        #[serde(rename = "ssc:String", alias = "String")]
        pub string: Option<serde::de::IgnoredAny>,
        #[serde(rename = "ssc:Enumeration", alias = "Enumeration")]
        pub enumeration: Option<serde::de::IgnoredAny>,
    }

    #[derive(Debug, Deserialize)]
    pub struct Annotations {
        #[serde(rename = "ssc:Annotation", alias = "Annotation", default)]
        pub annotations: Vec<Annotation>,
    }

    #[derive(Debug, Deserialize)]
    pub struct Annotation {
        #[serde(rename = "@type")]
        pub ty: Option<String>,
        #[serde(rename = "dc:Rate", alias = "Rate")]
        pub rate: Option<Rate>,
        #[serde(rename = "osp:StepSizeHint", alias = "StepSizeHint")]
        pub step_size_hint: Option<StepSizeHint>,
    }

    #[derive(Debug, Deserialize)]
    pub struct Rate {
        #[serde(rename = "@period")]
        pub period: Option<String>,
    }

    #[derive(Debug, Deserialize)]
    pub struct StepSizeHint {
        #[serde(rename = "@value")]
        pub value: Option<String>,
    }

    #[derive(Debug, Deserialize)]
    pub struct Connections {
        #[serde(rename = "ssd:Connection", alias = "Connection", default)]
        pub connections: Vec<Connection>,
    }

    #[derive(Debug, Deserialize)]
    pub struct Connection {
        #[serde(rename = "@startElement")]
        pub start_element: Option<String>,
        #[serde(rename = "@startConnector")]
        pub start_connector: Option<String>,
        #[serde(rename = "@endElement")]
        pub end_element: Option<String>,
        #[serde(rename = "@endConnector")]
        pub end_connector: Option<String>,
        #[serde(rename = "ssc:LinearTransformation", alias = "LinearTransformation")]
        pub linear: Option<serde::de::IgnoredAny>,
        #[serde(
            rename = "ssc:BooleanMappingTransformation",
            alias = "BooleanMappingTransformation"
        )]
        pub boolean_map: Option<serde::de::IgnoredAny>,
        #[serde(
            rename = "ssc:IntegerMappingTransformation",
            alias = "IntegerMappingTransformation"
        )]
        pub integer_map: Option<serde::de::IgnoredAny>,
        #[serde(
            rename = "ssc:EnumerationMappingTransformation",
            alias = "EnumerationMappingTransformation"
        )]
        pub enum_map: Option<serde::de::IgnoredAny>,
    }

    #[derive(Debug, Deserialize)]
    pub struct ParameterBindings {
        #[serde(rename = "ssd:ParameterBinding", alias = "ParameterBinding", default)]
        pub bindings: Vec<ParameterBinding>,
    }

    #[derive(Debug, Deserialize)]
    pub struct ParameterBinding {
        #[serde(rename = "@source")]
        pub source: Option<String>,
        #[serde(rename = "@prefix")]
        pub prefix: Option<String>,
        #[serde(rename = "@type")]
        pub ty: Option<String>,
        #[serde(rename = "ssd:ParameterValues", alias = "ParameterValues")]
        pub values: Option<ParameterValues>,
        #[serde(rename = "ssd:ParameterMapping", alias = "ParameterMapping")]
        pub mapping: Option<serde::de::IgnoredAny>,
    }

    #[derive(Debug, Deserialize)]
    pub struct ParameterValues {
        #[serde(rename = "ssv:ParameterSet", alias = "ParameterSet")]
        pub set: Option<ParameterSet>,
    }

    #[derive(Debug, Deserialize)]
    pub struct ParameterSet {
        #[serde(rename = "ssv:Parameters", alias = "Parameters")]
        pub parameters: Option<Parameters>,
    }

    #[derive(Debug, Deserialize)]
    pub struct Parameters {
        #[serde(rename = "ssv:Parameter", alias = "Parameter", default)]
        pub parameters: Vec<Parameter>,
    }

    #[derive(Debug, Deserialize)]
    pub struct Parameter {
        #[serde(rename = "@name")]
        pub name: Option<String>,
        #[serde(rename = "ssv:Real", alias = "Real")]
        pub real: Option<Val>,
        #[serde(rename = "ssv:Integer", alias = "Integer")]
        pub integer: Option<Val>,
        #[serde(rename = "ssv:Boolean", alias = "Boolean")]
        pub boolean: Option<Val>,
        #[serde(rename = "ssv:String", alias = "String")]
        pub string: Option<Val>,
        #[serde(rename = "ssv:Enumeration", alias = "Enumeration")]
        pub enumeration: Option<Val>,
        #[serde(rename = "ssv:Binary", alias = "Binary")]
        pub binary: Option<serde::de::IgnoredAny>,
    }

    #[derive(Debug, Deserialize)]
    pub struct Val {
        #[serde(rename = "@value")]
        pub value: Option<String>,
    }
}

/// Parses the .ssd at `path`; `shown` names it in errors; `archive_root` is the .ssp folder
/// that every referenced file must stay inside.
fn parse_ssd_file(path: &Path, shown: &Path, archive_root: Option<&Path>) -> Result<Ssd, SspError> {
    let xml = read_xml_file(path).map_err(|e| e.rename_file(shown))?;
    let raw: raw::Ssd = parse_xml(&xml, shown)?;
    let base = path.parent().unwrap_or(Path::new(".")).to_path_buf();
    let cx = Cx {
        shown,
        base: &base,
        archive_root,
    };
    convert(raw, path, &cx)
}

struct Cx<'a> {
    shown: &'a Path,
    base: &'a Path,
    archive_root: Option<&'a Path>,
}

impl Cx<'_> {
    fn err(&self, element: impl Into<String>, message: impl Into<String>) -> SspError {
        SspError::Ssd {
            file: self.shown.to_path_buf(),
            element: element.into(),
            message: message.into(),
        }
    }

    /// Resolves a file reference (relative URI or path) against the .ssd's folder.
    fn resolve(&self, element: &str, reference: &str) -> Result<(PathBuf, PathBuf), SspError> {
        let decoded = percent_decode(reference.trim())
            .ok_or_else(|| self.err(element, format!("`{reference}` is not a valid URI")))?;
        let mut s = decoded.as_str();
        let absolute_uri = s.starts_with("file://");
        if let Some(rest) = s.strip_prefix("file://") {
            // file:///abs/path or file://localhost/abs/path
            s = rest.strip_prefix("localhost").unwrap_or(rest);
        } else if let Some(rest) = s.strip_prefix("file:") {
            s = rest;
        } else if s.contains("://") {
            return Err(self.err(
                element,
                format!("`{reference}`: only local files are supported"),
            ));
        }
        let rel = Path::new(s);
        if let Some(root) = self.archive_root {
            // Inside an .ssp: a plain relative path that stays in the archive.
            if absolute_uri || rel.is_absolute() {
                return Err(self.err(
                    element,
                    format!("`{reference}` is absolute; an .ssp may only refer to its own files"),
                ));
            }
            let mut inner = self
                .base
                .strip_prefix(root)
                .unwrap_or(Path::new(""))
                .to_path_buf();
            for part in rel.components() {
                match part {
                    PathPart::Normal(p) => inner.push(p),
                    PathPart::CurDir => {}
                    PathPart::ParentDir if inner.pop() => {}
                    _ => {
                        return Err(self.err(element, format!("`{reference}` leaves the archive")));
                    }
                }
            }
            let shown = PathBuf::from(format!(
                "{}!/{}",
                self.shown
                    .to_string_lossy()
                    .split("!/")
                    .next()
                    .unwrap_or_default(),
                inner.display()
            ));
            return Ok((root.join(inner), shown));
        }
        let full = if rel.is_absolute() {
            rel.to_path_buf()
        } else {
            self.base.join(rel)
        };
        Ok((full.clone(), full))
    }
}

/// Decodes `%XX` escapes; `None` on a malformed escape or invalid UTF-8.
fn percent_decode(s: &str) -> Option<String> {
    let b = s.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let mut i = 0;
    while i < b.len() {
        if b[i] == b'%' {
            let hex = std::str::from_utf8(b.get(i + 1..i + 3)?).ok()?;
            out.push(u8::from_str_radix(hex, 16).ok()?);
            i += 3;
        } else {
            out.push(b[i]);
            i += 1;
        }
    }
    String::from_utf8(out).ok()
}

fn time_attr(cx: &Cx<'_>, attr: &str, v: &Option<String>) -> Result<Option<Rational>, SspError> {
    v.as_deref()
        .map(|s| {
            Rational::parse(s).map_err(|e| cx.err("ssd:DefaultExperiment", format!("{attr}: {e}")))
        })
        .transpose()
}

fn convert(raw: raw::Ssd, path: &Path, cx: &Cx<'_>) -> Result<Ssd, SspError> {
    let root = "ssd:SystemStructureDescription";
    let system = raw
        .system
        .ok_or_else(|| cx.err(root, "no ssd:System element"))?;
    let name = raw
        .name
        .or(system.name.clone())
        .or_else(|| path.file_stem().map(|s| s.to_string_lossy().into_owned()))
        .unwrap_or_else(|| "system".into());
    let (start_time, stop_time) = match &raw.default_experiment {
        Some(d) => (
            time_attr(cx, "startTime", &d.start_time)?,
            time_attr(cx, "stopTime", &d.stop_time)?,
        ),
        None => (None, None),
    };
    let elements = system.elements.unwrap_or(raw::Elements {
        components: Vec::new(),
        systems: Vec::new(),
    });
    if let Some(sub) = elements.systems.first() {
        return Err(cx.err(
            format!("ssd:System `{}`", sub.name.as_deref().unwrap_or("?")),
            "nested systems are not supported: list every FMU as an ssd:Component of one system",
        ));
    }
    let mut components = Vec::with_capacity(elements.components.len());
    for (i, c) in elements.components.into_iter().enumerate() {
        components.push(convert_component(cx, i, c)?);
    }
    let mut connections = Vec::new();
    for (i, c) in system
        .connections
        .map(|c| c.connections)
        .unwrap_or_default()
        .into_iter()
        .enumerate()
    {
        let el = format!("ssd:Connection {}", i + 1);
        let (Some(start_element), Some(end_element)) = (c.start_element, c.end_element) else {
            return Err(cx.err(
                el,
                "system-level connectors are not supported: a connection needs startElement and endElement",
            ));
        };
        let start_connector = c
            .start_connector
            .ok_or_else(|| cx.err(&el, "attribute startConnector is missing"))?;
        let end_connector = c
            .end_connector
            .ok_or_else(|| cx.err(&el, "attribute endConnector is missing"))?;
        let el =
            format!("{el} ({start_element}.{start_connector} -> {end_element}.{end_connector})");
        if c.linear.is_some()
            || c.boolean_map.is_some()
            || c.integer_map.is_some()
            || c.enum_map.is_some()
        {
            return Err(cx.err(el, "connection transformations are not supported"));
        }
        connections.push(SsdConnection {
            element: el,
            start_element,
            start_connector,
            end_element,
            end_connector,
        });
    }
    let parameters = bindings(cx, "ssd:System", system.parameter_bindings)?;
    Ok(Ssd {
        file: path.to_path_buf(),
        shown: cx.shown.to_path_buf(),
        name,
        components,
        connections,
        start_time,
        stop_time,
        parameters,
    })
}

fn convert_component(cx: &Cx<'_>, i: usize, c: raw::Component) -> Result<SsdComponent, SspError> {
    let name = c.name.ok_or_else(|| {
        cx.err(
            format!("ssd:Component {}", i + 1),
            "attribute name is missing",
        )
    })?;
    let el = format!("ssd:Component `{name}`");
    if let Some(t) = c.ty.as_deref()
        && t != "application/x-fmu-sharedlibrary"
    {
        return Err(cx.err(&el, format!("type `{t}` is not supported (only FMUs)")));
    }
    if c.implementation.as_deref() == Some("ModelExchange") {
        return Err(cx.err(&el, "implementation=\"ModelExchange\" is not supported"));
    }
    let source = c
        .source
        .ok_or_else(|| cx.err(&el, "attribute source is missing"))?;
    let (source_path, _) = cx.resolve(&el, &source)?;

    let mut connectors = Vec::new();
    for (k, con) in c
        .connectors
        .map(|c| c.connectors)
        .unwrap_or_default()
        .into_iter()
        .enumerate()
    {
        let cname = con.name.ok_or_else(|| {
            cx.err(
                format!("{el}, ssd:Connector {}", k + 1),
                "attribute name is missing",
            )
        })?;
        let ty = if con.real.is_some() {
            Some(VarType::Real)
        } else if con.integer.is_some() || con.enumeration.is_some() {
            Some(VarType::Integer)
        } else if con.boolean.is_some() {
            Some(VarType::Boolean)
        } else if con.string.is_some() {
            Some(VarType::String)
        } else {
            None
        };
        connectors.push(SsdConnector {
            name: cname,
            kind: con.kind,
            ty,
        });
    }

    let mut rate = None;
    let mut step_size_hint = None;
    for a in c.annotations.map(|a| a.annotations).unwrap_or_default() {
        match a.ty.as_deref() {
            Some(RATE_ANNOTATION) => {
                if let Some(text) = a.rate.and_then(|r| r.period)
                    && rate.is_none()
                {
                    let p = Rational::parse(&text).map_err(|e| SspError::BadPeriod {
                        file: cx.shown.to_path_buf(),
                        component: name.clone(),
                        message: format!("dc:Rate period: {e}"),
                    })?;
                    rate = Some(p);
                }
            }
            Some(OSP_ANNOTATION) => {
                if let Some(text) = a.step_size_hint.and_then(|h| h.value)
                    && step_size_hint.is_none()
                {
                    let v = text
                        .trim()
                        .parse::<f64>()
                        .ok()
                        .filter(|v| v.is_finite())
                        .ok_or_else(|| SspError::BadPeriod {
                            file: cx.shown.to_path_buf(),
                            component: name.clone(),
                            message: format!("osp:StepSizeHint value `{text}` is not a number"),
                        })?;
                    step_size_hint = Some((v, text));
                }
            }
            _ => {}
        }
    }
    let parameters = bindings(cx, &el, c.parameter_bindings)?;
    Ok(SsdComponent {
        name,
        source,
        source_path,
        connectors,
        rate,
        step_size_hint,
        parameters,
    })
}

fn bindings(
    cx: &Cx<'_>,
    owner: &str,
    pb: Option<raw::ParameterBindings>,
) -> Result<Vec<SsdParameter>, SspError> {
    let mut out = Vec::new();
    for (k, b) in pb
        .map(|p| p.bindings)
        .unwrap_or_default()
        .into_iter()
        .enumerate()
    {
        let el = format!("{owner}, ssd:ParameterBinding {}", k + 1);
        if let Some(t) = b.ty.as_deref()
            && t != "application/x-ssp-parameter-set"
        {
            return Err(cx.err(
                &el,
                format!("type `{t}` is not supported (only SSV parameter sets)"),
            ));
        }
        if b.mapping.is_some() {
            return Err(cx.err(&el, "ssd:ParameterMapping is not supported"));
        }
        let prefix = b.prefix.as_deref().unwrap_or("");
        match (b.source.as_deref(), b.values.and_then(|v| v.set)) {
            (Some(src), None) => {
                let (file, shown) = cx.resolve(&el, src)?;
                out.extend(read_ssv(&file, &shown, prefix)?);
            }
            (None, Some(set)) => {
                out.extend(parameter_set(&set, cx.shown, prefix, &el)?);
            }
            (Some(_), Some(_)) => {
                return Err(cx.err(&el, "both a source and inline ssd:ParameterValues"));
            }
            (None, None) => {}
        }
    }
    Ok(out)
}

fn parameter_set(
    set: &raw::ParameterSet,
    file: &Path,
    prefix: &str,
    origin: &str,
) -> Result<Vec<SsdParameter>, SspError> {
    let err = |element: String, message: String| SspError::Ssd {
        file: file.to_path_buf(),
        element,
        message,
    };
    let mut out = Vec::new();
    let params = set
        .parameters
        .as_ref()
        .map(|p| p.parameters.as_slice())
        .unwrap_or_default();
    for (k, p) in params.iter().enumerate() {
        let Some(name) = p.name.as_deref() else {
            return Err(err(
                format!("{origin}, ssv:Parameter {}", k + 1),
                "attribute name is missing".into(),
            ));
        };
        let el = format!("{origin}, ssv:Parameter `{name}`");
        let text = |v: &raw::Val| {
            v.value
                .clone()
                .ok_or_else(|| err(el.clone(), "attribute value is missing".into()))
        };
        let value = if let Some(v) = &p.real {
            let t = text(v)?;
            Value::Real(
                t.trim()
                    .parse::<f64>()
                    .ok()
                    .filter(|x| x.is_finite())
                    .ok_or_else(|| err(el.clone(), format!("`{t}` is not a finite real")))?,
            )
        } else if let Some(v) = &p.integer {
            let t = text(v)?;
            Value::Integer(
                t.trim()
                    .parse()
                    .map_err(|_| err(el.clone(), format!("`{t}` is not a 32-bit integer")))?,
            )
        } else if let Some(v) = &p.boolean {
            let t = text(v)?;
            Value::Boolean(match t.trim() {
                "true" | "1" => true,
                "false" | "0" => false,
                _ => return Err(err(el, format!("`{t}` is not a boolean"))),
            })
        } else if let Some(v) = &p.string {
            Value::String(text(v)?)
        } else if p.enumeration.is_some() || p.binary.is_some() {
            return Err(err(
                el,
                "Enumeration and Binary parameter values are not supported".into(),
            ));
        } else {
            return Err(err(
                el,
                "no value element (ssv:Real, ssv:Integer, ssv:Boolean, ssv:String)".into(),
            ));
        };
        out.push(SsdParameter {
            name: format!("{prefix}{name}"),
            value,
            origin: origin.to_string(),
        });
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::percent_decode;

    #[test]
    fn decode() {
        assert_eq!(percent_decode("a%20b.fmu").as_deref(), Some("a b.fmu"));
        assert_eq!(percent_decode("a%2"), None);
    }
}
