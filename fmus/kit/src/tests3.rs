//! FMI 3.0 kit tests through the generic fmi3 entry points (`export3.rs`), as an importer
//! calls them: state machine, clock in event mode on and off, arrays, FMU state.

use crate::export;
use crate::export3 as e3;
use crate::state::Call3;
use crate::sys3::*;
use crate::*;
use std::ffi::{CStr, CString, c_char, c_void};
use std::sync::Mutex;

const OK: fmi3Status = fmi3Status_fmi3OK;
const ERR: fmi3Status = fmi3Status_fmi3Error;

/// a: input vector, r: input 3x3 matrix, b = 2 a (elementwise), s = sum of r, flag = a1 > 0.
#[derive(Clone, Debug)]
struct Arr {
    b: [f64; 3],
    s: f64,
    flag: bool,
}

const A: Variable = Variable::real("a", 0)
    .vector(3)
    .input()
    .starts(&[1.0, 2.0, 3.0]);
const R: Variable = Variable::real("R", 3).matrix(3, 3).input().start(0.0);
const B: Variable = Variable::real("b", 12)
    .vector(3)
    .output()
    .depends_elementwise(&A);
const S: Variable = Variable::real("s", 15).output().depends_on(&[R]);
const FLAG: Variable = Variable::boolean("flag", 16).output().depends_on(&[A]);
const N: Variable = Variable::integer("n", 17).input().start_int(4);

impl Model for Arr {
    const INFO: ModelInfo = ModelInfo::continuous("arr", "arrays");
    const VARIABLES: &'static [Variable] = variables![&[A, R, B, S, FLAG, N]];
    fn new(_: &Values) -> Result<Self, ModelError> {
        Ok(Arr {
            b: [0.0; 3],
            s: 0.0,
            flag: false,
        })
    }
    fn outputs(&mut self, v: &Values, _: f64) -> Result<(), ModelError> {
        let a: [f64; 3] = v.reals(A);
        self.b = a.map(|x| 2.0 * x);
        self.s = v.reals::<9>(R).iter().sum();
        self.flag = a[0] > 0.0;
        Ok(())
    }
    fn get(&self, vr: u32) -> Option<Value> {
        read!(vr; B => self.b, S => self.s, FLAG => self.flag)
    }
    state!();
}

/// Periodic at 1/120 s, as the FMI 2.0 tests' `Tick`: z counts ticks, y = u + z sampled.
#[derive(Clone, Debug)]
struct Tick3 {
    z: f64,
    y: f64,
    last_t: f64,
}

const U: Variable = Variable::real("u", 1).input().start(0.0);

impl Model for Tick3 {
    const INFO: ModelInfo = ModelInfo::periodic("tick", "counts", 1, 120);
    const VARIABLES: &'static [Variable] = &[
        Variable::real("z", 0).sampled().no_feedthrough(),
        U,
        Variable::real("y", 2).sampled().depends_on(&[U]),
        Variable::real("last_t", 3).sampled().no_feedthrough(),
    ];
    fn new(_: &Values) -> Result<Self, ModelError> {
        Ok(Tick3 {
            z: 0.0,
            y: 0.0,
            last_t: -1.0,
        })
    }
    fn step(&mut self, _: &Values, t: f64, _: f64) -> Result<(), ModelError> {
        self.z += 1.0;
        self.last_t = t;
        Ok(())
    }
    fn outputs(&mut self, v: &Values, _: f64) -> Result<(), ModelError> {
        self.y = v.real(1) + self.z;
        Ok(())
    }
    fn get(&self, vr: u32) -> Option<Value> {
        Some(Value::Real(match vr {
            0 => self.z,
            2 => self.y,
            3 => self.last_t,
            _ => return None,
        }))
    }
    state!(z: f64, y: f64, last_t: f64);
}

// Tick3: time is vr 4, the clock vr 5 (the next free vrs, xml3.rs).
const TIME: u32 = 4;
const CLOCK: u32 = 5;

/// The messages of one instance (its instanceEnvironment).
type Messages = Mutex<Vec<String>>;

