//! Seeds and random streams that do not depend on the platform or on declaration order.
//!
//! Every object draws from its own stream, seeded from the model seed and the object's
//! path (`reflexes.contact[thumb]`). Adding or removing an object therefore leaves every
//! other object's random choices as they were — unlike Nengo, where seeds are handed out
//! in creation order.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

/// A 64-bit seed for `path` under `model_seed`: FNV-1a over the bytes, then SplitMix64's
/// finaliser to spread nearby inputs. Stable across platforms and releases.
pub fn object_seed(model_seed: u64, path: &str) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in model_seed.to_le_bytes().iter().chain(path.as_bytes()) {
        h ^= u64::from(*b);
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    splitmix64(h)
}

fn splitmix64(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9e37_79b9_7f4a_7c15);
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

/// The random stream of one object, or of one purpose of an object (`path` + `"/encoders"`).
pub fn stream(model_seed: u64, path: &str) -> ChaCha8Rng {
    ChaCha8Rng::seed_from_u64(object_seed(model_seed, path))
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::Rng;

    const PINNED: u64 = 3_046_858_750_335_756_382;

    #[test]
    fn seeds_are_stable_and_distinct() {
        // Fixed values: a change here reshuffles every shipped model.
        assert_eq!(object_seed(7, "grid"), PINNED);
        assert_ne!(object_seed(7, "a"), object_seed(7, "b"));
        assert_ne!(object_seed(7, "a"), object_seed(8, "a"));
        let x: u64 = stream(7, "grid").random();
        let y: u64 = stream(7, "grid").random();
        assert_eq!(x, y);
    }
}
