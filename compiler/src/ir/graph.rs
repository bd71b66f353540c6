//! The network as a graph, computed once by [`super::validate`] and read by every later
//! stage (as naga's validator returns a `ModuleInfo` that its back ends consume): the
//! connections and synapse groups entering and leaving each object, the error
//! connections of each learned connection, the *instant* edges (no synapse and no delay,
//! so the value crosses within the step) and an order in which one step computes its
//! objects.

use super::{Connection, ConnectionId, Model, ObjRef, Synapse, SynapseGroup, SynapseGroupId, Target};
use crate::source::Span;

/// Adjacency and step order of a [`Model`]. Lists are in declaration order.
#[derive(Debug, Clone, Default)]
pub struct Graph {
    /// Every object once, the pre of each instant edge before its post; otherwise in
    /// declaration order: nodes, ensembles, populations.
    pub order: Vec<ObjRef>,
    /// Instant edges `pre → post` (dense object indices, see [`Graph::slot`]) with the
    /// span of the connection or synapse group that makes each.
    pub instant: Vec<(usize, usize, Span)>,
    incoming: Vec<Vec<ConnectionId>>,
    outgoing: Vec<Vec<ConnectionId>>,
    incoming_groups: Vec<Vec<SynapseGroupId>>,
    outgoing_groups: Vec<Vec<SynapseGroupId>>,
    /// Per connection: the connections that deliver its PES error.
    errors: Vec<Vec<ConnectionId>>,
    /// Dense index of the first ensemble and the first population.
    first_ensemble: usize,
    first_population: usize,
}

/// Whether a connection passes its value on within the step.
pub fn is_instant(c: &Connection) -> bool {
    c.synapse == Synapse::None && c.delay_steps == 0
}

/// Whether a synapse group delivers within the step. A group without synapses delivers
/// nothing, so it orders nothing.
pub fn group_is_instant(g: &SynapseGroup) -> bool {
    g.synapse == Synapse::None && !g.synapses.is_empty() && g.synapses.iter().all(|s| s.delay_steps == 0)
}

impl Graph {
    pub fn new(m: &Model) -> Graph {
        let objects = m.nodes.len() + m.ensembles.len() + m.populations.len();
        let mut g = Graph {
            order: Vec::new(),
            instant: Vec::new(),
            incoming: vec![Vec::new(); objects],
            outgoing: vec![Vec::new(); objects],
            incoming_groups: vec![Vec::new(); objects],
            outgoing_groups: vec![Vec::new(); objects],
            errors: vec![Vec::new(); m.connections.len()],
            first_ensemble: m.nodes.len(),
            first_population: m.nodes.len() + m.ensembles.len(),
        };
        for (id, c) in m.connections.iter() {
            let pre = g.slot(c.pre.obj);
            g.outgoing[pre].push(id);
            match &c.post {
                Target::Object(e) => {
                    let post = g.slot(e.obj);
                    g.incoming[post].push(id);
                    if is_instant(c) {
                        g.instant.push((pre, post, c.span));
                    }
                }
                Target::Learning { connection, .. } => g.errors[connection.index()].push(id),
            }
        }
        for (id, s) in m.synapse_groups.iter() {
            let (pre, post) = (g.slot(s.pre), g.slot(s.post));
            g.outgoing_groups[pre].push(id);
            g.incoming_groups[post].push(id);
            if group_is_instant(s) {
                g.instant.push((pre, post, s.span));
            }
        }
        g.order = g.step_order();
        g
    }

    /// The dense index of an object: nodes, then ensembles, then populations.
    pub fn slot(&self, obj: ObjRef) -> usize {
        match obj {
            ObjRef::Node(id) => id.index(),
            ObjRef::Ensemble(id) => self.first_ensemble + id.index(),
            ObjRef::Population(id) => self.first_population + id.index(),
        }
    }

    /// The object at a dense index.
    pub fn object(&self, slot: usize) -> ObjRef {
        if slot < self.first_ensemble {
            ObjRef::Node(super::Id::new(slot))
        } else if slot < self.first_population {
            ObjRef::Ensemble(super::Id::new(slot - self.first_ensemble))
        } else {
            ObjRef::Population(super::Id::new(slot - self.first_population))
        }
    }

    pub fn objects(&self) -> usize {
        self.incoming.len()
    }

    /// Connections into an object's input (or neurons).
    pub fn incoming(&self, obj: ObjRef) -> &[ConnectionId] {
        &self.incoming[self.slot(obj)]
    }

    /// Connections reading an object.
    pub fn outgoing(&self, obj: ObjRef) -> &[ConnectionId] {
        &self.outgoing[self.slot(obj)]
    }

    pub fn incoming_groups(&self, obj: ObjRef) -> &[SynapseGroupId] {
        &self.incoming_groups[self.slot(obj)]
    }

