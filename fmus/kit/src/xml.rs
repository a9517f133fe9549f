//! modelDescription.xml, the GUID and documentation/index.html, all generated from the table.
//! The XML is FMI 2.0 and deliberately plain (no `xmlns:xsi`, no vendor attributes) so that
//! strict readers such as the `fmi` crate's accept it.

use crate::table::{
    self, Causality, Initial, ModelInfo, Rate, Value, VarType, Variability, Variable,
};
use std::fmt::Write as _;

/// `generationTool` attribute.
pub const GENERATION_TOOL: &str = "delta-cosim fmu-kit";
const GUID_PLACEHOLDER: &str = "@GUID@";

/// Escape text for an XML/HTML attribute or element.
pub fn escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            c => out.push(c),
        }
    }
    out
}

/// Shortest text that reads back as exactly `x` (Rust's `{:?}` is round-trip exact).
pub fn real_text(x: f64) -> String {
    format!("{x:?}")
}

pub(crate) fn value_text(v: Value) -> String {
    match v {
        Value::Real(x) => real_text(x),
        Value::Integer(i) => i.to_string(),
        Value::Boolean(b) => b.to_string(),
    }
}

pub(crate) fn causality_text(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "parameter",
        Causality::CalculatedParameter => "calculatedParameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Local => "local",
        Causality::Independent => "independent",
    }
}

pub(crate) fn variability_text(v: Variability) -> &'static str {
    match v {
        Variability::Constant => "constant",
        Variability::Fixed => "fixed",
        Variability::Tunable => "tunable",
        Variability::Discrete => "discrete",
        Variability::Continuous => "continuous",
    }
}

pub(crate) fn initial_text(i: Initial) -> &'static str {
    match i {
        Initial::Exact => "exact",
        Initial::Approx => "approx",
        Initial::Calculated => "calculated",
    }
}

fn type_text(t: VarType) -> &'static str {
    match t {
        VarType::Real => "Real",
        VarType::Integer => "Integer",
        VarType::Boolean => "Boolean",
    }
}