unsafe extern "C" fn log_message(
    env: fmi3InstanceEnvironment,
    _status: fmi3Status,
    _category: fmi3String,
    message: fmi3String,
) {
    // SAFETY: env is the test's Messages, message a C string from the kit.
    let (log, msg) = unsafe { (&*(env as *const Messages), CStr::from_ptr(message)) };
    log.lock().unwrap().push(msg.to_string_lossy().into_owned());
}

struct I3<M: Model> {
    c: fmi3Instance,
    log: Box<Messages>,
    _m: std::marker::PhantomData<M>,
}

impl<M: Model> I3<M> {
    fn new(event_mode_used: bool) -> Self {
        let log: Box<Messages> = Box::default();
        let token =
            CString::new(xml3::instantiation_token("m", &M::INFO, M::VARIABLES).unwrap()).unwrap();
        // SAFETY: valid strings and callback; the Messages box outlives the instance.
        let c = unsafe {
            e3::instantiate_cs::<M>(
                "m",
                c"inst".as_ptr(),
                token.as_ptr(),
                event_mode_used,
                true,
                &*log as *const Messages as *mut c_void,
                Some(log_message),
            )
        };
        I3 {
            c,
            log,
            _m: std::marker::PhantomData,
        }
    }
    fn last(&self) -> String {
        self.log.lock().unwrap().last().cloned().unwrap_or_default()
    }
    fn init(&self, t0: f64) {
        // SAFETY: a live instance.
        unsafe {
            assert_eq!(
                e3::enter_initialization_mode::<M>(self.c, t0, false, 0.0),
                OK
            );
            assert_eq!(
                e3::exit_initialization_mode::<M>(self.c),
                OK,
                "{}",
                self.last()
            );
        }
    }
    fn get(&self, vrs: &[u32], n: usize) -> Result<Vec<f64>, String> {
        let mut out = vec![0.0; n];
        // SAFETY: arrays of the lengths given.
        let s =
            unsafe { e3::get_float64::<M>(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), n) };
        if s == OK { Ok(out) } else { Err(self.last()) }
    }
    fn set(&self, vrs: &[u32], v: &[f64]) -> Result<(), String> {
        // SAFETY: arrays of the lengths given.
        let s =
            unsafe { e3::set_float64::<M>(self.c, vrs.as_ptr(), vrs.len(), v.as_ptr(), v.len()) };
        if s == OK { Ok(()) } else { Err(self.last()) }
    }
    fn step(&self, t: f64, h: f64) -> (fmi3Status, bool, f64) {
        let (mut ev, mut term, mut early, mut last) = (true, true, true, -1.0);
        // SAFETY: valid out-pointers.
        let s =
            unsafe { e3::do_step::<M>(self.c, t, h, &mut ev, &mut term, &mut early, &mut last) };
        if s == OK {
            assert!(!term && !early);
        }
        (s, ev, last)
    }
    fn update(&self) -> (fmi3Status, Option<f64>) {
        let mut b = [true; 5];
        let mut next = 0.0;
        let [a, t, n, v, d] = &mut b;
        // SAFETY: valid out-pointers.
        let s = unsafe { e3::update_discrete_states::<M>(self.c, a, t, n, v, d, &mut next) };
        if s == OK {
            assert!(!b[0] && !b[1] && !b[2] && !b[3]);
        }
        (s, b[4].then_some(next))
    }
    fn set_clock(&self, on: bool) -> fmi3Status {
        let v = [on as u8];
        // SAFETY: one vr, one value.
        unsafe { e3::clock_access::<M>(self.c, true, &CLOCK, 1, v.as_ptr() as *mut u8) }
    }
    fn call(&self, f: unsafe fn(fmi3Instance) -> fmi3Status) -> fmi3Status {
        // SAFETY: a live instance.
        unsafe { f(self.c) }
    }
}

impl<M: Model> Drop for I3<M> {
    fn drop(&mut self) {
        // SAFETY: from instantiate, freed once.
        unsafe { export::free_instance::<M>(self.c) }
    }
}

