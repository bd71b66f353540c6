//! libm's `expm1` and `log1p` (f64 and f32), eight arguments at a time, with the same bits as
//! the scalar functions: the path the LIF kernel's arguments take is straight-line lane
//! code with the scalar function's operations in the scalar function's order (which the
//! optimiser vectorises), and every lane outside that path is recomputed by the scalar
//! function. Transcribed from libm 0.2.16 (`src/math/{expm1,log1p,expm1f,log1pf}.rs`,
//! FreeBSD msun); `tests` checks them against it.

// The constants are libm's literals, digit for digit.
#![allow(clippy::excessive_precision)]

/// Lanes per call.
pub const W: usize = 8;

// expm1
const Q1: f64 = -3.33333333333331316428e-02;
const Q2: f64 = 1.58730158725481460165e-03;
const Q3: f64 = -7.93650757867487942473e-05;
const Q4: f64 = 4.00821782732936239552e-06;
const Q5: f64 = -2.01099218183624371326e-07;

// log1p
const LN2_HI: f64 = 6.93147180369123816490e-01;
const LN2_LO: f64 = 1.90821492927058770002e-10;
const LG1: f64 = 6.666666666666735130e-01;
const LG2: f64 = 3.999999999940941908e-01;
const LG3: f64 = 2.857142874366239149e-01;
const LG4: f64 = 2.222219843214978396e-01;
const LG5: f64 = 1.818357216161805012e-01;
const LG6: f64 = 1.531383769920937332e-01;
const LG7: f64 = 1.479819860511658591e-01;

/// `libm::expm1` of each lane. The lane path is libm's `k = 0` case,
/// 2⁻⁵⁴ ≤ |x| ≤ ½ ln 2 (the LIF kernel's −δ/τ_rc lies in it).
#[inline(always)]
pub fn expm1(x: [f64; W]) -> [f64; W] {
    let mut y = [0.0; W];
    for l in 0..W {
        let x = x[l];
        let hfx = 0.5 * x;
        let hxs = x * hfx;
        let r1 = 1.0 + hxs * (Q1 + hxs * (Q2 + hxs * (Q3 + hxs * (Q4 + hxs * Q5))));
        let t = 3.0 - r1 * hfx;
        let e = hxs * ((r1 - t) / (6.0 - x * t));
        y[l] = x - (x * e - hxs);
    }
    redo(x, y, libm::expm1, |x| !(0x3c90_0000..=0x3fd6_2e42).contains(&(((x.to_bits() >> 32) & 0x7fff_ffff) as u32)))
}

/// `libm::log1p` of each lane. The lane path covers −1 < x < +inf except
/// |x| < 2⁻⁵³ (the LIF kernel's −(v − 1)/(J − 1) lies in (−1, 0)).
#[inline(always)]
pub fn log1p(x: [f64; W]) -> [f64; W] {
    // sqrt(2)/2 ≤ 1 + x < sqrt(2): k = 0, f = x exactly.
    let small = |x: f64| {
        let hx = (x.to_bits() >> 32) as u32;
        hx < 0x3fda_827a || (hx >> 31 > 0 && hx <= 0xbfd2_bec4)
    };
    let mut y = [0.0; W];
    // Spike times mostly take the k = 0 case in every lane: then without the scaled
    // argument and its correction (a division).
    if lanes_all(x, small) {
        for l in 0..W {
            y[l] = log1p_reduced(0.0, 0.0, x[l]);
        }
    } else {
        log1p_any(x, &mut y, small);
    }
    // x ≤ −1 (or a negative NaN), |x| < 2⁻⁵³, +inf or NaN.
    redo(x, y, libm::log1p, |x| {
        let hx = (x.to_bits() >> 32) as u32;
        let negative = hx >> 31 > 0;
        (negative && hx >= 0xbff0_0000) || hx << 1 < 0x3ca0_0000 << 1 || (!negative && hx >= 0x7ff0_0000)
    })
}

/// The lane path of [`log1p`] for lanes that may need the scaling by 2^k.
#[inline(always)]
fn log1p_any(x: [f64; W], y: &mut [f64; W], small: impl Fn(f64) -> bool) {
    for l in 0..W {
        let x = x[l];
        // 1 + x = 2^k (1 + f) with a correction c, as libm's `k > 0` branch.
        let u = 1. + x;
        let ui = u.to_bits();
        let hu = ((ui >> 32) as u32).wrapping_add(0x3ff0_0000 - 0x3fe6_a09e);
        let ku = (hu >> 20) as i32 - 0x3ff;
        let cu = if ku >= 2 { 1. - (u - x) } else { x - (u - 1.) };
        let cu = if ku < 54 { cu / u } else { 0. };
        let fu = f64::from_bits((u64::from((hu & 0x000f_ffff) + 0x3fe6_a09e) << 32) | (ui & 0xffff_ffff)) - 1.;
        let (k, c, f) = if small(x) { (0, 0., x) } else { (ku, cu, fu) };
        y[l] = log1p_reduced(f64::from(k), c, f);
    }
}

