//! The variable table: the one source of truth for value references, types, causality,
//! start values, units and feedthrough. modelDescription.xml, the GUID and the HTML page are
//! generated from it (see `xml.rs`), so they cannot drift from the code.

/// Data type of a scalar variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum VarType {
    /// `fmi2Real` (f64).
    Real,
    /// `fmi2Integer` (i32).
    Integer,
    /// `fmi2Boolean` (bool).
    Boolean,
}

/// FMI 2.0 causality.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    /// Set by the user before (or, if tunable, during) the simulation.
    Parameter,
    /// Computed from parameters during initialisation.
    CalculatedParameter,
    /// Set by the master at communication points.
    Input,
    /// Read by the master.
    Output,
    /// Internal, readable for inspection.
    Local,
    /// The independent variable (time).
    Independent,
}

/// FMI 2.0 variability.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    /// Never changes.
    Constant,
    /// Fixed after initialisation.
    Fixed,
    /// Changes only when set between steps (parameters).
    Tunable,
    /// Changes only at communication points.
    Discrete,
    /// May change at any time (Real only).
    Continuous,
}

/// FMI 2.0 `initial` attribute.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Initial {
    /// The start value is used as given.
    Exact,
    /// The start value is a guess, the FMU may change it during initialisation.
    Approx,
    /// Computed by the FMU during initialisation, no start value.
    Calculated,
}

/// A typed value (start values, values passed to [`crate::Values`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Value {
    /// A Real.
    Real(f64),
    /// An Integer.
    Integer(i32),
    /// A Boolean.
    Boolean(bool),
}

impl Value {
    /// The type of this value.
    pub const fn ty(&self) -> VarType {
        match self {
            Value::Real(_) => VarType::Real,
            Value::Integer(_) => VarType::Integer,
            Value::Boolean(_) => VarType::Boolean,
        }
    }
}

/// The shape of a table entry: one scalar, a vector `x[1..n]` or a matrix `R[r x c]`
/// (elements `R[1,1]`, `R[1,2]`, … row-major). The kit expands an array into consecutive
/// scalars (value references `vr`, `vr + 1`, …); every element keeps the shape and its index,
/// so an FMI 3.0 exporter can write the array back as one variable with `<Dimension>`s.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Shape {
    /// One scalar.
    Scalar,
    /// `name[1]` … `name[n]`.
    Vector(u32),
    /// `name[1,1]` … `name[r,c]`, row-major.
    Matrix(u32, u32),
}

impl Shape {
    /// Number of scalar elements.
    pub const fn len(self) -> u32 {
        match self {
            Shape::Scalar => 1,
            Shape::Vector(n) => n,
            Shape::Matrix(r, c) => r * c,
        }
    }
    /// Always false (an entry has at least one element); for clippy's `len` convention.
    pub const fn is_empty(self) -> bool {
        self.len() == 0
    }
}

