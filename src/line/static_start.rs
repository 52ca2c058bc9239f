//! The track that enters a moved window, started in static equilibrium
//! with the track carried across.
//!
//! A node beyond the old window has no state to take. Starting it at zero
//! displacement leaves a step in the strain where the old window ended,
//! and that step starts a transient: next to a monitoring section it was
//! larger than the base's response to the passing car. Displacements
//! that solve the stiffness rows of the new nodes, the carried ones held,
//! leave no such step; the track ahead of the wheels moves slowly, so
//! velocity and acceleration start at zero.

use crate::assembly::System;
use crate::error::ModelError;
use crate::factor::{Factor, Symbolic};
use crate::sparse::{Pattern, Values};

/// Sets `u[d]` for each dof `d` of `resting` (increasing) to the static
/// displacement, m or rad, that the stiffness of `system` gives it with
/// every other dof held at its value in `u`: K_rr u_r = -K_rc u_c.
pub fn settle_resting(system: &System, u: &mut [f64], resting: &[usize]) -> Result<(), ModelError> {
    if resting.is_empty() {
        return Ok(());
    }
    let pattern = &system.pattern;
    let stiffness = &system.stiffness.0;
    let mut local = vec![usize::MAX; pattern.n];
    for (k, &d) in resting.iter().enumerate() {
        local[d] = k;
    }
    // K is stored in both triangles, so column d of the resting dof d
    // holds both its row of K_rr and its row of K_rc.
    let mut col_ptr = Vec::with_capacity(resting.len() + 1);
    let mut rows = Vec::new();
    let mut values = Vec::new();
    let mut rhs = vec![0.0; resting.len()];
    col_ptr.push(0);
    for (r, &d) in resting.iter().enumerate() {
        let column = pattern.col_ptr[d]..pattern.col_ptr[d + 1];
        for (&row, &k) in pattern.rows[column.clone()].iter().zip(&stiffness[column]) {
            if local[row] == usize::MAX {
                rhs[r] -= k * u[row];
            } else {
                rows.push(local[row]);
                values.push(k);
            }
        }
        col_ptr.push(rows.len());
    }
    let sub = Pattern {
        n: resting.len(),
        col_ptr,
        rows,
    };
    let values = Values(values);
    let symbolic = Symbolic::analyse(&sub)?;
    let mut factor = Factor::new(&symbolic, &sub, &values)?;
    factor.solve_in_place(&symbolic, &mut rhs);
    for (&d, value) in resting.iter().zip(rhs) {
        u[d] = value;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::TrackModel;
    use crate::passage::centred_case;

    /// The dofs past the middle of a short track resting, the others
    /// given: each resting row of K u, formed entry by entry, vanishes,
    /// and the given dofs keep their values.
    #[test]
    fn resting_dofs_balance_the_stiffness_of_the_given_ones() {
        let model = TrackModel::new(centred_case(30.24, 0.0)).unwrap();
        let system = model.system();
        let n = system.pattern.n;
        let resting: Vec<usize> = (n / 2..n).collect();
        let given: Vec<f64> = (0..n / 2).map(|d| 1e-3 * ((d % 7) as f64 - 3.0)).collect();
        let mut u = given.clone();
        u.resize(n, 0.0);
        settle_resting(system, &mut u, &resting).unwrap();
        assert_eq!(u[..n / 2], given[..]);
        let (pattern, k) = (&system.pattern, &system.stiffness.0);
        let mut force = vec![0.0; n];
        let mut scale = vec![0.0f64; n];
        for (col, &value) in u.iter().enumerate() {
            for p in pattern.col_ptr[col]..pattern.col_ptr[col + 1] {
                force[pattern.rows[p]] += k[p] * value;
                scale[pattern.rows[p]] = scale[pattern.rows[p]].max((k[p] * value).abs());
            }
        }
        for &r in &resting {
            assert!(
                force[r].abs() <= 1e-9 * scale[r],
                "row {r}: {} of {}",
                force[r],
                scale[r]
            );
        }
        assert!(u[n / 2..].iter().any(|&x| x != 0.0));
    }

    #[test]
    fn nothing_resting_changes_nothing() {
        let model = TrackModel::new(centred_case(30.24, 0.0)).unwrap();
        let mut u = vec![1e-3; model.system().pattern.n];
        settle_resting(model.system(), &mut u, &[]).unwrap();
        assert!(u.iter().all(|&x| x == 1e-3));
    }
}
