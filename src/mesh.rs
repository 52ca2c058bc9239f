//! Structured mesh of the track, generated from the parameters.
//!
//! All continua share one set of node columns along the track: the slab ends,
//! the fasteners and the track ends are columns, and the intervals between
//! them are split into equal elements no longer than `mesh.elementLength`.
//! So fasteners, CA mortar and contact join node pairs at the same x. Slabs are
//! separate blocks over their own columns (the gap columns belong to the base
//! and subgrade only); the rail has `mesh.railDivisions` beam elements per
//! column interval. Degrees of freedom are numbered column by column along
//! the track, which keeps the matrix banded before the fill-reducing
//! ordering.

use crate::error::{ModelError, Valid};
use crate::params::TrackParam;
use crate::params::TrackParams;

/// Degrees of freedom of one node; `None` where the motion is prescribed zero.
pub type NodeDofs = [Option<usize>; 2];

/// A structured block of nodes (rows from the top down, columns along x).
#[derive(Debug, Clone)]
pub struct Block {
    /// Index of the block's first column in [`Mesh::x`].
    pub first_column: usize,
    /// Number of node columns.
    pub columns: usize,
    /// Depth of each node row below the slab top, m, top row first.
    pub z: Vec<f64>,
    /// Material index of each element row (0 for single-material blocks).
    pub row_material: Vec<usize>,
    /// (u_x, u_z) degrees of freedom of node (row, column) at `row * columns + column`.
    pub dofs: Vec<NodeDofs>,
}

impl Block {
    /// Degrees of freedom of the node at `row`, local `column`.
    pub fn node(&self, row: usize, column: usize) -> NodeDofs {
        self.dofs[row * self.columns + column]
    }

    /// Number of node rows.
    pub fn rows(&self) -> usize {
        self.z.len()
    }

    /// Whether global column `column` lies in the block.
    pub fn has_column(&self, column: usize) -> bool {
        column >= self.first_column && column < self.first_column + self.columns
    }
}

/// A fastener: a rail node joined to the slab top node below it.
#[derive(Debug, Clone, Copy)]
pub struct Fastener {
    /// Rail node index.
    pub rail_node: usize,
    /// Slab index.
    pub slab: usize,
    /// Global column of the slab top node.
    pub column: usize,
}

/// The generated mesh.
#[derive(Debug, Clone)]
pub struct Mesh {
    /// x of every node column of the continua, m, increasing.
    pub x: Vec<f64>,
    /// x of every rail node, m, increasing.
    pub rail_x: Vec<f64>,
    /// (w, theta) degrees of freedom of each rail node.
    pub rail_dofs: Vec<NodeDofs>,
    /// The slabs, in order along the track.
    pub slabs: Vec<Block>,
    /// The concrete base (all columns).
    pub base: Block,
    /// The subgrade (all columns); row materials 0 upper bed, 1 bottom bed, 2 body.
    pub soil: Block,
    /// The fasteners.
    pub fasteners: Vec<Fastener>,
    /// Number of free degrees of freedom.
    pub dof_count: usize,
}

/// Positions closer than this are the same column, m.
const SAME: f64 = 1e-9;

/// Halvings of the element length towards a mud-pumping zone edge.
const EDGE_GRADING_LEVELS: u32 = 3;

/// Half-width of the refined band around the monitoring section, in
/// element lengths.
const MONITOR_BAND_ELEMENTS: f64 = 2.0;

/// Closest approach of an optional column to another, as a fraction of the
/// element length: half the finest grading step.
const MIN_GAP_FRACTION: f64 = 1.0 / (2 << EDGE_GRADING_LEVELS) as f64;

/// A slab's extent along the track and its fastener positions, m.
struct SlabLayout {
    start: f64,
    end: f64,
    fasteners: Vec<f64>,
}