#[test]
fn arrays_take_product_of_dimensions_values_from_one_vr() {
    let i = I3::<Arr>::new(false);
    assert!(!i.c.is_null(), "{}", i.last());
    i.init(0.0);
    // a (3 values) then R (9): 12 values for two value references.
    assert_eq!(i.get(&[0], 3).unwrap(), [1.0, 2.0, 3.0]);
    let r: Vec<f64> = (1..=9).map(f64::from).collect();
    i.set(&[3], &r).unwrap();
    assert_eq!(i.get(&[12, 15], 4).unwrap(), [2.0, 4.0, 6.0, 45.0]);
    let mut both = vec![-1.0, 0.0, 0.0];
    both.extend(&r);
    i.set(&[0, 3], &both).unwrap();
    assert_eq!(i.get(&[12], 3).unwrap(), [-2.0, 0.0, 0.0]);
    // Wrong nValues, an element's FMI 2.0 vr, the clock's type and a Boolean read as bytes.
    let e = i.get(&[0], 2).unwrap_err();
    assert!(
        e.contains("nValues = 2, but the 1 variables hold 3 values"),
        "{e}"
    );
    let e = i.set(&[3], &r[..8]).unwrap_err();
    assert!(e.contains("nValues = 8") && e.contains("hold 9"), "{e}");
    let e = i.get(&[1], 1).unwrap_err();
    assert!(e.contains("unknown value reference 1 (it is element a[2] of array a, whose FMI 3.0 value reference is 0)"), "{e}");
    let e = i.get(&[16], 1).unwrap_err();
    assert!(e.contains("flag") && e.contains("Boolean"), "{e}");
    let mut flag = [7u8];
    // SAFETY: one vr, one value.
    let s = unsafe { e3::get_boolean::<Arr>(i.c, &16, 1, flag.as_mut_ptr() as *mut bool, 1) };
    assert_eq!((s, flag[0]), (OK, 0));
    let mut n = [0i32];
    // SAFETY: one vr, one value.
    let s = unsafe { e3::get_int32::<Arr>(i.c, &17, 1, n.as_mut_ptr(), 1) };
    assert_eq!((s, n[0]), (OK, 4));
    // The added independent variable is time (vr 18 = one past the largest).
    assert_eq!(i.get(&[18], 1).unwrap(), [0.0]);
    assert_eq!(i.step(0.0, 0.25), (OK, false, 0.25));
    assert_eq!(i.get(&[18], 1).unwrap(), [0.25]);
    let e = i.set(&[18], &[1.0]).unwrap_err();
    assert!(e.contains("cannot be set"), "{e}");
}

#[test]
fn the_state_machine_refuses_illegal_calls_with_a_line() {
    let i = I3::<Tick3>::new(true);
    assert_eq!(i.step(0.0, 0.1).0, ERR);
    assert_eq!(i.last(), "fmi3DoStep: illegal call in state instantiated");
    assert_eq!(i.call(e3::exit_initialization_mode::<Tick3>), ERR);
    assert_eq!(
        i.last(),
        "fmi3ExitInitializationMode: illegal call in state instantiated"
    );
    i.init(0.0);
    // eventModeUsed: event mode after initialisation; no doStep there.
    assert_eq!(i.step(0.0, 0.1).0, ERR);
    assert_eq!(i.last(), "fmi3DoStep: illegal call in state event mode");
    assert_eq!(i.call(e3::enter_event_mode::<Tick3>), ERR);
    assert_eq!(
        i.last(),
        "fmi3EnterEventMode: illegal call in state event mode"
    );
    assert_eq!(i.call(e3::enter_step_mode::<Tick3>), OK);
    assert_eq!(i.update().0, ERR);
    assert_eq!(
        i.last(),
        "fmi3UpdateDiscreteStates: illegal call in state step complete"
    );
    assert_eq!(i.set_clock(true), ERR);
    assert_eq!(
        i.last(),
        "fmi3SetClock: illegal call in state step complete"
    );
    assert_eq!(i.call(e3::terminate::<Tick3>), OK);
    assert_eq!(i.call(e3::enter_event_mode::<Tick3>), ERR);
    assert_eq!(
        i.last(),
        "fmi3EnterEventMode: illegal call in state terminated"
    );
    assert_eq!(i.call(e3::reset::<Tick3>), OK);
    i.init(0.0);
    // Unsupported functions: an error saying why, in a legal state.
    // SAFETY: a live instance.
    let s =
        unsafe { e3::unsupported::<Tick3>(i.c, "fmi3SetTime", "Model Exchange is not supported") };
    assert_eq!(
        (s, i.last().as_str()),
        (
            ERR,
            "fmi3SetTime: not supported (Model Exchange is not supported)"
        )
    );
    // Without event mode, fmi3EnterEventMode is refused (FMI 3.0 §4.2.3).
    let j = I3::<Tick3>::new(false);
    j.init(0.0);
    assert_eq!(j.call(e3::enter_event_mode::<Tick3>), ERR);
    assert!(j.last().contains("eventModeUsed = false"), "{}", j.last());
    // A continuous FMU has no event mode: eventModeUsed = true fails instantiation.
    let k = I3::<Arr>::new(true);
    assert!(k.c.is_null());
    assert!(k.last().contains("hasEventMode = false"), "{}", k.last());
    // NULL instance: an error, no crash.
    // SAFETY: NULL is handled.
    assert_eq!(unsafe { e3::terminate::<Tick3>(std::ptr::null_mut()) }, ERR);
}

