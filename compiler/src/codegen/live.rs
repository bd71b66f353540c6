//! Which objects and connections can influence an output or a probe. The rest is not
//! emitted: it could only cost time.

use crate::ir::{Model, ObjRef, Target};
use std::collections::HashSet;

pub struct Live {
    pub objects: HashSet<ObjRef>,
    pub connections: Vec<bool>,
    pub groups: Vec<bool>,
}

/// Whether connection `c` keeps learning in the generated code.
pub fn learns(m: &Model, c: usize) -> bool {
    let conn = &m.connections[crate::ir::Id::new(c)];
    conn.learning.as_ref().is_some_and(|l| l.online) && matches!(conn.pre.obj, ObjRef::Ensemble(_))
}

pub fn analyse(m: &Model) -> Live {
    let mut objects: HashSet<ObjRef> = m.probes.iter().map(|p| p.obj).collect();
    objects.extend(m.outputs().map(|(id, _)| ObjRef::Node(id)));
    let mut connections = vec![false; m.connections.len()];
    let mut groups = vec![false; m.synapse_groups.len()];
    loop {
        let mut changed = false;
        for (i, (_, c)) in m.connections.iter().enumerate() {
            if connections[i] {
                continue;
            }
            let live = match &c.post {
                Target::Object(e) => objects.contains(&e.obj),
                Target::Learning { connection, .. } => connections[connection.index()] && learns(m, connection.index()),
            };
            if live {
                connections[i] = true;
                objects.insert(c.pre.obj);
                changed = true;
            }
        }
        for (i, (_, g)) in m.synapse_groups.iter().enumerate() {
            if !groups[i] && objects.contains(&g.post) {
                groups[i] = true;
                objects.insert(g.pre);
                changed = true;
            }
        }
        if !changed {
            return Live { objects, connections, groups };
        }
    }
}