    pub fn outgoing_groups(&self, obj: ObjRef) -> &[SynapseGroupId] {
        &self.outgoing_groups[self.slot(obj)]
    }

    /// The connections delivering the PES error of connection `c`.
    pub fn errors(&self, c: ConnectionId) -> &[ConnectionId] {
        &self.errors[c.index()]
    }

    /// Depth-first post-order over the instant edges (post depends on pre), iteratively;
    /// objects without such edges keep declaration order. A cycle (which validation
    /// reports) is cut where the search meets it.
    fn step_order(&self) -> Vec<ObjRef> {
        let n = self.objects();
        let mut deps: Vec<Vec<usize>> = vec![Vec::new(); n];
        for &(pre, post, _) in &self.instant {
            if pre != post {
                deps[post].push(pre);
            }
        }
        let mut done = vec![false; n];
        let mut on_stack = vec![false; n];
        let mut out = Vec::with_capacity(n);
        for start in 0..n {
            if done[start] {
                continue;
            }
            let mut stack = vec![(start, 0usize)];
            on_stack[start] = true;
            while let Some(&mut (node, ref mut next)) = stack.last_mut() {
                if *next < deps[node].len() {
                    let d = deps[node][*next];
                    *next += 1;
                    if !done[d] && !on_stack[d] {
                        on_stack[d] = true;
                        stack.push((d, 0));
                    }
                } else {
                    stack.pop();
                    on_stack[node] = false;
                    if !done[node] {
                        done[node] = true;
                        out.push(self.object(node));
                    }
                }
            }
        }
        out
    }

    /// The first cycle of instant edges found, as the edge that closes it and the object
    /// it returns to.
    pub fn instant_cycle(&self) -> Option<(Span, ObjRef)> {
        let n = self.objects();
        let mut edges: Vec<Vec<(usize, Span)>> = vec![Vec::new(); n];
        for &(pre, post, span) in &self.instant {
            edges[pre].push((post, span));
        }
        // Iterative DFS with colours: 0 unseen, 1 on the stack, 2 done.
        let mut colour = vec![0u8; n];
        for start in 0..n {
            if colour[start] != 0 {
                continue;
            }
            let mut stack: Vec<(usize, usize)> = vec![(start, 0)];
            colour[start] = 1;
            while let Some(&mut (node, ref mut next)) = stack.last_mut() {
                if *next < edges[node].len() {
                    let (to, span) = edges[node][*next];
                    *next += 1;
                    match colour[to] {
                        0 => {
                            colour[to] = 1;
                            stack.push((to, 0));
                        }
                        1 => return Some((span, self.object(to))),
                        _ => {}
                    }
                } else {
                    colour[node] = 2;
                    stack.pop();
                }
            }
        }
        None
    }
}

#[cfg(test)]
mod tests {
    use crate::ir::ObjRef;
    use crate::testing::built;

    fn order(src: &str) -> Vec<String> {
        let (m, g, _) = built(src);
        g.order.iter().map(|&o| m.obj_path(o).to_string()).collect()
    }

    #[test]
    fn an_instant_edge_orders_its_pre_first_and_a_synapse_does_not() {
        let instant =
            "node late { size_in = 1 }\nnode early { function = t => 1 }\nearly -> late { synapse = none }\nprobe late";
        assert_eq!(order(instant), ["early", "late"]);
        let filtered =
            "node late { size_in = 1 }\nnode early { function = t => 1 }\nearly -> late { synapse = 5 ms }\nprobe late";
        assert_eq!(order(filtered), ["late", "early"], "declaration order");
        let delayed = "node late { size_in = 1 }\nnode early { function = t => 1 }\nearly -> late { synapse = none, delay = 2 ms }\nprobe late";
        assert_eq!(order(delayed), ["late", "early"]);
    }

    #[test]
    fn adjacency_lists_follow_declaration_order() {
        let (m, g, _) = built(
            "node u { function = t => 1 }\nnode v { function = t => 2 }\nnode w { size_in = 1 }\nv -> w\nu -> w\nu -> w { transform = 2 }\nprobe w",
        );
        let id = |p: &str| ObjRef::Node(m.nodes.iter().find(|(_, n)| n.path == p).unwrap().0);
        let pre = |c: &crate::ir::ConnectionId| m.obj_path(m.connections[*c].pre.obj).to_string();
        let into_w: Vec<String> = g.incoming(id("w")).iter().map(pre).collect();
        assert_eq!(into_w, ["v", "u", "u"]);
        assert_eq!(g.outgoing(id("u")).len(), 2);
        assert!(g.incoming(id("u")).is_empty());
        for slot in 0..g.objects() {
            assert_eq!(g.slot(g.object(slot)), slot);
        }
    }
}
