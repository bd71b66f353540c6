//! Contact between the fingers and the held object. In each touching finger's flexion
//! plane the object is a disc; a link that penetrates it by δ is pushed out along the
//! normal with a spring-damper force F = k·δ + c·δ̇ (never pulling), and the force's
//! moment about each joint proximal to the contact is mapped onto the actuated joints
//! through the couplings (virtual work: a joint bent by `ratio · q` feels `ratio · τ`).
//! When a contact force exceeds the object's crush force the object gives way.

use crate::hand::{FingerChain, Joint};
use crate::table::Object;

#[derive(Debug, Clone)]
pub struct Contact {
    pub object: Object,
    /// Per finger: the disc (centre, radius) when the finger touches the object.
    discs: Vec<Option<([f64; 2], f64)>>,
    /// Per finger and link: the previous penetration, for δ̇.
    depth: Vec<Vec<f64>>,
    /// Per finger and link: the joint position (scratch, so a sub-step allocates nothing).
    bases: Vec<Vec<[f64; 2]>>,
    pub finger_force: Vec<f64>,
    pub peak_force: f64,
    /// When the object was crushed (s since the start).
    pub crushed_at: Option<f64>,
    time: f64,
}

impl Contact {
    pub fn new(object: &Object, fingers: &[FingerChain]) -> Result<Contact, String> {
        for t in object.touches.iter().chain(object.finger_radius.keys()).chain(object.finger_centre.keys()) {
            if !fingers.iter().any(|f| &f.name == t) {
                return Err(format!("object `{}`: no finger `{t}`", object.name));
            }
        }
        if !(object.radius > 0.0 && object.stiffness > 0.0 && object.damping >= 0.0 && object.crush_force > 0.0) {
            return Err(format!("object `{}`: radius, stiffness, crush_force > 0 and damping ≥ 0", object.name));
        }
        let discs = fingers
            .iter()
            .map(|f| {
                object.touches.contains(&f.name).then(|| {
                    let r = object.finger_radius.get(&f.name).copied().unwrap_or(object.radius);
                    let c = object.finger_centre.get(&f.name).copied().unwrap_or(object.centre);
                    (c, r)
                })
            })
            .collect();
        Ok(Contact {
            object: object.clone(),
            discs,
            depth: fingers.iter().map(|f| vec![0.0; f.links.len()]).collect(),
            bases: fingers.iter().map(|f| vec![[0.0; 2]; f.links.len()]).collect(),
            finger_force: vec![0.0; fingers.len()],
            peak_force: 0.0,
            crushed_at: None,
            time: 0.0,
        })
    }

    /// Load torques (N·m, positive = against flexion) on the actuated joints for the
    /// current posture, added into `tau`; advances the contact state by `h` seconds.
    pub fn torques(&mut self, fingers: &[FingerChain], joints: &[Joint], h: f64, tau: &mut [f64]) {
        self.time += h;
        let stiffness = match self.crushed_at {
            Some(_) => self.object.stiffness * self.object.crushed_stiffness,
            None => self.object.stiffness,
        };
        for (fi, f) in fingers.iter().enumerate() {
            self.finger_force[fi] = 0.0;
            let Some((c, r)) = self.discs[fi] else { continue };
            // Joint positions and absolute link angles along the chain.
            let mut p = [0.0, 0.0];
            let mut phi = 0.0;
            let bases = &mut self.bases[fi];
            for (li, &(len, j, ratio, offset)) in f.links.iter().enumerate() {
                phi += ratio * joints[j].q + offset;
                let d = [len * phi.cos(), len * phi.sin()];
                bases[li] = p;
                // Closest point of the link segment to the disc's centre.
                let rel = [c[0] - p[0], c[1] - p[1]];
                let t = ((rel[0] * d[0] + rel[1] * d[1]) / (len * len)).clamp(0.0, 1.0);
                let q = [p[0] + t * d[0], p[1] + t * d[1]];
                let n = [q[0] - c[0], q[1] - c[1]];
                let dist = (n[0] * n[0] + n[1] * n[1]).sqrt();
                let delta = (r - dist).max(0.0);
                let rate = (delta - self.depth[fi][li]) / h;
                self.depth[fi][li] = delta;
                if delta > 0.0 && dist > 1e-9 {
                    let force = (stiffness * delta + self.object.damping * rate).max(0.0);
                    self.finger_force[fi] += force;
                    let fv = [force * n[0] / dist, force * n[1] / dist];
                    // Moment about every joint up to this link, onto its actuated joint.
                    for (k, b) in bases[..=li].iter().enumerate() {
                        let arm = [q[0] - b[0], q[1] - b[1]];
                        let moment = arm[0] * fv[1] - arm[1] * fv[0];
                        let (_, jk, rk, _) = f.links[k];
                        // The object pushes against flexion: the motor sees −moment as load.
                        tau[jk] -= rk * moment;
                    }
                }
                p = [p[0] + d[0], p[1] + d[1]];
            }
            self.peak_force = self.peak_force.max(self.finger_force[fi]);
            if self.crushed_at.is_none() && self.finger_force[fi] > self.object.crush_force {
                self.crushed_at = Some(self.time);
            }
        }
    }
}