#[test]
fn event_mode_ticks_at_update_discrete_states_on_the_exact_120_hz_grid() {
    let i = I3::<Tick3>::new(true);
    i.init(0.0);
    let mut t = 0.0;
    for k in 0..240u32 {
        // At tick k (event mode): activate, set u, read live y = u + z, update, read held.
        assert_eq!(i.set_clock(true), OK, "{}", i.last());
        i.set(&[1], &[10.0 * f64::from(k)]).unwrap();
        let live = i.get(&[0, 2], 2).unwrap();
        assert_eq!(live, [f64::from(k), 11.0 * f64::from(k)]);
        let (s, next) = i.update();
        assert_eq!(s, OK);
        let next = next.unwrap();
        assert_eq!(next, f64::from(k + 1) / 120.0, "tick k+1 exactly");
        // Held: the outputs of tick k as read before its update (last_t of tick k - 1).
        let last_t = if k == 0 {
            -1.0
        } else {
            f64::from(k - 1) / 120.0
        };
        assert_eq!(
            i.get(&[0, 2, 3], 3).unwrap(),
            [f64::from(k), 11.0 * f64::from(k), last_t]
        );
        assert_eq!(i.call(e3::enter_step_mode::<Tick3>), OK);
        // Two steps per period: outputs held, time moves, the event is due at the tick.
        let h = (next - t) / 2.0;
        assert_eq!(i.step(t, h), (OK, false, t + h));
        assert_eq!(i.get(&[0], 1).unwrap(), [f64::from(k)]);
        let (s, ev, last) = i.step(t + h, next - (t + h));
        assert_eq!((s, ev, last), (OK, true, next));
        t = next;
        assert_eq!(i.call(e3::enter_event_mode::<Tick3>), OK);
    }
    assert_eq!(i.get(&[TIME], 1).unwrap(), [2.0]);
    // Activating the clock off its grid, or stepping past a tick not activated, is an error.
    assert_eq!(i.call(e3::enter_step_mode::<Tick3>), OK);
    let (s, _, _) = i.step(t, 0.5 / 120.0);
    assert_eq!(s, ERR);
    assert!(
        i.last().contains("passes tick 240 of the clock at t = 2"),
        "{}",
        i.last()
    );
}

#[test]
fn event_mode_clock_activation_must_be_on_a_tick() {
    let i = I3::<Tick3>::new(true);
    i.init(0.0);
    assert_eq!(i.set_clock(true), OK);
    assert_eq!(
        i.call(e3::enter_step_mode::<Tick3>),
        OK,
        "a pending tick runs here"
    );
    assert_eq!(i.get(&[3], 1).unwrap(), [-1.0], "held outputs of tick 0");
    assert_eq!(i.step(0.0, 0.004), (OK, false, 0.004));
    assert_eq!(i.call(e3::enter_event_mode::<Tick3>), OK);
    assert_eq!(i.set_clock(true), ERR);
    assert!(
        i.last().contains("activated at t = 0.0040000000000000001, but its next activation (tick 1) is at t = 0.0083333333333333332"),
        "{}",
        i.last()
    );
    // Not the clock's vr.
    let v = [1u8];
    // SAFETY: one vr, one value.
    let s = unsafe { e3::clock_access::<Tick3>(i.c, true, &2, 1, v.as_ptr() as *mut u8) };
    assert_eq!(s, ERR);
    assert!(
        i.last()
            .contains("value reference 2 is not a clock (the clock is 5)"),
        "{}",
        i.last()
    );
    // The clock is no Float64.
    let e = i.get(&[CLOCK], 1).unwrap_err();
    assert!(e.contains("it is the clock"), "{e}");
}