/// Slabs laid from the track start at the slab period, fasteners centred on
/// each slab at the fastener spacing; the last slab is cut by the track end
/// and dropped if no fastener is left on it.
fn slab_layout(p: &TrackParams) -> Result<Vec<SlabLayout>, ModelError> {
    let period = p.slab_period();
    let per_slab = ((period / p.fastener_spacing).round() as usize).max(1);
    let span = (per_slab - 1) as f64 * p.fastener_spacing;
    if span >= p.slab_length {
        return Err(ModelError::track(
            TrackParam::FastenerSpacing,
            p.fastener_spacing,
            Valid::FastenersFitOnSlab {
                spans: per_slab - 1,
                slab_length: p.slab_length,
            },
        ));
    }
    let mut slabs = Vec::new();
    let end_of_track = p.track_length - 0.5 * p.slab_gap;
    let mut j = 0usize;
    loop {
        let start = j as f64 * period + 0.5 * p.slab_gap;
        if start >= end_of_track {
            break;
        }
        let centre = start + 0.5 * p.slab_length;
        let end = (start + p.slab_length).min(end_of_track);
        let fasteners: Vec<f64> = (0..per_slab)
            .map(|m| centre + (m as f64 - 0.5 * (per_slab - 1) as f64) * p.fastener_spacing)
            .filter(|&x| x < end)
            .collect();
        if !fasteners.is_empty() {
            slabs.push(SlabLayout {
                start,
                end,
                fasteners,
            });
        }
        j += 1;
    }
    Ok(slabs)
}

/// Node columns: every `mandatory` breakpoint (track ends, slab ends,
/// fasteners), every `optional` one (zone edges and their grading) that is
/// at least `min_gap` m from all others, and intervals split into equal
/// parts no longer than `max_len` at the interval's middle. Dropping an
/// optional point loses nothing but resolution (the zone integral is exact),
/// where keeping it would make a sliver element whose stiffness ruins the
/// factorization.
fn columns(
    mut mandatory: Vec<f64>,
    mut optional: Vec<f64>,
    min_gap: f64,
    max_len: impl Fn(f64) -> f64,
) -> Vec<f64> {
    mandatory.sort_by(f64::total_cmp);
    mandatory.dedup_by(|a, b| (*a - *b).abs() < 1e-9);
    optional.sort_by(f64::total_cmp);
    let mut breakpoints = mandatory;
    for x in optional {
        let i = breakpoints.partition_point(|&b| b < x);
        let clear_left = i == 0 || x - breakpoints[i - 1] >= min_gap;
        let clear_right = i == breakpoints.len() || breakpoints[i] - x >= min_gap;
        if clear_left && clear_right {
            breakpoints.insert(i, x);
        }
    }
    let mut x = vec![breakpoints[0]];
    for pair in breakpoints.windows(2) {
        let len = pair[1] - pair[0];
        let n = (len / max_len(0.5 * (pair[0] + pair[1])) * (1.0 - 1e-9))
            .ceil()
            .max(1.0) as usize;
        for k in 1..=n {
            x.push(pair[0] + len * k as f64 / n as f64);
        }
    }
    x
}

/// Adds the monitoring section to the mandatory columns, so that its
/// responses are nodal values rather than linear interpolations across an
/// element (which would cut the peak of a curved deflection by a few per
/// cent). Mandatory, because a zone edge next to it must not displace it:
/// the monitor's mesh would then depend on the zone. Skipped when a
/// mandatory column is closer than `min_gap`, where interpolation errs
/// negligibly and a sliver element would be worse.
fn add_monitor_column(mandatory: &mut Vec<f64>, monitor: f64, min_gap: f64) {
    if mandatory.iter().all(|&c| (c - monitor).abs() >= min_gap) {
        mandatory.push(monitor);
    }
}