/// What an output depends on at the same instant (by handle: the table entries themselves).
#[derive(Clone, Copy, Debug)]
pub enum Deps {
    /// Every element of every entry listed (`&[]`: no direct feedthrough).
    On(&'static [Variable]),
    /// Element k of this output depends on element k of the entry (same length).
    Elementwise(&'static Variable),
}

/// One table entry: a scalar, vector or matrix variable. Build it with the `const` builders:
/// `Variable::real("T_c", 0).parameter().start(1.0).unit("s").desc("time constant")`,
/// `Variable::real("theta", 1).vector(3).input().start(0.0).desc("Joint angle {i}")`.
/// The const itself is the handle: `v.real(T_C)`, `v.reals(THETA)`, `.depends_on(&[THETA])`.
#[derive(Clone, Copy, Debug)]
pub struct Variable {
    /// Name (of the array for an array entry: `theta`; the elements print as `theta[1]`).
    pub name: &'static str,
    /// Value reference (of the first element for an array), unique over the whole table.
    pub vr: u32,
    /// Data type.
    pub ty: VarType,
    /// Causality.
    pub causality: Causality,
    /// Variability.
    pub variability: Variability,
    /// `initial`; `None` writes no attribute (required for inputs and independent).
    pub initial: Option<Initial>,
    /// Start value; must have the variable's type.
    pub start: Option<Value>,
    /// Real start value per element of an array (overrides `start` in the expansion).
    pub starts: Option<&'static [f64]>,
    /// Unit name (Real only), declared in UnitDefinitions.
    pub unit: Option<&'static str>,
    /// One-line description; in an array, `{i}` becomes the element number and `{x}` the
    /// axis x, y, z.
    pub description: &'static str,
    /// Per-element descriptions of an array (overrides `description`).
    pub descriptions: Option<&'static [&'static str]>,
    /// Outputs only: the inputs this output depends on at the same instant.
    /// `None` = not declared (depends on every input), `Some(On(&[]))` = no direct feedthrough.
    pub dependencies: Option<Deps>,
    /// Shape of the entry this element belongs to.
    pub shape: Shape,
    /// 0-based element index within the entry (0 for a scalar).
    pub element: u32,
    /// Real inputs of periodic models only: the entry all exactly 0.0 is invalid (a rotation, a duration > 0), so
    /// at the start time, before the master set any element non-zero, it means "not yet
    /// propagated" ([`Variable::zero_is_unset`]).
    pub zero_unset: bool,
}

impl Variable {
    const fn new(name: &'static str, vr: u32, ty: VarType) -> Self {
        Variable {
            name,
            vr,
            ty,
            causality: Causality::Local,
            variability: if matches!(ty, VarType::Real) {
                Variability::Continuous
            } else {
                Variability::Discrete
            },
            initial: None,
            start: None,
            starts: None,
            unit: None,
            description: "",
            descriptions: None,
            dependencies: None,
            shape: Shape::Scalar,
            element: 0,
            zero_unset: false,
        }
    }
    /// A Real variable (local, continuous until a causality builder says otherwise).
    pub const fn real(name: &'static str, vr: u32) -> Self {
        Self::new(name, vr, VarType::Real)
    }
    /// An Integer variable (local, discrete).
    pub const fn integer(name: &'static str, vr: u32) -> Self {
        Self::new(name, vr, VarType::Integer)
    }
    /// A Boolean variable (local, discrete).
    pub const fn boolean(name: &'static str, vr: u32) -> Self {
        Self::new(name, vr, VarType::Boolean)
    }
    /// A vector `name[1..n]`, value references `vr .. vr + n`.
    pub const fn vector(mut self, n: u32) -> Self {
        self.shape = Shape::Vector(n);
        self
    }
    /// A matrix `name[1,1] .. name[rows,cols]`, row-major, value references `vr + cols (i-1) + (j-1)`.
    pub const fn matrix(mut self, rows: u32, cols: u32) -> Self {
        self.shape = Shape::Matrix(rows, cols);
        self
    }
    /// Fixed parameter (set before initialisation only), `initial="exact"`; needs a start.
    pub const fn parameter(mut self) -> Self {
        self.causality = Causality::Parameter;
        self.variability = Variability::Fixed;
        self.initial = Some(Initial::Exact);
        self
    }
    /// Tunable parameter (may also be set between steps), `initial="exact"`; needs a start.
    pub const fn tunable(self) -> Self {
        let mut v = self.parameter();
        v.variability = Variability::Tunable;
        v
    }
    /// Calculated parameter (`initial="calculated"`, fixed), read from the model.
    pub const fn calculated_parameter(mut self) -> Self {
        self.causality = Causality::CalculatedParameter;
        self.variability = Variability::Fixed;
        self.initial = Some(Initial::Calculated);
        self
    }
    /// Input (continuous for Real, discrete otherwise); needs a start.
    pub const fn input(mut self) -> Self {
        self.causality = Causality::Input;
        self.initial = None;
        self
    }
    /// Output, `initial="calculated"` (continuous for Real, discrete otherwise).
    pub const fn output(mut self) -> Self {
        self.causality = Causality::Output;
        self.initial = Some(Initial::Calculated);
        self
    }
    /// Output sampled at communication points: `output()` with discrete variability.
    pub const fn sampled(self) -> Self {
        self.output().variability(Variability::Discrete)
    }
    /// Local variable, `initial="calculated"`.
    pub const fn local(mut self) -> Self {
        self.causality = Causality::Local;
        self.initial = Some(Initial::Calculated);
        self
    }
    /// The independent variable (time); the kit answers its value itself.
    pub const fn independent(mut self) -> Self {
        self.causality = Causality::Independent;
        self.variability = Variability::Continuous;
        self.initial = None;
        self
    }
    /// Override the variability (e.g. `Discrete` for a sampled Real output).
    pub const fn variability(mut self, v: Variability) -> Self {
        self.variability = v;
        self
    }
    /// Override `initial`.
    pub const fn initial(mut self, i: Initial) -> Self {
        self.initial = Some(i);
        self
    }
    /// Real start value (of every element of an array).
    pub const fn start(mut self, v: f64) -> Self {
        self.start = Some(Value::Real(v));
        self
    }
    /// Real start values, one per element of an array.
    pub const fn starts(mut self, v: &'static [f64]) -> Self {
        self.starts = Some(v);
        self.start(v[0])
    }
    /// Integer start value.
    pub const fn start_int(mut self, v: i32) -> Self {
        self.start = Some(Value::Integer(v));
        self
    }
    /// Boolean start value.
    pub const fn start_bool(mut self, v: bool) -> Self {
        self.start = Some(Value::Boolean(v));
        self
    }
    /// Unit (Real only), e.g. `"rad/s"`; must be in [`SI_UNITS`] or the model's extra units.
    pub const fn unit(mut self, u: &'static str) -> Self {
        self.unit = Some(u);
        self
    }
    /// Description (a template for an array: `{i}` element number, `{x}` axis).
    pub const fn desc(mut self, d: &'static str) -> Self {
        self.description = d;
        self
    }
    /// One description per element of an array.
    pub const fn descs(mut self, d: &'static [&'static str]) -> Self {
        self.descriptions = Some(d);
        self
    }
    /// A Real input for which all elements exactly 0.0 (the FMI default a master may set
    /// before it propagates anything) is never valid: a rotation matrix, a duration > 0.
    /// At the start time, before the master has set any element of it non-zero, such a
    /// value is taken as "not yet propagated": fmu-kit holds the tick (the model does not
    /// run it) and the initial outputs, with one warning. At any later tick the model's own
    /// check reports it, as for any other bad input. Periodic models only.
    pub const fn zero_is_unset(mut self) -> Self {
        self.zero_unset = true;
        self
    }
    /// Output depends (at the same instant) on exactly every element of these inputs.
    pub const fn depends_on(mut self, inputs: &'static [Variable]) -> Self {
        self.dependencies = Some(Deps::On(inputs));
        self
    }
    /// Output element k depends on element k of `input` only.
    pub const fn depends_elementwise(mut self, input: &'static Variable) -> Self {
        self.dependencies = Some(Deps::Elementwise(input));
        self
    }
    /// Output is state: no direct feedthrough (`dependencies=""`).
    pub const fn no_feedthrough(self) -> Self {
        self.depends_on(&[])
    }

