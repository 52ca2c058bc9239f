//! Four-node plane element with incompatible bending modes (Wilson's Q6 with
//! Taylor's correction, Taylor, Beresford & Wilson, IJNME 10, 1976).
//!
//! The bilinear field is enriched with the internal modes 1 - xi^2 and
//! 1 - eta^2 for each displacement component; their derivatives use the
//! Jacobian at the element centre scaled by det J0 / det J so that the patch
//! test is passed, and the four internal parameters are condensed out
//! statically. A rectangle then reproduces pure bending exactly, which is what
//! keeps a slab two elements thick free of shear locking. Node order is
//! (-1,-1), (1,-1), (1,1), (-1,1) in (xi, eta); degrees of freedom are
//! (u_x, u_z) per node.

use nalgebra::{Matrix2, Matrix3, SMatrix, Vector2};

/// 8x8 element matrix on the nodal degrees of freedom.
pub type Matrix8 = SMatrix<f64, 8, 8>;

/// Two-dimensional stress state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PlaneState {
    /// Thin body, sigma_yy = 0 (slab, base).
    Stress,
    /// Long body, eps_yy = 0 (subgrade).
    Strain,
}

/// An isotropic elastic material.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Material {
    /// Young's modulus, Pa.
    pub youngs_modulus: f64,
    /// Poisson's ratio, -.
    pub poisson: f64,
    /// Density, kg/m^3.
    pub density: f64,
    /// Out-of-plane thickness, m.
    pub thickness: f64,
    /// Plane stress or plane strain.
    pub state: PlaneState,
}

impl Material {
    /// Elasticity matrix relating (eps_xx, eps_zz, gamma_xz) to stresses, Pa.
    pub fn elasticity(&self) -> Matrix3<f64> {
        let (e, nu) = (self.youngs_modulus, self.poisson);
        let (scale, diag, off) = match self.state {
            PlaneState::Stress => (e / (1.0 - nu * nu), 1.0, nu),
            PlaneState::Strain => (e / ((1.0 + nu) * (1.0 - 2.0 * nu)), 1.0 - nu, nu),
        };
        let shear = match self.state {
            PlaneState::Stress => 0.5 * (1.0 - nu),
            PlaneState::Strain => 0.5 * (1.0 - 2.0 * nu),
        };
        Matrix3::new(diag, off, 0.0, off, diag, 0.0, 0.0, 0.0, shear) * scale
    }
}

const NODES: [(f64, f64); 4] = [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)];
const GAUSS: f64 = 0.577_350_269_189_625_8;

/// Bilinear shape functions and their (xi, eta) derivatives.
fn bilinear(xi: f64, eta: f64) -> ([f64; 4], [Vector2<f64>; 4]) {
    let mut n = [0.0; 4];
    let mut d = [Vector2::zeros(); 4];
    for (i, &(xi_i, eta_i)) in NODES.iter().enumerate() {
        n[i] = 0.25 * (1.0 + xi * xi_i) * (1.0 + eta * eta_i);
        d[i] = Vector2::new(
            0.25 * xi_i * (1.0 + eta * eta_i),
            0.25 * eta_i * (1.0 + xi * xi_i),
        );
    }
    (n, d)
}

/// Jacobian [[dx/dxi, dz/dxi], [dx/deta, dz/deta]].
fn jacobian(coords: &[[f64; 2]; 4], d: &[Vector2<f64>; 4]) -> Matrix2<f64> {
    let mut j = Matrix2::zeros();
    for (c, di) in coords.iter().zip(d) {
        j[(0, 0)] += di.x * c[0];
        j[(0, 1)] += di.x * c[1];
        j[(1, 0)] += di.y * c[0];
        j[(1, 1)] += di.y * c[1];
    }
    j
}

/// Stiffness, N/m, of the element with node coordinates `coords` (x, z) m.
/// Returns `None` for a degenerate or inverted element.
pub fn stiffness(coords: &[[f64; 2]; 4], material: &Material) -> Option<Matrix8> {
    let d_mat = material.elasticity();
    let (_, d0) = bilinear(0.0, 0.0);
    let j0 = jacobian(coords, &d0);
    let det0 = j0.determinant();
    let j0_inv = j0.try_inverse()?;
    let mut k = SMatrix::<f64, 12, 12>::zeros();
    for &(gx, gy) in &NODES {
        let (xi, eta) = (gx * GAUSS, gy * GAUSS);
        let (_, d) = bilinear(xi, eta);
        let j = jacobian(coords, &d);
        let det = j.determinant();
        if det <= 0.0 {
            return None;
        }
        let j_inv = j.try_inverse()?;
        let mut b = SMatrix::<f64, 3, 12>::zeros();
        for (i, di) in d.iter().enumerate() {
            let g = j_inv * di;
            b[(0, 2 * i)] = g.x;
            b[(1, 2 * i + 1)] = g.y;
            b[(2, 2 * i)] = g.y;
            b[(2, 2 * i + 1)] = g.x;
        }
        // Internal modes 1 - xi^2 and 1 - eta^2, with Taylor's correction.
        let modes = [Vector2::new(-2.0 * xi, 0.0), Vector2::new(0.0, -2.0 * eta)];
        for (m, dm) in modes.iter().enumerate() {
            let g = (j0_inv * dm) * (det0 / det);
            b[(0, 8 + m)] = g.x;
            b[(2, 8 + m)] = g.y;
            b[(1, 10 + m)] = g.y;
            b[(2, 10 + m)] = g.x;
        }
        k += b.transpose() * d_mat * b * (det * material.thickness);
    }
    let kcc = k.fixed_view::<8, 8>(0, 0).into_owned();
    let kci = k.fixed_view::<8, 4>(0, 8).into_owned();
    let kii = k.fixed_view::<4, 4>(8, 8).into_owned();
    let kii_inv = kii.try_inverse()?;
    let condensed = kcc - kci * kii_inv * kci.transpose();
    // Symmetrize away the round-off of the condensation.
    Some((condensed + condensed.transpose()) * 0.5)
}

