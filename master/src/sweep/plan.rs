//! A sweep plan (docs/sweeps.md, "The plan file"): parsed from TOML, checked key by key, and
//! expanded into its variants by a pure function, so that every machine (a laptop, each task of
//! a Slurm array) computes the same list in the same order.

use std::fmt;
use std::path::{Path, PathBuf};

use crate::rational::Rational;
use crate::recorder::write_f64;

/// Variants a plan may have at most (a typo in a range should not start 10^12 runs).
pub const MAX_VARIANTS: usize = 1_000_000;

/// A plan that cannot be run: the file, the key and what is wrong (one line, exit 2).
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{}: {key}: {message}", file.display())]
pub struct PlanError {
    /// The plan file.
    pub file: PathBuf,
    /// The key (`parameter[2].range`, `metric[1].signal`, or `toml` for a syntax error).
    pub key: String,
    /// What is wrong.
    pub message: String,
}

/// How one parameter varies.
#[derive(Debug, Clone, PartialEq)]
pub enum Values {
    /// The values as written (already texts for `--param`).
    List(Vec<String>),
    /// `n` random draws per grid point, one per sample.
    Random(Distribution),
}

/// A named distribution to draw from (docs/sweeps.md, "Random samples").
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Distribution {
    /// Uniform on [low, high).
    Uniform {
        /// Lower bound.
        low: f64,
        /// Upper bound (exclusive).
        high: f64,
    },
    /// Gaussian.
    Normal {
        /// Mean.
        mean: f64,
        /// Standard deviation (> 0).
        sigma: f64,
    },
    /// Integers uniform on low..=high.
    Integer {
        /// Lowest value.
        low: i64,
        /// Highest value (inclusive).
        high: i64,
    },
}

/// One varied parameter: `component.variable` and its values.
#[derive(Debug, Clone, PartialEq)]
pub struct Parameter {
    /// `component.variable`.
    pub name: String,
    /// Its values.
    pub values: Values,
}

/// What a metric computes over the samples at `t >= after`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MetricKind {
    /// Root mean square.
    Rms,
    /// Largest value.
    Max,
    /// Smallest value.
    Min,
    /// Largest absolute value.
    MaxAbs,
    /// Mean.
    Mean,
    /// The value at the last sample (the stop time).
    Final,
    /// Seconds the signal is above `threshold` (each sample holds until the next).
    TimeAbove,
}

impl MetricKind {
    const NAMES: [(&'static str, MetricKind); 7] = [
        ("rms", MetricKind::Rms),
        ("max", MetricKind::Max),
        ("min", MetricKind::Min),
        ("max_abs", MetricKind::MaxAbs),
        ("mean", MetricKind::Mean),
        ("final", MetricKind::Final),
        ("time_above", MetricKind::TimeAbove),
    ];
}

/// The derived signal of the robotenis camera-frame tracking error (docs/sweeps.md):
/// |e|, e = p* - R_CW (p_ball - (P + offset)), physics.md §6.3.
pub const TRACKING_ERROR: &str = "tracking_error";

/// The recorded signals [`TRACKING_ERROR`] is computed from.
pub const TRACKING_INPUTS: [&str; 6] = [
    "delta.P[1]",
    "delta.P[2]",
    "delta.P[3]",
    "ball.p[1]",
    "ball.p[2]",
    "ball.p[3]",
];

/// One summary metric of every run.
#[derive(Debug, Clone, PartialEq)]
pub struct Metric {
    /// Its column name in the table.
    pub name: String,
    /// What it computes.
    pub kind: MetricKind,
    /// `component.variable`, or [`TRACKING_ERROR`].
    pub signal: String,
    /// Only samples at t >= after count, s.
    pub after: f64,
    /// For [`MetricKind::TimeAbove`].
    pub threshold: f64,
}

/// A parsed plan.
#[derive(Debug, Clone, PartialEq)]
pub struct Plan {
    /// The plan file.
    pub file: PathBuf,
    /// The system, resolved against the plan's folder.
    pub system: PathBuf,
    /// Stop time, s.
    pub stop: Rational,
    /// Output interval, s (`None`: mrsim's default).
    pub output_interval: Option<Rational>,
    /// Parameters set in every variant, `(component.variable, value)`.
    pub fixed: Vec<(String, String)>,
    /// The varied parameters: the list ones form a grid (first outermost), the random ones
    /// are drawn `samples` times per grid point.
    pub parameters: Vec<Parameter>,
    /// Random draws per grid point (1 when no parameter is random).
    pub samples: usize,
    /// Seed of the draws.
    pub seed: u64,
    /// The metrics.
    pub metrics: Vec<Metric>,
}

/// One run of the plan: its index and one value text per parameter, in plan order.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Variant {
    /// 0-based, the row of the table.
    pub index: usize,
    /// The values, as given to `--param`.
    pub values: Vec<String>,
}