#[test]
fn without_event_mode_ticks_run_in_do_step_as_in_fmi2() {
    let i = I3::<Tick3>::new(false);
    i.init(0.0);
    let mut t = 0.0;
    for k in 0..120u32 {
        let live = i.get(&[0], 1).unwrap();
        assert_eq!(live, [f64::from(k)]);
        let next = f64::from(k + 1) / 120.0;
        assert_eq!(
            i.step(t, next - t),
            (OK, false, next),
            "no event without event mode"
        );
        t = next;
    }
    assert_eq!(i.get(&[0, 3], 2).unwrap(), [120.0, 119.0 / 120.0]);
}

#[test]
fn clock_interval_is_exact_and_constant() {
    let i = I3::<Tick3>::new(true);
    // SAFETY: a live instance.
    unsafe {
        assert_eq!(
            e3::enter_initialization_mode::<Tick3>(i.c, 0.0, false, 0.0),
            OK
        )
    };
    let (mut num, mut den, mut q) = ([0u64], [0u64], [9u32]);
    // SAFETY: one vr, arrays of one.
    let s = unsafe {
        e3::timing::<Tick3>(
            i.c,
            "fmi3GetIntervalFraction",
            e3::Timing::IntervalFraction,
            &CLOCK,
            1,
            num.as_mut_ptr() as *mut c_void,
            den.as_mut_ptr(),
            q.as_mut_ptr(),
        )
    };
    assert_eq!((s, num[0], den[0]), (OK, 1, 120));
    assert_eq!(
        q[0], fmi3IntervalQualifier_fmi3IntervalUnchanged,
        "constant"
    );
    let mut x = [0.0];
    // SAFETY: as above.
    let s = unsafe {
        e3::timing::<Tick3>(
            i.c,
            "fmi3GetIntervalDecimal",
            e3::Timing::IntervalDecimal,
            &CLOCK,
            1,
            x.as_mut_ptr() as *mut c_void,
            std::ptr::null_mut(),
            q.as_mut_ptr(),
        )
    };
    assert_eq!((s, x[0]), (OK, 1.0 / 120.0));
    // SAFETY: as above, a NULL qualifier array.
    let s = unsafe {
        e3::timing::<Tick3>(
            i.c,
            "fmi3GetIntervalDecimal",
            e3::Timing::IntervalDecimal,
            &CLOCK,
            1,
            x.as_mut_ptr() as *mut c_void,
            std::ptr::null_mut(),
            std::ptr::null_mut(),
        )
    };
    assert_eq!(s, ERR);
}