/// log1p(x) from 1 + x = 2^k (1 + f) and the correction c, as libm ends it.
#[inline(always)]
fn log1p_reduced(dk: f64, c: f64, f: f64) -> f64 {
    let hfsq = 0.5 * f * f;
    let s = f / (2.0 + f);
    let z = s * s;
    let w = z * z;
    let t1 = w * (LG2 + w * (LG4 + w * LG6));
    let t2 = z * (LG1 + w * (LG3 + w * (LG5 + w * LG7)));
    let r = t2 + t1;
    s * (hfsq + r) + (dk * LN2_LO + c) - hfsq + f + dk * LN2_HI
}

const Q1F: f32 = -3.3333212137e-2;
const Q2F: f32 = 1.5807170421e-3;
const LN2_HI_F: f32 = 6.9313812256e-01;
const LN2_LO_F: f32 = 9.0580006145e-06;
const LG1F: f32 = 0.66666662693;
const LG2F: f32 = 0.40000972152;
const LG3F: f32 = 0.28498786688;
const LG4F: f32 = 0.24279078841;

/// `libm::expm1f` of each lane; the lane path is 2⁻²⁵ ≤ |x| ≤ ½ ln 2.
#[inline(always)]
pub fn expm1f(x: [f32; W]) -> [f32; W] {
    let mut y = [0.0; W];
    for l in 0..W {
        let x = x[l];
        let hfx = 0.5 * x;
        let hxs = x * hfx;
        let r1 = 1. + hxs * (Q1F + hxs * Q2F);
        let t = 3. - r1 * hfx;
        let e = hxs * ((r1 - t) / (6. - x * t));
        y[l] = x - (x * e - hxs);
    }
    redo(x, y, libm::expm1f, |x| !(0x3300_0000..=0x3eb1_7218).contains(&(x.to_bits() & 0x7fff_ffff)))
}

/// `libm::log1pf` of each lane; the lane path is −1 < x < +inf except |x| < 2⁻²⁴.
#[inline(always)]
pub fn log1pf(x: [f32; W]) -> [f32; W] {
    let small = |x: f32| {
        let ix = x.to_bits();
        ix < 0x3ed4_13d0 || (ix >> 31 > 0 && ix <= 0xbe95_f619)
    };
    let mut y = [0.0; W];
    if lanes_all(x, small) {
        for l in 0..W {
            y[l] = log1pf_reduced(0.0, 0.0, x[l]);
        }
    } else {
        log1pf_any(x, &mut y, small);
    }
    redo(x, y, libm::log1pf, |x| {
        let ix = x.to_bits();
        let negative = ix >> 31 > 0;
        (negative && ix >= 0xbf80_0000) || ix << 1 < 0x3380_0000 << 1 || (!negative && ix >= 0x7f80_0000)
    })
}

/// [`log1p_any`] in f32.
#[inline(always)]
fn log1pf_any(x: [f32; W], y: &mut [f32; W], small: impl Fn(f32) -> bool) {
    for l in 0..W {
        let x = x[l];
        let u = 1. + x;
        let ui = u.to_bits();
        let iu = ui.wrapping_add(0x3f80_0000 - 0x3f35_04f3);
        let ku = (iu >> 23) as i32 - 0x7f;
        let cu = if ku >= 2 { 1. - (u - x) } else { x - (u - 1.) };
        let cu = if ku < 25 { cu / u } else { 0. };
        let fu = f32::from_bits((iu & 0x007f_ffff) + 0x3f35_04f3) - 1.;
        let (k, c, f) = if small(x) { (0, 0., x) } else { (ku, cu, fu) };
        y[l] = log1pf_reduced(k as f32, c, f);
    }
}

/// [`log1p_reduced`] in f32, as libm's `log1pf` ends.
#[inline(always)]
fn log1pf_reduced(dk: f32, c: f32, f: f32) -> f32 {
    let s = f / (2.0 + f);
    let z = s * s;
    let w = z * z;
    let t1 = w * (LG2F + w * LG4F);
    let t2 = z * (LG1F + w * LG3F);
    let r = t2 + t1;
    let hfsq = 0.5 * f * f;
    s * (hfsq + r) + (dk * LN2_LO_F + c) - hfsq + f + dk * LN2_HI_F
}

/// Whether every lane satisfies `p`: one branch for all lanes (see [`redo`]).
#[inline(always)]
fn lanes_all<T: Copy>(x: [T; W], p: impl Fn(T) -> bool) -> bool {
    let mut all = 1u8;
    for &x in &x {
        all &= u8::from(p(x));
    }
    all != 0
}