struct Ctx<'a> {
    file: &'a Path,
}

impl Ctx<'_> {
    fn err(&self, key: impl fmt::Display, message: impl fmt::Display) -> PlanError {
        PlanError {
            file: self.file.to_path_buf(),
            key: key.to_string(),
            message: message.to_string(),
        }
    }

    fn table<'t>(&self, v: &'t toml::Value, key: &str) -> Result<&'t toml::Table, PlanError> {
        v.as_table()
            .ok_or_else(|| self.err(key, format!("expected a table, found {}", v.type_str())))
    }

    fn string<'t>(&self, t: &'t toml::Table, key: &str, at: &str) -> Result<&'t str, PlanError> {
        match t.get(key) {
            Some(toml::Value::String(s)) => Ok(s),
            Some(v) => Err(self.err(
                join(at, key),
                format!("expected a string, found {}", v.type_str()),
            )),
            None => Err(self.err(join(at, key), "missing")),
        }
    }

    fn number(&self, v: &toml::Value, key: &str) -> Result<f64, PlanError> {
        let x = match v {
            toml::Value::Integer(i) => *i as f64,
            toml::Value::Float(x) => *x,
            v => {
                return Err(self.err(key, format!("expected a number, found {}", v.type_str())));
            }
        };
        if x.is_finite() {
            Ok(x)
        } else {
            Err(self.err(key, "must be finite"))
        }
    }

    fn time(&self, v: &toml::Value, key: &str) -> Result<Rational, PlanError> {
        let text = match v {
            toml::Value::String(s) => s.clone(),
            toml::Value::Integer(i) => i.to_string(),
            toml::Value::Float(x) => float_text(*x),
            v => {
                return Err(self.err(
                    key,
                    format!(
                        "expected a time (`3`, `0.5`, \"1/120\"), found {}",
                        v.type_str()
                    ),
                ));
            }
        };
        Rational::parse(&text).map_err(|e| self.err(key, e))
    }

    fn known(&self, t: &toml::Table, at: &str, keys: &[&str]) -> Result<(), PlanError> {
        match t.keys().find(|k| !keys.contains(&k.as_str())) {
            Some(k) => Err(self.err(
                join(at, k),
                format!("unknown key (expected one of {})", keys.join(", ")),
            )),
            None => Ok(()),
        }
    }
}

fn join(at: &str, key: &str) -> String {
    if at.is_empty() {
        key.to_string()
    } else {
        format!("{at}.{key}")
    }
}

/// `x` as mrsim writes floats (shortest text that reads back to the same bits).
pub fn float_text(x: f64) -> String {
    let mut s = String::new();
    write_f64(&mut s, x);
    s
}

/// A TOML value as a `--param` value text.
fn value_text(ctx: &Ctx, v: &toml::Value, key: &str) -> Result<String, PlanError> {
    match v {
        toml::Value::Integer(i) => Ok(i.to_string()),
        toml::Value::Float(x) if x.is_finite() => Ok(float_text(*x)),
        toml::Value::Float(_) => Err(ctx.err(key, "must be finite")),
        toml::Value::Boolean(b) => Ok(b.to_string()),
        toml::Value::String(s) => Ok(s.clone()),
        v => Err(ctx.err(
            key,
            format!(
                "expected a number, boolean or string, found {}",
                v.type_str()
            ),
        )),
    }
}

/// The line (1-based) of byte `offset` in `text`.
fn line_of(text: &str, offset: usize) -> usize {
    text[..offset.min(text.len())].matches('\n').count() + 1
}