#[test]
fn fmu_state_round_trips_in_event_mode() {
    let i = I3::<Tick3>::new(true);
    i.init(0.0);
    assert_eq!(i.set_clock(true), OK);
    assert_eq!(i.update().0, OK);
    assert_eq!(i.call(e3::enter_step_mode::<Tick3>), OK);
    let mut s: fmi3FMUState = std::ptr::null_mut();
    // SAFETY: live instance, valid out-pointer.
    unsafe {
        assert_eq!(
            export::get_fmu_state::<Tick3>("fmi3GetFMUState", Call3::FmuState, i.c, &mut s),
            OK
        );
        let mut size = 0;
        assert_eq!(
            export::serialized_fmu_state_size::<Tick3>("x", Call3::FmuState, i.c, s, &mut size),
            OK
        );
        let mut bytes = vec![0 as c_char; size];
        assert_eq!(
            export::serialize_fmu_state::<Tick3>(
                "x",
                Call3::FmuState,
                i.c,
                s,
                bytes.as_mut_ptr(),
                size
            ),
            OK
        );
        let before = i.get(&[0, 3], 2).unwrap();
        let h = 1.0 / 120.0;
        assert_eq!(i.step(0.0, h).0, OK);
        assert_eq!(i.call(e3::enter_event_mode::<Tick3>), OK);
        assert_eq!(i.set_clock(true), OK);
        assert_eq!(i.update().0, OK);
        assert_ne!(i.get(&[0, 3], 2).unwrap(), before);
        let mut s2: fmi3FMUState = std::ptr::null_mut();
        assert_eq!(
            export::deserialize_fmu_state::<Tick3>(
                "x",
                Call3::FmuState,
                i.c,
                bytes.as_ptr(),
                size,
                &mut s2
            ),
            OK
        );
        assert_eq!(
            export::set_fmu_state::<Tick3>("x", Call3::FmuState, i.c, s2),
            OK
        );
        assert_eq!(i.get(&[0, 3], 2).unwrap(), before);
        assert_eq!(i.get(&[TIME], 1).unwrap(), [0.0]);
        assert_eq!(i.step(0.0, h), (OK, true, h), "back in step mode at t = 0");
        for st in [&mut s, &mut s2] {
            assert_eq!(
                export::free_fmu_state::<Tick3>("x", Call3::Free, i.c, st),
                OK
            );
        }
    }
}

// ---- Scheduled Execution (FMI 3.0 §5) ----

/// Two partitions: `slow` (1/4 s, priority 0) counts its ticks in `n_slow`; `fast` (1/10 s,
/// priority 1) shows `y = u + n_slow` (a clocked variable of the other partition) and counts
/// in `n_fast`; `last_t` is the time of the last activation.
#[derive(Clone, Debug)]
struct Two {
    n_slow: f64,
    n_fast: f64,
    y: f64,
    last_t: f64,
}

const TU: Variable = Variable::real("u", 0).input().start(0.5);
const N_SLOW: Variable = Variable::real("n_slow", 1).sampled();
const N_FAST: Variable = Variable::real("n_fast", 2).sampled();
const TY: Variable = Variable::real("y", 3).sampled();
const LAST_T: Variable = Variable::real("last_t", 4).sampled();
const TWO_PARTITIONS: &[Partition] = &[
    Partition::new("slow", "slow partition", 1, 4, 0, &[N_SLOW]),
    Partition::new("fast", "fast partition", 1, 10, 1, &[N_FAST, TY, LAST_T]),
];
// Two: time is vr 5, the clocks 6 (slow) and 7 (fast).
const SLOW: u32 = 6;
const FAST: u32 = 7;

impl Model for Two {
    const INFO: ModelInfo = ModelInfo::scheduled("two", "two partitions", TWO_PARTITIONS);
    const VARIABLES: &'static [Variable] = variables![&[TU, N_SLOW, N_FAST, TY, LAST_T]];
    fn new(_: &Values) -> Result<Self, ModelError> {
        Ok(Two {
            n_slow: 0.0,
            n_fast: 0.0,
            y: 0.0,
            last_t: -1.0,
        })
    }
    fn activate(&mut self, v: &Values, p: usize, t: f64, _h: f64) -> Result<(), ModelError> {
        match p {
            0 => self.n_slow += 1.0,
            _ => {
                self.y = v.real(TU) + self.n_slow;
                self.n_fast += 1.0;
            }
        }
        self.last_t = t;
        Ok(())
    }
    fn get(&self, vr: u32) -> Option<Value> {
        read!(vr; N_SLOW => self.n_slow, N_FAST => self.n_fast, TY => self.y, LAST_T => self.last_t)
    }
    state!();
}

impl<M: Model> I3<M> {
    fn new_se(lock: fmi3LockPreemptionCallback) -> Self {
        let log: Box<Messages> = Box::default();
        let token =
            CString::new(xml3::instantiation_token("m", &M::INFO, M::VARIABLES).unwrap()).unwrap();
        // SAFETY: valid strings and callbacks; the Messages box outlives the instance.
        let c = unsafe {
            e3::instantiate_se::<M>(
                "m",
                c"inst".as_ptr(),
                token.as_ptr(),
                true,
                &*log as *const Messages as *mut c_void,
                Some(log_message),
                None,
                lock,
                lock,
            )
        };
        I3 {
            c,
            log,
            _m: std::marker::PhantomData,
        }
    }
    fn activate(&self, clock: u32, t: f64) -> Result<(), String> {
        // SAFETY: a live instance.
        let s = unsafe { e3::activate_model_partition::<M>(self.c, clock, t) };
        if s == OK { Ok(()) } else { Err(self.last()) }
    }
}

