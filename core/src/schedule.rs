//! The schedule: exact event times and per-instant visit orders (architecture.md, "mrsim").
//!
//! Pure: a function of the rates, connections and feedthrough of a [`System`], the output
//! interval and the stop time. No I/O, no FMI. Time is an integer count of one tick per run,
//! the largest rational dividing every period, the output interval, the start and the stop
//! time (1/2000 s and 1/120 s give 1/6000 s). Event ticks are counted from the start time.
//!
//! Who takes part in event `k` (relative tick):
//! - a periodic component, when `k` is a multiple of its period;
//! - a continuous component (sample-and-hold), when `k` is on the output grid, is the stop,
//!   or is a communication point of a periodic component connected to it (in either
//!   direction) directly or through other continuous components; an isolated continuous
//!   component therefore steps on the output grid;
//! - a continuous component (jacobi), on the base grid (gcd of the periods, or the output
//!   interval when nothing is periodic) and at the stop.

use crate::rational::{Rational, gcd_i128};
use crate::system::{Rate, System};

/// Which co-simulation algorithm the runner uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Algorithm {
    /// Exact multi-rate sample-and-hold, feedthrough resolved within each instant (default).
    #[default]
    SampleHold,
    /// libcosim-like: read all outputs, set all inputs, step all; one step of delay on every
    /// feedthrough path.
    Jacobi,
}

/// Why a schedule could not be built.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ScheduleError {
    /// Stop time not after the start time.
    #[error("stop time {stop} s is not after the start time {start} s")]
    StopNotAfterStart {
        /// Start, s.
        start: Rational,
        /// Stop, s.
        stop: Rational,
    },
    /// A period that is zero or negative.
    #[error("component `{component}`: period {period} s is not positive")]
    BadPeriod {
        /// Component name.
        component: String,
        /// The period, s.
        period: Rational,
    },
    /// Output interval zero or negative.
    #[error("output interval {0} s is not positive")]
    BadOutputInterval(Rational),
    /// The tick or a tick count does not fit in 64 bits.
    #[error("the times {0} need a tick too fine to count in 64 bits")]
    Overflow(String),
    /// A cycle through declared feedthrough.
    #[error("algebraic loop (a cycle through declared direct feedthrough): {0}")]
    AlgebraicLoop(String),
}

/// One visit of step 1: set `inputs` of `component` (those `outputs` depend on that no earlier
/// visit of the instant set), then read `outputs` (indices into the component's ports).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Visit {
    /// Component index.
    pub component: usize,
    /// Input indices to set first.
    pub inputs: Vec<usize>,
    /// Output indices to read.
    pub outputs: Vec<usize>,
}

/// A node of the feedthrough graph: the outputs of one component that share one dependency
/// set (`None`: undeclared, i.e. every input).
#[derive(Debug, Clone, PartialEq, Eq)]
struct Node {
    component: usize,
    deps: Option<Vec<usize>>,
    outputs: Vec<usize>,
}

impl Node {
    fn needs(&self, input: usize) -> bool {
        self.deps.as_ref().is_none_or(|d| d.contains(&input))
    }
}

/// Groups each component's outputs by dependency set: state outputs (no dependency) first,
/// then the other groups in order of their first output. A component without outputs gets
/// one empty node so that it is still ordered.
fn nodes(system: &System) -> Vec<Node> {
    let mut nodes = Vec::new();
    for (c, comp) in system.components.iter().enumerate() {
        let first = nodes.len();
        for (o, d) in comp.output_dependencies.iter().enumerate() {
            let deps = d.as_ref().map(|d| {
                let mut d = d.clone();
                d.sort_unstable();
                d.dedup();
                d
            });
            match nodes[first..]
                .iter_mut()
                .find(|n: &&mut Node| n.deps == deps)
            {
                Some(n) => n.outputs.push(o),
                None => nodes.push(Node {
                    component: c,
                    deps,
                    outputs: vec![o],
                }),
            }
        }
        if nodes.len() == first {
            nodes.push(Node {
                component: c,
                deps: Some(Vec::new()),
                outputs: Vec::new(),
            });
        }
        nodes[first..].sort_by_key(|n| (n.deps != Some(Vec::new()), n.outputs.first().copied()));
    }
    nodes
}

/// One edge of the feedthrough graph, between nodes: an output of `from` feeds an input that
/// an output of `to` depends on at the same instant.
#[derive(Debug, Clone, PartialEq, Eq)]
struct Edge {
    from: usize,
    to: usize,
    /// Connection indices making up this edge.
    connections: Vec<usize>,
    /// True when at least one of them reaches a declared dependency (never broken).
    declared: bool,
}

