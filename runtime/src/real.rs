//! The two precisions a generated crate is compiled for. Transcendental functions come
//! from the libm crate, so a step gives the same bits on every platform (and the same
//! bits as `snnc simulate`, which uses libm too).

use core::fmt::Debug;
use core::ops::{Add, AddAssign, Div, Mul, MulAssign, Neg, Sub, SubAssign};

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
    const NEG_ZERO: Self;
    const ONE: Self;
    /// Half an ulp of 1: the relative error bound of one rounded operation.
    const UNIT_ROUNDOFF: f64;
    fn from_f64(x: f64) -> Self;
    fn to_f64(self) -> f64;
    fn expm1(self) -> Self;
    fn log1p(self) -> Self;
    fn sqrt(self) -> Self;
    /// [`Real::expm1`] of eight values, bit for bit ([`crate::lanes`]).
    #[inline(always)]
    fn expm1_lanes(x: [Self; 8]) -> [Self; 8] {
        x.map(Self::expm1)
    }
    /// [`Real::log1p`] of eight values, bit for bit ([`crate::lanes`]).
    #[inline(always)]
    fn log1p_lanes(x: [Self; 8]) -> [Self; 8] {
        x.map(Self::log1p)
    }
}

impl Real for f64 {
    const ZERO: f64 = 0.0;
    const NEG_ZERO: f64 = -0.0;
    const ONE: f64 = 1.0;
    const UNIT_ROUNDOFF: f64 = f64::EPSILON / 2.0;
    #[inline(always)]
    fn from_f64(x: f64) -> f64 {
        x
    }
    #[inline(always)]
    fn to_f64(self) -> f64 {
        self
    }
    #[inline]
    fn expm1(self) -> f64 {
        libm::expm1(self)
    }
    #[inline]
    fn log1p(self) -> f64 {
        libm::log1p(self)
    }
    #[inline]
    fn sqrt(self) -> f64 {
        libm::sqrt(self)
    }
    #[inline(always)]
    fn expm1_lanes(x: [f64; 8]) -> [f64; 8] {
        crate::lanes::expm1(x)
    }
    #[inline(always)]
    fn log1p_lanes(x: [f64; 8]) -> [f64; 8] {
        crate::lanes::log1p(x)
    }
}

impl Real for f32 {
    const ZERO: f32 = 0.0;
    const NEG_ZERO: f32 = -0.0;
    const ONE: f32 = 1.0;
    const UNIT_ROUNDOFF: f64 = f32::EPSILON as f64 / 2.0;
    #[inline(always)]
    fn from_f64(x: f64) -> f32 {
        x as f32
    }
    #[inline(always)]
    fn to_f64(self) -> f64 {
        f64::from(self)
    }
    #[inline]
    fn expm1(self) -> f32 {
        libm::expm1f(self)
    }
    #[inline]
    fn log1p(self) -> f32 {
        libm::log1pf(self)
    }
    #[inline]
    fn sqrt(self) -> f32 {
        libm::sqrtf(self)
    }
    #[inline(always)]
    fn expm1_lanes(x: [f32; 8]) -> [f32; 8] {
        crate::lanes::expm1f(x)
    }
    #[inline(always)]
    fn log1p_lanes(x: [f32; 8]) -> [f32; 8] {
        crate::lanes::log1pf(x)
    }
}
