//! The effective matrix of the implicit-explicit step (explicit soil):
//! M + gamma dt C_I + beta dt^2 K_I, where the rows of the dofs that only
//! explicit elements join are diagonal. Those are solved by a division;
//! the rest, the track above the soil and the soil's top row, form a
//! reduced system with a factor of its own, far smaller than the whole
//! matrix's.

use crate::assembly::ImplicitPart;
use crate::error::ModelError;
use crate::factor::{Factor, Symbolic};
use crate::sparse::{Pattern, Values};

/// The split of the dofs and the reduced system's layout.
pub struct Partition {
    /// Dofs with a diagonal effective row.
    diagonal: Vec<u32>,
    /// Position of each diagonal dof's entry in the implicit pattern.
    diagonal_source: Vec<usize>,
    /// The reduced system's dof k is the model's `coupled[k]`.
    coupled: Vec<u32>,
    /// `diagonal` and `coupled` as runs of consecutive dofs (first, count):
    /// a node column's dofs are numbered together, so a run is about a
    /// column's track or soil, and a solve moves them slice by slice.
    diagonal_runs: Vec<(usize, usize)>,
    coupled_runs: Vec<(usize, usize)>,
    reduced: Pattern,
    /// Position in the implicit pattern of each entry of `reduced`.
    reduced_source: Vec<usize>,
    symbolic: Symbolic,
    /// With the envelope layout, the model's dof at each position of the
    /// reduced system's order, so that its solve reads and writes the
    /// model's right-hand side in place.
    placed_order: Option<Vec<usize>>,
    /// The reduced right-hand side and solution, for the other layout.
    work: Vec<f64>,
    /// The explicit elements' stable step, s.
    stable_step: f64,
}

impl Partition {
    /// Splits the dofs of `part` and analyses the reduced pattern.
    pub fn new(part: &ImplicitPart) -> Result<Partition, ModelError> {
        let pattern = &part.pattern;
        let n = pattern.n;
        let column = |j: usize| pattern.col_ptr[j]..pattern.col_ptr[j + 1];
        let is_diagonal = |j: usize| column(j).all(|p| pattern.rows[p] == j);
        let mut index = vec![u32::MAX; n];
        let (mut diagonal, mut diagonal_source, mut coupled) = (Vec::new(), Vec::new(), Vec::new());
        for (j, index) in index.iter_mut().enumerate() {
            if is_diagonal(j) {
                diagonal.push(j as u32);
                diagonal_source.push(pattern.col_ptr[j]);
            } else {
                *index = coupled.len() as u32;
                coupled.push(j as u32);
            }
        }
        let mut col_ptr = vec![0];
        let (mut rows, mut reduced_source) = (Vec::new(), Vec::new());
        for &j in &coupled {
            for p in column(j as usize) {
                // A coupled dof's column holds coupled dofs only: a dof it
                // shares an implicit element with has an off-diagonal entry.
                let row = index[pattern.rows[p]];
                debug_assert!(row != u32::MAX, "a diagonal dof in a coupled column");
                rows.push(row as usize);
                reduced_source.push(p);
            }
            col_ptr.push(rows.len());
        }
        let reduced = Pattern {
            n: coupled.len(),
            col_ptr,
            rows,
        };
        let symbolic = Symbolic::analyse(&reduced)?;
        let placed_order = match &symbolic {
            Symbolic::Envelope(s) => Some(s.order().iter().map(|&k| coupled[k] as usize).collect()),
            #[cfg(feature = "supernodal")]
            Symbolic::Supernodal(_) => None,
        };
        let work = match placed_order {
            Some(_) => Vec::new(),
            None => vec![0.0; coupled.len()],
        };
        Ok(Partition {
            placed_order,
            diagonal_runs: runs(&diagonal),
            coupled_runs: runs(&coupled),
            diagonal,
            diagonal_source,
            work,
            coupled,
            reduced,
            reduced_source,
            symbolic,
            stable_step: part.stable_step,
        })
    }

    /// The explicit elements' stable step, s.
    pub fn stable_step(&self) -> f64 {
        self.stable_step
    }

    /// The dofs solved in the reduced system, ascending: the only ones a
    /// solve of a load at one of them can move, since the diagonal rows
    /// join no other dof.
    pub fn coupled_dofs(&self) -> &[u32] {
        &self.coupled
    }

    /// The reduced system's analysis and pattern, for its factor.
    pub fn reduced(&self) -> (&Symbolic, &Pattern) {
        (&self.symbolic, &self.reduced)
    }

    /// The effective matrix `values` (on the implicit pattern) split into
    /// the reduced system's values and the inverses of the diagonal rows.
    pub fn split(&self, values: &Values) -> Result<(Values, Vec<f64>), ModelError> {
        Ok((self.gather(values), self.diagonal_inverse(values)?))
    }