/// The immutable plan of a run: tick, grids, who takes part in each event, visit order.
#[derive(Debug, Clone, PartialEq)]
pub struct Schedule {
    /// Time resolution of this run, s.
    pub tick: Rational,
    /// Start time, s.
    pub start: Rational,
    /// Stop time, s.
    pub stop: Rational,
    /// Start time in absolute ticks (start = start_ticks * tick).
    pub start_ticks: i128,
    /// Stop, in ticks after the start.
    pub stop_ticks: u64,
    /// Output interval, s.
    pub output_interval: Rational,
    /// Output interval in ticks.
    pub output_ticks: u64,
    /// Per component: its period in ticks, `None` if continuous.
    pub period_ticks: Vec<Option<u64>>,
    /// Least common multiple of the periods, s (`None` when nothing is periodic).
    pub hyperperiod: Option<Rational>,
    /// The hyperperiod in ticks.
    pub hyperperiod_ticks: Option<u64>,
    /// The algorithm this schedule was built for.
    pub algorithm: Algorithm,
    /// All components in the order of their first visit; each instant visits the
    /// components taking part in it in this order.
    pub order: Vec<usize>,
    /// Step 1 of every instant, port by port: each visit sets the inputs its outputs depend
    /// on, then reads those outputs. A component whose outputs have different dependencies is
    /// visited once per group, so `planner.p_ref` (state) can feed `visual_controller`, whose
    /// `p_f` feeds `planner.segment`, without a loop (Drake's per-port feedthrough).
    pub visits: Vec<Visit>,
    /// Per component: the grids (in ticks) whose points it takes part in.
    grids: Vec<Vec<u64>>,
    /// Per component: also takes part at the stop tick (continuous ones).
    at_stop: Vec<bool>,
    /// Every distinct grid (periods, output interval, jacobi base step).
    all_grids: Vec<u64>,
    /// Per connection: true when it is a feedthrough edge broken to cut an undeclared loop
    /// (it then carries one step of delay).
    pub delayed: Vec<bool>,
    /// Warnings for the user (broken undeclared loops), one sentence each.
    pub warnings: Vec<String>,
}

/// The largest power of two below which every integer is an exact f64.
const EXACT_INT: i128 = 1 << 53;

/// `x / tick` as a non-negative tick count, or an overflow error naming `what`.
fn ticks_of(x: Rational, tick: Rational, what: &str) -> Result<u64, ScheduleError> {
    x.ratio_integer(tick)
        .and_then(|n| u64::try_from(n).ok())
        .ok_or_else(|| ScheduleError::Overflow(what.to_string()))
}

impl Schedule {
    /// Builds the schedule of `system` for a run to `stop` recording every `output_interval`.
    ///
    /// Errors: stop not after start, a non-positive period or output interval, a tick that
    /// cannot be counted in 64 bits, an algebraic loop through declared dependencies. A loop
    /// that exists only through undeclared (`None`) dependencies is broken with a warning.
    pub fn new(
        system: &System,
        output_interval: Rational,
        stop: Rational,
        algorithm: Algorithm,
    ) -> Result<Self, ScheduleError> {
        let start = system.start_time;
        if stop <= start {
            return Err(ScheduleError::StopNotAfterStart { start, stop });
        }
        if output_interval.num() <= 0 {
            return Err(ScheduleError::BadOutputInterval(output_interval));
        }
        let mut tick = output_interval;
        let overflow = || ScheduleError::Overflow(format!("{start}, {stop}, {output_interval}"));
        for c in &system.components {
            if let Rate::Periodic(p) = c.rate {
                if p.num() <= 0 {
                    return Err(ScheduleError::BadPeriod {
                        component: c.name.clone(),
                        period: p,
                    });
                }
                tick = tick.gcd(p).ok_or_else(overflow)?;
            }
        }
        // gcd with zero is the identity, so a zero start or stop adds nothing.
        tick = tick.gcd(start).ok_or_else(overflow)?;
        tick = tick.gcd(stop).ok_or_else(overflow)?;

        let start_ticks = i128::from(start.ratio_integer(tick).ok_or_else(overflow)?);
        let stop_abs = i128::from(stop.ratio_integer(tick).ok_or_else(overflow)?);
        let stop_ticks = u64::try_from(stop_abs - start_ticks).map_err(|_| overflow())?;
        let output_ticks = ticks_of(output_interval, tick, "the output interval")?;

        let mut period_ticks = Vec::with_capacity(system.components.len());
        for c in &system.components {
            period_ticks.push(match c.rate {
                Rate::Periodic(p) => Some(ticks_of(p, tick, &c.name)?),
                Rate::Continuous => None,
            });
        }
        // The grids of each periodic component: its period, or its partition clocks'.
        let mut clock_ticks: Vec<Vec<u64>> = Vec::with_capacity(period_ticks.len());
        for (c, p) in system.components.iter().zip(&period_ticks) {
            clock_ticks.push(match (p, c.clocks.is_empty()) {
                (Some(_), false) => c
                    .clocks
                    .iter()
                    .map(|&x| ticks_of(x, tick, &c.name))
                    .collect::<Result<_, _>>()?,
                (p, _) => p.iter().copied().collect(),
            });
        }
        let mut hyper: Option<u64> = None;
        for p in clock_ticks.iter().flatten() {
            hyper = Some(match hyper {
                None => *p,
                // The gcd of two u64 is at most the larger one, so it fits in u64.
                Some(h) => (h / gcd_i128(h.into(), (*p).into()) as u64)
                    .checked_mul(*p)
                    .ok_or_else(|| ScheduleError::Overflow("the hyperperiod".into()))?,
            });
        }
        let hyperperiod = match hyper {
            Some(h) => Some(
                i64::try_from(h)
                    .ok()
                    .and_then(|h| tick.checked_mul(Rational::integer(h)))
                    .ok_or_else(overflow)?,
            ),
            None => None,
        };

        let (grids, at_stop) =
            participation(system, &period_ticks, &clock_ticks, output_ticks, algorithm);
        let mut all_grids: Vec<u64> = grids.iter().flatten().copied().collect();
        all_grids.push(output_ticks);
        all_grids.sort_unstable();
        all_grids.dedup();

        let (visits, delayed, warnings) = feedthrough_order(system)?;
        let mut order: Vec<usize> = Vec::with_capacity(system.components.len());
        let mut seen = vec![false; system.components.len()];
        for v in &visits {
            if !std::mem::replace(&mut seen[v.component], true) {
                order.push(v.component);
            }
        }
        Ok(Self {
            tick,
            start,
            stop,
            start_ticks,
            stop_ticks,
            output_interval,
            output_ticks,
            period_ticks,
            hyperperiod,
            hyperperiod_ticks: hyper,
            algorithm,
            order,
            visits,
            grids,
            at_stop,
            all_grids,
            delayed,
            warnings,
        })
    }

