//! The FMI 3.0 modelDescription.xml, generated from the same table as the FMI 2.0 one
//! (`xml.rs`; units and log categories are shared).
//!
//! Value references (FMI 3.0 §2.4.7): an array entry of the table is ONE FMI 3.0 variable
//! with `<Dimension>`s, whose value reference is that of its first element (the entry's `vr`);
//! the other element vrs of the FMI 2.0 expansion do not exist in FMI 3.0. Row-major order
//! (FMI 3.0 §2.2.6.1) is the table's order, so element k of an array is scalar `vr + k` of the
//! FMI 2.0 export. Two variables the table does not have get the next free value references
//! after the table's largest, in this order: `time` (the independent variable FMI 3.0
//! requires, when the table has none) and, for a periodic model, its input clock `clock`.

use crate::table::{self, Causality, Initial, ModelInfo, Rate, VarType, Variable};
use crate::xml::{
    GENERATION_TOOL, causality_text, escape, guid_of, initial_text, real_text,
    units_and_categories, value_text, variability_text,
};
use std::fmt::Write as _;

const TOKEN_PLACEHOLDER: &str = "@TOKEN@";

/// One FMI 3.0 variable: a scalar, or an array entry of the table (its first element).
#[derive(Clone, Copy, Debug)]
pub struct Entry {
    /// The first element, whose vr is the variable's; `shape` is the entry's.
    pub var: Variable,
    /// Position of that element in the expanded table.
    pub index: usize,
}

impl Entry {
    /// Number of scalar values (product of the dimensions).
    pub fn len(&self) -> usize {
        self.var.len() as usize
    }
    /// Always false (an entry has at least one element).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
    /// The elements in the expanded table.
    pub fn elements<'a>(&self, vars: &'a [Variable]) -> &'a [Variable] {
        &vars[self.index..self.index + self.len()]
    }
}

/// The table entries of the expanded `vars` (an array's elements are consecutive, element 0
/// first), or why the expansion is broken.
pub fn entries(vars: &[Variable]) -> Result<Vec<Entry>, String> {
    let mut out = Vec::new();
    let mut i = 0;
    while i < vars.len() {
        let v = vars[i];
        let n = v.len() as usize;
        let whole = vars.get(i..i + n).is_some_and(|els| {
            els.iter()
                .enumerate()
                .all(|(k, e)| e.name == v.name && e.shape == v.shape && e.element as usize == k)
        });
        if v.element != 0 || !whole {
            return Err(format!(
                "variable {}: the elements of an array must be consecutive, in order",
                v.name()
            ));
        }
        out.push(Entry { var: v, index: i });
        i += n;
    }
    Ok(out)
}

/// The value references FMI 3.0 adds to the table (see the module doc).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Extra {
    /// The independent variable `time` (None: the table has one).
    pub time: Option<u32>,
    /// The input clock of a periodic model.
    pub clock: Option<u32>,
    /// The first of the partition clocks of a Scheduled Execution model, one per partition
    /// in the order of `ModelInfo::partitions`.
    pub partitions: Option<u32>,
}

/// [`Extra`] of a table.
pub fn extra(info: &ModelInfo, vars: &[Variable]) -> Extra {
    let mut next = vars.iter().map(|v| v.vr + 1).max().unwrap_or(0);
    let mut take = || {
        next += 1;
        next - 1
    };
    let has_time = vars.iter().any(|v| v.causality == Causality::Independent);
    let time = (!has_time).then(&mut take);
    let clock = matches!(info.rate, Rate::Periodic(_)).then(&mut take);
    let partitions = info.is_scheduled().then(|| {
        let first = take();
        for _ in 1..info.partitions.len() {
            take();
        }
        first
    });
    Extra {
        time,
        clock,
        partitions,
    }
}

/// Does the FMU offer Scheduled Execution (FMI 3.0 §5)? Models with partitions (only that),
/// and periodic models: their one clock is one partition, beside Co-Simulation.
pub fn offers_scheduled_execution(info: &ModelInfo) -> bool {
    info.is_scheduled() || matches!(info.rate, Rate::Periodic(_))
}

/// The clock `v` is clocked by: the periodic model's clock, or the partition that lists it.
fn clock_of(info: &ModelInfo, extra: &Extra, v: &Variable) -> Option<u32> {
    if let Some(first) = extra.partitions {
        return info
            .partitions
            .iter()
            .position(|p| p.outputs.iter().any(|o| o.vr == v.vr))
            .map(|k| first + k as u32);
    }
    is_clocked(info, v).then_some(extra.clock).flatten()
}