/// Parses plan `text` read from `file`; the system path is resolved against `file`'s folder.
pub fn parse(file: &Path, text: &str) -> Result<Plan, PlanError> {
    let ctx = Ctx { file };
    let root: toml::Table = text.parse().map_err(|e: toml::de::Error| {
        let line = e.span().map_or(0, |s| line_of(text, s.start));
        let first = e
            .message()
            .lines()
            .next()
            .unwrap_or("syntax error")
            .to_string();
        ctx.err(format!("line {line}"), format!("not TOML: {first}"))
    })?;
    ctx.known(
        &root,
        "",
        &[
            "system",
            "stop",
            "output_interval",
            "seed",
            "samples",
            "fixed",
            "parameter",
            "metric",
        ],
    )?;
    let system = ctx.string(&root, "system", "")?;
    let dir = file.parent().unwrap_or(Path::new(""));
    let system = dir.join(system);
    let stop = match root.get("stop") {
        Some(v) => ctx.time(v, "stop")?,
        None => return Err(ctx.err("stop", "missing (the stop time of every run, s)")),
    };
    if stop <= Rational::integer(0) {
        return Err(ctx.err("stop", format!("{stop} s is not positive")));
    }
    let output_interval = match root.get("output_interval") {
        Some(v) => {
            let i = ctx.time(v, "output_interval")?;
            if i <= Rational::integer(0) {
                return Err(ctx.err("output_interval", format!("{i} s is not positive")));
            }
            Some(i)
        }
        None => None,
    };
    let seed = match root.get("seed") {
        Some(toml::Value::Integer(s)) if *s >= 0 => *s as u64,
        Some(v) => {
            return Err(ctx.err(
                "seed",
                format!("expected an integer >= 0, found {}", v.type_str()),
            ));
        }
        None => 0,
    };
    let mut fixed = Vec::new();
    if let Some(v) = root.get("fixed") {
        for (name, value) in ctx.table(v, "fixed")? {
            let key = format!("fixed.\"{name}\"");
            check_name(&ctx, name, &key)?;
            fixed.push((name.clone(), value_text(&ctx, value, &key)?));
        }
    }
    let mut parameters = Vec::new();
    if let Some(v) = root.get("parameter") {
        let list = v.as_array().ok_or_else(|| {
            ctx.err(
                "parameter",
                "expected [[parameter]] tables (name = ..., values/range/distribution = ...)",
            )
        })?;
        for (i, p) in list.iter().enumerate() {
            let at = format!("parameter[{}]", i + 1);
            let p = parameter(&ctx, ctx.table(p, &at)?, &at)?;
            if parameters.iter().any(|q: &Parameter| q.name == p.name)
                || fixed.iter().any(|(n, _)| *n == p.name)
            {
                return Err(ctx.err(join(&at, "name"), format!("`{}` is given twice", p.name)));
            }
            parameters.push(p);
        }
    }
    let random = parameters
        .iter()
        .any(|p| matches!(p.values, Values::Random(_)));
    let samples = match (root.get("samples"), random) {
        (Some(toml::Value::Integer(n)), true) if *n >= 1 => *n as usize,
        (Some(v), true) => {
            return Err(ctx.err(
                "samples",
                format!("expected an integer >= 1 (random draws per grid point), found {v:?}"),
            ));
        }
        (None, true) => {
            return Err(ctx.err(
                "samples",
                "missing: a parameter has a distribution, so give the number of draws",
            ));
        }
        (Some(_), false) => {
            return Err(ctx.err(
                "samples",
                "no parameter has a distribution to draw samples from",
            ));
        }
        (None, false) => 1,
    };
    let mut metrics = Vec::new();
    if let Some(v) = root.get("metric") {
        let list = v
            .as_array()
            .ok_or_else(|| ctx.err("metric", "expected [[metric]] tables"))?;
        for (i, m) in list.iter().enumerate() {
            let at = format!("metric[{}]", i + 1);
            let m = metric(&ctx, ctx.table(m, &at)?, &at, stop)?;
            if metrics.iter().any(|q: &Metric| q.name == m.name)
                || parameters.iter().any(|p| p.name == m.name)
            {
                return Err(ctx.err(
                    join(&at, "name"),
                    format!("column `{}` is given twice", m.name),
                ));
            }
            metrics.push(m);
        }
    }
    if metrics.is_empty() {
        return Err(ctx.err("metric", "missing: give at least one [[metric]]"));
    }
    let plan = Plan {
        file: file.to_path_buf(),
        system,
        stop,
        output_interval,
        fixed,
        parameters,
        samples,
        seed,
        metrics,
    };
    let n = variant_count(&plan);
    if n.is_none_or(|n| n > MAX_VARIANTS) {
        return Err(ctx.err(
            "parameter",
            format!("the plan has more than {MAX_VARIANTS} variants"),
        ));
    }
    Ok(plan)
}

fn check_name(ctx: &Ctx, name: &str, key: &str) -> Result<(), PlanError> {
    match name.split_once('.') {
        Some((c, v)) if !c.is_empty() && !v.is_empty() => Ok(()),
        _ => Err(ctx.err(key, format!("`{name}` is not component.variable"))),
    }
}