    /// Simulation time of relative tick `k`, s: `(start_ticks + k) * num / den` computed from
    /// integers, never accumulated. While numerator and denominator are below 2^53 (for a
    /// 1/6000 s tick: 47 000 years) this is one correctly rounded division, so `k/120 s` is
    /// bit-identical to `k as f64 / 120.0`.
    #[inline]
    pub fn time(&self, k: u64) -> f64 {
        // The common case in 64-bit arithmetic: the same integers, so the same bits as below.
        if let Ok(s) = i64::try_from(self.start_ticks)
            && let Ok(k) = i64::try_from(k)
            && let Some(n) = s
                .checked_add(k)
                .and_then(|a| a.checked_mul(self.tick.num()))
            && n.unsigned_abs() < EXACT_INT as u64
            && self.tick.den() < EXACT_INT as i64
        {
            return n as f64 / self.tick.den() as f64;
        }
        let n = (self.start_ticks + k as i128) * self.tick.num() as i128;
        let d = self.tick.den() as i128;
        if n.abs() < EXACT_INT && d < EXACT_INT {
            // Both exact in f64: one correctly rounded division gives the same bits as the
            // reduced fraction below would (the quotient is the same real number). Through
            // i64, which converts exactly and without the 128-bit `__floattidf`.
            return n as i64 as f64 / d as i64 as f64;
        }
        let g = gcd_i128(n, d).max(1);
        let (n, d) = (n / g, d / g);
        if n.abs() < EXACT_INT && d < EXACT_INT {
            n as f64 / d as f64
        } else {
            // Integer part exact, fraction rounded once more: within one ulp.
            n.div_euclid(d) as f64 + n.rem_euclid(d) as f64 / d as f64
        }
    }

    /// Length of `ticks` ticks, s (exact integers, one rounding).
    #[inline]
    pub fn duration(&self, ticks: u64) -> f64 {
        // As in `time`: 64-bit arithmetic when it is exact.
        if let Ok(t) = i64::try_from(ticks)
            && let Some(n) = t.checked_mul(self.tick.num())
            && n < EXACT_INT as i64
            && self.tick.den() < EXACT_INT as i64
        {
            return n as f64 / self.tick.den() as f64;
        }
        let n = ticks as i128 * self.tick.num() as i128;
        let d = self.tick.den() as i128;
        if n < EXACT_INT && d < EXACT_INT {
            // As in `time`: exact operands, so the same bits as the reduced fraction.
            return n as i64 as f64 / d as i64 as f64;
        }
        let g = gcd_i128(n, d).max(1);
        (n / g) as f64 / (d / g) as f64
    }

    /// Number of components.
    pub fn len(&self) -> usize {
        self.grids.len()
    }

    /// True when the system has no component.
    pub fn is_empty(&self) -> bool {
        self.grids.is_empty()
    }

    /// Whether component `c` is at a communication point at event tick `k`.
    pub fn takes_part(&self, c: usize, k: u64) -> bool {
        (self.at_stop[c] && k == self.stop_ticks)
            || self.grids[c].iter().any(|&g| k.is_multiple_of(g))
    }

    /// The next tick after `k` at which component `c` takes part, capped at the stop (so a
    /// periodic component whose next point lies beyond the stop gets a value > stop_ticks).
    pub fn next_part(&self, c: usize, k: u64) -> u64 {
        let mut next = self.grids[c]
            .iter()
            .map(|g| (k / g + 1).saturating_mul(*g))
            .min()
            .unwrap_or(u64::MAX);
        if self.at_stop[c] && k < self.stop_ticks {
            next = next.min(self.stop_ticks);
        }
        next
    }

    /// Whether `k` is on the output grid or is the stop (both are recorded).
    pub fn is_output(&self, k: u64) -> bool {
        k.is_multiple_of(self.output_ticks) || k == self.stop_ticks
    }

    /// The event tick after `k` (never beyond the stop); `None` after the stop.
    pub fn next_event(&self, k: u64) -> Option<u64> {
        if k >= self.stop_ticks {
            return None;
        }
        let next = self
            .all_grids
            .iter()
            .map(|g| (k / g + 1).saturating_mul(*g))
            .min()
            .unwrap_or(u64::MAX);
        Some(next.min(self.stop_ticks))
    }

    /// The events of one hyperperiod (or up to the stop, if sooner, or only the first
    /// `limit`): for each event tick, the components taking part in visit order.
    pub fn events(&self, limit: usize) -> Vec<(u64, Vec<usize>)> {
        let end = self
            .hyperperiod_ticks
            .unwrap_or(self.output_ticks)
            .min(self.stop_ticks);
        let mut out = Vec::new();
        let mut k = Some(0);
        while let Some(t) = k {
            if (t >= end && t != 0) || out.len() >= limit {
                break;
            }
            let who = self
                .order
                .iter()
                .copied()
                .filter(|&c| self.takes_part(c, t))
                .collect();
            out.push((t, who));
            k = self.next_event(t);
        }
        out
    }
}

