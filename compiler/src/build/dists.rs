//! Sampling the parameters of an ensemble: scalar distributions and points spread over
//! the unit sphere (encoders) or the unit ball (evaluation points).
//!
//! Spread points follow the method Nengo 4.1's `ScatteredHypersphere` uses, with its
//! "tfww" transform (exact, needs no tables):
//! 1. a quasi-random Rd sequence in the unit cube (Roberts 2018: point k is
//!    `(seed + k·α) mod 1` with `α_j = φ_d^-j`, φ_d the root of `x^(d+1) = x + 1`),
//!    offset by a random seed and shuffled;
//! 2. the Tashiro–Fang–Wang–Wong transform of the cube onto the sphere surface (Fang and
//!    Wang 1994, §4.3, with eq. 1.5.28 for odd dimensions); for the ball, one extra
//!    coordinate `u` gives the radius `u^(1/d)`;
//! 3. a random rotation (QR of a Gaussian matrix, signs fixed), so that different
//!    ensembles do not share axes.
//!
//! In one dimension the surface is `±1` and the ball is half positive, half negative
//! quasi-random magnitudes, as in Nengo. Random numbers come from the object's own
//! stream (see [`crate::rng`]), so these are not Nengo's samples, but they have the same
//! distribution and the same low discrepancy.

use crate::ir::Dist;
use rand::seq::SliceRandom;
use rand::Rng;
use rand_distr::{Distribution, StandardNormal};

pub fn sample_dist(d: &Dist, n: usize, rng: &mut impl Rng) -> Vec<f64> {
    match d {
        Dist::Uniform { low, high } => (0..n).map(|_| low + (high - low) * rng.random::<f64>()).collect(),
        Dist::Gaussian { mean, std } => (0..n)
            .map(|_| {
                let z: f64 = StandardNormal.sample(rng);
                mean + std * z
            })
            .collect(),
        Dist::Choice { options } => (0..n).map(|_| options[rng.random_range(0..options.len())]).collect(),
        Dist::Constant { value } => vec![*value; n],
        Dist::Values { values } => values.clone(),
    }
}

/// Newton's method for φ_d, the positive root of x^(d+1) = x + 1.
fn phi(d: usize) -> f64 {
    let mut x = 1.0f64;
    for _ in 0..100 {
        let dx = (x.powi(d as i32 + 1) - x - 1.0) / ((d as f64 + 1.0) * x.powi(d as i32) - 1.0);
        x -= dx;
        if dx.abs() < 1e-12 {
            break;
        }
    }
    x
}

/// `n` quasi-random points in the unit cube of dimension `d`, row-major.
pub fn quasirandom(n: usize, d: usize, rng: &mut impl Rng) -> Vec<Vec<f64>> {
    let seed: Vec<f64> = (0..d).map(|_| rng.random::<f64>()).collect();
    let mut z: Vec<Vec<f64>> = if d == 1 {
        (0..n).map(|k| vec![(seed[0] + k as f64 / n as f64).rem_euclid(1.0)]).collect()
    } else {
        let inv = 1.0 / phi(d);
        let alpha: Vec<f64> = (1..=d).map(|j| inv.powi(j as i32)).collect();
        (1..=n).map(|k| (0..d).map(|j| (seed[j] + k as f64 * alpha[j]).rem_euclid(1.0)).collect()).collect()
    };
    z.shuffle(rng);
    z
}

/// Map points of the (d−1)-cube onto the surface of the unit sphere in d dimensions.
fn tfww(c: &[f64], d: usize) -> Vec<f64> {
    let mut x = vec![0.0; d];
    if d == 2 {
        let p = 2.0 * std::f64::consts::PI * c[0];
        x[0] = p.cos();
        x[1] = p.sin();
        return x;
    }
    let even = d.is_multiple_of(2);
    let m = if even { d / 2 } else { (d - 1) / 2 };
    let mut g = vec![0.0; m + 1];
    g[m] = 1.0;
    for j in (1..m).rev() {
        let e = if even { 1.0 / j as f64 } else { 2.0 / (2 * j + 1) as f64 };
        g[j] = g[j + 1] * c[j - 1].powf(e);
    }
    let dd: Vec<f64> = (0..m).map(|j| (g[j + 1] - g[j]).sqrt()).collect();
    let phi = &c[m - 1..];
    if even {
        for j in 0..m {
            let p = 2.0 * std::f64::consts::PI * phi[j];
            x[2 * j] = dd[j] * p.cos();
            x[2 * j + 1] = dd[j] * p.sin();
        }
    } else {
        let p0 = phi[0];
        let f = 2.0 * dd[0] * (p0 * (1.0 - p0)).sqrt();
        x[0] = dd[0] * (1.0 - 2.0 * p0);
        let p1 = 2.0 * std::f64::consts::PI * phi[1];
        x[1] = f * p1.cos();
        x[2] = f * p1.sin();
        for j in 1..m {
            let p = 2.0 * std::f64::consts::PI * phi[j + 1];
            x[2 * j + 1] = dd[j] * p.cos();
            x[2 * j + 2] = dd[j] * p.sin();
        }
    }
    x
}

