//! The build report: what was solved and how well.

use super::BuiltModel;
use crate::ir::Model;
use std::fmt::Write;

pub fn render(m: &Model, b: &BuiltModel) -> String {
    let mut s = String::new();
    let decoded: Vec<(usize, f64)> = b
        .connections
        .iter()
        .enumerate()
        .filter_map(|(i, c)| c.rmse.as_ref().map(|r| (i, r.iter().copied().fold(0.0, f64::max))))
        .collect();
    let weights: usize = b.connections.iter().map(|c| c.weights.data.len()).sum();
    let _ = writeln!(s, "model {}: {} ensembles, {} neurons", m.name, m.ensembles.len(), m.total_neurons());
    let _ = writeln!(
        s,
        "  {} connections, {} decoded; {} weights ({:.1} KiB as f32)",
        m.connections.len(),
        decoded.len(),
        weights,
        weights as f64 * 4.0 / 1024.0
    );
    if !decoded.is_empty() {
        let mean = decoded.iter().map(|d| d.1).sum::<f64>() / decoded.len() as f64;
        let _ = writeln!(s, "  solver RMSE at the evaluation points: mean {mean:.4}");
        let mut worst = decoded.clone();
        worst.sort_by(|a, b| b.1.total_cmp(&a.1));
        let _ = writeln!(s, "  per connection, largest first:");
        for (i, r) in worst.iter() {
            let _ = writeln!(s, "    {r:.4}  {}", m.connections[crate::ir::Id::new(*i)].path);
        }
    }
    s
}