/// The grids each component takes part in, and whether it takes part at the stop.
fn participation(
    system: &System,
    period_ticks: &[Option<u64>],
    clock_ticks: &[Vec<u64>],
    output_ticks: u64,
    algorithm: Algorithm,
) -> (Vec<Vec<u64>>, Vec<bool>) {
    // A grid that is a multiple of another adds no point.
    let minimal = |mut g: Vec<u64>| -> Vec<u64> {
        g.sort_unstable();
        g.dedup();
        g.iter()
            .copied()
            .filter(|&x| !g.iter().any(|&y| y < x && x.is_multiple_of(y)))
            .collect()
    };
    let n = system.components.len();
    let base = period_ticks
        .iter()
        .flatten()
        .copied()
        .reduce(|a, b| gcd_i128(a.into(), b.into()) as u64)
        .unwrap_or(output_ticks);
    // Clusters of continuous components joined by connections (union-find).
    let mut parent: Vec<usize> = (0..n).collect();
    fn root(parent: &mut [usize], mut i: usize) -> usize {
        while parent[i] != i {
            parent[i] = parent[parent[i]];
            i = parent[i];
        }
        i
    }
    for c in &system.connections {
        let (a, b) = (c.from.0, c.to.0);
        if period_ticks[a].is_none() && period_ticks[b].is_none() {
            let (ra, rb) = (root(&mut parent, a), root(&mut parent, b));
            parent[ra.max(rb)] = ra.min(rb);
        }
    }
    let mut cluster_grids: Vec<Vec<u64>> = vec![vec![output_ticks]; n];
    for c in &system.connections {
        for (cont, other) in [(c.from.0, c.to.0), (c.to.0, c.from.0)] {
            if let (None, Some(_)) = (period_ticks[cont], period_ticks[other]) {
                let r = root(&mut parent, cont);
                cluster_grids[r].extend(&clock_ticks[other]);
            }
        }
    }
    let mut grids = Vec::with_capacity(n);
    let mut at_stop = Vec::with_capacity(n);
    for (i, period) in period_ticks.iter().enumerate() {
        match (*period, algorithm) {
            (Some(_), _) => {
                grids.push(minimal(clock_ticks[i].clone()));
                at_stop.push(false);
            }
            (None, Algorithm::Jacobi) => {
                grids.push(vec![base]);
                at_stop.push(true);
            }
            (None, Algorithm::SampleHold) => {
                let r = root(&mut parent, i);
                grids.push(minimal(cluster_grids[r].clone()));
                at_stop.push(true);
            }
        }
    }
    (grids, at_stop)
}

/// `comp.var` of an output or input, for messages.
fn out_name(system: &System, (c, o): (usize, usize)) -> String {
    let comp = &system.components[c];
    format!("{}.{}", comp.name, comp.outputs[o].name)
}

fn in_name(system: &System, (c, i): (usize, usize)) -> String {
    let comp = &system.components[c];
    format!("{}.{}", comp.name, comp.inputs[i].name)
}

/// The feedthrough edges between nodes: connection src -> dst for every node of dst whose
/// outputs depend on the input it feeds; declared when that dependency is listed explicitly.
fn feedthrough_edges(system: &System, nodes: &[Node]) -> Vec<Edge> {
    // Nodes are component-major: the nodes of component c are `first[c]..first[c + 1]`.
    let mut first = vec![nodes.len(); system.components.len() + 1];
    for (i, node) in nodes.iter().enumerate().rev() {
        first[node.component] = i;
    }
    let mut edges: Vec<Edge> = Vec::new();
    let mut index: std::collections::HashMap<(usize, usize), usize> = Default::default();
    for (ci, conn) in system.connections.iter().enumerate() {
        let (dst, input) = conn.to;
        let (c, o) = conn.from;
        let Some(src) = (first[c]..first[c + 1]).find(|&i| nodes[i].outputs.contains(&o)) else {
            continue;
        };
        let range = first[dst]..first[dst + 1];
        for (to, node) in nodes.iter().enumerate().take(range.end).skip(range.start) {
            if !node.needs(input) {
                continue;
            }
            let declared = node.deps.is_some();
            match index.get(&(src, to)) {
                Some(&e) => {
                    edges[e].connections.push(ci);
                    edges[e].declared |= declared;
                }
                None => {
                    index.insert((src, to), edges.len());
                    edges.push(Edge {
                        from: src,
                        to,
                        connections: vec![ci],
                        declared,
                    });
                }
            }
        }
    }
    edges
}

