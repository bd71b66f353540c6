//! The two precisions the simulator runs in: `f64` (Nengo-exact) and `f32` (fast).
//! Transcendental functions come from the libm crate so results do not depend on the
//! platform's C library.

use std::fmt::Debug;
use std::ops::{Add, AddAssign, Div, Mul, MulAssign, Neg, Sub, SubAssign};

pub trait Real:
    Copy
    + Debug
    + PartialOrd
    + Default
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + AddAssign
    + SubAssign
    + MulAssign
    + Send
    + Sync
    + 'static
{
    const ZERO: Self;
    const ONE: Self;
    const NAME: &'static str;
    fn from_f64(x: f64) -> Self;
    fn to_f64(self) -> f64;
    fn expm1(self) -> Self;
    fn log1p(self) -> Self;
    fn sqrt(self) -> Self;
}

impl Real for f64 {
    const ZERO: f64 = 0.0;
    const ONE: f64 = 1.0;
    const NAME: &'static str = "f64";
    fn from_f64(x: f64) -> f64 {
        x
    }
    fn to_f64(self) -> f64 {
        self
    }
    fn expm1(self) -> f64 {
        libm::expm1(self)
    }
    fn log1p(self) -> f64 {
        libm::log1p(self)
    }
    fn sqrt(self) -> f64 {
        libm::sqrt(self)
    }
}

impl Real for f32 {
    const ZERO: f32 = 0.0;
    const ONE: f32 = 1.0;
    const NAME: &'static str = "f32";
    fn from_f64(x: f64) -> f32 {
        x as f32
    }
    fn to_f64(self) -> f64 {
        f64::from(self)
    }
    fn expm1(self) -> f32 {
        libm::expm1f(self)
    }
    fn log1p(self) -> f32 {
        libm::log1pf(self)
    }
    fn sqrt(self) -> f32 {
        libm::sqrtf(self)
    }
}