/// A random orthogonal d×d matrix (row-major): Gram–Schmidt on Gaussian columns.
fn random_rotation(d: usize, rng: &mut impl Rng) -> Vec<f64> {
    let mut q = vec![0.0; d * d];
    let mut cols: Vec<Vec<f64>> = Vec::with_capacity(d);
    while cols.len() < d {
        let mut v: Vec<f64> = (0..d).map(|_| StandardNormal.sample(rng)).collect();
        for c in &cols {
            let dot: f64 = v.iter().zip(c).map(|(a, b)| a * b).sum();
            v.iter_mut().zip(c).for_each(|(a, b)| *a -= dot * b);
        }
        let norm = v.iter().map(|a| a * a).sum::<f64>().sqrt();
        if norm > 1e-8 {
            v.iter_mut().for_each(|a| *a /= norm);
            cols.push(v);
        }
    }
    for (j, c) in cols.iter().enumerate() {
        for i in 0..d {
            q[i * d + j] = c[i];
        }
    }
    q
}

/// `n` points spread evenly on the unit sphere (`surface`) or in the unit ball, in `d`
/// dimensions, row-major `n × d`.
pub fn scattered(n: usize, d: usize, surface: bool, rng: &mut impl Rng) -> Vec<f64> {
    if d == 1 {
        if surface {
            return quasirandom(n, 1, rng).into_iter().map(|p| if p[0] - 0.5 < 0.0 { -1.0 } else { 1.0 }).collect();
        }
        let pos = quasirandom(n / 2, 1, rng);
        let neg = quasirandom(n - n / 2, 1, rng);
        let mut all: Vec<f64> = pos.into_iter().map(|p| p[0]).chain(neg.into_iter().map(|p| -p[0])).collect();
        all.shuffle(rng);
        return all;
    }
    let cube = quasirandom(n, if surface { d - 1 } else { d }, rng);
    let rot = random_rotation(d, rng);
    let mut out = vec![0.0; n * d];
    for (c, row) in cube.iter().zip(out.chunks_exact_mut(d)) {
        let (dirs, radius) = if surface { (&c[..], 1.0) } else { (&c[..d - 1], c[d - 1].powf(1.0 / d as f64)) };
        let p = tfww(dirs, d);
        // row = p · radius · rot, accumulated over k in order as a dot product per column
        // would (same bits), but along rot's rows: contiguous, so it vectorises.
        for (k, r) in rot.chunks_exact(d).enumerate() {
            let s = p[k] * radius;
            row.iter_mut().zip(r).for_each(|(acc, x)| *acc += s * x);
        }
    }
    out
}

