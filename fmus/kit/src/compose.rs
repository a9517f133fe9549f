//! Models made of other models (FMI 3.0 Scheduled Execution FMUs that chain several FMUs'
//! models, e.g. fmus/robot_controller): each [`Part`] is one model with its own knowns, fed
//! from the composite's inputs and from the outputs the other parts showed, by name.

use crate::model::{Model, ModelError, Values};
use crate::table::{Causality, Value, Variable};

/// Which outputs of a part show as which of the composite's: (ours, the part's name).
pub type Outs = &'static [(Variable, &'static str)];
/// Which knowns of a part come from which of the composite's variables: (the part's name,
/// ours: an input or parameter of ours, or an output of ours another part shows).
pub type Ins = &'static [(&'static str, Variable)];

/// One element-wise link: `len` values between a part's vr and ours.
#[derive(Clone, Copy, Debug)]
pub struct Link {
    theirs: u32,
    ours: u32,
    len: u32,
    /// Ours is an input (else an output shown by another part).
    input: bool,
}

/// The link of `M`'s variable `name` to `ours`, or an error naming both when `M` has no such
/// variable or it differs from ours in type or size.
pub fn link<M: Model>(name: &str, ours: &Variable) -> Result<Link, ModelError> {
    let v = M::VARIABLES
        .iter()
        .find(|v| v.name == name)
        .ok_or_else(|| {
            ModelError::new(format!(
                "{} has no variable {name} (for {})",
                M::INFO.name,
                ours.name
            ))
        })?;
    if v.len() != ours.len() || v.ty != ours.ty {
        return Err(ModelError::new(format!(
            "{}.{name} and {} differ in type or size",
            M::INFO.name,
            ours.name
        )));
    }
    Ok(Link {
        theirs: v.vr,
        ours: ours.vr,
        len: v.len(),
        input: ours.causality == Causality::Input,
    })
}

/// [`link`] of each entry.
pub fn links_in<M: Model>(ins: Ins) -> Result<Vec<Link>, ModelError> {
    ins.iter()
        .map(|(name, ours)| link::<M>(name, ours))
        .collect()
}

/// One model of a composite, with its own knowns and the links of its outputs.
#[derive(Clone, Debug)]
pub struct Part<M: Model> {
    model: M,
    values: Values,
    outs: Vec<Link>,
}

impl<M: Model> Part<M> {
    /// The model from its start values, with `params` (its name, our parameter) set from
    /// ours; `outs` are the outputs it shows.
    pub fn new(values: &Values, params: Ins, outs: Outs) -> Result<Self, ModelError> {
        let mut own = Values::from_starts(M::VARIABLES);
        for l in links_in::<M>(params)? {
            for k in 0..l.len {
                if let Some(v) = values.get(l.ours + k) {
                    own.set(l.theirs + k, v);
                }
            }
        }
        let outs = outs
            .iter()
            .map(|(ours, name)| link::<M>(name, ours))
            .collect::<Result<_, _>>()?;
        Ok(Part {
            model: M::new(&own)?,
            values: own,
            outs,
        })
    }

    /// The model's `initialize` at t0.
    pub fn initialize(&mut self, t0: f64) -> Result<(), ModelError> {
        self.model.initialize(&self.values, t0)
    }

    /// Sets the knowns `links` from our inputs and the outputs shown (`shown`, by our vr);
    /// one not shown yet (before the first activation) keeps the value it was last set to.
    pub fn feed(&mut self, links: &[Link], values: &Values, shown: &[Option<Value>]) {
        for l in links {
            for k in 0..l.len {
                let v = if l.input {
                    values.get(l.ours + k)
                } else {
                    shown.get((l.ours + k) as usize).copied().flatten()
                };
                if let Some(v) = v {
                    self.values.set(l.theirs + k, v);
                }
            }
        }
    }

    /// The model's outputs at t (`Model::outputs`), written into `shown` by our vr.
    pub fn show(&mut self, t: f64, shown: &mut [Option<Value>]) -> Result<(), ModelError> {
        self.model.outputs(&self.values, t)?;
        for l in &self.outs {
            for k in 0..l.len {
                let v = self.model.get(l.theirs + k).ok_or_else(|| {
                    ModelError::new(format!(
                        "{}: no value for output vr {}",
                        M::INFO.name,
                        l.theirs + k
                    ))
                })?;
                if let Some(slot) = shown.get_mut((l.ours + k) as usize) {
                    *slot = Some(v);
                }
            }
        }
        Ok(())
    }

    /// The model's step from t over h, with the knowns as fed.
    pub fn step(&mut self, t: f64, h: f64) -> Result<(), ModelError> {
        self.model.step(&self.values, t, h)
    }
}
