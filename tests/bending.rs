//! Verification rung 2: a slab strip meshed like the slab (the default
//! mesh's columns over one slab, `mesh.plateRows` rows through the
//! thickness), simply supported at its end faces, under a
//! point load near mid-span. Beam theory (with Timoshenko's shear term, which
//! is 0.5 % here) must be met within 2 %: a locking element would be several
//! times too stiff.

use track_subgrade::elements::quad::{self, Material, PlaneState};
use track_subgrade::factor::{Factor, Symbolic};
use track_subgrade::mesh::Mesh;
use track_subgrade::params::MudPumping;
use track_subgrade::sparse::{Pattern, Values};
use track_subgrade::TrackParams;

fn strip_deflection(plate_rows: i32) -> (f64, f64) {
    let p = TrackParams {
        track_length: 30.0,
        // A short track: no absorbing layer at its ends.
        absorbing_length: 0.0,
        monitor_x: 12.6,
        mud_pumping: MudPumping {
            start: 12.6,
            ..TrackParams::default().mud_pumping
        },
        plate_rows,
        ..TrackParams::default()
    };
    let mesh = Mesh::generate(&p).unwrap();
    let slab = &mesh.slabs[1];
    let xs: Vec<f64> = mesh.x[slab.first_column..slab.first_column + slab.columns].to_vec();
    let rows = slab.rows();
    let (cols, h) = (xs.len(), p.slab.thickness);
    let node = |r: usize, c: usize| r * cols + c;
    // Simple supports: every node of both end columns held vertically (the
    // end faces may rotate), the bottom left node held horizontally.
    let bottom = rows - 1;
    let fixed = |d: usize| {
        let (k, vertical) = (d / 2, d % 2 == 1);
        let (r, c) = (k / cols, k % cols);
        if vertical {
            c == 0 || c == cols - 1
        } else {
            r == bottom && c == 0
        }
    };
    let mut map = vec![None; 2 * rows * cols];
    let mut n = 0;
    for (d, slot) in map.iter_mut().enumerate() {
        if !fixed(d) {
            *slot = Some(n);
            n += 1;
        }
    }
    let material = Material {
        youngs_modulus: p.slab.youngs_modulus,
        poisson: p.slab.poisson,
        density: p.slab.density,
        thickness: p.slab_width,
        state: PlaneState::Stress,
    };
    let z: Vec<f64> = (0..rows)
        .map(|r| h * r as f64 / (rows - 1) as f64)
        .collect();
    let mut elements = Vec::new();
    for r in 0..rows - 1 {
        for c in 0..cols - 1 {
            let nodes = [
                node(r, c),
                node(r, c + 1),
                node(r + 1, c + 1),
                node(r + 1, c),
            ];
            let dofs: Vec<Option<usize>> = nodes
                .iter()
                .flat_map(|&k| [map[2 * k], map[2 * k + 1]])
                .collect();
            let coords = [
                [xs[c], z[r]],
                [xs[c + 1], z[r]],
                [xs[c + 1], z[r + 1]],
                [xs[c], z[r + 1]],
            ];
            elements.push((dofs, quad::stiffness(&coords, &material).unwrap()));
        }
    }
    let pattern = Pattern::from_elements(n, elements.iter().map(|(d, _)| d.as_slice()));
    let mut k = Values::zeros(&pattern);
    for (dofs, ke) in &elements {
        k.add(&pattern, dofs, |i, j| ke[(i, j)]).unwrap();
    }
    // Load at the top node of the column nearest mid-span, read on the neutral axis.
    let centre = 0.5 * (xs[0] + xs[cols - 1]);
    let c_load = (0..cols)
        .min_by(|&a, &b| (xs[a] - centre).abs().total_cmp(&(xs[b] - centre).abs()))
        .unwrap();
    let force = 1.0e5;
    let mut rhs = vec![0.0; n];
    rhs[map[2 * node(0, c_load) + 1].unwrap()] = force;
    let symbolic = Symbolic::analyse(&pattern).unwrap();
    let mut factor = Factor::new(&symbolic, &pattern, &k).unwrap();
    factor.solve_in_place(&symbolic, &mut rhs);
    // Deflection of the section: the mean over its nodes.
    let fem = (0..rows)
        .map(|r| rhs[map[2 * node(r, c_load) + 1].unwrap()])
        .sum::<f64>()
        / rows as f64;

    let span = xs[cols - 1] - xs[0];
    let (a, b) = (xs[c_load] - xs[0], xs[cols - 1] - xs[c_load]);
    // Plane stress: the out-of-plane direction is free, so the beam modulus is E.
    let e = p.slab.youngs_modulus;
    let inertia = p.slab_width * h.powi(3) / 12.0;
    let shear_modulus = p.slab.youngs_modulus / (2.0 * (1.0 + p.slab.poisson));
    let bending = force * a * a * b * b / (3.0 * e * inertia * span);
    let shear = force * a * b / ((5.0 / 6.0) * shear_modulus * p.slab_width * h * span);
    (fem, bending + shear)
}

#[test]
fn slab_strip_bends_like_a_beam() {
    for rows in [1, 2, 4] {
        let (fem, theory) = strip_deflection(rows);
        let error = (fem - theory).abs() / theory;
        println!(
            "plate rows {rows}: FEM {fem:e} m, beam theory {theory:e} m, error {:.3} %",
            100.0 * error
        );
        assert!(error < 0.02, "rows {rows}: {fem} vs {theory}");
    }
}
