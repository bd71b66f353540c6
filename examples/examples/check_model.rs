//! Check a model with snnc as a library and print what it builds.
//!
//! ```text
//! cargo run -p snnc-examples --example check_model -- models/softgrasp.snn
//! ```

use std::process::ExitCode;

fn main() -> ExitCode {
    let Some(path) = std::env::args().nth(1) else {
        eprintln!("usage: check_model FILE.snn");
        return ExitCode::from(2);
    };
    let checked = snnc::front::check_file(path.as_ref());
    for d in &checked.diagnostics.list {
        eprint!("{}", snnc::diag::render(d, &checked.sources));
    }
    let Some(model) = &checked.model else { return ExitCode::from(checked.exit_code()) };
    let report = snnc::inspect::report(model);
    println!(
        "{}: {} ensembles, {} neurons, {} connections ({} learning)",
        report.model,
        report.totals.ensembles,
        report.totals.neurons,
        report.totals.connections,
        report.totals.learning_connections
    );
    for sub in report.subnets.iter().filter(|s| s.depth == 0) {
        println!("  {:<24} {:>4} ensembles {:>7} neurons", sub.path, sub.counts.ensembles, sub.counts.neurons);
    }
    ExitCode::SUCCESS
}