thread_local! {
    static LOCKS: std::cell::Cell<u32> = const { std::cell::Cell::new(0) };
}
unsafe extern "C" fn count_lock() {
    LOCKS.with(|l| l.set(l.get() + 1));
}

#[test]
fn scheduled_execution_runs_each_partition_at_its_ticks() {
    let i = I3::<Two>::new_se(Some(count_lock));
    assert!(!i.c.is_null(), "{}", i.last());
    // Not before initialisation: clock activation mode comes after it.
    let e = i.activate(FAST, 0.0).unwrap_err();
    assert!(e.contains("illegal call in state instantiated"), "{e}");
    i.init(0.0);
    // In clock activation mode fmi3DoStep and event mode do not exist.
    assert_eq!(i.step(0.0, 0.1).0, ERR);
    assert!(
        i.last()
            .contains("illegal call in state clock activation mode")
    );
    // t = 0: both tick, slow first (priority 0); y reads the slow partition's count.
    i.set(&[0], &[2.0]).unwrap();
    i.activate(SLOW, 0.0).unwrap();
    i.activate(FAST, 0.0).unwrap();
    assert_eq!(i.get(&[1, 2, 3, 4], 4).unwrap(), [1.0, 1.0, 3.0, 0.0]);
    // Ticks 1 and 2 of fast, then t = 0.25: slow only (0.25 is no tenth).
    i.activate(FAST, 0.1).unwrap();
    i.activate(FAST, 0.2).unwrap();
    i.activate(SLOW, 0.25).unwrap();
    assert_eq!(i.get(&[1, 2, 3, 4], 4).unwrap(), [2.0, 3.0, 3.0, 0.25]);
    // An input set between activations changes nothing until the next one.
    i.set(&[0], &[10.0]).unwrap();
    assert_eq!(i.get(&[3], 1).unwrap(), [3.0]);
    i.activate(FAST, 0.30000000000000004).unwrap();
    assert_eq!(i.get(&[3, 5], 2).unwrap(), [12.0, 0.3]);
    // lockPreemption and unlockPreemption around each of the 6 activations, and around a
    // refused one too.
    assert_eq!(LOCKS.with(|l| l.get()), 12);
    assert!(i.activate(FAST, 0.35).is_err());
    assert_eq!(LOCKS.with(|l| l.get()), 14);
    // The exact intervals of the clocks.
    let (mut num, mut den, mut q) = ([0u64; 2], [0u64; 2], [0; 2]);
    // SAFETY: two vrs, two slots per array.
    let s = unsafe {
        e3::timing::<Two>(
            i.c,
            "fmi3GetIntervalFraction",
            e3::Timing::IntervalFraction,
            [SLOW, FAST].as_ptr(),
            2,
            num.as_mut_ptr() as *mut c_void,
            den.as_mut_ptr(),
            q.as_mut_ptr(),
        )
    };
    assert_eq!((s, num, den), (OK, [1, 1], [4, 10]), "{}", i.last());
    assert_eq!(i.call(e3::terminate::<Two>), OK);
}