/// Node columns of the track `p` with slabs `layout`, m: the mandatory
/// breakpoints, the zone's graded ones and the refinements.
fn node_columns(p: &TrackParams, layout: &[SlabLayout]) -> Vec<f64> {
    let mut mandatory = vec![0.0, p.track_length];
    for s in layout {
        mandatory.extend([s.start, s.end]);
        mandatory.extend(&s.fasteners);
    }
    // The edges of the mud-pumping zone are columns, with columns graded
    // towards them: the base bears on the subgrade there with a pressure
    // peak that uniform elements of the default length under-resolve by
    // several per cent in the deflection over the void.
    // A zone with full residual support changes nothing and refines nothing.
    let zones: Vec<_> = p.defect_zones().collect();
    let mut optional = Vec::new();
    for zone in &zones {
        for edge in [zone.start, zone.end()] {
            optional.push(edge);
            for k in 1..=EDGE_GRADING_LEVELS {
                let d =
                    p.element_length * ((1 << k) - 1) as f64 / (1 << EDGE_GRADING_LEVELS) as f64;
                optional.extend(
                    [edge - d, edge + d]
                        .iter()
                        .filter(|&&x| x > 0.0 && x < p.track_length),
                );
            }
        }
    }
    // Over a zone the slab and base span the void as plates in strong
    // bending, and get elements of a quarter of the length. A band
    // around the monitoring section gets the finest grading step in
    // every mesh, zone or not, and no zone columns: a zone there would
    // otherwise refine the monitor's mesh, and a short one would read
    // stiffer than intact track.
    let margin = p.element_length;
    let band = MONITOR_BAND_ELEMENTS * p.element_length;
    // Every monitoring section, the line file's as `monitor.x`.
    let monitors: Vec<f64> = std::iter::once(p.monitor_x)
        .chain(p.features.monitors.iter().map(|m| m.item))
        .collect();
    let max_len = |xm: f64| {
        let in_zone = zones
            .iter()
            .any(|z| xm > z.start - margin && xm < z.end() + margin);
        if monitors.iter().any(|m| (xm - m).abs() < band) {
            p.element_length / (1 << EDGE_GRADING_LEVELS) as f64
        } else if in_zone {
            0.25 * p.element_length
        } else {
            p.element_length
        }
    };
    optional.retain(|&x| monitors.iter().all(|m| (x - m).abs() >= band));
    let min_gap = MIN_GAP_FRACTION * p.element_length;
    for &m in &monitors {
        add_monitor_column(&mut mandatory, m, min_gap);
    }
    columns(mandatory, optional, min_gap, max_len)
}

struct Numbering {
    next: usize,
}

impl Numbering {
    fn take(&mut self, free: bool) -> Option<usize> {
        free.then(|| {
            self.next += 1;
            self.next - 1
        })
    }
}

impl Mesh {
    /// Generates the mesh; parameters must already be validated.
    pub fn generate(p: &TrackParams) -> Result<Mesh, ModelError> {
        let layout = slab_layout(p)?;
        let x = node_columns(p, &layout);
        Self::assemble_blocks(p, &layout, x)
    }

    /// The node columns [`Mesh::generate`] places for `p`, m; parameters
    /// must already be validated.
    pub fn columns(p: &TrackParams) -> Result<Vec<f64>, ModelError> {
        Ok(node_columns(p, &slab_layout(p)?))
    }

    /// The mesh of `p` on the node columns `x` (m, increasing, from 0 to
    /// `track.length`, with a column at every slab end and fastener of
    /// `p`): a window of a line takes the line's columns, so that it
    /// meshes its stretch as the line does.
    pub fn on_columns(p: &TrackParams, x: Vec<f64>) -> Result<Mesh, ModelError> {
        let layout = slab_layout(p)?;
        let bad = |detail: String| Err(ModelError::Solver(format!("mesh columns: {detail}")));
        let finite = x.iter().all(|v| v.is_finite());
        if x.len() < 2 || !finite || x.windows(2).any(|w| w[1] <= w[0]) {
            return bad("not finite and increasing".into());
        }
        let ends = [x[0], x[x.len() - 1]];
        if ends[0].abs() > SAME || (ends[1] - p.track_length).abs() > SAME {
            return bad(format!(
                "from {} to {} m, not 0 to {} m",
                ends[0], ends[1], p.track_length
            ));
        }
        for s in &layout {
            for &xv in [s.start, s.end].iter().chain(&s.fasteners) {
                let i = x.partition_point(|&c| c < xv - SAME);
                if i == x.len() || (x[i] - xv).abs() > SAME {
                    return bad(format!("no column at {xv} m, a slab end or fastener"));
                }
            }
        }
        Self::assemble_blocks(p, &layout, x)
    }

