//! The Co-Simulation state machines: FMI 2.0 (FMI 2.0.4 §4.2.4) and FMI 3.0 (FMI 3.0 §4.2.2,
//! with event mode and step mode): which call is legal in which state, as bit masks.

use std::fmt;

/// Where an instance is in its life cycle.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum State {
    /// After fmi2Instantiate or fmi2Reset.
    Instantiated,
    /// Between fmi2EnterInitializationMode and fmi2ExitInitializationMode.
    InitializationMode,
    /// Ready for fmi2DoStep (FMI 3.0: step mode).
    StepComplete,
    /// After fmi2Terminate.
    Terminated,
    /// A model error happened; only getters, state restore, reset and free are legal.
    Error,
    /// A panic happened; nothing but fmi2FreeInstance is legal.
    Fatal,
    /// FMI 3.0 only: event mode (clock activations, fmi3UpdateDiscreteStates).
    EventMode,
    /// FMI 3.0 Scheduled Execution only: clock activation mode (FMI 3.0 §5.2.2), where the
    /// importer activates model partitions.
    ClockActivation,
}

impl State {
    const fn bit(self) -> u8 {
        1 << self as u8
    }

    pub(crate) fn to_u8(self) -> u8 {
        self as u8
    }

    pub(crate) fn from_u8(b: u8) -> Option<State> {
        use State::*;
        [
            Instantiated,
            InitializationMode,
            StepComplete,
            Terminated,
            Error,
            Fatal,
            EventMode,
            // ClockActivation is not here: no FMU state is taken in it (Call3::FmuState).
        ]
        .get(b as usize)
        .copied()
    }
}

impl fmt::Display for State {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            State::Instantiated => "instantiated",
            State::InitializationMode => "initialization mode",
            State::StepComplete => "step complete",
            State::EventMode => "event mode",
            State::Terminated => "terminated",
            State::Error => "error",
            State::Fatal => "fatal",
            State::ClockActivation => "clock activation mode",
        })
    }
}

const INST: u8 = State::Instantiated.bit();
const INIT: u8 = State::InitializationMode.bit();
const STEP: u8 = State::StepComplete.bit();
const TERM: u8 = State::Terminated.bit();
const ERR: u8 = State::Error.bit();
const FATAL: u8 = State::Fatal.bit();
const EVENT: u8 = State::EventMode.bit();
const ACT: u8 = State::ClockActivation.bit();

/// A group of calls with one mask of the states they are legal in.
pub trait Legal: Copy {
    /// Is this call legal in `state`?
    fn legal(self, state: State) -> bool;
}

impl Legal for Call {
    fn legal(self, state: State) -> bool {
        self.allowed(state)
    }
}

impl Legal for Call3 {
    fn legal(self, state: State) -> bool {
        self.mask() & state.bit() != 0
    }
}

/// The groups of fmi3 calls that share an allowed-state mask (FMI 3.0 §4.2.2, Co-Simulation).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Call3 {
    /// fmi3SetDebugLogging.
    SetDebugLogging,
    /// fmi3EnterInitializationMode.
    EnterInitializationMode,
    /// fmi3ExitInitializationMode.
    ExitInitializationMode,
    /// fmi3EnterEventMode (step mode, eventModeUsed only).
    EnterEventMode,
    /// fmi3EnterStepMode and fmi3UpdateDiscreteStates.
    EventMode,
    /// fmi3Terminate (also legal in error, as fmi2Terminate).
    Terminate,
    /// fmi3Reset.
    Reset,
    /// fmi3Get{Float64,Int32,Boolean,...}.
    Get,
    /// fmi3Set{Float64,Int32,Boolean,...}.
    Set,
    /// fmi3GetClock, fmi3SetClock.
    Clock,
    /// fmi3GetInterval*, fmi3GetShift*.
    Interval,
    /// fmi3GetFMUState, fmi3SetFMUState, serialisation.
    FmuState,
    /// fmi3FreeFMUState, fmi3FreeInstance.
    Free,
    /// fmi3DoStep.
    DoStep,
    /// fmi3ActivateModelPartition (Scheduled Execution).
    Activate,
    /// A function this FMU does not provide: fmi3Error with a line saying so in every state
    /// but fatal.
    Unsupported,
}

