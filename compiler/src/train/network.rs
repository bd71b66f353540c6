//! A feed-forward network made of the model's own nodes, for the training kinds that fit
//! one (`autoencoder`, `regression`): the units are the nodes between the learned
//! connections and the output, each computing its function of the weighted sum of its
//! inputs; the parameters are the learned connections' transforms (biases are the
//! transforms from a constant node). Inputs from outside the network (sources) are
//! recorded while the dataset plays, so the fit then runs on the recorded samples.
//!
//! Gradients are exact: back-propagation through the transforms, and through each
//! node's function by forward-mode differentiation of its expressions
//! ([`crate::ir::dual`]).

use crate::build::{BuiltModel, Matrix};
use crate::diag::Diagnostic;
use crate::ir::{self, dual, ConnectionId, Model, NodeId, NodeKind, ObjRef, Port, Target};
use crate::source::Span;

/// Where an edge's input comes from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum From {
    /// A recorded node, by its index in [`Net::sources`].
    Source(usize),
    /// An earlier unit.
    Unit(usize),
}

#[derive(Debug, Clone)]
pub struct Edge {
    pub conn: ConnectionId,
    pub from: From,
    /// Components of the pre's output the connection takes (`None`: all).
    pub select: Option<Vec<usize>>,
    /// Post channels the rows land on (`None`: all, in order).
    pub scatter: Option<Vec<usize>>,
    pub rows: usize,
    pub cols: usize,
    /// Offset of the weights in the parameter vector, or the fixed weights.
    pub param: Option<usize>,
    pub fixed: Vec<f64>,
}

#[derive(Debug, Clone)]
pub struct Unit {
    pub size_in: usize,
    pub size_out: usize,
    /// `None`: the identity (a passthrough node).
    pub function: Option<ir::Function>,
    pub edges: Vec<Edge>,
}

#[derive(Debug, Clone)]
pub struct Net {
    pub sources: Vec<NodeId>,
    pub units: Vec<Unit>,
    /// The unit whose output is fitted.
    pub output: usize,
    /// Number of parameters.
    pub len: usize,
    /// Runtime parameters' defaults, for node functions that read a `param`.
    params: Vec<f64>,
}

/// Values of one forward pass: each unit's summed input and output.
pub struct Pass {
    pub input: Vec<Vec<f64>>,
    pub output: Vec<Vec<f64>>,
}

fn pre_node(c: &ir::Connection) -> Option<NodeId> {
    match (c.pre.obj, c.pre.port) {
        (ObjRef::Node(n), Port::Value) => Some(n),
        _ => None,
    }
}

fn post_node(c: &ir::Connection) -> Option<(NodeId, Option<Vec<usize>>)> {
    match &c.post {
        Target::Object(e) => match (e.obj, e.port) {
            (ObjRef::Node(n), Port::Value) => Some((n, e.select.clone())),
            _ => None,
        },
        Target::Learning { .. } => None,
    }
}