    /// Number of scalar elements.
    pub const fn len(&self) -> u32 {
        self.shape.len()
    }
    /// Always false; for clippy's `len` convention.
    pub const fn is_empty(&self) -> bool {
        self.shape.is_empty()
    }
    /// Element k (0-based) of this entry, as the kit expands it.
    pub const fn at(&self, k: u32) -> Variable {
        let mut e = *self;
        e.vr = self.vr + k;
        e.element = k;
        if let Some(starts) = self.starts
            && (k as usize) < starts.len()
        {
            e.start = Some(Value::Real(starts[k as usize]));
        }
        e
    }
    /// The 0-based element of this entry whose value reference is `vr`, if any.
    #[inline]
    pub const fn index_of(&self, vr: u32) -> Option<usize> {
        if vr >= self.vr && vr - self.vr < self.len() {
            Some((vr - self.vr) as usize)
        } else {
            None
        }
    }
    /// The value references of the elements.
    pub fn vrs(&self) -> impl Iterator<Item = u32> + use<> {
        self.vr..self.vr + self.len()
    }
    /// Structured name of this element: `theta`, `theta[2]` or `R[1,3]`.
    pub fn name(&self) -> String {
        let k = self.element;
        match self.shape {
            Shape::Scalar => self.name.to_owned(),
            Shape::Vector(_) => format!("{}[{}]", self.name, k + 1),
            Shape::Matrix(_, c) => format!("{}[{},{}]", self.name, k / c + 1, k % c + 1),
        }
    }
    /// Description of this element (the template filled in, or its own line).
    pub fn description(&self) -> String {
        let k = self.element as usize;
        if let Some(d) = self.descriptions {
            return d.get(k).copied().unwrap_or("").to_owned();
        }
        if self.shape == Shape::Scalar {
            return self.description.to_owned();
        }
        let axis = ["x", "y", "z"].get(k).copied().unwrap_or("");
        self.description
            .replace("{i}", &(k + 1).to_string())
            .replace("{x}", axis)
    }
    /// Value references of the inputs this element depends on (`None`: not declared).
    pub fn dependency_vrs(&self) -> Option<Vec<u32>> {
        Some(match self.dependencies? {
            Deps::On(list) => list.iter().flat_map(Variable::vrs).collect(),
            Deps::Elementwise(input) => vec![input.vr + self.element],
        })
    }

    /// Can the importer set this variable at all (parameters and inputs)?
    pub fn is_settable(&self) -> bool {
        matches!(self.causality, Causality::Parameter | Causality::Input)
    }
}

