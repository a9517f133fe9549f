//! FMU-state serialisation, written once: a model returns its state as a plain value
//! (`Model::State`) and the kit writes it with [`Persist`], little-endian, fixed-size values
//! without framing, `Option` as a flag byte and the value, `Vec`/`VecDeque` as a u64 length
//! and the items. Every read fails cleanly on truncated or corrupt input.

use crate::model::{ModelError, StateReader, StateWriter};
use crate::table::Value;
use nalgebra::{Const, SMatrix};
use std::collections::VecDeque;

/// A value the kit can write into a serialized FMU state and read back.
pub trait Persist: Sized {
    /// Append the value.
    fn save(&self, w: &mut StateWriter);
    /// Read a value written by `save`.
    fn load(r: &mut StateReader<'_>) -> Result<Self, ModelError>;
}

macro_rules! persist_number {
    ($($t:ty => $w:ident, $r:ident, $to:ty);* $(;)?) => {$(
        impl Persist for $t {
            fn save(&self, w: &mut StateWriter) {
                w.$w(*self as $to);
            }
            fn load(r: &mut StateReader<'_>) -> Result<Self, ModelError> {
                let x = r.$r()?;
                <$t>::try_from(x).map_err(|_| {
                    ModelError::new(format!("serialized FMU state: {x} is not a {}", stringify!($t)))
                })
            }
        }
    )*};
}
persist_number! {
    u64 => u64, u64, u64;
    u32 => u64, u64, u64;
    usize => u64, u64, u64;
    i32 => i32, i32, i32;
}

impl Persist for f64 {
    fn save(&self, w: &mut StateWriter) {
        w.f64(*self);
    }
    fn load(r: &mut StateReader<'_>) -> Result<Self, ModelError> {
        r.f64()
    }
}

impl Persist for i64 {
    fn save(&self, w: &mut StateWriter) {
        w.u64(*self as u64);
    }
    fn load(r: &mut StateReader<'_>) -> Result<Self, ModelError> {
        Ok(r.u64()? as i64)
    }
}

impl Persist for bool {
    fn save(&self, w: &mut StateWriter) {
        w.bool(*self);
    }
    fn load(r: &mut StateReader<'_>) -> Result<Self, ModelError> {
        r.bool()
    }
}

impl<T: Persist> Persist for Option<T> {
    fn save(&self, w: &mut StateWriter) {
        w.bool(self.is_some());
        if let Some(x) = self {
            x.save(w);
        }
    }
    fn load(r: &mut StateReader<'_>) -> Result<Self, ModelError> {
        r.bool()?.then(|| T::load(r)).transpose()
    }
}

impl<T: Persist, const N: usize> Persist for [T; N] {
    fn save(&self, w: &mut StateWriter) {
        self.iter().for_each(|x| x.save(w));
    }
    fn load(r: &mut StateReader<'_>) -> Result<Self, ModelError> {
        let items: Vec<T> = (0..N).map(|_| T::load(r)).collect::<Result<_, _>>()?;
        items
            .try_into()
            .map_err(|_| ModelError::new("serialized FMU state: array length"))
    }
}

/// The length of a sequence, which cannot exceed the bytes left (every item takes one or more).
fn sequence_len(r: &mut StateReader<'_>) -> Result<usize, ModelError> {
    let n = r.u64()?;
    if n > r.remaining() as u64 {
        return Err(ModelError::new(format!(
            "serialized FMU state: {n} items do not fit in {} bytes",
            r.remaining()
        )));
    }
    Ok(n as usize)
}

impl<T: Persist> Persist for Vec<T> {
    fn save(&self, w: &mut StateWriter) {
        w.u64(self.len() as u64);
        self.iter().for_each(|x| x.save(w));
    }
    fn load(r: &mut StateReader<'_>) -> Result<Self, ModelError> {
        let n = sequence_len(r)?;
        (0..n).map(|_| T::load(r)).collect()
    }
}

impl<T: Persist> Persist for VecDeque<T> {
    fn save(&self, w: &mut StateWriter) {
        w.u64(self.len() as u64);
        self.iter().for_each(|x| x.save(w));
    }
    fn load(r: &mut StateReader<'_>) -> Result<Self, ModelError> {
        let n = sequence_len(r)?;
        (0..n).map(|_| T::load(r)).collect()
    }
}

impl<const R: usize, const C: usize> Persist for SMatrix<f64, R, C> {
    fn save(&self, w: &mut StateWriter) {
        self.iter().for_each(|&x| w.f64(x));
    }
    fn load(r: &mut StateReader<'_>) -> Result<Self, ModelError> {
        let mut m = Self::zeros_generic(Const::<R>, Const::<C>);
        for x in m.iter_mut() {
            *x = r.f64()?;
        }
        Ok(m)
    }
}

macro_rules! persist_tuple {
    ($($t:ident)*) => {
        #[allow(non_snake_case)]
        impl<$($t: Persist),*> Persist for ($($t,)*) {
            fn save(&self, _w: &mut StateWriter) {
                let ($($t,)*) = self;
                $($t.save(_w);)*
            }
            fn load(_r: &mut StateReader<'_>) -> Result<Self, ModelError> {
                Ok(($($t::load(_r)?,)*))
            }
        }
    };
}
persist_tuple!();
persist_tuple!(A);
persist_tuple!(A B);
persist_tuple!(A B C);
persist_tuple!(A B C D);
persist_tuple!(A B C D E);
persist_tuple!(A B C D E F);
persist_tuple!(A B C D E F G);
persist_tuple!(A B C D E F G H);

/// Element k of an output value, for [`crate::read!`]: a scalar (k = 0), an array, an
/// nalgebra vector or matrix (row-major, as the table names `R[i,j]`), or an `Option` of one
/// (`None`: the value is not available).
pub trait Component {
    /// Element `k`, row-major.
    fn component(&self, k: usize) -> Option<Value>;
}

macro_rules! scalar_component {
    ($($t:ty => $v:ident),*) => {$(
        impl Component for $t {
            #[inline]
            fn component(&self, k: usize) -> Option<Value> {
                (k == 0).then_some(Value::$v(*self))
            }
        }
    )*};
}
scalar_component!(f64 => Real, i32 => Integer, bool => Boolean);

impl<T: Component, const N: usize> Component for [T; N] {
    #[inline]
    fn component(&self, k: usize) -> Option<Value> {
        self.get(k)?.component(0)
    }
}

impl<const R: usize, const C: usize> Component for SMatrix<f64, R, C> {
    #[inline]
    fn component(&self, k: usize) -> Option<Value> {
        (k < R * C).then(|| Value::Real(self[(k / C, k % C)]))
    }
}

impl<X: Component> Component for Option<X> {
    #[inline]
    fn component(&self, k: usize) -> Option<Value> {
        self.as_ref()?.component(k)
    }
}
