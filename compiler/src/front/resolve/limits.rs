//! What expanding a model may cost: objects, neurons, loop iterations and evaluation work,
//! each counted as it is spent (a running total, so checking stays linear in the model)
//! and reported once, where it ran out (after that, every further step would repeat it).

use super::{Resolver, R};
use crate::diag::{Diagnostic, Reported};
use crate::ir::ScalarExpr;
use crate::source::Span;

/// Neurons in one ensemble or population.
pub const MAX_NEURONS: usize = 10_000_000;
/// Neurons in a whole model.
pub const MAX_TOTAL_NEURONS: usize = 50_000_000;
/// Objects created by expanding loops and templates (template instances and groups count).
pub const MAX_OBJECTS: usize = 1_000_000;
/// Loop iterations in total (loops that create nothing still cost time).
pub const MAX_ITERATIONS: usize = 2_000_000;
/// Expression steps evaluated plus expression nodes built, in all. Functions are inlined,
/// so `fn f(x) = g(x) + g(x)` doubles the work per level of nesting; this bounds it
/// however the nesting is written. The shipped models spend about 10 000; 4·10⁶ takes about a second and 250 MB at worst.
pub const MAX_WORK: u64 = 4_000_000;

/// Steps of one delay (its ring buffer holds a value per step).
pub const MAX_DELAY_STEPS: usize = 1_000_000;
/// Values all delay lines hold together (steps + 1 per row): 400 MB in f64.
pub const MAX_DELAY_VALUES: usize = 50_000_000;
/// Operations in one lowered function (all its outputs).
pub const MAX_FUNCTION_OPS: usize = 100_000;
/// Pairs examined by the `where` rules of a model, times the size of each rule's function.
pub const MAX_RULE_OPS: usize = 1_000_000_000;

/// A limit that is reported once.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Limit {
    Objects,
    Neurons,
    Iterations,
    Work,
    Delays,
    RuleOps,
}

/// Running totals of what the expansion has spent.
#[derive(Default)]
pub struct Spent {
    objects: usize,
    neurons: usize,
    iterations: usize,
    work: u64,
    rule_ops: usize,
    delay_values: usize,
    reported: Vec<Limit>,
}

impl<'a> Resolver<'a> {
    /// Report `d` for `limit` unless it was reported already; fails either way.
    fn exceeded<T>(&mut self, limit: Limit, d: impl FnOnce() -> Diagnostic) -> R<T> {
        if self.spent.reported.contains(&limit) {
            return Err(Reported);
        }
        self.spent.reported.push(limit);
        self.fail(d())
    }

    pub(super) fn count_object(&mut self, span: Span) -> R<()> {
        self.spent.objects += 1;
        if self.spent.objects > MAX_OBJECTS {
            return self.exceeded(Limit::Objects, || {
                Diagnostic::error("E0404", format!("the model expands to more than {MAX_OBJECTS} objects"))
                    .at(span, "limit reached here")
                    .help("check the loop bounds, table sizes and template instances")
            });
        }
        Ok(())
    }

    pub(super) fn count_neurons(&mut self, n: usize, span: Span) -> R<()> {
        self.spent.neurons = self.spent.neurons.saturating_add(n);
        if self.spent.neurons > MAX_TOTAL_NEURONS {
            return self.exceeded(Limit::Neurons, || {
                Diagnostic::error("E0404", format!("the model has more than {MAX_TOTAL_NEURONS} neurons"))
                    .at(span, "limit reached here")
            });
        }
        Ok(())
    }

    pub(super) fn count_iteration(&mut self, span: Span) -> R<()> {
        self.spent.iterations += 1;
        if self.spent.iterations > MAX_ITERATIONS {
            return self.exceeded(Limit::Iterations, || {
                Diagnostic::error("E0404", format!("the loops run more than {MAX_ITERATIONS} iterations in all"))
                    .at(span, "limit reached in this loop")
                    .help("check the loop bounds and table sizes")
            });
        }
        Ok(())
    }

    /// Charge `amount` steps of evaluation work, spent at `span`.
    pub(super) fn charge(&mut self, amount: u64, span: Span) -> R<()> {
        self.spent.work = self.spent.work.saturating_add(amount);
        if self.spent.work > MAX_WORK {
            return self.exceeded(Limit::Work, || {
                Diagnostic::error(
                    "E0404",
                    format!("the model's expressions take more than {MAX_WORK} steps to evaluate"),
                )
                .at(span, "limit reached here")
                .help(
                    "functions are inlined, so a function that uses its argument or calls another \
                     function twice doubles the work at each level of nesting",
                )
            });
        }
        Ok(())
    }

    /// A new expression tree, charged by its size: building it cloned its operands.
    pub(super) fn charge_tree(&mut self, e: &ScalarExpr, span: Span) -> R<()> {
        self.charge(e.size() as u64, span)
    }

    /// A delay line of `steps` steps on a signal `rows` wide: its ring buffer, in the
    /// simulator and in the generated crate, counted for the whole model.
    pub(super) fn charge_delay(&mut self, steps: usize, rows: usize, span: Span) -> R<()> {
        let values = steps.saturating_add(1).saturating_mul(rows);
        self.spent.delay_values = self.spent.delay_values.saturating_add(values);
        if steps > 0 && self.spent.delay_values > MAX_DELAY_VALUES {
            return self.exceeded(Limit::Delays, || {
                Diagnostic::error(
                    "E0404",
                    format!("the model's delays would hold more than {MAX_DELAY_VALUES} values in all"),
                )
                .at(span, format!("{} steps × {rows} values", steps + 1))
                .help("a shorter delay, or a delay on a narrower signal")
            });
        }
        Ok(())
    }

    /// A rule's function evaluated for `pairs` neuron pairs: bounded by pairs × its size,
    /// for the whole model, so many rules or one huge function cannot add up to hours.
    pub(super) fn charge_rule(&mut self, pairs: usize, f: &ScalarExpr, span: Span) -> R<()> {
        let size = f.size();
        self.spent.rule_ops = self.spent.rule_ops.saturating_add(pairs.saturating_mul(size));
        if self.spent.rule_ops > MAX_RULE_OPS {
            return self.exceeded(Limit::RuleOps, || {
                Diagnostic::error(
                    "E0404",
                    format!("synapse rules would evaluate more than {MAX_RULE_OPS} operations in all"),
                )
                .at(span, format!("{pairs} pairs × {size} operations each"))
                .help("a simpler rule, or a random `rule` such as `fixed_fanout(n)`")
            });
        }
        Ok(())
    }

    /// A function lowered for the network: the simulator evaluates it every step and the
    /// generated crate spells it out, so its size is bounded too.
    pub(super) fn check_function_size(&mut self, outputs: &[ScalarExpr], span: Span) -> R<()> {
        let ops: usize = outputs.iter().map(ScalarExpr::size).sum();
        if ops > MAX_FUNCTION_OPS {
            return self.fail(
                Diagnostic::error(
                    "E0404",
                    format!("this function lowers to {ops} operations; at most {MAX_FUNCTION_OPS} are allowed"),
                )
                .at(span, "too large")
                .help("functions are inlined: a function that uses its argument twice doubles in size per level"),
            );
        }
        Ok(())
    }
}