/// Kahn's algorithm over the live edges, lowest index first (deterministic). Returns the
/// order, or the components left on cycles.
fn kahn(n: usize, edges: &[Edge], live: &[bool]) -> Result<Vec<usize>, Vec<usize>> {
    use std::cmp::Reverse;
    let mut indeg = vec![0usize; n];
    let mut out: Vec<Vec<usize>> = vec![Vec::new(); n];
    for (e, _) in edges.iter().zip(live).filter(|(_, l)| **l) {
        indeg[e.to] += 1;
        out[e.from].push(e.to);
    }
    let mut ready: std::collections::BinaryHeap<Reverse<usize>> =
        (0..n).filter(|&c| indeg[c] == 0).map(Reverse).collect();
    let mut order = Vec::with_capacity(n);
    while let Some(Reverse(c)) = ready.pop() {
        order.push(c);
        for &to in &out[c] {
            indeg[to] -= 1;
            if indeg[to] == 0 {
                ready.push(Reverse(to));
            }
        }
    }
    if order.len() == n {
        Ok(order)
    } else {
        let mut done = vec![false; n];
        order.iter().for_each(|&c| done[c] = true);
        Err((0..n).filter(|&c| !done[c]).collect())
    }
}

/// One cycle among `stuck` (components that all have a live predecessor among them), as
/// edge indices in path order. Walks predecessors from the lowest index until one repeats.
fn find_cycle(edges: &[Edge], live: &[bool], stuck: &[usize], only_declared: bool) -> Vec<usize> {
    let usable =
        |i: usize| live[i] && (!only_declared || edges[i].declared) && stuck.contains(&edges[i].to);
    let mut path: Vec<usize> = Vec::new(); // edges, walking backwards
    let mut seen: Vec<usize> = Vec::new(); // nodes
    let Some(&first) = stuck.first() else {
        return path;
    };
    let mut node = first;
    loop {
        if let Some(pos) = seen.iter().position(|&s| s == node) {
            let mut cycle: Vec<usize> = path[pos..].to_vec();
            cycle.reverse();
            return cycle;
        }
        seen.push(node);
        let Some(e) = (0..edges.len())
            .find(|&i| usable(i) && edges[i].to == node && stuck.contains(&edges[i].from))
        else {
            return Vec::new();
        };
        path.push(e);
        node = edges[e].from;
    }
}

/// Human description of a cycle: `a.y -> b.u (b.y depends on it) -> ...`.
fn describe_cycle(system: &System, nodes: &[Node], edges: &[Edge], cycle: &[usize]) -> String {
    let parts: Vec<String> = cycle
        .iter()
        .map(|&e| {
            let edge = &edges[e];
            let conn = &system.connections[edge.connections[0]];
            format!(
                "{} -> {}",
                out_name(system, conn.from),
                in_name(system, conn.to)
            )
        })
        .collect();
    let comps: Vec<&str> = cycle
        .iter()
        .map(|&e| {
            system.components[nodes[edges[e].from].component]
                .name
                .as_str()
        })
        .collect();
    format!(
        "components {} through {}",
        comps.join(", "),
        parts.join(", ")
    )
}

/// Visits of step 1, delayed connections, warnings.
type Ordering = (Vec<Visit>, Vec<bool>, Vec<String>);

