//! Latency figures without storing samples: a fixed histogram of 10 µs bins.

const BIN_US: f64 = 10.0;
const BINS: usize = 2000;

#[derive(Debug, Clone)]
pub struct Latency {
    bins: Vec<u64>,
    count: u64,
    max_us: f64,
}

impl Default for Latency {
    fn default() -> Latency {
        Latency { bins: vec![0; BINS + 1], count: 0, max_us: 0.0 }
    }
}

impl Latency {
    pub fn add(&mut self, us: f64) {
        let us = us.max(0.0);
        let bin = ((us / BIN_US) as usize).min(BINS);
        self.bins[bin] += 1;
        self.count += 1;
        self.max_us = self.max_us.max(us);
    }

    /// Upper edge of the bin holding quantile `q` (the overflow bin reports the maximum).
    pub fn quantile_us(&self, q: f64) -> f64 {
        let target = (q * self.count as f64).ceil().max(1.0) as u64;
        let mut seen = 0;
        for (i, &n) in self.bins.iter().enumerate() {
            seen += n;
            if seen >= target {
                return if i == BINS { self.max_us } else { ((i + 1) as f64 * BIN_US).min(self.max_us) };
            }
        }
        self.max_us
    }

    pub fn json(&self) -> serde_json::Value {
        serde_json::json!({
            "count": self.count,
            "p50": self.quantile_us(0.5),
            "p99": self.quantile_us(0.99),
            "max": self.max_us,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quantiles_within_a_bin() {
        let mut l = Latency::default();
        for i in 0..100 {
            l.add(i as f64 * 10.0 + 5.0);
        }
        assert_eq!(l.quantile_us(0.5), 500.0);
        assert_eq!(l.quantile_us(0.99), 990.0);
        assert_eq!(l.quantile_us(1.0), 995.0);
        l.add(1e9);
        assert_eq!(l.quantile_us(1.0), 1e9);
    }
}