/// The scalars of `entries`, arrays expanded (at run time; tables use [`crate::variables!`]).
pub fn expand_all(entries: &[Variable]) -> Vec<Variable> {
    entries
        .iter()
        .flat_map(|v| (0..v.len()).map(|k| v.at(k)))
        .collect()
}

/// The number of scalars in the entries of `parts` (for [`crate::variables!`]).
#[doc(hidden)]
pub const fn count(parts: &[&[Variable]]) -> usize {
    let (mut n, mut i) = (0, 0);
    while i < parts.len() {
        let mut j = 0;
        while j < parts[i].len() {
            n += parts[i][j].len() as usize;
            j += 1;
        }
        i += 1;
    }
    n
}

/// The `N` scalars of the entries of `parts`, in order, arrays expanded (for [`crate::variables!`]).
#[doc(hidden)]
pub const fn expand<const N: usize>(parts: &[&[Variable]]) -> [Variable; N] {
    assert!(count(parts) == N, "expand: N is not the number of scalars");
    let mut out = [Variable::real("", 0); N];
    let (mut n, mut i) = (0, 0);
    while i < parts.len() {
        let mut j = 0;
        while j < parts[i].len() {
            let v = parts[i][j];
            let mut k = 0;
            while k < v.len() {
                out[n] = v.at(k);
                (n, k) = (n + 1, k + 1);
            }
            j += 1;
        }
        i += 1;
    }
    out
}

/// A unit with its SI base-unit exponents (FMI 2.0 `<Unit><BaseUnit .../></Unit>`).
#[derive(Clone, Copy, Debug)]
pub struct Unit {
    /// Unit name as used in `Variable::unit`.
    pub name: &'static str,
    /// Exponents of kg, m, s, A, K, mol, cd, rad.
    pub exponents: [i8; 8],
    /// value_in_base_units = factor * value + offset.
    pub factor: f64,
    /// See `factor`.
    pub offset: f64,
}

impl Unit {
    /// A unit that is a product of powers of the base units (`[kg, m, s, A, K, mol, cd, rad]`).
    pub const fn si(name: &'static str, exponents: [i8; 8]) -> Self {
        Unit {
            name,
            exponents,
            factor: 1.0,
            offset: 0.0,
        }
    }
    /// A scaled unit (e.g. `deg` = pi/180 rad).
    pub const fn scaled(name: &'static str, exponents: [i8; 8], factor: f64) -> Self {
        Unit {
            name,
            exponents,
            factor,
            offset: 0.0,
        }
    }
}

/// Base-unit names in the order of [`Unit::exponents`].
pub const BASE_UNITS: [&str; 8] = ["kg", "m", "s", "A", "K", "mol", "cd", "rad"];

/// Units every model may use without declaring them.
pub const SI_UNITS: &[Unit] = &[
    Unit::si("1", [0, 0, 0, 0, 0, 0, 0, 0]),
    Unit::si("s", [0, 0, 1, 0, 0, 0, 0, 0]),
    Unit::si("1/s", [0, 0, -1, 0, 0, 0, 0, 0]),
    Unit::si("Hz", [0, 0, -1, 0, 0, 0, 0, 0]),
    Unit::si("m", [0, 1, 0, 0, 0, 0, 0, 0]),
    Unit::si("m/s", [0, 1, -1, 0, 0, 0, 0, 0]),
    Unit::si("m/s2", [0, 1, -2, 0, 0, 0, 0, 0]),
    Unit::si("m/s3", [0, 1, -3, 0, 0, 0, 0, 0]),
    Unit::si("m2", [0, 2, 0, 0, 0, 0, 0, 0]),
    Unit::si("rad", [0, 0, 0, 0, 0, 0, 0, 1]),
    Unit::si("rad/s", [0, 0, -1, 0, 0, 0, 0, 1]),
    Unit::si("rad/s2", [0, 0, -2, 0, 0, 0, 0, 1]),
    Unit::scaled(
        "deg",
        [0, 0, 0, 0, 0, 0, 0, 1],
        std::f64::consts::PI / 180.0,
    ),
    Unit::si("kg", [1, 0, 0, 0, 0, 0, 0, 0]),
    Unit::si("kg.m2", [1, 2, 0, 0, 0, 0, 0, 0]),
    Unit::si("N", [1, 1, -2, 0, 0, 0, 0, 0]),
    Unit::si("N.m", [1, 2, -2, 0, 0, 0, 0, 0]),
    Unit::si("N.m/rad", [1, 2, -2, 0, 0, 0, 0, -1]),
    Unit::si("N.m.s/rad", [1, 2, -1, 0, 0, 0, 0, -1]),
    Unit::si("N/m", [1, 0, -2, 0, 0, 0, 0, 0]),
    Unit::si("N.s/m", [1, 0, -1, 0, 0, 0, 0, 0]),
    Unit::si("kg/m3", [1, -3, 0, 0, 0, 0, 0, 0]),
    Unit::si("px", [0, 0, 0, 0, 0, 0, 0, 0]),
];