/// Is this variable in the periodic model's clocked partition (FMI 3.0 §2.2.9)? The discrete
/// outputs (the samples, held between ticks); inputs stay continuous, sampled at the ticks.
pub fn is_clocked(info: &ModelInfo, v: &Variable) -> bool {
    if info.is_scheduled() {
        return info
            .partitions
            .iter()
            .any(|p| p.outputs.iter().any(|o| o.vr == v.vr));
    }
    matches!(info.rate, Rate::Periodic(_))
        && v.causality == Causality::Output
        && v.variability == table::Variability::Discrete
}

fn type_text3(t: VarType) -> &'static str {
    match t {
        VarType::Real => "Float64",
        VarType::Integer => "Int32",
        VarType::Boolean => "Boolean",
    }
}

/// One description for an array: its own per-element lines joined, or the template with
/// `{i}` and `{x}` left as the index names.
fn entry_description(v: &Variable) -> String {
    if v.shape == table::Shape::Scalar {
        return v.description();
    }
    if let Some(d) = v.descriptions {
        return d.join("; ");
    }
    v.description.replace("{i}", "i").replace("{x}", "x/y/z")
}

/// The `type` of the kit's annotations (FMI 3.0 §2.4.1: reverse domain notation).
const CLOCK_ANNOTATION: &str = "org.delta-cosim";

/// The clock's timing attributes: `intervalVariability` and, for a constant interval, the
/// exact fraction (FMI 3.0 §2.4.7.5, Table "Overview of Clock types"). A period parameter
/// (a fixed parameter) can change the rate, so that clock is `fixed` with no interval in the
/// XML: the importer asks fmi3GetIntervalFraction in initialisation mode.
fn clock_attributes(info: &ModelInfo) -> Option<String> {
    let Rate::Periodic(p) = info.rate else {
        return None;
    };
    Some(if info.period_parameter.is_some() {
        r#"intervalVariability="fixed" supportsFraction="true""#.to_owned()
    } else {
        format!(
            r#"intervalVariability="constant" intervalDecimal="{}" supportsFraction="true" resolution="{}" intervalCounter="{}""#,
            real_text(p.seconds()),
            p.den,
            p.num
        )
    })
}

/// The value references of the entries `vrs` (scalar vrs of the table) belong to, sorted,
/// without repeats.
fn entry_vrs(entries: &[Entry], vrs: &[u32]) -> Vec<u32> {
    let mut out: Vec<u32> = vrs
        .iter()
        .filter_map(|vr| {
            entries
                .iter()
                .find(|e| e.var.index_of(*vr).is_some())
                .map(|e| e.var.vr)
        })
        .collect();
    out.sort_unstable();
    out.dedup();
    out
}

