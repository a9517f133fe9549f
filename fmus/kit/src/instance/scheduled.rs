//! FMI 3.0 Scheduled Execution (FMI 3.0 §5): the importer activates each model partition at
//! the ticks of its input clock with fmi3ActivateModelPartition, in clock activation mode.
//!
//! The clocks are time-based and periodic, so every activation is checked against the tick
//! grid of its clock exactly as the Co-Simulation path checks ticks: tick n of a clock is at
//! t_start + (n p)/q (`TickClock`), an activation must be tick `next` of its clock within
//! `TICK_TOLERANCE` of the interval, and no tick may be skipped. Across clocks, time never goes
//! back, and clocks due at one instant are activated in priority order (smaller first). An
//! activation is not preemptible: lockPreemption/unlockPreemption enclose each one.

use super::{Instance, OK, Status, g17};
use crate::clock::TickClock;
use crate::model::Model;
use crate::sys3 as s3;

/// The importer's callbacks of fmi3InstantiateScheduledExecution, kept per instance.
#[derive(Clone, Copy)]
pub(crate) struct Callbacks {
    /// clockUpdate: for output clocks and triggered input clocks, which these FMUs do not
    /// have, so it is kept but never called (FMI 3.0 §5.2.1).
    #[allow(dead_code)]
    pub(crate) clock_update: s3::fmi3ClockUpdateCallback,
    /// lockPreemption (may be NULL: then nothing is locked).
    pub(crate) lock: s3::fmi3LockPreemptionCallback,
    /// unlockPreemption.
    pub(crate) unlock: s3::fmi3UnlockPreemptionCallback,
}

/// One input clock of a Scheduled Execution instance.
#[derive(Clone)]
struct SeClock {
    vr: u32,
    name: &'static str,
    priority: u32,
    /// Interval as an exact fraction (counter, resolution), for messages.
    fraction: Option<(u64, u64)>,
    clock: TickClock,
    /// The tick to activate next.
    next: u64,
}

/// Calls unlockPreemption when dropped (every exit of an activation).
struct Unlock(s3::fmi3UnlockPreemptionCallback);

impl Drop for Unlock {
    fn drop(&mut self) {
        if let Some(unlock) = self.0 {
            // SAFETY: the importer's callback, as fmi3InstantiateScheduledExecution got it.
            unsafe { unlock() };
        }
    }
}

/// What a Scheduled Execution instance adds: callbacks, clocks, the last activation.
pub(crate) struct Se {
    pub(crate) callbacks: Callbacks,
    clocks: Vec<SeClock>,
    /// (time, priority, clock index) of the last activation.
    last: Option<(f64, u32, usize)>,
}

impl Se {
    /// The clocks of `M`: its partitions', or the one clock of a periodic model.
    pub(crate) fn new<M: Model>(callbacks: Callbacks, extra: crate::xml3::Extra) -> Self {
        let clocks = match extra.partitions {
            Some(first) => M::INFO
                .partitions
                .iter()
                .zip(first..)
                .map(|(p, vr)| SeClock {
                    vr,
                    name: p.name,
                    priority: p.priority,
                    fraction: Some((p.period.num, p.period.den)),
                    clock: TickClock::new(p.period.seconds()),
                    next: 0,
                })
                .collect(),
            None => extra
                .clock
                .map(|vr| SeClock {
                    vr,
                    name: "clock",
                    priority: 0,
                    fraction: None,
                    clock: TickClock::new(M::INFO.period().unwrap_or(1.0)),
                    next: 0,
                })
                .into_iter()
                .collect(),
        };
        Se {
            callbacks,
            clocks,
            last: None,
        }
    }

    /// Back to before the first activation (fmi3Reset).
    pub(crate) fn reset(&mut self) {
        self.last = None;
        for c in &mut self.clocks {
            c.next = 0;
        }
    }

    fn names(&self) -> String {
        let list: Vec<String> = self
            .clocks
            .iter()
            .map(|c| format!("{} (vr {})", c.name, c.vr))
            .collect();
        list.join(", ")
    }
}

impl<M: Model> Instance<M> {
    /// At fmi3ExitInitializationMode: every clock's tick 0 is at the start time; a periodic
    /// model's clock takes the period its parameters give.
    pub(super) fn start_clocks(&mut self) {
        let start = self.start_time;
        let period = self.ticks.map(|t| t.clock);
        if let Some(se) = self.fmi3.as_mut().and_then(|f| f.se.as_mut()) {
            se.last = None;
            for c in &mut se.clocks {
                if let (None, Some(p)) = (c.fraction, period) {
                    c.clock = p;
                }
                c.clock.t_start = start;
                c.next = 0;
            }
        }
    }

    /// The interval of partition clock `vr` (None: `vr` is no partition clock).
    pub(crate) fn partition_interval(&self, vr: u32) -> Option<(f64, Option<(u64, u64)>)> {
        let first = self.fmi3.as_ref()?.extra.partitions?;
        let p = M::INFO.partitions.get(vr.checked_sub(first)? as usize)?;
        Some((p.period.seconds(), Some((p.period.num, p.period.den))))
    }