fn parameter(ctx: &Ctx, t: &toml::Table, at: &str) -> Result<Parameter, PlanError> {
    ctx.known(t, at, &["name", "values", "range", "distribution"])?;
    let name = ctx.string(t, "name", at)?.to_string();
    check_name(ctx, &name, &join(at, "name"))?;
    let given: Vec<&str> = ["values", "range", "distribution"]
        .into_iter()
        .filter(|k| t.contains_key(*k))
        .collect();
    if given.len() != 1 {
        return Err(ctx.err(
            at,
            format!(
                "`{name}`: give exactly one of values, range, distribution (given: {})",
                if given.is_empty() {
                    "none".to_string()
                } else {
                    given.join(", ")
                }
            ),
        ));
    }
    let values = match given[0] {
        "values" => {
            let key = join(at, "values");
            let list = t["values"]
                .as_array()
                .ok_or_else(|| ctx.err(&key, "expected a list: values = [1, 2, 3]"))?;
            if list.is_empty() {
                return Err(ctx.err(&key, "empty list"));
            }
            // Integers and floats are both numbers; anything else must not mix.
            let kind = |v: &toml::Value| match v {
                toml::Value::Integer(_) | toml::Value::Float(_) => "number",
                v => v.type_str(),
            };
            if let Some(v) = list.iter().find(|v| kind(v) != kind(&list[0])) {
                return Err(ctx.err(
                    &key,
                    format!(
                        "mixed types ({} and {}): write every value of one type",
                        list[0].type_str(),
                        v.type_str()
                    ),
                ));
            }
            Values::List(
                list.iter()
                    .map(|v| value_text(ctx, v, &key))
                    .collect::<Result<_, _>>()?,
            )
        }
        "range" => Values::List(range(ctx, &t["range"], &join(at, "range"))?),
        _ => Values::Random(distribution(
            ctx,
            &t["distribution"],
            &join(at, "distribution"),
        )?),
    };
    Ok(Parameter { name, values })
}

/// `range = { from, to, step }` (inclusive; integers when all three are) or
/// `{ from, to, count }` (count points evenly spaced, both ends included).
fn range(ctx: &Ctx, v: &toml::Value, key: &str) -> Result<Vec<String>, PlanError> {
    let t = ctx.table(v, key)?;
    ctx.known(t, key, &["from", "to", "step", "count"])?;
    let get = |k: &str| {
        t.get(k)
            .ok_or_else(|| ctx.err(join(key, k), "missing"))
            .and_then(|v| ctx.number(v, &join(key, k)).map(|x| (v, x)))
    };
    let ((fv, from), (tv, to)) = (get("from")?, get("to")?);
    match (t.get("step"), t.get("count")) {
        (Some(_), Some(_)) => Err(ctx.err(key, "give step or count, not both")),
        (None, Some(c)) => {
            let count = match c {
                toml::Value::Integer(n) if *n >= 1 => *n as usize,
                _ => {
                    return Err(ctx.err(join(key, "count"), "expected an integer >= 1"));
                }
            };
            if count > MAX_VARIANTS {
                return Err(ctx.err(join(key, "count"), "too many points"));
            }
            if count == 1 && from != to {
                return Err(ctx.err(join(key, "count"), "count = 1 needs from = to (one point)"));
            }
            if from > to {
                return Err(ctx.err(key, format!("empty range: from {from} > to {to}")));
            }
            Ok((0..count)
                .map(|k| {
                    if count == 1 {
                        float_text(from)
                    } else {
                        // From the ends, not accumulated: the last point is `to` exactly.
                        let s = k as f64 / (count - 1) as f64;
                        float_text(if k + 1 == count {
                            to
                        } else {
                            from + (to - from) * s
                        })
                    }
                })
                .collect())
        }
        (step, None) => {
            let (sv, step) = match step {
                Some(s) => (Some(s), ctx.number(s, &join(key, "step"))?),
                None => (None, 1.0),
            };
            if step <= 0.0 {
                return Err(ctx.err(join(key, "step"), format!("{step} is not positive")));
            }
            if from > to {
                return Err(ctx.err(key, format!("empty range: from {from} > to {to}")));
            }
            let ints = [Some(fv), Some(tv), sv.or(Some(&toml::Value::Integer(1)))]
                .iter()
                .all(|v| matches!(v, Some(toml::Value::Integer(_))));
            let n = ((to - from) / step * (1.0 + 1e-12)).floor() + 1.0;
            if n > MAX_VARIANTS as f64 {
                return Err(ctx.err(key, "too many points"));
            }
            let n = n as usize;
            Ok((0..n)
                .map(|k| {
                    if ints {
                        (from as i64 + k as i64 * step as i64).to_string()
                    } else {
                        float_text(from + k as f64 * step)
                    }
                })
                .collect())
        }
    }
}