/// The visits of the feedthrough graph in topological order, the connections delayed to cut
/// undeclared loops, and a warning for each cut (architecture.md, step 2).
fn feedthrough_order(system: &System) -> Result<Ordering, ScheduleError> {
    let nodes = nodes(system);
    let n = nodes.len();
    let edges = feedthrough_edges(system, &nodes);
    // A cycle through declared edges alone is an algebraic loop.
    let declared_only: Vec<bool> = edges.iter().map(|e| e.declared).collect();
    if let Err(stuck) = kahn(n, &edges, &declared_only) {
        let cycle = find_cycle(&edges, &declared_only, &stuck, true);
        return Err(ScheduleError::AlgebraicLoop(describe_cycle(
            system, &nodes, &edges, &cycle,
        )));
    }
    let mut live = vec![true; edges.len()];
    let mut delayed = vec![false; system.connections.len()];
    let mut warnings = Vec::new();
    let order = loop {
        match kahn(n, &edges, &live) {
            Ok(order) => break order,
            Err(stuck) => {
                let cycle = find_cycle(&edges, &live, &stuck, false);
                // The declared edges are acyclic, so the cycle has an undeclared edge: cut
                // the one made of the lowest connection index.
                let Some(&cut) = cycle
                    .iter()
                    .filter(|&&e| !edges[e].declared)
                    .min_by_key(|&&e| edges[e].connections[0])
                else {
                    return Err(ScheduleError::AlgebraicLoop(describe_cycle(
                        system, &nodes, &edges, &cycle,
                    )));
                };
                live[cut] = false;
                for &ci in &edges[cut].connections {
                    delayed[ci] = true;
                }
                let conn = &system.connections[edges[cut].connections[0]];
                let dst = &system.components[conn.to.0];
                let outs: Vec<&str> = dst
                    .outputs
                    .iter()
                    .zip(&dst.output_dependencies)
                    .filter(|(_, d)| d.is_none())
                    .map(|(o, _)| o.name.as_str())
                    .collect();
                warnings.push(format!(
                    "loop {} exists only through outputs without declared dependencies \
                     ({}.{}); cut at {} -> {}, which now carries one step of delay",
                    describe_cycle(system, &nodes, &edges, &cycle),
                    dst.name,
                    outs.join(", "),
                    out_name(system, conn.from),
                    in_name(system, conn.to),
                ));
            }
        }
    };
    // Each visit sets the inputs its outputs need that no earlier visit of the same component
    // has set in this instant.
    let mut set: Vec<Vec<bool>> = system
        .components
        .iter()
        .map(|c| vec![false; c.inputs.len()])
        .collect();
    let mut visits: Vec<Visit> = Vec::with_capacity(order.len());
    for i in order {
        let node = &nodes[i];
        let c = node.component;
        let inputs: Vec<usize> = (0..system.components[c].inputs.len())
            .filter(|&k| node.needs(k) && !std::mem::replace(&mut set[c][k], true))
            .collect();
        // Consecutive groups of one component merge into one visit (one set, one get): no other
        // component is visited in between, so the values seen are the same.
        match visits.last_mut() {
            Some(last) if last.component == c => {
                last.inputs.extend(inputs);
                last.outputs.extend(&node.outputs);
            }
            _ => visits.push(Visit {
                component: c,
                inputs,
                outputs: node.outputs.clone(),
            }),
        }
    }
    Ok((visits, delayed, warnings))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::system::{Component, Connection, Port, VarType};

    fn r(n: i64, d: i64) -> Rational {
        Rational::new(n, d).unwrap()
    }

    fn port(name: &str, vr: u32) -> Port {
        Port {
            name: name.into(),
            vr,
            ty: VarType::Real,
            unit: None,
        }
    }

    /// A component with one input `u` and one output `y` whose dependencies are `deps`.
    fn comp(name: &str, rate: Rate, deps: Option<Vec<usize>>) -> Component {
        Component {
            name: name.into(),
            rate,
            inputs: vec![port("u", 1)],
            outputs: vec![port("y", 2)],
            output_dependencies: vec![deps],
            parameters: vec![],
            clocks: vec![],
        }
    }

    fn system(components: Vec<Component>, links: &[(usize, usize)]) -> System {
        System {
            name: "s".into(),
            components,
            connections: links
                .iter()
                .map(|&(a, b)| Connection {
                    from: (a, 0),
                    to: (b, 0),
                })
                .collect(),
            start_time: Rational::integer(0),
            stop_time: None,
        }
    }

    fn robotenis_rates() -> System {
        system(
            vec![
                comp("joint", Rate::Periodic(r(1, 2000)), Some(vec![])),
                comp("camera", Rate::Periodic(r(1, 120)), Some(vec![])),
            ],
            &[(0, 1), (1, 0)],
        )
    }

    #[test]
    fn robotenis_tick_hyperperiod_and_event_count() {
        let s = Schedule::new(
            &robotenis_rates(),
            r(1, 1000),
            Rational::integer(2),
            Algorithm::SampleHold,
        )
        .unwrap();
        assert_eq!(s.tick, r(1, 6000));
        assert_eq!(s.period_ticks, vec![Some(3), Some(50)]);
        assert_eq!(s.output_ticks, 6);
        assert_eq!(s.hyperperiod, Some(r(1, 40)));
        assert_eq!(s.hyperperiod_ticks, Some(150));
        // Events in [0, 1 s): 2000 + 120 - 40 coincidences.
        let mut k = 0;
        let mut count = 0;
        while k < 6000 {
            count += 1;
            k = s.next_event(k).unwrap();
        }
        assert_eq!(count, 2080);
        // The camera takes part exactly at k/120.
        assert!(s.takes_part(1, 50) && !s.takes_part(1, 51) && s.takes_part(0, 51));
        assert_eq!(s.next_part(1, 50), 100);
        // One hyperperiod: 50 joint + 3 camera points, coinciding only at 0.
        let ev = s.events(1000);
        assert_eq!(ev.len(), 52);
        assert_eq!(ev[0], (0, vec![0, 1]));
    }

    /// A Scheduled Execution component (rate = the gcd of its clocks) takes part at its clocks'
    /// ticks only, and so does the continuous plant beside it: the instants of the two
    /// Co-Simulation components it replaces, not every 1/6000 s.
    #[test]
    fn partition_clocks_make_the_union_of_their_grids() {
        let mut se = comp("controller", Rate::Periodic(r(1, 6000)), None);
        se.clocks = vec![r(1, 120), r(1, 2000)];
        let plant = comp("plant", Rate::Continuous, Some(vec![]));
        let sys = system(vec![plant, se], &[(0, 1), (1, 0)]);
        let s = Schedule::new(&sys, r(1, 40), Rational::integer(1), Algorithm::SampleHold).unwrap();
        assert_eq!((s.tick, s.period_ticks[1]), (r(1, 6000), Some(1)));
        assert_eq!(s.hyperperiod_ticks, Some(150));
        for c in 0..2 {
            assert!(s.takes_part(c, 3) && s.takes_part(c, 50) && !s.takes_part(c, 1));
        }
        assert_eq!(s.next_part(1, 48), 50);
        // One hyperperiod: 50 joint + 3 visual instants, coinciding only at 0.
        assert_eq!(s.events(150).len(), 52);
    }

    #[test]
    fn times_are_exact_after_1e7_seconds() {
        let s = Schedule::new(
            &robotenis_rates(),
            r(1, 120),
            Rational::integer(20_000_000),
            Algorithm::SampleHold,
        )
        .unwrap();
        let k0: u64 = 1_200_000_000; // 1e7 s
        for k in k0..k0 + 10_000 {
            let t = s.time(50 * k);
            assert_eq!(t.to_bits(), (k as f64 / 120.0).to_bits(), "k = {k}");
            assert_eq!(s.time(3 * k).to_bits(), (k as f64 / 2000.0).to_bits());
        }
        // Accumulating the period would have drifted far from it.
        let mut acc = 0.0f64;
        for _ in 0..1_200_000 {
            acc += 1.0 / 120.0;
        }
        assert_ne!(acc, 10_000.0);
        assert_eq!(s.time(50 * 1_200_000), 10_000.0);
    }

    #[test]
    fn start_time_offsets_the_grid() {
        let mut sys = robotenis_rates();
        sys.start_time = r(1, 3);
        let s =
            Schedule::new(&sys, r(1, 120), Rational::integer(1), Algorithm::SampleHold).unwrap();
        assert_eq!(s.time(0), 1.0 / 3.0);
        assert_eq!(s.stop_ticks, 4000);
        assert_eq!(s.time(50).to_bits(), (41.0f64 / 120.0).to_bits());
    }

    #[test]
    fn stop_off_the_grid_refines_the_tick() {
        let s = Schedule::new(
            &robotenis_rates(),
            r(1, 120),
            r(1, 7),
            Algorithm::SampleHold,
        )
        .unwrap();
        assert_eq!(s.tick, r(1, 42000));
        assert_eq!(s.next_event(s.stop_ticks - 1), Some(s.stop_ticks));
        assert_eq!(s.next_event(s.stop_ticks), None);
        // The camera's next point after its last one before the stop lies beyond it.
        assert!(s.next_part(1, 350 * 17) > s.stop_ticks);
    }

    #[test]
    fn bad_times_are_named() {
        let sys = robotenis_rates();
        let e = Schedule::new(&sys, r(1, 100), Rational::integer(0), Algorithm::SampleHold);
        assert!(matches!(e, Err(ScheduleError::StopNotAfterStart { .. })));
        let e = Schedule::new(
            &sys,
            Rational::integer(0),
            Rational::integer(1),
            Algorithm::SampleHold,
        );
        assert!(matches!(e, Err(ScheduleError::BadOutputInterval(_))));
        let mut bad = sys.clone();
        bad.components[1].rate = Rate::Periodic(Rational::integer(0));
        let e = Schedule::new(&bad, r(1, 100), Rational::integer(1), Algorithm::SampleHold)
            .unwrap_err();
        assert!(e.to_string().contains("`camera`"), "{e}");
        // Coprime huge denominators cannot share a 64-bit tick.
        let mut fine = sys.clone();
        fine.components[0].rate = Rate::Periodic(r(1, 1_000_000_007));
        fine.components[1].rate = Rate::Periodic(r(1, 998_244_353));
        let e = Schedule::new(
            &fine,
            r(1, 999_999_937),
            Rational::integer(1),
            Algorithm::SampleHold,
        );
        assert!(matches!(e, Err(ScheduleError::Overflow(_))), "{e:?}");
    }

    #[test]
    fn feedthrough_chain_is_ordered_within_the_instant() {
        // 0 -> 1 -> 2 with 2 and 1 feedthrough, listed backwards in the file.
        let sys = system(
            vec![
                comp("jc", Rate::Periodic(r(1, 2000)), Some(vec![0])),
                comp("planner", Rate::Periodic(r(1, 120)), Some(vec![0])),
                comp("camera", Rate::Periodic(r(1, 120)), Some(vec![])),
            ],
            &[(2, 1), (1, 0)],
        );
        let s =
            Schedule::new(&sys, r(1, 120), Rational::integer(1), Algorithm::SampleHold).unwrap();
        assert_eq!(s.order, vec![2, 1, 0]);
        assert!(s.warnings.is_empty());
    }

    #[test]
    fn physical_loop_without_feedthrough_is_no_cycle() {
        // plant -> encoders -> controller -> plant; the plant's torque input feeds no output.
        let sys = system(
            vec![
                comp("plant", Rate::Continuous, Some(vec![])),
                comp("enc", Rate::Periodic(r(1, 2000)), Some(vec![0])),
                comp("jc", Rate::Periodic(r(1, 2000)), Some(vec![0])),
            ],
            &[(0, 1), (1, 2), (2, 0)],
        );
        let s = Schedule::new(
            &sys,
            r(1, 1000),
            Rational::integer(1),
            Algorithm::SampleHold,
        )
        .unwrap();
        assert_eq!(s.order, vec![0, 1, 2]);
        assert!(s.delayed.iter().all(|d| !d));
    }

    #[test]
    fn declared_loop_is_an_error_naming_components_and_variables() {
        let sys = system(
            vec![
                comp("a", Rate::Periodic(r(1, 100)), Some(vec![0])),
                comp("b", Rate::Periodic(r(1, 100)), Some(vec![0])),
                comp("c", Rate::Periodic(r(1, 100)), Some(vec![])),
            ],
            &[(0, 1), (1, 0), (2, 0)],
        );
        let e = Schedule::new(&sys, r(1, 100), Rational::integer(1), Algorithm::SampleHold)
            .unwrap_err();
        let msg = e.to_string();
        assert!(matches!(e, ScheduleError::AlgebraicLoop(_)));
        assert!(
            msg.contains("a.y -> b.u") && msg.contains("b.y -> a.u"),
            "{msg}"
        );
        assert!(!msg.contains("c.y"), "{msg}");
        // A self-loop through a declared dependency, too.
        let selfloop = system(vec![comp("a", Rate::Continuous, Some(vec![0]))], &[(0, 0)]);
        let e = Schedule::new(
            &selfloop,
            r(1, 100),
            Rational::integer(1),
            Algorithm::SampleHold,
        )
        .unwrap_err();
        assert!(e.to_string().contains("a.y -> a.u"), "{e}");
    }

    #[test]
    fn undeclared_loop_is_cut_with_a_warning() {
        // a declares feedthrough, b declares nothing (= depends on all inputs).
        let sys = system(
            vec![
                comp("a", Rate::Periodic(r(1, 100)), Some(vec![0])),
                comp("b", Rate::Periodic(r(1, 100)), None),
            ],
            &[(0, 1), (1, 0)],
        );
        let s =
            Schedule::new(&sys, r(1, 100), Rational::integer(1), Algorithm::SampleHold).unwrap();
        // The edge into b (connection 0, a.y -> b.u) is the undeclared one: cut, so b first.
        assert_eq!(s.delayed, vec![true, false]);
        assert_eq!(s.order, vec![1, 0]);
        assert_eq!(s.warnings.len(), 1);
        let w = &s.warnings[0];
        assert!(w.contains("b.y") && w.contains("a.y -> b.u"), "{w}");
    }

    #[test]
    fn continuous_components_take_part_with_their_neighbours() {
        // plant (continuous) <-> enc (1/2000); plant2 (continuous) fed by plant;
        // lonely (continuous) connected to nothing.
        let sys = system(
            vec![
                comp("plant", Rate::Continuous, Some(vec![])),
                comp("enc", Rate::Periodic(r(1, 2000)), Some(vec![])),
                comp("plant2", Rate::Continuous, Some(vec![])),
                comp("lonely", Rate::Continuous, Some(vec![])),
                comp("cam", Rate::Periodic(r(1, 120)), Some(vec![])),
            ],
            &[(0, 1), (1, 0), (0, 2)],
        );
        let s = Schedule::new(&sys, r(1, 100), r(1, 7), Algorithm::SampleHold).unwrap();
        assert_eq!(s.tick, r(1, 42000));
        let p = 21; // 1/2000 s in ticks
        for c in [0, 2] {
            assert!(s.takes_part(c, p) && !s.takes_part(c, p + 1));
            assert_eq!(s.next_part(c, 0), p);
        }
        // lonely: the output grid (1/100 s = 420 ticks) and the stop (6000 ticks).
        assert!(!s.takes_part(3, p) && s.takes_part(3, 420) && s.takes_part(3, 6000));
        assert_eq!(s.next_part(3, 5880), 6000);
        // The camera is not connected to the plants: they do not step at its points.
        assert!(!s.takes_part(0, 350) && s.takes_part(4, 350));
        // Jacobi: continuous ones on the base grid gcd(1/2000, 1/120) = 1/6000 s.
        let j = Schedule::new(&sys, r(1, 100), r(1, 7), Algorithm::Jacobi).unwrap();
        assert!(j.takes_part(3, 7) && !j.takes_part(3, 8) && j.takes_part(3, 6000));
    }
    /// physics.md §6.5 wiring: the planner's reference (state) feeds the visual controller,
    /// whose target feeds the planner's segment. A loop between components, none between
    /// ports: the planner is visited twice in one instant.
    #[test]
    fn port_level_feedthrough_resolves_planner_and_visual_controller() {
        let mut vc = comp("vc", Rate::Periodic(r(1, 120)), Some(vec![0]));
        vc.inputs = vec![port("p_ref", 1)];
        vc.outputs = vec![port("p_f", 2)];
        let planner = Component {
            name: "planner".into(),
            rate: Rate::Periodic(r(1, 120)),
            inputs: vec![port("p_f", 1)],
            outputs: vec![port("segment", 2), port("p_ref", 3)],
            output_dependencies: vec![Some(vec![0]), Some(vec![])],
            parameters: vec![],
            clocks: vec![],
        };
        let joint = comp("joint", Rate::Periodic(r(1, 2000)), Some(vec![0]));
        let mut sys = system(vec![joint, vc, planner], &[]);
        sys.connections = vec![
            Connection {
                from: (2, 1),
                to: (1, 0),
            }, // planner.p_ref -> vc.p_ref
            Connection {
                from: (1, 0),
                to: (2, 0),
            }, // vc.p_f -> planner.p_f
            Connection {
                from: (2, 0),
                to: (0, 0),
            }, // planner.segment -> joint.u
        ];
        let s =
            Schedule::new(&sys, r(1, 120), Rational::integer(1), Algorithm::SampleHold).unwrap();
        let visits: Vec<(usize, Vec<usize>, Vec<usize>)> = s
            .visits
            .iter()
            .map(|v| (v.component, v.inputs.clone(), v.outputs.clone()))
            .collect();
        assert_eq!(
            visits,
            vec![
                (2, vec![], vec![1]),  // planner.p_ref: no input needed
                (1, vec![0], vec![0]), // vc: set p_ref, read p_f
                (2, vec![0], vec![0]), // planner: set p_f, read segment
                (0, vec![0], vec![0]), // joint: set segment, read tau
            ]
        );
        assert_eq!(s.order, vec![2, 1, 0]);
        assert!(s.warnings.is_empty());
        // The same wiring with the planner's reference depending on its target is a real loop.
        sys.components[2].output_dependencies[1] = Some(vec![0]);
        let err = Schedule::new(&sys, r(1, 120), Rational::integer(1), Algorithm::SampleHold)
            .unwrap_err();
        assert!(
            matches!(&err, ScheduleError::AlgebraicLoop(m) if m.contains("planner.p_ref -> vc.p_ref")),
            "{err}"
        );
    }
}