    /// fmi3ActivateModelPartition(clockReference, activationTime) (FMI 3.0 §5.2.2): runs the
    /// partition of `clock_vr` at its next tick, which `t` must be.
    pub(crate) fn activate(&mut self, func: &str, clock_vr: u32, t: f64) -> Status {
        let Some(se) = self.fmi3.as_ref().and_then(|f| f.se.as_deref()) else {
            return self.fail(format!(
                "{func}: this instance was not created by fmi3InstantiateScheduledExecution"
            ));
        };
        // The whole activation, checks included, is one critical section: lockPreemption at
        // entry, unlockPreemption at every exit (FMI 3.0 §5.2.1).
        let callbacks = se.callbacks;
        if let Some(lock) = callbacks.lock {
            // SAFETY: the importer's callback, as fmi3InstantiateScheduledExecution got it.
            unsafe { lock() };
        }
        let _unlock = Unlock(callbacks.unlock);
        let Some(i) = se.clocks.iter().position(|c| c.vr == clock_vr) else {
            return self.fail(format!(
                "{func}: value reference {clock_vr} is not an input clock of this FMU (its clocks: {})",
                se.names()
            ));
        };
        let c = se.clocks[i].clone();
        let period = c.clock.period();
        let tol = crate::TICK_TOLERANCE * period;
        let t_n = c.clock.time(c.next);
        let interval = match c.fraction {
            Some((num, den)) => format!("{num}/{den} s"),
            None => format!("{} s", g17(period)),
        };
        // A NaN t is off every grid too (`is_nan` below).
        let on_tick = (t - t_n).abs() <= tol;
        if t.is_nan() || !on_tick {
            let k = ((t - c.clock.t_start) / period).round();
            let on_grid = (0.0..9e15).contains(&k) && (c.clock.time(k as u64) - t).abs() <= tol;
            return self.fail(if on_grid && (k as u64) > c.next {
                format!(
                    "{func}: clock {} activated at t = {} (tick {}), but its tick {} at t = {} was never activated (the ticks of a periodic clock are activated in order, none skipped)",
                    c.name,
                    g17(t),
                    k as u64,
                    c.next,
                    g17(t_n)
                )
            } else if on_grid {
                format!(
                    "{func}: clock {} activated at t = {} (tick {}), which has run already; its next tick is {} at t = {}",
                    c.name,
                    g17(t),
                    k as u64,
                    c.next,
                    g17(t_n)
                )
            } else {
                format!(
                    "{func}: t = {} is not a tick of clock {} (interval {interval} from t = {}); its next tick is {} at t = {}",
                    g17(t),
                    c.name,
                    g17(c.clock.t_start),
                    c.next,
                    g17(t_n)
                )
            });
        }
        if let Some((t_last, prio_last, j)) = se.last {
            let other = se.clocks[j].name;
            if t_n < t_last - tol {
                return self.fail(format!(
                    "{func}: clock {} activated at t = {}, before the last activation (clock {other} at t = {}): activations must not go back in time",
                    c.name,
                    g17(t_n),
                    g17(t_last)
                ));
            }
            if t_n <= t_last + tol && c.priority < prio_last {
                return self.fail(format!(
                    "{func}: clock {} (priority {}) activated at t = {} after clock {other} (priority {prio_last}) at the same instant: clocks due at one instant are activated in priority order, smallest first",
                    c.name,
                    c.priority,
                    g17(t_n)
                ));
            }
        }
        let result = self.run_partition(i, t_n, period);
        if let Err(e) = result {
            return self.model_failed(format!(
                "{func}: clock {} tick {} at t = {}: {e}",
                c.name,
                c.next,
                g17(t_n)
            ));
        }
        if let Some(se) = self.fmi3.as_mut().and_then(|f| f.se.as_mut()) {
            se.clocks[i].next = c.next + 1;
            se.last = Some((t_n, c.priority, i));
        }
        self.time = self.time.max(t_n);
        OK
    }

    /// One tick of partition `i`: a partitioned model's own `activate`; a periodic model's
    /// tick as in event mode (outputs from the inputs set, then the step over one period,
    /// the outputs of the tick shown until the next activation).
    fn run_partition(&mut self, i: usize, t: f64, h: f64) -> Result<(), crate::ModelError> {
        let values = &self.values;
        let Some(model) = self.model.as_mut() else {
            return Err("no model (internal error)".into());
        };
        if M::INFO.is_scheduled() {
            model.activate(values, i, t, h)?;
            self.held = None;
        } else {
            model.outputs(values, t)?;
            let before = model.clone();
            model.step(values, t, h)?;
            self.held = Some(before);
            if let Some(ticks) = self.ticks.as_mut() {
                ticks.next += 1;
            }
        }
        self.outputs_dirty = true;
        Ok(())
    }
}