    /// Overwrites `rhs` with A^-1 rhs for the effective matrix A whose
    /// reduced system `factor` factorizes and whose diagonal rows' inverses
    /// are `diagonal_inverse`.
    pub fn solve(&mut self, factor: &mut Factor, diagonal_inverse: &[f64], rhs: &mut [f64]) {
        let mut inverses = diagonal_inverse.iter();
        for &(first, count) in &self.diagonal_runs {
            for (r, d) in rhs[first..first + count].iter_mut().zip(&mut inverses) {
                *r *= d;
            }
        }
        if let (Factor::Envelope(f), Some(order)) = (&mut *factor, &self.placed_order) {
            f.solve_ordered(order, rhs);
            return;
        }
        let mut work = self.work.as_mut_slice();
        for &(first, count) in &self.coupled_runs {
            let (run, rest) = work.split_at_mut(count);
            run.copy_from_slice(&rhs[first..first + count]);
            work = rest;
        }
        factor.solve_in_place(&self.symbolic, &mut self.work);
        let mut work = self.work.as_slice();
        for &(first, count) in &self.coupled_runs {
            let (run, rest) = work.split_at(count);
            rhs[first..first + count].copy_from_slice(run);
            work = rest;
        }
    }

    fn gather(&self, values: &Values) -> Values {
        Values(self.reduced_source.iter().map(|&p| values.0[p]).collect())
    }

    fn diagonal_inverse(&self, values: &Values) -> Result<Vec<f64>, ModelError> {
        self.diagonal_source
            .iter()
            .zip(&self.diagonal)
            .map(|(&p, &i)| match values.0[p] {
                d if d > 0.0 => Ok(d.recip()),
                d => Err(ModelError::NotPositiveDefinite(format!(
                    "the effective matrix's diagonal row {i} is {d:e}"
                ))),
            })
            .collect()
    }
}

/// Ascending `dofs` as runs of consecutive dofs: (first, count).
fn runs(dofs: &[u32]) -> Vec<(usize, usize)> {
    let mut runs: Vec<(usize, usize)> = Vec::new();
    for &d in dofs {
        match runs.last_mut() {
            Some((first, count)) if *first + *count == d as usize => *count += 1,
            _ => runs.push((d as usize, 1)),
        }
    }
    runs
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::factor::tests::backward_error;
    use crate::newmark::{BETA, GAMMA};
    use crate::passage::centred_case;
    use crate::{TrackModel, TrackParams};

    /// The split solve solves the effective matrix itself: its residual,
    /// with A x formed from the implicit pattern's values, is at the
    /// round-off of a backward-stable Cholesky (1e-12 normwise, as the
    /// whole factor's check in `factor`), on a track with mud pumping;
    /// and every dof of the soil's second node row is left to the
    /// division but in the columns next to the track's ends, whose
    /// elements stay implicit.
    #[test]
    fn the_split_solve_solves_the_effective_matrix() {
        let model = TrackModel::new(TrackParams {
            explicit_soil: true,
            ..centred_case(60.48, 6.3)
        })
        .expect("a valid track");
        let part = model.system().implicit.as_ref().expect("an implicit part");
        let dt = 1e-4;
        let a = part.mass.combine(
            1.0,
            &part.damping,
            GAMMA * dt,
            &part.stiffness,
            BETA * dt * dt,
        );
        let mut partition = Partition::new(part).expect("a partition");
        let (values, inverse) = partition.split(&a).expect("positive diagonal");
        let (symbolic, reduced) = partition.reduced();
        let mut factor = Factor::new(symbolic, reduced, &values).expect("positive definite");
        let pattern = &part.pattern;
        let b: Vec<f64> = (0..pattern.n)
            .map(|i| ((i * 7919) % 1000) as f64 * 1e-3 - 0.5)
            .collect();
        let mut x = b.clone();
        partition.solve(&mut factor, &inverse, &mut x);
        let error = backward_error(pattern, &a, &x, &b);
        println!(
            "backward error {error:.2e}, {} of {} dofs coupled, in {} runs ({} of the others)",
            partition.coupled_dofs().len(),
            pattern.n,
            partition.coupled_runs.len(),
            partition.diagonal_runs.len()
        );
        assert!(error < 1e-12, "{error:e}");
        let soil = &model.mesh().soil;
        for column in 2..soil.columns - 2 {
            for dof in soil.node(1, column).into_iter().flatten() {
                assert!(
                    partition.diagonal.contains(&(dof as u32)),
                    "soil dof {dof} in column {column} is coupled"
                );
            }
        }
    }
}