    /// Blocks, numbering and fasteners on the node columns `x`.
    fn assemble_blocks(
        p: &TrackParams,
        layout: &[SlabLayout],
        x: Vec<f64>,
    ) -> Result<Mesh, ModelError> {
        let column_of = |xv: f64| -> usize { x.partition_point(|&c| c < xv - SAME) };
        let divisions = p.rail_divisions as usize;
        let rail_count = (x.len() - 1) * divisions + 1;
        let rail_x: Vec<f64> = (0..rail_count)
            .map(|r| {
                let (i, k) = (r / divisions, r % divisions);
                if i + 1 < x.len() {
                    x[i] + (x[i + 1] - x[i]) * k as f64 / divisions as f64
                } else {
                    x[i]
                }
            })
            .collect();

        let plate_rows = p.plate_rows as usize;
        let slab_z: Vec<f64> = (0..=plate_rows)
            .map(|r| p.slab.thickness * r as f64 / plate_rows as f64)
            .collect();
        let base_z: Vec<f64> = (0..=plate_rows)
            .map(|r| p.slab.thickness + p.base.thickness * r as f64 / plate_rows as f64)
            .collect();
        let soil_rows = p.soil_rows().ok_or_else(|| {
            ModelError::track(
                TrackParam::SoilMaxHeight,
                p.soil_max_height,
                Valid::MeshTooLarge {
                    max: crate::params::MAX_DOFS,
                    dofs: f64::INFINITY,
                },
            )
        })?;
        let mut soil_z = vec![p.slab.thickness + p.base.thickness];
        for &(h, _) in &soil_rows {
            soil_z.push(soil_z.last().copied().unwrap_or(0.0) + h);
        }

        let block = |first: usize, columns: usize, z: Vec<f64>, row_material: Vec<usize>| Block {
            first_column: first,
            columns,
            dofs: vec![[None, None]; z.len() * columns],
            z,
            row_material,
        };
        let mut slabs: Vec<Block> = layout
            .iter()
            .map(|s| {
                let (c0, c1) = (column_of(s.start), column_of(s.end));
                block(c0, c1 - c0 + 1, slab_z.clone(), vec![0; plate_rows])
            })
            .collect();
        let mut base = block(0, x.len(), base_z, vec![0; plate_rows]);
        let mut soil = block(
            0,
            x.len(),
            soil_z,
            soil_rows.iter().map(|&(_, layer)| layer).collect(),
        );

        // Number column by column along the track.
        let mut rail_dofs = vec![[None, None]; rail_count];
        let mut numbering = Numbering { next: 0 };
        let mut slab_cursor = 0;
        for i in 0..x.len() {
            let rail_nodes = if i + 1 < x.len() {
                i * divisions..(i + 1) * divisions
            } else {
                i * divisions..rail_count
            };
            for r in rail_nodes {
                let [start, end] = p.rail_ends_pinned;
                let pinned = (start && r == 0) || (end && r == rail_count - 1);
                rail_dofs[r] = [numbering.take(!pinned), numbering.take(true)];
            }
            while slab_cursor < slabs.len()
                && slabs[slab_cursor].first_column + slabs[slab_cursor].columns <= i
            {
                slab_cursor += 1;
            }
            if let Some(slab) = slabs.get_mut(slab_cursor).filter(|s| s.has_column(i)) {
                let c = i - slab.first_column;
                for row in 0..slab.rows() {
                    slab.dofs[row * slab.columns + c] =
                        [numbering.take(true), numbering.take(true)];
                }
            }
            for row in 0..base.rows() {
                base.dofs[row * base.columns + i] = [numbering.take(true), numbering.take(true)];
            }
            let bottom = soil.rows() - 1;
            for row in 0..soil.rows() {
                let free = row != bottom || p.bottom_absorbing;
                soil.dofs[row * soil.columns + i] = [numbering.take(free), numbering.take(free)];
            }
        }

        let mut fasteners = Vec::new();
        for (j, s) in layout.iter().enumerate() {
            for &xf in &s.fasteners {
                let column = column_of(xf);
                fasteners.push(Fastener {
                    rail_node: column * divisions,
                    slab: j,
                    column,
                });
            }
        }
        Ok(Mesh {
            x,
            rail_x,
            rail_dofs,
            slabs,
            base,
            soil,
            fasteners,
            dof_count: numbering.next,
        })
    }