/// Consistent mass, kg, of the element with node coordinates `coords` m.
pub fn mass(coords: &[[f64; 2]; 4], material: &Material) -> Option<Matrix8> {
    let mut m = Matrix8::zeros();
    for &(gx, gy) in &NODES {
        let (n, d) = bilinear(gx * GAUSS, gy * GAUSS);
        let det = jacobian(coords, &d).determinant();
        if det <= 0.0 {
            return None;
        }
        let w = material.density * material.thickness * det;
        for a in 0..4 {
            for b in 0..4 {
                let v = w * n[a] * n[b];
                m[(2 * a, 2 * b)] += v;
                m[(2 * a + 1, 2 * b + 1)] += v;
            }
        }
    }
    Some(m)
}

/// The row-sum lumped (diagonal) form of a mass matrix: each node keeps
/// the mass the consistent matrix gives it under a rigid translation.
pub fn lumped(m: &Matrix8) -> Matrix8 {
    Matrix8::from_diagonal(&m.column_sum())
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::SVector;

    fn concrete() -> Material {
        Material {
            youngs_modulus: 3.6e10,
            poisson: 0.2,
            density: 2500.0,
            thickness: 1.0,
            state: PlaneState::Stress,
        }
    }

    const RECT: [[f64; 2]; 4] = [[0.0, 0.0], [0.63, 0.0], [0.63, 0.095], [0.0, 0.095]];
    const SKEW: [[f64; 2]; 4] = [[0.0, 0.0], [0.7, 0.05], [0.6, 0.4], [-0.1, 0.3]];

    fn rigid_modes(coords: &[[f64; 2]; 4]) -> [SVector<f64, 8>; 3] {
        let mut modes = [SVector::<f64, 8>::zeros(); 3];
        for (i, c) in coords.iter().enumerate() {
            modes[0][2 * i] = 1.0;
            modes[1][2 * i + 1] = 1.0;
            modes[2][2 * i] = -c[1];
            modes[2][2 * i + 1] = c[0];
        }
        modes
    }

    #[test]
    fn stiffness_is_symmetric_psd_with_three_rigid_modes() {
        for coords in [RECT, SKEW] {
            for state in [PlaneState::Stress, PlaneState::Strain] {
                let material = Material {
                    state,
                    ..concrete()
                };
                let k = stiffness(&coords, &material).unwrap();
                let scale = k.norm();
                assert!((k - k.transpose()).norm() < 1e-12 * scale);
                for mode in rigid_modes(&coords) {
                    assert!(
                        (k * mode).norm() < 1e-9 * scale,
                        "rigid mode carries energy"
                    );
                }
                let eig = k.symmetric_eigen().eigenvalues;
                assert!(eig.iter().all(|&e| e > -1e-9 * scale));
                let positive = eig.iter().filter(|&&e| e > 1e-8 * scale).count();
                assert_eq!(positive, 5, "8 dofs minus 3 rigid modes");
            }
        }
    }

    #[test]
    fn mass_sums_to_element_mass() {
        for coords in [RECT, SKEW] {
            let m = mass(&coords, &concrete()).unwrap();
            let [ux, uz, _] = rigid_modes(&coords);
            // Area by the shoelace formula.
            let area = 0.5
                * (0..4)
                    .map(|i| {
                        let (a, b) = (coords[i], coords[(i + 1) % 4]);
                        a[0] * b[1] - b[0] * a[1]
                    })
                    .sum::<f64>();
            let expected = 2500.0 * area;
            for mode in [ux, uz] {
                let total = (mode.transpose() * m * mode)[0];
                assert!((total - expected).abs() < 1e-10 * expected);
            }
        }
    }

    #[test]
    fn constant_strain_patch_is_exact_on_a_skewed_element() {
        // A linear field u = eps x gives a uniform stress; the nodal forces
        // must be those of that stress on the element edges, i.e. the
        // incompatible modes must not disturb it (Taylor's correction).
        let material = concrete();
        let k = stiffness(&SKEW, &material).unwrap();
        let mut u = SVector::<f64, 8>::zeros();
        for (i, c) in SKEW.iter().enumerate() {
            u[2 * i] = 1e-4 * c[0];
        }
        let f = k * u;
        let sigma = material.elasticity() * nalgebra::Vector3::new(1e-4, 0.0, 0.0);
        // Sum of x forces is zero and the moment balance holds.
        let fx: f64 = (0..4).map(|i| f[2 * i]).sum();
        assert!(fx.abs() < 1e-9 * sigma.x);
        // Edge-traction nodal forces of the uniform stress.
        let mut expected = SVector::<f64, 8>::zeros();
        for i in 0..4 {
            let (a, b) = (SKEW[i], SKEW[(i + 1) % 4]);
            // Outward normal times length for a counter-clockwise polygon.
            let (nx, nz) = (b[1] - a[1], -(b[0] - a[0]));
            let tx = sigma.x * nx + sigma.z * nz;
            let tz = sigma.z * nx + sigma.y * nz;
            for node in [i, (i + 1) % 4] {
                expected[2 * node] += 0.5 * tx;
                expected[2 * node + 1] += 0.5 * tz;
            }
        }
        assert!((f - expected).norm() < 1e-9 * expected.norm());
    }
}