/// `n` points: the first `share` of them evenly spread in the shell `inner ≤ |x| ≤ outer`
/// of the unit ball (the ball's points with each radius r mapped to
/// (inner^d + r^d (outer^d − inner^d))^(1/d), which keeps them uniform in volume), the
/// rest in the whole ball, each part from the same stream in turn.
pub fn shell(n: usize, d: usize, inner: f64, outer: f64, share: f64, rng: &mut impl Rng) -> Vec<f64> {
    let k = ((n as f64 * share).round() as usize).min(n);
    let mut out = scattered(k, d, false, rng);
    let (lo, hi) = (inner.powi(d as i32), outer.powi(d as i32));
    for p in out.chunks_exact_mut(d) {
        let r = p.iter().map(|x| x * x).sum::<f64>().sqrt();
        let to = (lo + r.powi(d as i32) * (hi - lo)).powf(1.0 / d as f64);
        if r > 0.0 {
            p.iter_mut().for_each(|x| *x *= to / r);
        } else {
            // The centre has no direction: put it on the first axis.
            p[0] = to;
        }
    }
    out.extend(scattered(n - k, d, false, rng));
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    fn rng() -> rand_chacha::ChaCha8Rng {
        rand_chacha::ChaCha8Rng::seed_from_u64(1)
    }

    #[test]
    fn surface_points_are_unit_and_balanced() {
        for d in 2..7 {
            let n = 2000;
            let p = scattered(n, d, true, &mut rng());
            let mut mean = vec![0.0; d];
            for row in p.chunks(d) {
                let norm: f64 = row.iter().map(|x| x * x).sum::<f64>().sqrt();
                assert!((norm - 1.0).abs() < 1e-12, "d={d} norm={norm}");
                mean.iter_mut().zip(row).for_each(|(m, x)| *m += x / n as f64);
            }
            // Low discrepancy: the mean is far closer to 0 than random sampling's ~1/√n.
            assert!(mean.iter().all(|m| m.abs() < 0.01), "d={d} mean={mean:?}");
        }
    }

    #[test]
    fn ball_points_fill_the_volume_uniformly() {
        let d = 3;
        let n = 4000;
        let p = scattered(n, d, false, &mut rng());
        let r: Vec<f64> = p.chunks(d).map(|row| row.iter().map(|x| x * x).sum::<f64>().sqrt()).collect();
        assert!(r.iter().all(|&x| x <= 1.0 + 1e-12));
        // Uniform in the ball: P(r < 0.5) = 0.5³.
        let inner = r.iter().filter(|&&x| x < 0.5).count() as f64 / n as f64;
        assert!((inner - 0.125).abs() < 0.01, "{inner}");
        let one = scattered(1001, 1, false, &mut rng());
        assert_eq!(one.iter().filter(|&&x| x > 0.0).count(), 500);
        assert!(scattered(10, 1, true, &mut rng()).iter().all(|x| x.abs() == 1.0));
    }

    #[test]
    fn shell_points_fill_the_shell_uniformly() {
        for d in [1, 2, 3] {
            let n = 4000;
            let p = shell(n, d, 0.6, 0.9, 1.0, &mut rng());
            let r: Vec<f64> = p.chunks(d).map(|row| row.iter().map(|x| x * x).sum::<f64>().sqrt()).collect();
            assert!(r.iter().all(|&x| (0.6 - 1e-12..=0.9 + 1e-12).contains(&x)), "d={d}");
            // Uniform in volume: the share inside radius 0.75 is (0.75^d - 0.6^d) / (0.9^d - 0.6^d).
            let want =
                (0.75f64.powi(d as i32) - 0.6f64.powi(d as i32)) / (0.9f64.powi(d as i32) - 0.6f64.powi(d as i32));
            let got = r.iter().filter(|&&x| x < 0.75).count() as f64 / n as f64;
            assert!((got - want).abs() < 0.02, "d={d}: {got} inside 0.75, want {want}");
            // Both halves of every axis, as the ball's points.
            for k in 0..d {
                let pos = p.chunks(d).filter(|row| row[k] > 0.0).count() as f64 / n as f64;
                assert!((pos - 0.5).abs() < 0.03, "d={d} axis {k}: {pos}");
            }
        }
        // The same stream gives the same points; a full shell is the ball.
        assert_eq!(shell(50, 2, 0.2, 0.8, 1.0, &mut rng()), shell(50, 2, 0.2, 0.8, 1.0, &mut rng()));
        let full = shell(50, 3, 0.0, 1.0, 1.0, &mut rng());
        assert!(full.iter().zip(scattered(50, 3, false, &mut rng())).all(|(a, b)| (a - b).abs() < 1e-12));
    }

    #[test]
    fn a_shell_share_puts_that_many_points_in_the_shell_and_the_rest_in_the_ball() {
        let p = shell(1000, 2, 0.7, 0.9, 0.6, &mut rng());
        let r: Vec<f64> = p.chunks(2).map(|x| x[0].hypot(x[1])).collect();
        assert!(r[..600].iter().all(|&r| (0.7 - 1e-12..=0.9 + 1e-12).contains(&r)));
        // The ball's 400: a quarter of them within radius 0.5, as in any uniform disc.
        let inside = r[600..].iter().filter(|&&r| r < 0.5).count();
        assert!((80..=120).contains(&inside), "{inside} of the ball's points within 0.5");
    }

    #[test]
    fn phi_is_the_plastic_number_family() {
        assert!((phi(1) - 1.618_033_988_749_895).abs() < 1e-12);
        assert!((phi(2) - 1.324_717_957_244_746).abs() < 1e-12);
    }
}