impl Net {
    /// The network from the posts of `learn` to `output`. `span` is the training step's,
    /// for errors about the structure.
    pub fn new(
        model: &Model,
        built: &BuiltModel,
        learn: &[ConnectionId],
        output: NodeId,
        span: Span,
    ) -> Result<Net, Diagnostic> {
        let err = |msg: String, at: Span, label: &str| Diagnostic::error("E0503", msg).at(at, label.to_string());
        // Nodes downstream of the learned connections, and upstream of the output.
        let mut down = vec![false; model.nodes.len()];
        let mut stack = Vec::new();
        for &c in learn {
            let conn = &model.connections[c];
            let Some((post, _)) = post_node(conn) else {
                return Err(err(format!("`{}` does not end on a node's value", conn.path), conn.span, "here"));
            };
            if pre_node(conn).is_none() {
                return Err(err(format!("`{}` does not start from a node", conn.path), conn.span, "here")
                    .help("the fitted networks are made of nodes; decode an ensemble into a node first"));
            }
            stack.push(post);
        }
        while let Some(n) = stack.pop() {
            if std::mem::replace(&mut down[n.index()], true) {
                continue;
            }
            for c in model.connections.values() {
                if let (Some(p), Some((q, _))) = (pre_node(c), post_node(c)) {
                    if p == n && !down[q.index()] {
                        stack.push(q);
                    }
                }
            }
        }
        let mut up = vec![false; model.nodes.len()];
        stack.push(output);
        while let Some(n) = stack.pop() {
            if std::mem::replace(&mut up[n.index()], true) {
                continue;
            }
            for c in model.connections.values() {
                if let (Some(p), Some((q, _))) = (pre_node(c), post_node(c)) {
                    if q == n && !up[p.index()] {
                        stack.push(p);
                    }
                }
            }
        }
        let inside = |n: NodeId| down[n.index()] && up[n.index()];
        if !inside(output) {
            return Err(err(
                format!("`{}` is not fed by the learned connections", model.nodes[output].path),
                span,
                "this step",
            ));
        }
        for &c in learn {
            let (post, _) = post_node(&model.connections[c]).expect("checked");
            if !inside(post) {
                let conn = &model.connections[c];
                return Err(err(
                    format!("`{}` does not lead to `{}`", conn.path, model.nodes[output].path),
                    conn.span,
                    "not on a path to the output",
                ));
            }
        }
        // Units in the model's dependency order (instant connections only, so the order
        // of evaluation is the order of the graph).
        let mut members: Vec<NodeId> = model.nodes.iter().map(|(n, _)| n).filter(|&n| inside(n)).collect();
        let order = topological(model, &mut members).ok_or_else(|| {
            err("the fitted network has a loop".into(), span, "this step")
                .help("only feed-forward networks of nodes can be fitted")
        })?;
        let mut net = Net { sources: Vec::new(), units: Vec::new(), output: 0, len: 0, params: Vec::new() };
        net.params = model.params.values().map(|p| p.default).collect();
        for &n in &order {
            let node = &model.nodes[n];
            let function = match &node.kind {
                NodeKind::Function { function } if function.uses_time() => {
                    return Err(err(format!("`{}` depends on time", node.path), node.span, "in the fitted network"))
                }
                NodeKind::Function { function } => Some(function.clone()),
                NodeKind::Passthrough | NodeKind::Output { .. } => None,
                _ => {
                    return Err(err(
                        format!("`{}` is not a function node", node.path),
                        node.span,
                        "in the fitted network",
                    ))
                }
            };
            let mut edges = Vec::new();
            for (cid, c) in model.connections.iter() {
                let Some((q, scatter)) = post_node(c) else { continue };
                if q != n {
                    continue;
                }
                let Some(p) = pre_node(c) else {
                    return Err(err(
                        format!("`{}` does not start from a node", c.path),
                        c.span,
                        "into the fitted network",
                    ));
                };
                if !ir::graph::is_instant(c) || c.function.is_some() || c.gain_param.is_some() {
                    return Err(err(
                        format!("`{}` is not a plain weighted connection", c.path),
                        c.span,
                        "inside the fitted network",
                    )
                    .help("connections in a fitted network have `synapse = none`, no delay, function or gain"));
                }
                let from = match order.iter().position(|&u| u == p) {
                    Some(u) => From::Unit(u),
                    None => From::Source(match net.sources.iter().position(|&s| s == p) {
                        Some(i) => i,
                        None => {
                            net.sources.push(p);
                            net.sources.len() - 1
                        }
                    }),
                };
                let w = &built.connections[cid.index()].weights;
                let param = learn.contains(&cid).then(|| {
                    net.len += w.rows * w.cols;
                    net.len - w.rows * w.cols
                });
                edges.push(Edge {
                    conn: cid,
                    from,
                    select: c.pre.select.clone(),
                    scatter,
                    rows: w.rows,
                    cols: w.cols,
                    param,
                    fixed: w.data.clone(),
                });
            }
            net.units.push(Unit { size_in: node.size_in, size_out: node.size_out, function, edges });
        }
        net.output = order.iter().position(|&u| u == output).expect("the output is a unit");
        Ok(net)
    }

    /// The learned connections' current weights, as a parameter vector.
    pub fn initial(&self) -> Vec<f64> {
        let mut p = vec![0.0; self.len];
        for e in self.units.iter().flat_map(|u| &u.edges) {
            if let Some(o) = e.param {
                p[o..o + e.fixed.len()].copy_from_slice(&e.fixed);
            }
        }
        p
    }

    /// Write the fitted weights into the built model.
    pub fn store(&self, p: &[f64], built: &mut BuiltModel) {
        for e in self.units.iter().flat_map(|u| &u.edges) {
            if let Some(o) = e.param {
                built.connections[e.conn.index()].weights =
                    Matrix { rows: e.rows, cols: e.cols, data: p[o..o + e.rows * e.cols].to_vec() };
            }
        }
    }

    fn weights<'w>(e: &'w Edge, p: &'w [f64]) -> &'w [f64] {
        match e.param {
            Some(o) => &p[o..o + e.rows * e.cols],
            None => &e.fixed,
        }
    }