/// `distribution = { uniform = [low, high] }`, `{ normal = [mean, sigma] }` or
/// `{ integer = [low, high] }`.
fn distribution(ctx: &Ctx, v: &toml::Value, key: &str) -> Result<Distribution, PlanError> {
    const HINT: &str = "expected { uniform = [low, high] }, { normal = [mean, sigma] } or { integer = [low, high] }";
    let t = ctx.table(v, key).map_err(|e| ctx.err(&e.key, HINT))?;
    if t.len() != 1 {
        return Err(ctx.err(key, HINT));
    }
    let (name, args) = t.iter().next().ok_or_else(|| ctx.err(key, HINT))?;
    let at = join(key, name);
    let args = args
        .as_array()
        .filter(|a| a.len() == 2)
        .ok_or_else(|| ctx.err(&at, "expected two numbers: [a, b]"))?;
    let (a, b) = (ctx.number(&args[0], &at)?, ctx.number(&args[1], &at)?);
    match name.as_str() {
        "uniform" if a < b => Ok(Distribution::Uniform { low: a, high: b }),
        "uniform" => Err(ctx.err(&at, format!("low {a} must be below high {b}"))),
        "normal" if b > 0.0 => Ok(Distribution::Normal { mean: a, sigma: b }),
        "normal" => Err(ctx.err(&at, format!("sigma {b} must be positive"))),
        "integer" => match (&args[0], &args[1]) {
            (toml::Value::Integer(l), toml::Value::Integer(h)) if l <= h => {
                Ok(Distribution::Integer { low: *l, high: *h })
            }
            _ => Err(ctx.err(&at, "expected two integers low <= high")),
        },
        other => Err(ctx.err(
            key,
            format!("unknown distribution `{other}` (uniform, normal, integer)"),
        )),
    }
}

fn metric(ctx: &Ctx, t: &toml::Table, at: &str, stop: Rational) -> Result<Metric, PlanError> {
    ctx.known(t, at, &["name", "kind", "signal", "after", "threshold"])?;
    let name = ctx.string(t, "name", at)?.to_string();
    if name.is_empty() || name == "index" || name == "status" || name == "exit" || name == "error" {
        return Err(ctx.err(
            join(at, "name"),
            format!("`{name}` is not a free column name"),
        ));
    }
    let kind_text = ctx.string(t, "kind", at)?;
    let kind = MetricKind::NAMES
        .iter()
        .find(|(n, _)| *n == kind_text)
        .map(|(_, k)| *k)
        .ok_or_else(|| {
            let names: Vec<&str> = MetricKind::NAMES.iter().map(|(n, _)| *n).collect();
            ctx.err(
                join(at, "kind"),
                format!("unknown kind `{kind_text}` ({})", names.join(", ")),
            )
        })?;
    let signal = ctx.string(t, "signal", at)?.to_string();
    if signal != TRACKING_ERROR {
        check_name(ctx, &signal, &join(at, "signal"))?;
        if signal.contains('*') {
            return Err(ctx.err(join(at, "signal"), "one signal, not a glob"));
        }
    }
    let after = match t.get("after") {
        Some(v) => ctx.number(v, &join(at, "after"))?,
        None => 0.0,
    };
    if after >= stop.to_f64() {
        return Err(ctx.err(
            join(at, "after"),
            format!("{after} s is not before the stop time {stop} s"),
        ));
    }
    let threshold = match (t.get("threshold"), kind) {
        (Some(v), MetricKind::TimeAbove) => ctx.number(v, &join(at, "threshold"))?,
        (None, MetricKind::TimeAbove) => {
            return Err(ctx.err(join(at, "threshold"), "missing (time_above needs one)"));
        }
        (Some(_), _) => {
            return Err(ctx.err(join(at, "threshold"), "only time_above takes a threshold"));
        }
        (None, _) => 0.0,
    };
    Ok(Metric {
        name,
        kind,
        signal,
        after,
        threshold,
    })
}

/// How many variants `plan` has (`None` on overflow).
pub fn variant_count(plan: &Plan) -> Option<usize> {
    plan.parameters
        .iter()
        .filter_map(|p| match &p.values {
            Values::List(v) => Some(v.len()),
            Values::Random(_) => None,
        })
        .try_fold(plan.samples, usize::checked_mul)
}