/// `y`, the lane path's results, with the lanes whose argument is `outside` it recomputed
/// by the scalar function. One branch on all lanes together: tested lane by lane, the
/// optimiser moves the lane path into each lane's branch and no longer vectorises it.
#[inline(always)]
fn redo<T: Copy>(x: [T; W], mut y: [T; W], scalar: fn(T) -> T, outside: impl Fn(T) -> bool) -> [T; W] {
    let mut any = 0u8;
    for (l, &x) in x.iter().enumerate() {
        any |= u8::from(outside(x)) << l;
    }
    if any != 0 {
        for (l, (y, &x)) in y.iter_mut().zip(&x).enumerate() {
            if any >> l & 1 != 0 {
                *y = scalar(x);
            }
        }
    }
    y
}

#[cfg(test)]
mod tests {
    use super::*;

    fn same(a: f64, b: f64) -> bool {
        a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan())
    }

    /// Arguments: random bit patterns (every exponent, NaN, inf, subnormals), the
    /// special values, and dense samples of the LIF kernel's ranges.
    fn arguments() -> std::vec::Vec<f64> {
        let mut s = 0x9e37_79b9_7f4a_7c15u64;
        let mut next = move || {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            s
        };
        let mut xs = std::vec![
            0.0,
            -0.0,
            1.0,
            -1.0,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NAN,
            f64::MIN_POSITIVE,
            -f64::MIN_POSITIVE,
            5e-324,
            -5e-324,
            f64::MAX,
            f64::MIN,
            0.5 * core::f64::consts::LN_2,
            -0.5 * core::f64::consts::LN_2,
            -0.2928932188134524,
            -0.2928932188134525,
            0.41421356237309503,
            2f64.powi(-53),
            -(2f64.powi(-53)),
            2f64.powi(-54),
            -(2f64.powi(-54)),
            -1.0 + f64::EPSILON,
        ];
        for _ in 0..200_000 {
            xs.push(f64::from_bits(next()));
        }
        for i in 0..200_000 {
            let u = (next() >> 11) as f64 / (1u64 << 53) as f64;
            // LIF spike times: −(v − 1)/(J − 1) in (−1, 0); partial steps: −δ/τ_rc.
            xs.push(-u);
            xs.push(-u * 0.05);
            xs.push(if i % 2 == 0 { u * 4.0 - 2.0 } else { (u - 0.5) * 1e-12 });
        }
        // Whole batches inside log1p's k = 0 case (its own path), a few tiny ones among them.
        for i in 0..100_000 {
            let u = (next() >> 11) as f64 / (1u64 << 53) as f64;
            xs.push(match i % 3 {
                0 => -u * 0.29,
                1 => u * 0.41,
                _ if i % 1000 == 2 => u * 1e-17,
                _ => -u * 0.01,
            });
        }
        xs
    }

    #[test]
    fn f32_lanes_give_the_scalar_functions_bits() {
        let same = |a: f32, b: f32| a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan());
        let mut xs: std::vec::Vec<f32> = arguments().iter().map(|&x| x as f32).collect();
        // Every 2^12-th f32 bit pattern, and the f32 bits of the random f64 patterns.
        xs.extend((0..(1u32 << 20)).map(|i| f32::from_bits(i << 12 | (i & 0xfff))));
        xs.extend(arguments().iter().map(|x| f32::from_bits(x.to_bits() as u32)));
        for chunk in xs.chunks_exact(W) {
            let x: [f32; W] = chunk.try_into().unwrap();
            let (e, l) = (expm1f(x), log1pf(x));
            for k in 0..W {
                assert!(
                    same(e[k], libm::expm1f(x[k])),
                    "expm1f({:e}) = {:e}, libm {:e}",
                    x[k],
                    e[k],
                    libm::expm1f(x[k])
                );
                assert!(
                    same(l[k], libm::log1pf(x[k])),
                    "log1pf({:e}) = {:e}, libm {:e}",
                    x[k],
                    l[k],
                    libm::log1pf(x[k])
                );
            }
        }
    }

    #[test]
    fn lanes_give_the_scalar_functions_bits() {
        let xs = arguments();
        for chunk in xs.chunks_exact(W) {
            let x: [f64; W] = chunk.try_into().unwrap();
            let (e, l) = (expm1(x), log1p(x));
            for k in 0..W {
                assert!(same(e[k], libm::expm1(x[k])), "expm1({:e}) = {:e}, libm {:e}", x[k], e[k], libm::expm1(x[k]));
                assert!(same(l[k], libm::log1p(x[k])), "log1p({:e}) = {:e}, libm {:e}", x[k], l[k], libm::log1p(x[k]));
            }
        }
    }
}