    fn pre_value<'v>(e: &Edge, sources: &'v [&[f64]], out: &'v [Vec<f64>]) -> &'v [f64] {
        match e.from {
            From::Source(i) => sources[i],
            From::Unit(u) => &out[u],
        }
    }

    /// One forward pass; `sources[i]` is the recorded output of `self.sources[i]`.
    pub fn forward(&self, p: &[f64], sources: &[&[f64]]) -> Pass {
        let mut pass =
            Pass { input: Vec::with_capacity(self.units.len()), output: Vec::with_capacity(self.units.len()) };
        for u in &self.units {
            let mut x = vec![0.0; u.size_in];
            for e in &u.edges {
                let pre = Self::pre_value(e, sources, &pass.output);
                let w = Self::weights(e, p);
                for r in 0..e.rows {
                    let mut s = 0.0;
                    for c in 0..e.cols {
                        let v = match &e.select {
                            Some(sel) => pre[sel[c]],
                            None => pre[c],
                        };
                        s += w[r * e.cols + c] * v;
                    }
                    let at = e.scatter.as_ref().map_or(r, |sc| sc[r]);
                    x[at] += s;
                }
            }
            let y = match &u.function {
                Some(f) => {
                    let mut y = vec![0.0; u.size_out];
                    f.eval_into(0.0, &x, &self.params, &mut y);
                    y
                }
                None => x.clone(),
            };
            pass.input.push(x);
            pass.output.push(y);
        }
        pass
    }

    /// Add to `grad` the gradient of a loss whose derivative with respect to the output
    /// unit's value is `d_out`, back-propagated through `pass`.
    pub fn backward(&self, p: &[f64], sources: &[&[f64]], pass: &Pass, d_out: &[f64], grad: &mut [f64]) {
        let mut d_y: Vec<Vec<f64>> = self.units.iter().map(|u| vec![0.0; u.size_out]).collect();
        d_y[self.output].copy_from_slice(d_out);
        for (k, u) in self.units.iter().enumerate().rev() {
            if d_y[k].iter().all(|v| *v == 0.0) {
                continue;
            }
            // dL/dx = Jᵀ dL/dy, one directional derivative per input.
            let d_x: Vec<f64> = match &u.function {
                Some(f) => {
                    let mut dir = vec![0.0; u.size_in];
                    (0..u.size_in)
                        .map(|i| {
                            dir[i] = 1.0;
                            let s = f
                                .outputs
                                .iter()
                                .zip(&d_y[k])
                                .filter(|(_, g)| **g != 0.0)
                                .map(|(o, g)| g * dual::eval(o, &pass.input[k], &dir, &self.params).1)
                                .sum();
                            dir[i] = 0.0;
                            s
                        })
                        .collect()
                }
                None => d_y[k].clone(),
            };
            for e in &u.edges {
                let pre = Self::pre_value(e, sources, &pass.output);
                let w = Self::weights(e, p);
                let get = |c: usize| match &e.select {
                    Some(sel) => sel[c],
                    None => c,
                };
                for r in 0..e.rows {
                    let g = d_x[e.scatter.as_ref().map_or(r, |sc| sc[r])];
                    if g == 0.0 {
                        continue;
                    }
                    if let Some(o) = e.param {
                        for c in 0..e.cols {
                            grad[o + r * e.cols + c] += g * pre[get(c)];
                        }
                    }
                    if let From::Unit(q) = e.from {
                        for c in 0..e.cols {
                            d_y[q][get(c)] += g * w[r * e.cols + c];
                        }
                    }
                }
            }
        }
    }
}

/// `members` in an order where every pre comes before its post (connections between
/// members only); `None` if they form a loop.
fn topological(model: &Model, members: &mut [NodeId]) -> Option<Vec<NodeId>> {
    let index = |n: NodeId| members.iter().position(|&m| m == n);
    let mut indegree = vec![0usize; members.len()];
    let mut edges = Vec::new();
    for c in model.connections.values() {
        if let (Some(p), Some((q, _))) = (pre_node(c), post_node(c)) {
            if let (Some(a), Some(b)) = (index(p), index(q)) {
                edges.push((a, b));
                indegree[b] += 1;
            }
        }
    }
    let mut ready: Vec<usize> = (0..members.len()).filter(|&i| indegree[i] == 0).rev().collect();
    let mut out = Vec::new();
    while let Some(a) = ready.pop() {
        out.push(members[a]);
        for &(x, y) in &edges {
            if x == a {
                indegree[y] -= 1;
                if indegree[y] == 0 {
                    ready.push(y);
                }
            }
        }
    }
    (out.len() == members.len()).then_some(out)
}