/// SplitMix64 (Steele, Lea, Flood 2014): a tiny generator whose output is defined by integer
/// arithmetic only, so the draws are the same on every machine.
#[derive(Debug, Clone)]
pub struct SplitMix64(u64);

impl SplitMix64 {
    /// A generator seeded with `seed`.
    pub fn new(seed: u64) -> Self {
        Self(seed)
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform on [0, 1): the top 53 bits.
    pub fn next_f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }
}

/// ln x for x > 0 from + - * / only (IEEE 754 makes those exact-rounded everywhere; the
/// platform's `ln` is not): x = m 2^e with m in [sqrt(1/2), sqrt(2)), ln m = 2 atanh(s),
/// s = (m - 1)/(m + 1), |s| < 0.172, summed to s^41.
pub fn portable_ln(x: f64) -> f64 {
    debug_assert!(x > 0.0 && x.is_finite());
    let bits = x.to_bits();
    let (mut m, mut e) = if bits >> 52 == 0 {
        // Subnormal: scale into the normal range first.
        let y = x * (1u64 << 54) as f64;
        let b = y.to_bits();
        (
            f64::from_bits((b & 0x000F_FFFF_FFFF_FFFF) | 0x3FF0_0000_0000_0000),
            ((b >> 52) as i64) - 1023 - 54,
        )
    } else {
        (
            f64::from_bits((bits & 0x000F_FFFF_FFFF_FFFF) | 0x3FF0_0000_0000_0000),
            ((bits >> 52) as i64) - 1023,
        )
    };
    if m > std::f64::consts::SQRT_2 {
        m /= 2.0;
        e += 1;
    }
    let s = (m - 1.0) / (m + 1.0);
    let s2 = s * s;
    let (mut term, mut sum) = (s, 0.0);
    for k in 0..21 {
        sum += term / (2 * k + 1) as f64;
        term *= s2;
    }
    2.0 * sum + e as f64 * std::f64::consts::LN_2
}

impl Distribution {
    /// One draw. Normal: Marsaglia's polar method, which needs only ln and sqrt (sqrt is
    /// correctly rounded by IEEE 754; ln is [`portable_ln`]).
    pub fn draw(&self, rng: &mut SplitMix64) -> String {
        match *self {
            Distribution::Uniform { low, high } => float_text(low + (high - low) * rng.next_f64()),
            Distribution::Normal { mean, sigma } => loop {
                let u = 2.0 * rng.next_f64() - 1.0;
                let v = 2.0 * rng.next_f64() - 1.0;
                let s = u * u + v * v;
                if s > 0.0 && s < 1.0 {
                    let z = u * (-2.0 * portable_ln(s) / s).sqrt();
                    break float_text(mean + sigma * z);
                }
            },
            Distribution::Integer { low, high } => {
                let span = (high as i128 - low as i128 + 1) as u128;
                // Rejection keeps it unbiased.
                let zone = (u64::MAX as u128 + 1) / span * span;
                loop {
                    let r = rng.next_u64() as u128;
                    if r < zone {
                        break (low as i128 + (r % span) as i128).to_string();
                    }
                }
            }
        }
    }
}

