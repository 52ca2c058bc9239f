//! Carrying a window's dynamic state onto the mesh of the next window.
//!
//! Both meshes lie on the same line, the new one shifted by a whole number
//! of slab periods, and their node columns are generated from the same
//! local rules: where the windows overlap, a node of the new mesh almost
//! always sits where a node of the old one did, and takes its values
//! exactly. Where a feature's refinement entered or left the window (at
//! its ends, far from the wheels) a new node between old ones takes the
//! linear interpolation of its neighbours. Nodes beyond the old window
//! take nothing here and are listed, for `static_start` to give them
//! the displacement that holds them in equilibrium with the rest.

use crate::mesh::{Block, Mesh, NodeDofs};
use crate::newmark::Kinematics;

/// Two positions closer than this are the same node, m.
const SAME_NODE: f64 = 1e-9;

/// Where a new node reads its value in the old mesh: up to two old nodes
/// with weights (none beyond the old window).
#[derive(Debug, Clone, Copy)]
enum Source {
    Rest,
    One(usize),
    Two(usize, usize, f64),
}

/// Locates `x` m (old window coordinates) among increasing node positions
/// `nodes`.
fn locate(nodes: &[f64], x: f64) -> Source {
    let (first, last) = (nodes[0], nodes[nodes.len() - 1]);
    if x < first - SAME_NODE || x > last + SAME_NODE {
        return Source::Rest;
    }
    let i = nodes.partition_point(|&c| c < x - SAME_NODE);
    if i < nodes.len() && (nodes[i] - x).abs() <= SAME_NODE {
        return Source::One(i);
    }
    let (a, b) = (i - 1, i);
    Source::Two(a, b, (x - nodes[a]) / (nodes[b] - nodes[a]))
}

/// The three state vectors of the old window and where they go.
struct Copier<'a> {
    from: &'a Kinematics,
    to: &'a mut Kinematics,
    /// Per new dof: whether it took a value from the old window.
    carried: Vec<bool>,
}

impl Copier<'_> {
    /// Component `k` of new node `target` from the old nodes of `source`
    /// (their dofs given by `old_dofs`).
    fn node(&mut self, target: NodeDofs, source: Source, old_dofs: impl Fn(usize) -> NodeDofs) {
        for (k, t) in target.into_iter().enumerate() {
            let Some(t) = t else { continue };
            self.carried[t] = !matches!(source, Source::Rest);
            let read = |values: &[f64], i: usize| old_dofs(i)[k].map_or(0.0, |d| values[d]);
            let pick = |values: &[f64]| match source {
                Source::Rest => 0.0,
                Source::One(i) => read(values, i),
                Source::Two(a, b, w) => read(values, a) * (1.0 - w) + read(values, b) * w,
            };
            self.to.u[t] = pick(&self.from.u);
            self.to.v[t] = pick(&self.from.v);
            self.to.a[t] = pick(&self.from.a);
        }
    }
}

/// A state carried onto a new window.
pub struct Carried {
    /// The new window's state, at rest beyond the old window.
    pub state: Kinematics,
    /// The new window's dofs beyond the old window, increasing.
    pub resting: Vec<usize>,
}

/// The state `from` on mesh `old` carried onto mesh `new`, whose window
/// starts `shift` m further along the line.
pub fn carry(old: &Mesh, from: &Kinematics, new: &Mesh, shift: f64) -> Carried {
    let mut to = Kinematics::zeros(new.dof_count);
    let mut copier = Copier {
        from,
        to: &mut to,
        carried: vec![false; new.dof_count],
    };
    for (r, &x) in new.rail_x.iter().enumerate() {
        let source = locate(&old.rail_x, x + shift);
        copier.node(new.rail_dofs[r], source, |i| old.rail_dofs[i]);
    }
    for (new_block, old_block) in [(&new.base, &old.base), (&new.soil, &old.soil)] {
        carry_block(&mut copier, new, new_block, old, old_block, shift);
    }
    for new_slab in &new.slabs {
        let centre = 0.5
            * (new.x[new_slab.first_column] + new.x[new_slab.first_column + new_slab.columns - 1]);
        // A slab new to the window is at rest: its dofs are already 0.
        if let Some(s) = old.slab_at(centre + shift) {
            carry_block(&mut copier, new, new_slab, old, &old.slabs[s], shift);
        }
    }
    let resting = (0..new.dof_count).filter(|&d| !copier.carried[d]).collect();
    Carried { state: to, resting }
}

/// Every node of `new_block` from `old_block` (same rows).
fn carry_block(
    copier: &mut Copier<'_>,
    new: &Mesh,
    new_block: &Block,
    old: &Mesh,
    old_block: &Block,
    shift: f64,
) {
    let columns = &old.x[old_block.first_column..old_block.first_column + old_block.columns];
    for c in 0..new_block.columns {
        let source = locate(columns, new.x[new_block.first_column + c] + shift);
        for row in 0..new_block.rows() {
            copier.node(new_block.node(row, c), source, |i| old_block.node(row, i));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_position_on_a_node_takes_it_between_nodes_interpolates_and_beyond_rests() {
        let nodes = [0.0, 1.0, 3.0];
        assert!(matches!(locate(&nodes, 1.0 + 1e-12), Source::One(1)));
        assert!(matches!(locate(&nodes, 0.0), Source::One(0)));
        assert!(matches!(locate(&nodes, 3.0), Source::One(2)));
        match locate(&nodes, 2.5) {
            Source::Two(1, 2, w) => assert!((w - 0.75).abs() < 1e-15),
            other => panic!("{other:?}"),
        }
        assert!(matches!(locate(&nodes, 3.1), Source::Rest));
        assert!(matches!(locate(&nodes, -0.1), Source::Rest));
    }
}