/// A communication period as an exact fraction of a second, e.g. `Period::new(1, 120)`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Period {
    /// Numerator (seconds).
    pub num: u64,
    /// Denominator.
    pub den: u64,
}

impl Period {
    /// `num/den` seconds.
    pub const fn new(num: u64, den: u64) -> Self {
        Period { num, den }
    }
    /// The period in seconds (nearest f64).
    pub const fn seconds(&self) -> f64 {
        self.num as f64 / self.den as f64
    }
}

/// How the FMU advances.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Rate {
    /// Any step size (`canHandleVariableCommunicationStepSize="true"`).
    Continuous,
    /// Samples on its own exact clock of this period (DefaultExperiment stepSize = period,
    /// the exact fraction in the vendor annotation); any communication step is accepted.
    Periodic(Period),
}

/// A model partition of a Scheduled Execution FMU (FMI 3.0 §5.1): a time-based periodic input
/// clock of constant interval `num/den` s, the importer's priority for it (0 is the highest;
/// FMI 3.0 §2.4.7.5 `priority`) and the outputs it computes (clocked by it).
#[derive(Clone, Copy, Debug)]
pub struct Partition {
    /// The clock's name, e.g. `joint_clock`.
    pub name: &'static str,
    /// The clock's description.
    pub description: &'static str,
    /// The interval, exactly.
    pub period: Period,
    /// Priority among the clocks (smaller runs first at one instant).
    pub priority: u32,
    /// The outputs this partition computes (table entries, first element of arrays).
    pub outputs: &'static [Variable],
}

impl Partition {
    /// A partition `name` of interval `num/den` s and priority `priority`.
    pub const fn new(
        name: &'static str,
        description: &'static str,
        num: u64,
        den: u64,
        priority: u32,
        outputs: &'static [Variable],
    ) -> Self {
        Partition {
            name,
            description,
            period: Period::new(num, den),
            priority,
            outputs,
        }
    }
}

/// Model-level facts for modelDescription.xml.
#[derive(Clone, Copy, Debug)]
pub struct ModelInfo {
    /// `modelName`.
    pub name: &'static str,
    /// `description`.
    pub description: &'static str,
    /// Continuous or periodic.
    pub rate: Rate,
    /// DefaultExperiment startTime.
    pub start_time: f64,
    /// DefaultExperiment stopTime.
    pub stop_time: f64,
    /// DefaultExperiment stepSize for continuous models (periodic ones use their period).
    pub step_hint: Option<f64>,
    /// Units used by the table that are not in [`SI_UNITS`].
    pub units: &'static [Unit],
    /// The Real parameter (s) that sets the period of a periodic model, if it has one; the
    /// vendor annotation names it so that a master schedules the value actually set.
    pub period_parameter: Option<&'static str>,
    /// FMI 3.0 Scheduled Execution only (no Co-Simulation): the model partitions, run by
    /// [`crate::Model::activate`]. Empty for every other model.
    pub partitions: &'static [Partition],
}

impl ModelInfo {
    /// A continuous-time model (variable communication step size), stop time 10 s.
    pub const fn continuous(name: &'static str, description: &'static str) -> Self {
        ModelInfo {
            name,
            description,
            rate: Rate::Continuous,
            start_time: 0.0,
            stop_time: 10.0,
            step_hint: None,
            units: &[],
            period_parameter: None,
            partitions: &[],
        }
    }
    /// A Scheduled Execution model of these partitions (FMI 3.0 §5), stop time 10 s.
    pub const fn scheduled(
        name: &'static str,
        description: &'static str,
        partitions: &'static [Partition],
    ) -> Self {
        let mut m = Self::continuous(name, description);
        m.partitions = partitions;
        m
    }
    /// Is this a Scheduled Execution model (partitions, no Co-Simulation)?
    pub const fn is_scheduled(&self) -> bool {
        !self.partitions.is_empty()
    }
    /// A periodic model of period `num/den` seconds, stop time 10 s.
    pub const fn periodic(
        name: &'static str,
        description: &'static str,
        num: u64,
        den: u64,
    ) -> Self {
        let mut m = Self::continuous(name, description);
        m.rate = Rate::Periodic(Period::new(num, den));
        m
    }
    /// DefaultExperiment stopTime.
    pub const fn stop_time(mut self, t: f64) -> Self {
        self.stop_time = t;
        self
    }
    /// DefaultExperiment stepSize for a continuous model.
    pub const fn step_hint(mut self, h: f64) -> Self {
        self.step_hint = Some(h);
        self
    }
    /// The period is the Real parameter `name` (s), whose start value is the table's period.
    pub const fn period_parameter(mut self, name: &'static str) -> Self {
        self.period_parameter = Some(name);
        self
    }
    /// Extra units beyond [`SI_UNITS`].
    pub const fn units(mut self, units: &'static [Unit]) -> Self {
        self.units = units;
        self
    }
    /// The period in seconds, if periodic.
    pub const fn period(&self) -> Option<f64> {
        match self.rate {
            Rate::Continuous => None,
            Rate::Periodic(p) => Some(p.seconds()),
        }
    }
    /// Find a unit by name among the model's and the built-in ones.
    pub fn find_unit(&self, name: &str) -> Option<&'static Unit> {
        self.units.iter().chain(SI_UNITS).find(|u| u.name == name)
    }
}