#[test]
fn scheduled_execution_refuses_wrong_clocks_times_and_orders() {
    let i = I3::<Two>::new_se(None);
    i.init(0.0);
    let e = i.activate(99, 0.0).unwrap_err();
    assert!(
        e.contains("value reference 99 is not an input clock of this FMU (its clocks: slow (vr 6), fast (vr 7))"),
        "{e}"
    );
    // Not at the same instant against the priorities.
    i.activate(FAST, 0.0).unwrap();
    let e = i.activate(SLOW, 0.0).unwrap_err();
    assert!(
        e.contains("clock slow (priority 0) activated at t = 0 after clock fast (priority 1) at the same instant"),
        "{e}"
    );
    let i = I3::<Two>::new_se(None);
    i.init(0.0);
    i.activate(SLOW, 0.0).unwrap();
    i.activate(FAST, 0.0).unwrap();
    // Off the grid, a skipped tick, a tick run already, time going back.
    let e = i.activate(FAST, 0.15).unwrap_err();
    assert!(
        e.contains("t = 0.14999999999999999 is not a tick of clock fast (interval 1/10 s from t = 0); its next tick is 1 at t = 0.10000000000000001"),
        "{e}"
    );
    let e = i.activate(FAST, 0.2).unwrap_err();
    assert!(
        e.contains("(tick 2), but its tick 1 at t = 0.10000000000000001 was never activated"),
        "{e}"
    );
    let e = i.activate(SLOW, 0.0).unwrap_err();
    assert!(
        e.contains("(tick 0), which has run already; its next tick is 1 at t = 0.25"),
        "{e}"
    );
    i.activate(FAST, 0.1).unwrap();
    i.activate(FAST, 0.2).unwrap();
    i.activate(FAST, 0.3).unwrap();
    let e = i.activate(SLOW, 0.25).unwrap_err();
    assert!(
        e.contains("clock slow activated at t = 0.25, before the last activation (clock fast at t = 0.29999999999999999)"),
        "{e}"
    );
    // Within the tolerance of the Co-Simulation path a tick is the tick.
    i.activate(FAST, 0.4 + 1e-9).unwrap();
    assert_eq!(i.get(&[4], 1).unwrap(), [0.4]);
    // fmi3Reset: back to tick 0.
    assert_eq!(i.call(e3::reset::<Two>), OK);
    i.init(0.0);
    i.activate(SLOW, 0.0).unwrap();
}

#[test]
fn a_model_with_partitions_is_scheduled_execution_only() {
    let xml = xml3::model_description("two", &Two::INFO, Two::VARIABLES).unwrap();
    assert!(!xml.contains("<CoSimulation"));
    assert!(xml.contains(
        r#"<ScheduledExecution modelIdentifier="two" canGetAndSetFMUState="false" canSerializeFMUState="false"/>"#
    ));
    assert!(xml.contains(r#"<Clock name="slow" valueReference="6" description="slow partition" causality="input" variability="discrete" intervalVariability="constant" intervalDecimal="0.25" supportsFraction="true" resolution="4" intervalCounter="1" priority="0"/>"#), "{xml}");
    assert!(xml.contains(r#"name="y" valueReference="3" causality="output" variability="discrete" initial="calculated" clocks="7""#), "{xml}");
    assert!(xml.contains(r#"name="n_slow" valueReference="1" causality="output" variability="discrete" initial="calculated" clocks="6""#), "{xml}");
    // No FMI 2.0 description, and Co-Simulation is refused.
    assert!(xml::model_description("two", &Two::INFO, Two::VARIABLES).is_err());
    let i = I3::<Two>::new(false);
    assert!(i.c.is_null());
    assert!(
        i.last().contains("Scheduled Execution only"),
        "{}",
        i.last()
    );
    // A periodic model offers both, its clock with priority 0.
    let xml = xml3::model_description("tick", &Tick3::INFO, Tick3::VARIABLES).unwrap();
    assert!(xml.contains("<CoSimulation ") && xml.contains("<ScheduledExecution "));
    assert!(
        xml.contains(r#"intervalCounter="1" priority="0"/>"#),
        "{xml}"
    );
}

#[test]
fn a_periodic_model_in_scheduled_execution_ticks_at_each_activation() {
    let i = I3::<Tick3>::new_se(None);
    assert!(!i.c.is_null(), "{}", i.last());
    i.init(0.5);
    i.set(&[1], &[10.0]).unwrap();
    // Tick 0 at the start time: y = u + z before the update, z counts after it.
    i.activate(CLOCK, 0.5).unwrap();
    assert_eq!(i.get(&[2, 3], 2).unwrap(), [10.0, -1.0]);
    i.activate(CLOCK, 0.5 + 1.0 / 120.0).unwrap();
    assert_eq!(i.get(&[0, 2, 3], 3).unwrap(), [1.0, 11.0, 0.5]);
    let e = i.activate(CLOCK, 0.5 + 1.5 / 120.0).unwrap_err();
    assert!(e.contains("is not a tick of clock clock"), "{e}");
}
