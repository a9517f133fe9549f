//! FMI 2.0 Co-Simulation state machine (FMI 2.0.4 §4.2.4): which call is legal in which state,
//! as bit masks like Reference-FMUs' `MASK_fmi2*`.

use std::fmt;

/// Where an instance is in its life cycle.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum State {
    /// After fmi2Instantiate or fmi2Reset.
    Instantiated,
    /// Between fmi2EnterInitializationMode and fmi2ExitInitializationMode.
    InitializationMode,
    /// Ready for fmi2DoStep.
    StepComplete,
    /// After fmi2Terminate.
    Terminated,
    /// A model error happened; only getters, state restore, reset and free are legal.
    Error,
    /// A panic happened; nothing but fmi2FreeInstance is legal.
    Fatal,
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
            State::Terminated => "terminated",
            State::Error => "error",
            State::Fatal => "fatal",
        })
    }
}

const INST: u8 = State::Instantiated.bit();
const INIT: u8 = State::InitializationMode.bit();
const STEP: u8 = State::StepComplete.bit();
const TERM: u8 = State::Terminated.bit();
const ERR: u8 = State::Error.bit();
const FATAL: u8 = State::Fatal.bit();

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
        for b in 0..6 {
            assert_eq!(State::from_u8(b).unwrap().to_u8(), b);
        }
        assert_eq!(State::from_u8(6), None);
    }
}