/// Value references are indexed densely, so they must stay below this.
pub const MAX_VR: u32 = 1 << 16;

/// Is `name` a legal FMI 2.0 structured name (`a.b[1,2].c`, `der(x)`)?
fn is_structured_name(name: &str) -> bool {
    if let Some(inner) = name.strip_prefix("der(").and_then(|s| s.strip_suffix(')')) {
        let inner = inner.split_once(',').map_or(inner, |(a, _)| a);
        return is_structured_name(inner);
    }
    !name.is_empty() && name.split('.').all(is_name_part)
}

fn is_name_part(part: &str) -> bool {
    let (ident, index) = match part.find('[') {
        Some(i) => (&part[..i], Some(&part[i..])),
        None => (part, None),
    };
    let mut chars = ident.chars();
    let ident_ok = matches!(chars.next(), Some(c) if c.is_ascii_alphabetic() || c == '_')
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_');
    let index_ok = index.is_none_or(|ix| {
        ix.strip_prefix('[')
            .and_then(|s| s.strip_suffix(']'))
            .is_some_and(|list| {
                list.split(',').all(|n| {
                    let n = n.trim();
                    !n.is_empty() && n.bytes().all(|b| b.is_ascii_digit())
                })
            })
    });
    ident_ok && index_ok
}