fn deps_attr(vrs: &[u32]) -> String {
    let list: Vec<String> = vrs.iter().map(u32::to_string).collect();
    format!(r#" dependencies="{}""#, list.join(" "))
}

/// FMI 3.0 §2.4.8: outputs with initial approx/calculated that are not clocked, and every
/// calculated parameter. (Clocked outputs "may" be listed; FMPy's validation says they must
/// not, so they are not: their values in initialisation mode are still readable.)
fn is_initial_unknown(info: &ModelInfo, v: &Variable) -> bool {
    if is_clocked(info, v) {
        return false;
    }
    match v.causality {
        Causality::Output => matches!(v.initial, Some(Initial::Approx | Initial::Calculated)),
        Causality::CalculatedParameter => true,
        _ => false,
    }
}

/// A Scheduled Execution model: positive intervals, distinct clock names, every discrete
/// output in exactly one partition and nothing else in one.
fn check_partitions(info: &ModelInfo, entries: &[Entry]) -> Result<(), String> {
    for (k, p) in info.partitions.iter().enumerate() {
        if p.period.num == 0 || p.period.den == 0 {
            return Err(format!("partition {}: interval must be positive", p.name));
        }
        if info.partitions[..k].iter().any(|q| q.name == p.name)
            || entries.iter().any(|e| e.var.name == p.name)
        {
            return Err(format!("partition {}: the name is taken", p.name));
        }
        for o in p.outputs {
            if !entries
                .iter()
                .any(|e| e.var.vr == o.vr && e.var.name == o.name)
            {
                return Err(format!(
                    "partition {}: {} is not a variable of the table",
                    p.name, o.name
                ));
            }
        }
    }
    for e in entries.iter().filter(|_| info.is_scheduled()) {
        let v = &e.var;
        let n = info
            .partitions
            .iter()
            .filter(|p| p.outputs.iter().any(|o| o.vr == v.vr))
            .count();
        let discrete_output =
            v.causality == Causality::Output && v.variability == table::Variability::Discrete;
        if discrete_output != (n == 1) {
            return Err(format!(
                "variable {}: a discrete output of a model with partitions is in exactly one partition (it is in {n}), and nothing else is",
                v.name
            ));
        }
    }
    Ok(())
}

fn render(model_identifier: &str, info: &ModelInfo, vars: &[Variable]) -> Result<String, String> {
    table::validate(info, vars)?;
    let entries = entries(vars)?;
    let extra = extra(info, vars);
    for (name, added) in [("time", extra.time), ("clock", extra.clock)] {
        if added.is_some() && entries.iter().any(|e| e.var.name == name) {
            return Err(format!(
                "variable {name}: FMI 3.0 adds a variable of this name; rename the table's"
            ));
        }
    }
    check_partitions(info, &entries)?;
    let periodic = matches!(info.rate, Rate::Periodic(_));
    let mut x = String::new();
    let w = &mut x;
    let _ = writeln!(w, r#"<?xml version="1.0" encoding="UTF-8"?>"#);
    let _ = writeln!(
        w,
        r#"<fmiModelDescription fmiVersion="3.0" modelName="{}" instantiationToken="{TOKEN_PLACEHOLDER}" description="{}" generationTool="{GENERATION_TOOL}" variableNamingConvention="structured">"#,
        escape(info.name),
        escape(info.description)
    );
    // Periodic models have event mode (their clock); every model takes any step (lib.rs).
    if !info.is_scheduled() {
        let _ = writeln!(
            w,
            r#"  <CoSimulation modelIdentifier="{}" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUState="true" canSerializeFMUState="true" hasEventMode="{periodic}" providesIntermediateUpdate="false" canReturnEarlyAfterIntermediateUpdate="false"/>"#,
            escape(model_identifier)
        );
    }
    // FMI 3.0 §5: the same binary, the clocks as model partitions (no FMU state in SE).
    if offers_scheduled_execution(info) {
        let _ = writeln!(
            w,
            r#"  <ScheduledExecution modelIdentifier="{}" canGetAndSetFMUState="false" canSerializeFMUState="false"/>"#,
            escape(model_identifier)
        );
    }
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

    let _ = writeln!(w, "  <ModelVariables>");
    if let Some(vr) = extra.time {
        let _ = writeln!(
            w,
            r#"    <Float64 name="time" valueReference="{vr}" description="Simulation time" causality="independent" variability="continuous"/>"#
        );
    }
    for e in &entries {
        let v = &e.var;
        let _ = write!(
            w,
            r#"    <{} name="{}" valueReference="{}""#,
            type_text3(v.ty),
            escape(v.name),
            v.vr
        );
        let description = entry_description(v);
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
        if let Some(clock) = clock_of(info, &extra, v) {
            let _ = write!(w, r#" clocks="{clock}""#);
        }
        if v.start.is_some() {
            let starts: Vec<String> = e
                .elements(vars)
                .iter()
                .filter_map(|el| el.start.map(value_text))
                .collect();
            let _ = write!(w, r#" start="{}""#, starts.join(" "));
        }
        if let Some(u) = v.unit {
            let _ = write!(w, r#" unit="{}""#, escape(u));
        }
        match v.shape {
            table::Shape::Scalar => {
                let _ = writeln!(w, "/>");
            }
            table::Shape::Vector(n) => {
                let _ = writeln!(w, r#"><Dimension start="{n}"/></{}>"#, type_text3(v.ty));
            }
            table::Shape::Matrix(r, c) => {
                let _ = writeln!(
                    w,
                    r#"><Dimension start="{r}"/><Dimension start="{c}"/></{}>"#,
                    type_text3(v.ty)
                );
            }
        }
    }
    if let (Some(vr), Some(attrs)) = (extra.clock, clock_attributes(info)) {
        // A fixed clock names the parameter its interval follows, so that an importer that
        // schedules before loading the binary knows it (read back with
        // fmi3GetIntervalFraction in initialisation mode; docs/fmi3.md).
        let end = match info.period_parameter {
            Some(p) => format!(
                r#"><Annotations><Annotation type="{CLOCK_ANNOTATION}"><Interval parameter="{}"/></Annotation></Annotations></Clock>"#,
                escape(p)
            ),
            None => "/>".to_owned(),
        };
        let _ = writeln!(
            w,
            r#"    <Clock name="clock" valueReference="{vr}" description="The sample clock: each activation is one tick of the model" causality="input" variability="discrete" {attrs} priority="0"{end}"#
        );
    }
    if let Some(first) = extra.partitions {
        for (p, vr) in info.partitions.iter().zip(first..) {
            let _ = writeln!(
                w,
                r#"    <Clock name="{}" valueReference="{vr}" description="{}" causality="input" variability="discrete" intervalVariability="constant" intervalDecimal="{}" supportsFraction="true" resolution="{}" intervalCounter="{}" priority="{}"/>"#,
                escape(p.name),
                escape(p.description),
                real_text(p.period.seconds()),
                p.period.den,
                p.period.num,
                p.priority
            );
        }
    }
    let _ = writeln!(w, "  </ModelVariables>");

    let _ = writeln!(w, "  <ModelStructure>");
    for e in entries
        .iter()
        .filter(|e| e.var.causality == Causality::Output)
    {
        let deps = e
            .var
            .dependency_vrs()
            .map(|vrs| deps_attr(&entry_vrs(&entries, &vrs)))
            .unwrap_or_default();
        let _ = writeln!(w, r#"    <Output valueReference="{}"{deps}/>"#, e.var.vr);
    }
    // As FMI 2.0 (xml.rs): an output's initial value depends on its inputs and on every
    // parameter; no attribute (depends on every known) for an output that declares nothing.
    let parameters: Vec<u32> = entries
        .iter()
        .filter(|e| e.var.causality == Causality::Parameter)
        .map(|e| e.var.vr)
        .collect();
    for e in entries.iter().filter(|e| is_initial_unknown(info, &e.var)) {
        let deps = match (e.var.causality, e.var.dependency_vrs()) {
            (Causality::Output, None) => String::new(),
            (_, vrs) => {
                let mut d = entry_vrs(&entries, &vrs.unwrap_or_default());
                d.extend(&parameters);
                d.sort_unstable();
                deps_attr(&d)
            }
        };
        let _ = writeln!(
            w,
            r#"    <InitialUnknown valueReference="{}"{deps}/>"#,
            e.var.vr
        );
    }
    let _ = writeln!(w, "  </ModelStructure>");
    let _ = writeln!(w, "</fmiModelDescription>");
    Ok(x)
}

/// The instantiationToken: a stable hash of the rendered FMI 3.0 description.
pub fn instantiation_token(
    model_identifier: &str,
    info: &ModelInfo,
    vars: &[Variable],
) -> Result<String, String> {
    render(model_identifier, info, vars).map(|x| guid_of(&x))
}

/// The complete FMI 3.0 modelDescription.xml.
pub fn model_description(
    model_identifier: &str,
    info: &ModelInfo,
    vars: &[Variable],
) -> Result<String, String> {
    let x = render(model_identifier, info, vars)?;
    let token = guid_of(&x);
    Ok(x.replacen(TOKEN_PLACEHOLDER, &token, 1))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::table::Variability;

    const THETA: Variable = Variable::real("theta", 0)
        .vector(3)
        .input()
        .starts(&[0.5, 0.0, -0.5])
        .unit("rad")
        .desc("Joint angle {i}");
    const R: Variable = Variable::real("R", 3).matrix(3, 3).input().start(0.0);
    const THETA_M: Variable = Variable::real("theta_m", 12)
        .vector(3)
        .sampled()
        .depends_elementwise(&THETA)
        .unit("rad");
    const E: Variable = Variable::real("e", 15).output().no_feedthrough();
    const K: Variable = Variable::integer("k", 16).parameter().start_int(2);
    const OK: Variable = Variable::boolean("ok", 17)
        .output()
        .variability(Variability::Discrete)
        .depends_on(&[R]);
    const VARS: &[Variable] = crate::variables![&[THETA, R, THETA_M, E, K, OK]];

    fn line<'a>(xml: &'a str, needle: &str) -> &'a str {
        xml.lines()
            .find(|l| l.contains(needle))
            .unwrap_or_else(|| panic!("no line with {needle} in\n{xml}"))
            .trim()
    }

    #[test]
    fn arrays_are_one_variable_with_dimensions_and_the_first_vr() {
        let info = ModelInfo::periodic("m", "", 1, 120);
        let xml = model_description("m", &info, VARS).unwrap();
        assert_eq!(
            line(&xml, r#"name="theta""#),
            r#"<Float64 name="theta" valueReference="0" description="Joint angle i" causality="input" variability="continuous" start="0.5 0.0 -0.5" unit="rad"><Dimension start="3"/></Float64>"#
        );
        assert_eq!(
            line(&xml, r#"name="R""#),
            r#"<Float64 name="R" valueReference="3" causality="input" variability="continuous" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0"><Dimension start="3"/><Dimension start="3"/></Float64>"#
        );
        // Largest vr 17: time is 18, the clock 19; sampled outputs are clocked.
        assert!(line(&xml, r#"name="time""#).contains(r#"valueReference="18""#));
        assert_eq!(
            line(&xml, "<Clock "),
            r#"<Clock name="clock" valueReference="19" description="The sample clock: each activation is one tick of the model" causality="input" variability="discrete" intervalVariability="constant" intervalDecimal="0.008333333333333333" supportsFraction="true" resolution="120" intervalCounter="1" priority="0"/>"#
        );
        assert!(line(&xml, r#"name="theta_m""#).contains(r#" clocks="19""#));
        assert!(line(&xml, r#"name="ok""#).contains(r#" clocks="19""#));
        assert!(!line(&xml, r#"name="e""#).contains("clocks"));
        assert!(line(&xml, r#"name="k""#).starts_with(r#"<Int32 name="k""#));
        assert!(line(&xml, "<CoSimulation").contains(r#"hasEventMode="true""#));
        // Structure by value reference: elementwise becomes the whole array.
        assert_eq!(
            line(&xml, r#"<Output valueReference="12""#),
            r#"<Output valueReference="12" dependencies="0"/>"#
        );
        assert_eq!(
            line(&xml, r#"<Output valueReference="15""#),
            r#"<Output valueReference="15" dependencies=""/>"#
        );
        // Clocked outputs are no initial unknowns; the others depend on their inputs and
        // every parameter.
        assert_eq!(
            line(&xml, "<InitialUnknown "),
            r#"<InitialUnknown valueReference="15" dependencies="16"/>"#
        );
        assert_eq!(xml.matches("<InitialUnknown ").count(), 1);
        let continuous = model_description("m", &ModelInfo::continuous("m", ""), VARS).unwrap();
        assert_eq!(
            line(&continuous, r#"<InitialUnknown valueReference="17""#),
            r#"<InitialUnknown valueReference="17" dependencies="3 16"/>"#
        );
        assert_eq!(xml.matches("<Output ").count(), 3);
        assert!(!xml.contains("@TOKEN@"));
        assert_eq!(
            extra(&info, VARS),
            Extra {
                time: Some(18),
                clock: Some(19),
                partitions: None,
            }
        );
    }

    #[test]
    fn periods_are_exact_fractions_and_parameters_make_them_fixed() {
        let half_ms = ModelInfo::periodic("m", "", 1, 2000);
        let xml = model_description("m", &half_ms, VARS).unwrap();
        assert!(line(&xml, "<Clock ").contains(
            r#"intervalVariability="constant" intervalDecimal="0.0005" supportsFraction="true" resolution="2000" intervalCounter="1""#
        ));
        const P: Variable = Variable::real("period", 20).parameter().start(0.01);
        const WITH_P: &[Variable] = crate::variables![&[THETA, P]];
        let info = ModelInfo::periodic("m", "", 1, 100).period_parameter("period");
        let xml = model_description("m", &info, WITH_P).unwrap();
        let clock = line(&xml, "<Clock ");
        assert!(clock.contains(
            r#"intervalVariability="fixed" supportsFraction="true" priority="0"><Annotations><Annotation type="org.delta-cosim"><Interval parameter="period"/></Annotation></Annotations></Clock>"#
        ));
        assert!(!clock.contains("intervalDecimal") && !clock.contains("intervalCounter"));
        let continuous = ModelInfo::continuous("m", "");
        let xml = model_description("m", &continuous, VARS).unwrap();
        assert!(!xml.contains("<Clock") && !xml.contains("clocks="));
        assert!(line(&xml, "<CoSimulation").contains(r#"hasEventMode="false""#));
    }

    #[test]
    fn the_token_follows_the_table() {
        let info = ModelInfo::periodic("m", "", 1, 120);
        let a = instantiation_token("m", &info, VARS).unwrap();
        let b = instantiation_token("m", &ModelInfo::periodic("m", "", 1, 100), VARS).unwrap();
        assert_ne!(a, b);
        assert!(model_description("m", &info, VARS).unwrap().contains(&a));
        const CLOCK: Variable = Variable::real("clock", 30).input().start(0.0);
        let e = model_description("m", &info, &[CLOCK]).unwrap_err();
        assert!(e.contains("clock"), "{e}");
    }
}