    /// Index of the column interval [x_i, x_i+1] that holds `xv`, clamped
    /// to the mesh.
    pub fn interval(&self, xv: f64) -> usize {
        self.x
            .partition_point(|&c| c <= xv)
            .saturating_sub(1)
            .min(self.x.len() - 2)
    }

    /// Index of the rail element that holds `xv`, clamped to the rail.
    pub fn rail_element(&self, xv: f64) -> usize {
        let x = &self.rail_x;
        let last = x.len() - 2;
        // The rail's nodes are about evenly spaced, so the search starts
        // where the mean spacing puts `xv` and walks the few nodes to it: a
        // train's step asks for every wheel several times.
        let spacing = (x[last + 1] - x[0]) / (last + 1) as f64;
        let mut e = (((xv - x[0]) / spacing) as usize).min(last);
        while e > 0 && x[e] > xv {
            e -= 1;
        }
        while e < last && x[e + 1] <= xv {
            e += 1;
        }
        e
    }

    /// Index of the slab whose extent holds `xv`, if any.
    pub fn slab_at(&self, xv: f64) -> Option<usize> {
        self.slabs.iter().position(|s| {
            let x0 = self.x[s.first_column];
            let x1 = self.x[s.first_column + s.columns - 1];
            xv >= x0 - 1e-12 && xv <= x1 + 1e-12
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn mesh(edit: impl Fn(&mut TrackParams)) -> (TrackParams, Mesh) {
        let mut p = TrackParams {
            track_length: 30.0,
            // A short track: no absorbing layer at its ends.
            absorbing_length: 0.0,
            monitor_x: 12.6,
            mud_pumping: crate::params::MudPumping {
                start: 12.6,
                ..TrackParams::default().mud_pumping
            },
            ..TrackParams::default()
        };
        edit(&mut p);
        p.validate().unwrap();
        let m = Mesh::generate(&p).unwrap();
        (p, m)
    }

    #[test]
    fn fasteners_are_on_columns_at_the_spacing() {
        let (p, m) = mesh(|_| {});
        let xs: Vec<f64> = m.fasteners.iter().map(|f| m.x[f.column]).collect();
        for pair in xs.windows(2) {
            assert!((pair[1] - pair[0] - p.fastener_spacing).abs() < 1e-9);
        }
        assert!((xs[0] - 0.315).abs() < 1e-9);
        for f in &m.fasteners {
            assert!((m.rail_x[f.rail_node] - m.x[f.column]).abs() < 1e-12);
            assert!(m.slabs[f.slab].has_column(f.column));
        }
    }

    /// The element found from the mean spacing is the one a scan of the
    /// rail's nodes finds: at nodes, between them, just before them (the
    /// refined band's shorter elements put the mean spacing's guess
    /// several nodes off), off both ends and at a NaN.
    #[test]
    fn the_rail_element_is_the_last_node_at_or_before_the_point() {
        for element_length in [0.315, 0.2] {
            let (_, m) = mesh(|p| p.element_length = element_length);
            let x = &m.rail_x;
            let scan = |xv: f64| {
                let at_or_before = x[..x.len() - 1].iter().rposition(|&c| c <= xv);
                at_or_before.unwrap_or(0)
            };
            let end = x[x.len() - 1];
            let mut points = vec![
                -1.0,
                f64::NEG_INFINITY,
                end,
                end + 3.0,
                f64::INFINITY,
                f64::NAN,
            ];
            points.extend(x.iter().copied());
            points.extend(x.windows(2).map(|w| 0.5 * (w[0] + w[1])));
            points.extend(x.iter().map(|&c| c - 1e-9));
            for xv in points {
                assert_eq!(m.rail_element(xv), scan(xv), "x = {xv}");
            }
        }
    }

    #[test]
    fn slabs_are_separate_with_gaps() {
        let (p, m) = mesh(|_| {});
        for pair in m.slabs.windows(2) {
            let end = m.x[pair[0].first_column + pair[0].columns - 1];
            let start = m.x[pair[1].first_column];
            assert!((start - end - p.slab_gap).abs() < 1e-9);
        }
        let first = &m.slabs[0];
        let length = m.x[first.first_column + first.columns - 1] - m.x[first.first_column];
        assert!((length - p.slab_length).abs() < 1e-9);
    }

    #[test]
    fn elements_respect_the_length_limit_and_numbering_is_dense() {
        let (p, m) = mesh(|p| p.element_length = 0.2);
        for pair in m.x.windows(2) {
            assert!(pair[1] - pair[0] <= p.element_length + 1e-9);
            assert!(pair[1] > pair[0]);
        }
        let mut seen = vec![false; m.dof_count];
        let blocks = m.slabs.iter().chain([&m.base, &m.soil]);
        let all = blocks.flat_map(|b| b.dofs.iter()).chain(m.rail_dofs.iter());
        for d in all.flatten().flatten() {
            assert!(!seen[*d], "dof {d} numbered twice");
            seen[*d] = true;
        }
        assert!(seen.iter().all(|&s| s));
    }

    #[test]
    fn a_mesh_on_its_own_columns_is_the_generated_one_and_bad_columns_are_refused() {
        let (p, generated) = mesh(|_| {});
        let x = Mesh::columns(&p).unwrap();
        assert_eq!(x, generated.x);
        let again = Mesh::on_columns(&p, x.clone()).unwrap();
        assert_eq!(again.dof_count, generated.dof_count);
        assert_eq!(again.rail_x, generated.rail_x);
        let fastener = generated.x[generated.fasteners[3].column];
        let without: Vec<f64> = x.iter().copied().filter(|&c| c != fastener).collect();
        assert!(Mesh::on_columns(&p, without).is_err());
        let mut short = x.clone();
        short.pop();
        assert!(Mesh::on_columns(&p, short).is_err());
        let mut unordered = x;
        unordered.swap(1, 2);
        assert!(Mesh::on_columns(&p, unordered).is_err());
    }

    #[test]
    fn monitoring_section_is_a_column() {
        let (p, m) = mesh(|p| p.monitor_x = 13.23);
        assert!(m.x.iter().any(|&x| (x - p.monitor_x).abs() < 1e-12));
    }

    #[test]
    fn soil_rows_grow_with_depth_and_hit_layer_boundaries() {
        let (p, m) = mesh(|_| {});
        let top = p.slab.thickness + p.base.thickness;
        let z = &m.soil.z;
        for boundary in [p.upper.thickness, p.upper.thickness + p.bottom.thickness] {
            assert!(z.iter().any(|&zi| (zi - top - boundary).abs() < 1e-9));
        }
        let total = p.upper.thickness + p.bottom.thickness + p.body.thickness;
        assert!((z.last().unwrap() - top - total).abs() < 1e-9);
        let h: Vec<f64> = z.windows(2).map(|w| w[1] - w[0]).collect();
        assert!(h.last().unwrap() > &(2.0 * h[0]));
    }
}