/// FNV-1a, 64 bit, from a chosen offset basis.
fn fnv1a(bytes: &[u8], basis: u64) -> u64 {
    bytes.iter().fold(basis, |h, &b| {
        (h ^ b as u64).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

/// `{8-4-4-4-12}` hex from two FNV-1a hashes of `text`.
pub(crate) fn guid_of(text: &str) -> String {
    let a = fnv1a(text.as_bytes(), 0xcbf2_9ce4_8422_2325);
    let b = fnv1a(text.as_bytes(), 0x6c62_272e_07bb_0142);
    format!(
        "{{{:08x}-{:04x}-{:04x}-{:04x}-{:012x}}}",
        a >> 32,
        (a >> 16) & 0xffff,
        a & 0xffff,
        b >> 48,
        b & 0xffff_ffff_ffff
    )
}

/// The XML without its GUID (which is the hash of exactly this text).
fn render(model_identifier: &str, info: &ModelInfo, vars: &[Variable]) -> Result<String, String> {
    table::validate(info, vars)?;
    let mut x = String::new();
    let w = &mut x;
    // `write!` to a String cannot fail.
    let _ = writeln!(w, r#"<?xml version="1.0" encoding="UTF-8"?>"#);
    let _ = writeln!(
        w,
        r#"<fmiModelDescription fmiVersion="2.0" modelName="{}" guid="{GUID_PLACEHOLDER}" description="{}" generationTool="{GENERATION_TOOL}" variableNamingConvention="structured" numberOfEventIndicators="0">"#,
        escape(info.name),
        escape(info.description)
    );
    // Periodic models too: they sample on their own clock whatever the step (lib.rs).
    let _ = writeln!(
        w,
        r#"  <CoSimulation modelIdentifier="{}" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" canNotUseMemoryManagementFunctions="true"/>"#,
        escape(model_identifier)
    );

    units_and_categories(w, info, vars)?;

    let step = match info.rate {
        Rate::Periodic(p) => Some(p.seconds()),
        Rate::Continuous => info.step_hint,
    };
    let step = step
        .map(|h| format!(r#" stepSize="{}""#, real_text(h)))
        .unwrap_or_default();
    let _ = writeln!(
        w,
        r#"  <DefaultExperiment startTime="{}" stopTime="{}"{step}/>"#,
        real_text(info.start_time),
        real_text(info.stop_time)
    );
    if let Rate::Periodic(p) = info.rate {
        let parameter = info
            .period_parameter
            .map(|n| format!(r#" parameter="{}""#, escape(n)))
            .unwrap_or_default();
        let _ = writeln!(
            w,
            r#"  <VendorAnnotations><Tool name="delta-cosim"><Rate period="{}/{}" seconds="{}"{parameter}/></Tool></VendorAnnotations>"#,
            p.num,
            p.den,
            real_text(p.seconds())
        );
    }

    let _ = writeln!(w, "  <ModelVariables>");
    for (i, v) in vars.iter().enumerate() {
        let _ = write!(
            w,
            r#"    <ScalarVariable name="{}" valueReference="{}""#,
            escape(&v.name()),
            v.vr
        );
        let description = v.description();
        if !description.is_empty() {
            let _ = write!(w, r#" description="{}""#, escape(&description));
        }
        let _ = write!(
            w,
            r#" causality="{}" variability="{}""#,
            causality_text(v.causality),
            variability_text(v.variability)
        );
        if let Some(init) = v.initial {
            let _ = write!(w, r#" initial="{}""#, initial_text(init));
        }
        let _ = write!(w, "> <!-- index {} -->\n      <{}", i + 1, type_text(v.ty));
        if let Some(s) = v.start {
            let _ = write!(w, r#" start="{}""#, value_text(s));
        }
        if let Some(u) = v.unit {
            let _ = write!(w, r#" unit="{}""#, escape(u));
        }
        let _ = writeln!(w, "/>\n    </ScalarVariable>");
    }
    let _ = writeln!(w, "  </ModelVariables>");

    let _ = writeln!(w, "  <ModelStructure>");
    let outputs: Vec<_> = vars
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output)
        .collect();
    if !outputs.is_empty() {
        let _ = writeln!(w, "    <Outputs>");
        for (i, v) in outputs {
            let deps = v
                .dependency_vrs()
                .map(|vrs| dependencies_attr(&input_indices(vars, &vrs)))
                .unwrap_or_default();
            let _ = writeln!(w, r#"      <Unknown index="{}"{deps}/>"#, i + 1);
        }
        let _ = writeln!(w, "    </Outputs>");
    }
    let initial_unknowns: Vec<_> = vars
        .iter()
        .enumerate()
        .filter(|(_, v)| is_initial_unknown(v))
        .collect();
    if !initial_unknowns.is_empty() {
        // FMI 2.0 §2.2.8: in initialisation mode the knowns are the inputs and the exact
        // parameters. An output's initial value depends on the inputs its `dependencies`
        // name and on every parameter (they all go into `Model::new`); an undeclared output
        // depends on every known, which an absent attribute says.
        let parameters = parameter_indices(vars);
        let _ = writeln!(w, "    <InitialUnknowns>");
        for (i, v) in initial_unknowns {
            let deps = match (v.causality, v.dependency_vrs()) {
                (Causality::Output, None) => String::new(),
                (_, vrs) => {
                    let mut idx = input_indices(vars, &vrs.unwrap_or_default());
                    idx.extend(&parameters);
                    idx.sort_unstable();
                    dependencies_attr(&idx)
                }
            };
            let _ = writeln!(w, r#"      <Unknown index="{}"{deps}/>"#, i + 1);
        }
        let _ = writeln!(w, "    </InitialUnknowns>");
    }
    let _ = writeln!(w, "  </ModelStructure>");
    let _ = writeln!(w, "</fmiModelDescription>");
    Ok(x)
}

/// `<UnitDefinitions>` (the units actually used, in first-use order) and `<LogCategories>`:
/// the same elements in FMI 2.0 and 3.0.
pub(crate) fn units_and_categories(
    w: &mut String,
    info: &ModelInfo,
    vars: &[Variable],
) -> Result<(), String> {
    let mut used: Vec<&str> = Vec::new();
    for u in vars.iter().filter_map(|v| v.unit) {
        if !used.contains(&u) {
            used.push(u);
        }
    }
    if !used.is_empty() {
        let _ = writeln!(w, "  <UnitDefinitions>");
        for name in used {
            let unit = info
                .find_unit(name)
                .ok_or_else(|| format!("unit {name:?} is not declared"))?;
            let mut base = String::new();
            for (exp, b) in unit.exponents.iter().zip(table::BASE_UNITS) {
                if *exp != 0 {
                    let _ = write!(base, r#" {b}="{exp}""#);
                }
            }
            if unit.factor != 1.0 {
                let _ = write!(base, r#" factor="{}""#, real_text(unit.factor));
            }
            if unit.offset != 0.0 {
                let _ = write!(base, r#" offset="{}""#, real_text(unit.offset));
            }
            if base.is_empty() {
                let _ = writeln!(w, r#"    <Unit name="{}"/>"#, escape(name));
            } else {
                let _ = writeln!(
                    w,
                    r#"    <Unit name="{}"><BaseUnit{base}/></Unit>"#,
                    escape(name)
                );
            }
        }
        let _ = writeln!(w, "  </UnitDefinitions>");
    }

    let _ = writeln!(w, "  <LogCategories>");
    for (name, desc) in crate::log::CATEGORIES {
        let _ = writeln!(
            w,
            r#"    <Category name="{name}" description="{}"/>"#,
            escape(desc)
        );
    }
    let _ = writeln!(w, "  </LogCategories>");

    Ok(())
}

/// The 1-based indices of the variables with value references `vrs`, sorted, without repeats.
fn input_indices(vars: &[Variable], vrs: &[u32]) -> Vec<usize> {
    let mut idx: Vec<usize> = vrs
        .iter()
        .filter_map(|vr| vars.iter().position(|v| v.vr == *vr).map(|i| i + 1))
        .collect();
    idx.sort_unstable();
    idx.dedup();
    idx
}

/// The 1-based indices of the parameters: the knowns of initialisation mode besides inputs.
fn parameter_indices(vars: &[Variable]) -> Vec<usize> {
    vars.iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Parameter)
        .map(|(i, _)| i + 1)
        .collect()
}

/// ` dependencies="1 2 3"` (empty list: no dependency).
fn dependencies_attr(idx: &[usize]) -> String {
    let list: Vec<String> = idx.iter().map(|i| i.to_string()).collect();
    format!(r#" dependencies="{}""#, list.join(" "))
}

/// FMI 2.0 §2.2.8: outputs with initial approx/calculated and every calculated parameter.
fn is_initial_unknown(v: &Variable) -> bool {
    match v.causality {
        Causality::Output => matches!(v.initial, Some(Initial::Approx | Initial::Calculated)),
        Causality::CalculatedParameter => true,
        _ => false,
    }
}

/// Reads `<ModelStructure>` back from the rendered XML and checks it against the table: every
/// output is listed once in `<Outputs>` and, with `initial` approx or calculated, once in
/// `<InitialUnknowns>`; an output that declares its dependencies has them in both, and in
/// `<InitialUnknowns>` they are its inputs plus every parameter (FMI 2.0 §2.2.8).
pub fn check_model_structure(xml: &str, vars: &[Variable]) -> Result<(), String> {
    // (1-based index, dependencies attribute if present) of each <Unknown> of a section.
    type Unknowns = Vec<(usize, Option<Vec<usize>>)>;
    let section = |tag: &str| -> Result<Unknowns, String> {
        let Some(start) = xml.find(&format!("<{tag}>")) else {
            return Ok(Vec::new());
        };
        let end = xml[start..]
            .find(&format!("</{tag}>"))
            .ok_or_else(|| format!("<{tag}> is not closed"))?;
        let attr = |line: &str, name: &str| {
            line.split_once(&format!(r#" {name}=""#))
                .and_then(|(_, rest)| rest.split_once('"'))
                .map(|(v, _)| v.to_owned())
        };
        xml[start..start + end]
            .lines()
            .filter(|l| l.trim_start().starts_with("<Unknown "))
            .map(|l| {
                let index = attr(l, "index")
                    .and_then(|i| i.parse().ok())
                    .ok_or_else(|| format!("<{tag}>: bad Unknown {l}"))?;
                let deps = attr(l, "dependencies")
                    .map(|d| {
                        d.split_whitespace()
                            .map(|i| {
                                i.parse()
                                    .map_err(|_| format!("<{tag}>: bad dependency in {l}"))
                            })
                            .collect()
                    })
                    .transpose()?;
                Ok((index, deps))
            })
            .collect()
    };
    let outputs = section("Outputs")?;
    let initial = section("InitialUnknowns")?;
    let parameters = parameter_indices(vars);
    for (i, v) in vars
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output)
    {
        let index = i + 1;
        let declared = v.dependency_vrs().map(|vrs| input_indices(vars, &vrs));
        let find = |list: &[(usize, Option<Vec<usize>>)]| {
            let mut hits = list.iter().filter(|(j, _)| *j == index);
            match (hits.next(), hits.next()) {
                (Some((_, d)), None) => Ok(d.clone()),
                _ => Err(format!(
                    "output {} (index {index}) is not listed exactly once",
                    v.name()
                )),
            }
        };
        if find(&outputs)? != declared {
            return Err(format!(
                "<Outputs>: dependencies of {} differ from the table",
                v.name()
            ));
        }
        if is_initial_unknown(v) {
            let want = declared.map(|mut d| {
                d.extend(&parameters);
                d.sort_unstable();
                d
            });
            if find(&initial)? != want {
                return Err(format!(
                    "<InitialUnknowns>: dependencies of {} must be its inputs and every parameter",
                    v.name()
                ));
            }
        }
    }
    Ok(())
}

/// The GUID: a stable hash of the rendered table (any change to a variable changes it).
pub fn guid(model_identifier: &str, info: &ModelInfo, vars: &[Variable]) -> Result<String, String> {
    render(model_identifier, info, vars).map(|x| guid_of(&x))
}

/// The complete modelDescription.xml.
pub fn model_description(
    model_identifier: &str,
    info: &ModelInfo,
    vars: &[Variable],
) -> Result<String, String> {
    if info.is_scheduled() {
        return Err(format!(
            "{model_identifier} has model partitions: FMI 3.0 Scheduled Execution only, no FMI 2.0 description"
        ));
    }
    let x = render(model_identifier, info, vars)?;
    let g = guid_of(&x);
    Ok(x.replacen(GUID_PLACEHOLDER, &g, 1))
}

/// documentation/index.html: a self-contained page with the description and every variable.
pub fn documentation_html(
    model_identifier: &str,
    info: &ModelInfo,
    vars: &[Variable],
) -> Result<String, String> {
    let g = guid(model_identifier, info, vars)?;
    let token = crate::xml3::instantiation_token(model_identifier, info, vars)?;
    let partitions: Vec<String> = info
        .partitions
        .iter()
        .map(|p| {
            format!(
                "{} every {}/{} s (priority {})",
                escape(p.name),
                p.period.num,
                p.period.den,
                p.priority
            )
        })
        .collect();
    let interfaces = if info.is_scheduled() {
        "FMI 3.0 Scheduled Execution only"
    } else if matches!(info.rate, Rate::Periodic(_)) {
        "FMI 2.0 and FMI 3.0 Co-Simulation, FMI 3.0 Scheduled Execution (one binary, two archives)"
    } else {
        "FMI 2.0 and FMI 3.0 Co-Simulation (one binary, two archives)"
    };
    let rate = match info.rate {
        _ if info.is_scheduled() => format!("model partitions: {}", partitions.join(", ")),
        Rate::Continuous => "continuous (variable communication step size)".to_owned(),
        Rate::Periodic(p) => format!(
            "periodic, period {}/{} s = {} s",
            p.num,
            p.den,
            real_text(p.seconds())
        ),
    };
    let mut h = String::new();
    let _ = writeln!(
        h,
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{name}</title>\n\
         <style>body{{font-family:sans-serif;margin:2em}}table{{border-collapse:collapse}}\
         td,th{{border:1px solid #999;padding:0.2em 0.5em;text-align:left}}th{{background:#eee}}</style>\n\
         </head>\n<body>\n<h1>{name}</h1>\n<p>{desc}</p>\n<ul>\n<li>{interfaces}, modelIdentifier <code>{id}</code></li>\n\
         <li>GUID (FMI 2.0) <code>{g}</code>, instantiationToken (FMI 3.0) <code>{token}</code></li>\n<li>Rate: {rate}</li>\n<li>Default experiment: {t0} s to {t1} s</li>\n\
         <li>Generated by {GENERATION_TOOL}</li>\n</ul>",
        name = escape(info.name),
        desc = escape(info.description),
        id = escape(model_identifier),
        t0 = real_text(info.start_time),
        t1 = real_text(info.stop_time),
    );
    let _ = writeln!(
        h,
        "<h2>Variables</h2>\n<table>\n<tr><th>name</th><th>vr</th><th>causality</th><th>variability</th>\
         <th>type</th><th>unit</th><th>start</th><th>depends on</th><th>description</th></tr>"
    );
    for v in vars {
        let names = |vrs: Vec<u32>| -> Vec<String> {
            vrs.iter()
                .filter_map(|vr| vars.iter().find(|w| w.vr == *vr).map(Variable::name))
                .collect()
        };
        let deps = match (v.causality, v.dependency_vrs()) {
            (Causality::Output, None) => "all inputs (not declared)".to_owned(),
            (Causality::Output, Some(d)) if d.is_empty() => {
                "none (no direct feedthrough)".to_owned()
            }
            (_, Some(d)) => names(d).join(", "),
            (_, None) => String::new(),
        };
        let _ = writeln!(
            h,
            "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
            escape(&v.name()),
            v.vr,
            causality_text(v.causality),
            variability_text(v.variability),
            type_text(v.ty),
            escape(v.unit.unwrap_or("")),
            v.start.map(value_text).unwrap_or_default(),
            escape(&deps),
            escape(&v.description())
        );
    }
    let _ = writeln!(h, "</table>\n</body>\n</html>");
    Ok(h)
}