/// Every variant of `plan`, in index order: the list parameters form a grid (the first
/// parameter outermost, the last varying fastest); each grid point is repeated `samples` times,
/// and the random parameters are drawn from one SplitMix64 stream seeded with `plan.seed`,
/// variant by variant and, within one, parameter by parameter in plan order. Pure: the same
/// plan gives the same list on every machine.
pub fn expand(plan: &Plan) -> Vec<Variant> {
    let n = variant_count(plan).unwrap_or(0);
    let mut rng = SplitMix64::new(plan.seed);
    let mut out = Vec::with_capacity(n);
    for index in 0..n {
        let mut rest = index / plan.samples;
        // Mixed radix, last list parameter fastest.
        let mut digits = vec![0usize; plan.parameters.len()];
        for (d, p) in digits.iter_mut().zip(&plan.parameters).rev() {
            if let Values::List(v) = &p.values {
                *d = rest % v.len();
                rest /= v.len();
            }
        }
        let values = plan
            .parameters
            .iter()
            .zip(&digits)
            .map(|(p, &d)| match &p.values {
                Values::List(v) => v[d].clone(),
                Values::Random(dist) => dist.draw(&mut rng),
            })
            .collect();
        out.push(Variant { index, values });
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn plan(text: &str) -> Result<Plan, PlanError> {
        parse(Path::new("dir/plan.toml"), text)
    }

    const METRIC: &str = "[[metric]]\nname = \"m\"\nkind = \"rms\"\nsignal = \"a.y\"\n";

    fn err(text: &str) -> String {
        plan(&format!("{text}\n{METRIC}")).unwrap_err().to_string()
    }

    #[test]
    fn a_grid_of_a_list_and_ranges_in_order() {
        let p = plan(&format!(
            "system = \"s.ssd\"\nstop = \"1/2\"\n[fixed]\n\"a.k\" = true\n\
             [[parameter]]\nname = \"a.T_c\"\nvalues = [0.5, 1]\n\
             [[parameter]]\nname = \"b.n\"\nrange = {{ from = 1, to = 3 }}\n{METRIC}"
        ))
        .unwrap();
        assert_eq!(p.system, Path::new("dir/s.ssd"));
        assert_eq!(p.stop, Rational::parse("1/2").unwrap());
        assert_eq!(p.fixed, vec![("a.k".to_string(), "true".to_string())]);
        let v = expand(&p);
        assert_eq!(v.len(), 6);
        let got: Vec<Vec<&str>> = v
            .iter()
            .map(|v| v.values.iter().map(String::as_str).collect())
            .collect();
        assert_eq!(
            got,
            [
                ["0.5", "1"],
                ["0.5", "2"],
                ["0.5", "3"],
                ["1", "1"],
                ["1", "2"],
                ["1", "3"]
            ]
        );
        assert!(v.iter().enumerate().all(|(i, v)| v.index == i));
    }

    #[test]
    fn float_ranges_by_step_and_count_end_exactly() {
        let p = plan(&format!(
            "system = \"s.ssd\"\nstop = 1\n\
             [[parameter]]\nname = \"a.x\"\nrange = {{ from = 0.1, to = 0.3, step = 0.1 }}\n\
             [[parameter]]\nname = \"a.z\"\nrange = {{ from = 0, to = 1, count = 5 }}\n{METRIC}"
        ))
        .unwrap();
        let Values::List(x) = &p.parameters[0].values else {
            panic!()
        };
        // 0.1 + 2 * 0.1 is 0.30000000000000004: computed from the start, not accumulated.
        assert_eq!(x, &["0.1", "0.2", "0.30000000000000004"]);
        let Values::List(z) = &p.parameters[1].values else {
            panic!()
        };
        assert_eq!(z, &["0", "0.25", "0.5", "0.75", "1"]);
    }

    #[test]
    fn random_samples_are_fixed_by_the_seed_and_follow_their_distributions() {
        let text = |seed: u64| {
            format!(
                "system = \"s.ssd\"\nstop = 1\nseed = {seed}\nsamples = 2000\n\
                 [[parameter]]\nname = \"a.g\"\nvalues = [1, 2]\n\
                 [[parameter]]\nname = \"a.u\"\ndistribution = {{ uniform = [2, 4] }}\n\
                 [[parameter]]\nname = \"a.n\"\ndistribution = {{ normal = [1, 0.5] }}\n\
                 [[parameter]]\nname = \"a.s\"\ndistribution = {{ integer = [1, 16] }}\n{METRIC}"
            )
        };
        let a = expand(&plan(&text(7)).unwrap());
        assert_eq!(a, expand(&plan(&text(7)).unwrap()));
        assert_ne!(a, expand(&plan(&text(8)).unwrap()));
        assert_eq!(a.len(), 4000);
        // The grid point is outermost: the first 2000 have a.g = 1.
        assert!(a[..2000].iter().all(|v| v.values[0] == "1"));
        assert!(a[2000..].iter().all(|v| v.values[0] == "2"));
        let col = |j: usize| -> Vec<f64> {
            a.iter()
                .map(|v| v.values[j].parse::<f64>().unwrap())
                .collect()
        };
        let mean = |x: &[f64]| x.iter().sum::<f64>() / x.len() as f64;
        let (u, n, s) = (col(1), col(2), col(3));
        assert!(u.iter().all(|&x| (2.0..4.0).contains(&x)));
        assert!((mean(&u) - 3.0).abs() < 0.05, "{}", mean(&u));
        let m = mean(&n);
        let sd = (n.iter().map(|x| (x - m).powi(2)).sum::<f64>() / n.len() as f64).sqrt();
        assert!(
            (m - 1.0).abs() < 0.03 && (sd - 0.5).abs() < 0.03,
            "{m} {sd}"
        );
        assert!(
            s.iter()
                .all(|&x| x.fract() == 0.0 && (1.0..=16.0).contains(&x))
        );
        assert!((1..=16).all(|k| s.contains(&(k as f64))));
        // The first draws of seed 7 are pinned: any change to the generator shows here.
        // (Checked against an independent Python SplitMix64 with the platform's ln.)
        assert_eq!(
            a[0].values[1..],
            ["2.7796594967825428", "2.1157963520710954", "2"]
        );
    }

    #[test]
    fn portable_ln_matches_the_platform_to_an_ulp() {
        for x in [
            1e-300, 1e-10, 0.001, 0.3, 0.5, 0.7, 1.0, 1.5, 2.0, 10.0, 1e300, 5e-324,
        ] {
            let (a, b) = (portable_ln(x), x.ln());
            assert!(
                (a - b).abs() <= 2.0 * f64::EPSILON * b.abs().max(1.0),
                "{x}: {a} {b}"
            );
        }
        assert_eq!(portable_ln(1.0), 0.0);
    }

    #[test]
    fn bad_plans_name_the_file_and_the_key() {
        let base = "system = \"s.ssd\"\nstop = 1\n";
        let cases = [
            (
                format!("{base}[[parameter]]\nname = \"a.x\"\nrange = {{ from = 3, to = 1 }}"),
                "dir/plan.toml: parameter[1].range: empty range: from 3 > to 1",
            ),
            (
                format!("{base}[[parameter]]\nname = \"a.x\"\nvalues = []"),
                "dir/plan.toml: parameter[1].values: empty list",
            ),
            (
                format!(
                    "{base}samples = 3\n[[parameter]]\nname = \"a.x\"\ndistribution = {{ normal = [0, -1] }}"
                ),
                "dir/plan.toml: parameter[1].distribution.normal: sigma -1 must be positive",
            ),
            (
                format!(
                    "{base}samples = 3\n[[parameter]]\nname = \"a.x\"\ndistribution = {{ cauchy = [0, 1] }}"
                ),
                "dir/plan.toml: parameter[1].distribution: unknown distribution `cauchy`",
            ),
            (
                format!(
                    "{base}[[parameter]]\nname = \"a.x\"\ndistribution = {{ uniform = [0, 1] }}"
                ),
                "dir/plan.toml: samples: missing",
            ),
            (
                format!("{base}[[parameter]]\nname = \"x\"\nvalues = [1]"),
                "dir/plan.toml: parameter[1].name: `x` is not component.variable",
            ),
            (
                format!("{base}[[parameter]]\nname = \"a.x\"\nvalues = [1, \"b\"]"),
                "dir/plan.toml: parameter[1].values: mixed types",
            ),
            (
                format!("{base}colour = 1"),
                "dir/plan.toml: colour: unknown key",
            ),
            ("stop = 1".to_string(), "dir/plan.toml: system: missing"),
            (
                "system = \"s.ssd\"\nstop = \"-1\"".to_string(),
                "dir/plan.toml: stop: -1 s is not positive",
            ),
            (format!("{base}x = = 1"), "dir/plan.toml: line 3: not TOML"),
            (
                format!(
                    "{base}[[parameter]]\nname = \"a.x\"\nrange = {{ from = 0, to = 1e9, step = 1e-9 }}"
                ),
                "dir/plan.toml: parameter[1].range: too many points",
            ),
        ];
        for (text, want) in cases {
            let got = err(&text);
            assert!(got.starts_with(want), "{got}\nwanted: {want}");
            assert!(!got.contains('\n'), "one line: {got}");
        }
        let bad_metric = |m: &str| {
            plan(&format!("{base}[[metric]]\nname = \"m\"\n{m}"))
                .unwrap_err()
                .to_string()
        };
        assert!(
            bad_metric("kind = \"median\"\nsignal = \"a.y\"")
                .starts_with("dir/plan.toml: metric[1].kind: unknown kind `median`")
        );
        assert!(
            bad_metric("kind = \"time_above\"\nsignal = \"a.y\"")
                .starts_with("dir/plan.toml: metric[1].threshold: missing")
        );
        assert!(
            bad_metric("kind = \"rms\"\nsignal = \"a.y\"\nafter = 2")
                .starts_with("dir/plan.toml: metric[1].after: 2 s is not before the stop time")
        );
        assert!(
            plan(base)
                .unwrap_err()
                .to_string()
                .starts_with("dir/plan.toml: metric: missing")
        );
    }
}