/// Check a table against the FMI 2.0 rules (combinations of causality, variability and
/// initial; start values; units; dependencies) and our own (unique names and value references).
pub fn validate(info: &ModelInfo, vars: &[Variable]) -> Result<(), String> {
    use Causality as C;
    use Variability as V;
    if let Rate::Periodic(p) = info.rate
        && (p.num == 0 || p.den == 0)
    {
        return Err(format!("period {}/{} must be positive", p.num, p.den));
    }
    if let Some(name) = info.period_parameter {
        let Rate::Periodic(p) = info.rate else {
            return Err(format!(
                "period parameter {name}: the model is not periodic"
            ));
        };
        let ok = vars.iter().any(|v| {
            v.name() == name
                && v.causality == C::Parameter
                && v.start == Some(Value::Real(p.seconds()))
        });
        if !ok {
            return Err(format!(
                "period parameter {name} must be a Real parameter with start {} s (the period)",
                p.seconds()
            ));
        }
    }
    if !(info.stop_time.is_finite()
        && info.start_time.is_finite()
        && info.stop_time > info.start_time)
    {
        return Err(format!(
            "default experiment needs finite startTime < stopTime, got {} and {}",
            info.start_time, info.stop_time
        ));
    }
    if vars
        .iter()
        .filter(|v| v.zero_unset && v.element == 0)
        .count()
        >= u8::MAX as usize
    {
        return Err(format!("at most {} zero_is_unset inputs", u8::MAX - 1));
    }
    let names: Vec<String> = vars.iter().map(Variable::name).collect();
    for (i, v) in vars.iter().enumerate() {
        let n = &names[i];
        let err = |m: &str| Err(format!("variable {n} (vr {}): {m}", v.vr));
        if !is_structured_name(n) {
            return err("not a legal structured name");
        }
        if names[..i].contains(n) {
            return err("duplicate name");
        }
        if v.vr >= MAX_VR {
            return err(&format!(
                "value references must be < {MAX_VR} (the kit indexes them densely)"
            ));
        }
        if vars[..i].iter().any(|w| w.vr == v.vr) {
            return err("duplicate value reference");
        }
        if v.ty != VarType::Real && v.variability == V::Continuous {
            return err("only Real variables can be continuous");
        }
        if let Some(s) = v.start {
            if s.ty() != v.ty {
                return err("start value has the wrong type");
            }
            if let Value::Real(x) = s
                && !x.is_finite()
            {
                return err("start value must be finite");
            }
        }
        let var_ok = match v.causality {
            C::Parameter | C::CalculatedParameter => matches!(v.variability, V::Fixed | V::Tunable),
            C::Input => matches!(v.variability, V::Discrete | V::Continuous),
            C::Output => matches!(v.variability, V::Constant | V::Discrete | V::Continuous),
            C::Local => true,
            C::Independent => v.variability == V::Continuous && v.ty == VarType::Real,
        };
        if !var_ok {
            return err("illegal combination of causality and variability");
        }
        let init_ok = match (v.causality, v.initial) {
            (C::Parameter, Some(Initial::Exact)) => true,
            (C::CalculatedParameter, Some(Initial::Approx | Initial::Calculated)) => true,
            (C::Input | C::Independent, None) => true,
            (C::Output | C::Local, Some(Initial::Exact)) => true,
            (C::Output | C::Local, Some(_)) => v.variability != V::Constant,
            _ => false,
        };
        if !init_ok {
            return err("illegal combination of causality, variability and initial");
        }
        let needs_start = match v.initial {
            Some(Initial::Exact | Initial::Approx) => true,
            Some(Initial::Calculated) => false,
            None => v.causality == C::Input,
        };
        if needs_start && v.start.is_none() {
            return err("needs a start value");
        }
        if !needs_start && v.start.is_some() {
            return err("must not have a start value (initial is calculated or it is independent)");
        }
        if let Some(u) = v.unit {
            if v.ty != VarType::Real {
                return err("only Real variables can have a unit");
            }
            if info.find_unit(u).is_none() {
                return Err(format!(
                    "variable {n}: unit {u:?} is neither built in nor in ModelInfo::units"
                ));
            }
        }
        if v.starts.is_some_and(|s| s.len() != v.len() as usize) {
            return err("needs one start value per element");
        }
        if v.descriptions.is_some_and(|d| d.len() != v.len() as usize) {
            return err("needs one description per element");
        }
        if v.zero_unset {
            if v.causality != C::Input || v.ty != VarType::Real {
                return err("only Real inputs can be zero_is_unset");
            }
            if info.period().is_none() {
                return err("is zero_is_unset, which holds a tick: the model must be periodic");
            }
            // The tick held at the start runs on the start values: they must not be all zero.
            let entry = vars
                .iter()
                .filter(|w| w.name == v.name && w.shape == v.shape);
            if v.element == 0 && entry.clone().all(|w| w.start == Some(Value::Real(0.0))) {
                return err("is zero_is_unset, so its start values must not all be 0");
            }
        }
        if let Some(deps) = v.dependency_vrs() {
            if v.causality != C::Output {
                return err("only outputs declare dependencies");
            }
            if let Some(Deps::Elementwise(input)) = v.dependencies
                && input.len() != v.len()
            {
                return err("depends elementwise on an input of another length");
            }
            for d in deps {
                if !vars.iter().any(|w| w.vr == d && w.causality == C::Input) {
                    return Err(format!("variable {n}: dependency vr {d} is not an input"));
                }
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn structured_names() {
        for ok in ["x", "theta[1]", "R[1,2]", "a.b[3].c", "der(x)", "_a1"] {
            assert!(is_structured_name(ok), "{ok}");
        }
        for bad in ["", "1x", "x[", "x[a]", "a..b", "x y", "x[]"] {
            assert!(!is_structured_name(bad), "{bad}");
        }
    }

    const THETA: Variable = Variable::real("theta", 4)
        .vector(3)
        .input()
        .starts(&[0.5, 0.0, -0.5])
        .desc("Joint angle {i}, axis {x}");
    const R: Variable = Variable::real("R", 10).matrix(2, 3).input().start(0.0);
    const THETA_M: Variable = Variable::real("theta_m", 20)
        .vector(3)
        .sampled()
        .depends_elementwise(&THETA)
        .descs(&["first", "second", "third"]);
    const E: Variable = Variable::real("e", 30).output().depends_on(&[THETA, R]);
    const ARRAYS: &[Variable] = crate::variables![&[THETA, R], &[THETA_M, E]];

    #[test]
    fn arrays_expand_to_consecutive_scalars_with_todays_names() {
        let names: Vec<String> = ARRAYS.iter().map(Variable::name).collect();
        assert_eq!(
            names,
            [
                "theta[1]",
                "theta[2]",
                "theta[3]",
                "R[1,1]",
                "R[1,2]",
                "R[1,3]",
                "R[2,1]",
                "R[2,2]",
                "R[2,3]",
                "theta_m[1]",
                "theta_m[2]",
                "theta_m[3]",
                "e"
            ]
        );
        let vrs: Vec<u32> = ARRAYS.iter().map(|v| v.vr).collect();
        assert_eq!(vrs, [4, 5, 6, 10, 11, 12, 13, 14, 15, 20, 21, 22, 30]);
        assert!(ARRAYS[..12].iter().all(|v| v.shape != Shape::Scalar));
        assert_eq!(
            (ARRAYS[5].shape, ARRAYS[5].element),
            (Shape::Matrix(2, 3), 2)
        );
        let starts: Vec<_> = ARRAYS[..3].iter().map(|v| v.start).collect();
        assert_eq!(starts, [0.5, 0.0, -0.5].map(|x| Some(Value::Real(x))));
        assert_eq!(ARRAYS[1].description(), "Joint angle 2, axis y");
        assert_eq!(ARRAYS[11].description(), "third");
        assert_eq!(ARRAYS[10].dependency_vrs(), Some(vec![5]));
        assert_eq!(
            ARRAYS[12].dependency_vrs(),
            Some(vec![4, 5, 6, 10, 11, 12, 13, 14, 15])
        );
        assert_eq!(
            (R.index_of(12), R.index_of(16), R.index_of(9)),
            (Some(2), None, None)
        );
        assert_eq!(validate(&ModelInfo::continuous("m", ""), ARRAYS), Ok(()));
    }

    #[test]
    fn read_picks_the_element_of_the_handle_row_major() {
        let r = nalgebra::Matrix2x3::new(1.0, 2.0, 3.0, 4.0, 5.0, 6.0);
        let get = |vr| crate::read!(vr; THETA_M => [7.0, 8.0, 9.0], R => r, E => true);
        assert_eq!(get(21), Some(Value::Real(8.0)));
        assert_eq!(get(13), Some(Value::Real(4.0)));
        assert_eq!(get(30), Some(Value::Boolean(true)));
        assert_eq!(get(31), None);
        let none: Option<f64> = None;
        assert_eq!(crate::read!(30; E => none), None);
    }

    #[test]
    fn rejects_bad_arrays() {
        const SHORT: Variable = Variable::real("s", 40).vector(2).input().start(0.0);
        const ODD: Variable = Variable::real("o", 50)
            .vector(3)
            .sampled()
            .depends_elementwise(&SHORT);
        const FEW: Variable = Variable::real("f", 60)
            .vector(3)
            .input()
            .starts(&[1.0, 2.0]);
        const DESCS: Variable = Variable::real("d", 70)
            .vector(2)
            .input()
            .start(0.0)
            .descs(&["a"]);
        let info = ModelInfo::continuous("m", "");
        for (vars, want) in [
            (&[SHORT, ODD][..], "another length"),
            (&[FEW], "one start value per element"),
            (&[DESCS], "one description per element"),
            (&[THETA_M], "not an input"),
        ] {
            let vars = crate::table::expand_all(vars);
            let e = validate(&info, &vars).unwrap_err();
            assert!(e.contains(want), "{e} should contain {want}");
        }
    }

    #[test]
    fn rejects_bad_tables() {
        let info = ModelInfo::continuous("m", "");
        const NOPE: Variable = Variable::real("nope", 7);
        let cases: &[(&[Variable], &str)] = &[
            (&[Variable::real("p", 0).parameter()], "needs a start"),
            (
                &[Variable::real("y", 0).output().start(1.0)],
                "must not have a start",
            ),
            (
                &[Variable::integer("i", 0)
                    .input()
                    .start_int(0)
                    .variability(Variability::Continuous)],
                "continuous",
            ),
            (
                &[
                    Variable::real("a", 0).input().start(0.0),
                    Variable::real("b", 0).input().start(0.0),
                ],
                "duplicate value reference",
            ),
            (
                &[Variable::real("y", 0).output().depends_on(&[NOPE])],
                "not an input",
            ),
            (&[Variable::real("y", 0).output().unit("furlong")], "unit"),
            (
                &[Variable::real("p", 0)
                    .parameter()
                    .start(1.0)
                    .initial(Initial::Calculated)],
                "illegal",
            ),
            (&[Variable::real("p", 0).input().start(f64::NAN)], "finite"),
        ];
        for (vars, want) in cases {
            let e = validate(&info, vars).unwrap_err();
            assert!(e.contains(want), "{e} should contain {want}");
        }
    }
}