impl Call3 {
    const fn mask(self) -> u8 {
        let all = INST | INIT | EVENT | STEP | TERM | ERR;
        match self {
            Call3::SetDebugLogging | Call3::Reset | Call3::Unsupported => all | ACT,
            // Scheduled Execution declares canGetAndSetFMUState = false.
            Call3::FmuState => all,
            Call3::EnterInitializationMode => INST,
            Call3::ExitInitializationMode => INIT,
            Call3::EnterEventMode | Call3::DoStep => STEP,
            Call3::EventMode | Call3::Clock => EVENT,
            // FMI 3.0 §5.2.2: fmi3ActivateModelPartition in clock activation mode only.
            Call3::Activate => ACT,
            Call3::Terminate => EVENT | STEP | ACT | ERR,
            Call3::Get => INIT | EVENT | STEP | ACT | TERM | ERR,
            Call3::Set => INST | INIT | EVENT | STEP | ACT,
            Call3::Interval => INIT | EVENT | ACT,
            Call3::Free => all | ACT | FATAL,
        }
    }
}

/// The groups of fmi2 calls that share an allowed-state mask.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Call {
    /// fmi2SetDebugLogging.
    SetDebugLogging,
    /// fmi2SetupExperiment.
    SetupExperiment,
    /// fmi2EnterInitializationMode.
    EnterInitializationMode,
    /// fmi2ExitInitializationMode.
    ExitInitializationMode,
    /// fmi2Terminate (also legal in error, so an importer can clean up).
    Terminate,
    /// fmi2Reset.
    Reset,
    /// fmi2Get{Real,Integer,Boolean,String}.
    Get,
    /// fmi2Set{Real,Integer,Boolean,String} (which variable may be set is checked per state too).
    Set,
    /// fmi2GetFMUstate, fmi2SetFMUstate, the three serialisation functions.
    FmuState,
    /// fmi2FreeFMUstate and fmi2FreeInstance: always legal, freeing is always safe.
    Free,
    /// fmi2GetDirectionalDerivative.
    DirectionalDerivative,
    /// fmi2SetRealInputDerivatives.
    SetInputDerivatives,
    /// fmi2GetRealOutputDerivatives.
    GetOutputDerivatives,
    /// fmi2DoStep.
    DoStep,
    /// fmi2CancelStep (we never return fmi2Pending, so never legal).
    CancelStep,
    /// fmi2Get*Status.
    Status,
}

impl Call {
    const fn mask(self) -> u8 {
        match self {
            Call::SetDebugLogging => INST | INIT | STEP | TERM | ERR,
            Call::SetupExperiment | Call::EnterInitializationMode => INST,
            Call::ExitInitializationMode => INIT,
            Call::Terminate => STEP | ERR,
            Call::Reset => INST | INIT | STEP | TERM | ERR,
            Call::Get => INIT | STEP | TERM | ERR,
            Call::Set => INST | INIT | STEP,
            Call::FmuState => INST | INIT | STEP | TERM | ERR,
            Call::Free => INST | INIT | STEP | TERM | ERR | FATAL,
            Call::DirectionalDerivative => INIT | STEP | TERM | ERR,
            Call::SetInputDerivatives => INST | INIT | STEP,
            Call::GetOutputDerivatives => STEP | TERM | ERR,
            Call::DoStep => STEP,
            Call::CancelStep => 0,
            Call::Status => STEP | TERM | ERR,
        }
    }

    /// Is this call legal in `state`?
    pub const fn allowed(self, state: State) -> bool {
        self.mask() & state.bit() != 0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn masks() {
        assert!(Call::DoStep.allowed(State::StepComplete));
        assert!(!Call::DoStep.allowed(State::InitializationMode));
        assert!(!Call::Get.allowed(State::Instantiated));
        assert!(Call::Free.allowed(State::Fatal));
        assert!(!Call::Reset.allowed(State::Fatal));
        for b in 0..7 {
            assert_eq!(State::from_u8(b).unwrap().to_u8(), b);
        }
        assert_eq!(State::from_u8(7), None);
        // FMI 3.0: event mode is its own state; nothing of FMI 2.0 is legal there.
        assert!(Call3::EventMode.legal(State::EventMode));
        // Scheduled Execution: activations in clock activation mode only, no steps there.
        assert!(Call3::Activate.legal(State::ClockActivation));
        assert!(!Call3::Activate.legal(State::StepComplete));
        assert!(!Call3::DoStep.legal(State::ClockActivation));
        assert!(!Call3::FmuState.legal(State::ClockActivation));
        assert!(!Call3::DoStep.legal(State::EventMode));
        assert!(Call3::EnterEventMode.legal(State::StepComplete));
        assert!(!Call3::Clock.legal(State::StepComplete));
        assert!(!Call::DoStep.allowed(State::EventMode) && !Call::Get.allowed(State::EventMode));
        assert!(Call3::Free.legal(State::Fatal) && !Call3::Unsupported.legal(State::Fatal));
    }
}
