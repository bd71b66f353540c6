//! Random networks for property tests of the code generator: every feature the
//! generated step specialises (neuron types, dimensions, decoded functions, transforms,
//! lowpass/alpha/no synapses, delays, `.neurons` targets, recurrence, PES, filtered and
//! raw probes), in valid `.snn` text. Deterministic in the seed.

/// SplitMix64: enough randomness for choosing network shapes.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
    fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }
    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }
    fn chance(&mut self, p: f64) -> bool {
        self.unit() < p
    }
}

fn matrix(rng: &mut Rng, rows: usize, cols: usize) -> String {
    let rows: Vec<String> = (0..rows)
        .map(|_| {
            let r: Vec<String> = (0..cols).map(|_| format!("{:.3}", rng.range(-1.2, 1.2))).collect();
            format!("[{}]", r.join(", "))
        })
        .collect();
    format!("[{}]", rows.join(", "))
}

/// A random network named `r<seed>`.
pub fn random_model(seed: u64) -> String {
    let mut rng = Rng(seed.wrapping_mul(7919).wrapping_add(13));
    let mut s = format!("model r{seed} {{ dt = 1 ms, seed = {} }}\n", seed % 1000);
    let n_src = 1 + rng.below(2);
    for k in 0..n_src {
        let period = rng.range(0.2, 1.0);
        let amp = rng.range(0.3, 1.0);
        s += &format!("node s{k} {{ function = t => {amp:.3} * sin(2 * pi * t / {period:.3} s) }}\n");
    }
    let n_ens = 2 + rng.below(4);
    let mut dims = Vec::new();
    let mut spiking = Vec::new();
    for i in 0..n_ens {
        let d = 1 + rng.below(3);
        dims.push(d);
        let n = 20 + rng.below(60);
        let kind = rng.below(8);
        spiking.push(kind >= 2);
        let neuron = match kind {
            0 => "lif_rate".to_string(),
            1 => "relu(amplitude = 0.01)".to_string(),
            2 => format!("lif(tau_rc = {} ms, tau_ref = {} ms)", 10 + rng.below(20), 1 + rng.below(2)),
            _ => "lif".to_string(),
        };
        let radius = rng.range(0.8, 1.5);
        s += &format!("ensemble e{i} {{ neurons = {n}, dims = {d}, radius = {radius:.2}, neuron = {neuron} }}\n");
    }
    let synapse = |rng: &mut Rng, allow_none: bool| -> String {
        match rng.below(if allow_none { 5 } else { 4 }) {
            0 => format!("alpha({} ms)", 2 + rng.below(10)),
            4 => "none".into(),
            _ => format!("{} ms", 2 + rng.below(20)),
        }
    };
    // Drive every ensemble from a source node.
    for (i, &d) in dims.iter().enumerate() {
        let k = rng.below(n_src);
        s += &format!("s{k} -> e{i} {{ transform = {} }}\n", matrix(&mut rng, d, 1));
    }
    // Feed-forward connections (a `none` synapse only forward, so no instant loop).
    let functions = ["x[0] * x[0]", "abs(x[0]) - 0.3", "sin(x[0] * 2)", "clamp(x[0], -0.5, 0.5)", "x[0] * x[X]"];
    for i in 0..n_ens {
        for j in i + 1..n_ens {
            if !rng.chance(0.6) {
                continue;
            }
            let f = functions[rng.below(functions.len())].replace('X', &(dims[i] - 1).to_string());
            let delay = if rng.chance(0.25) { format!(", delay = {} ms", 1 + rng.below(5)) } else { String::new() };
            s += &format!(
                "e{i} -> e{j} : x => {f} {{ transform = {}, synapse = {}{delay} }}\n",
                matrix(&mut rng, dims[j], 1),
                synapse(&mut rng, true)
            );
            if rng.chance(0.3) {
                s += &format!(
                    "e{i} -> e{j}.neurons : x => x[0] {{ transform = {:.2}, synapse = {} }}\n",
                    -rng.range(0.5, 3.0),
                    synapse(&mut rng, false)
                );
            }
        }
        if rng.chance(0.3) {
            s += &format!("e{i} -> e{i} {{ transform = 0.9, synapse = {} }}\n", synapse(&mut rng, false));
        }
    }
    // Learning: PES from the first ensemble into a 1-d ensemble, error from a third.
    if n_ens >= 3 && rng.chance(0.5) {
        let post = n_ens;
        s += &format!("ensemble e{post} {{ neurons = 40 }}\nensemble err {{ neurons = 40 }}\n");
        s += &format!("conn learned = e0 -> e{post} : x => 0 {{ learn = pes(rate = {:.0e}, error = err) }}\n", 1e-4);
        s += &format!(
            "e{post} -> err\ns0 -> err {{ transform = -1 }}\nprobe learned_out = e{post} {{ synapse = 10 ms }}\n"
        );
    }
    for (i, &spikes) in spiking.iter().enumerate() {
        match rng.below(4) {
            0 => s += &format!("probe p{i} = e{i}\n"),
            1 => s += &format!("probe p{i} = e{i} {{ synapse = alpha(5 ms) }}\n"),
            2 if spikes => s += &format!("probe e{i}.spikes\nprobe v{i} = e{i}.voltage\n"),
            _ => s += &format!("probe p{i} = e{i} {{ synapse = {} ms }}\n", 5 + rng.below(10)),
        }
    }
    s
}

#[cfg(test)]
mod tests {
    #[test]
    fn random_models_check() {
        let dir = crate::temp_dir("random");
        for seed in 0..60 {
            let text = super::random_model(seed);
            let path = dir.path().join(format!("r{seed}.snn"));
            std::fs::write(&path, &text).unwrap();
            let c = snnc::front::check_file(&path);
            let errs: Vec<String> =
                c.diagnostics.list.iter().filter(|d| d.is_error()).map(|d| d.message.clone()).collect();
            assert!(c.model.is_some() && errs.is_empty(), "seed {seed}: {errs:?}\n{text}");
        }
    }
}
