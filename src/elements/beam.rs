//! Euler-Bernoulli beam element with cubic Hermite shape functions.
//!
//! Degrees of freedom (w1, theta1, w2, theta2), theta = dw/dx. Stiffness
//! EI/L^3 [..] and consistent mass m L/420 [..] are the textbook matrices
//! (Przemieniecki, Theory of Matrix Structural Analysis, 1968, ch. 5 and 11),
//! exact for the cubic field.

use nalgebra::{SMatrix, SVector};

/// 4x4 element matrix.
pub type Matrix4 = SMatrix<f64, 4, 4>;

/// Bending stiffness of an element of length `length` m with bending
/// stiffness `ei` N m^2, in N/m, N, N m.
#[rustfmt::skip]
pub fn stiffness(ei: f64, length: f64) -> Matrix4 {
    let l = length;
    let l2 = l * l;
    Matrix4::from_row_slice(&[
         12.0,  6.0 * l, -12.0,  6.0 * l,
         6.0 * l, 4.0 * l2, -6.0 * l, 2.0 * l2,
        -12.0, -6.0 * l,  12.0, -6.0 * l,
         6.0 * l, 2.0 * l2, -6.0 * l, 4.0 * l2,
    ]) * (ei / (l2 * l))
}

/// Consistent mass of an element of length `length` m with mass per length
/// `mass` kg/m, in kg, kg m, kg m^2.
#[rustfmt::skip]
pub fn mass(mass: f64, length: f64) -> Matrix4 {
    let l = length;
    let l2 = l * l;
    Matrix4::from_row_slice(&[
        156.0,  22.0 * l,  54.0, -13.0 * l,
        22.0 * l, 4.0 * l2, 13.0 * l, -3.0 * l2,
        54.0,  13.0 * l, 156.0, -22.0 * l,
       -13.0 * l, -3.0 * l2, -22.0 * l, 4.0 * l2,
    ]) * (mass * l / 420.0)
}

/// Hermite shape functions at local coordinate `xi` in [0, 1] of an element of
/// length `length` m: w(xi) = N . (w1, theta1, w2, theta2). Used both for the
/// consistent load of a point force and for reading w at a point, so the two
/// are reciprocal.
pub fn shape(xi: f64, length: f64) -> SVector<f64, 4> {
    let xi2 = xi * xi;
    let xi3 = xi2 * xi;
    SVector::<f64, 4>::new(
        1.0 - 3.0 * xi2 + 2.0 * xi3,
        length * (xi - 2.0 * xi2 + xi3),
        3.0 * xi2 - 2.0 * xi3,
        length * (xi3 - xi2),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stiffness_is_symmetric_with_two_rigid_modes() {
        let k = stiffness(2.0e6, 0.4);
        assert!((k - k.transpose()).norm() < 1e-9 * k.norm());
        // Translation and rotation about the first node carry no energy.
        let translation = SVector::<f64, 4>::new(1.0, 0.0, 1.0, 0.0);
        let rotation = SVector::<f64, 4>::new(0.0, 1.0, 0.4, 1.0);
        assert!((k * translation).norm() < 1e-9 * k.norm());
        assert!((k * rotation).norm() < 1e-9 * k.norm());
        let eig = k.symmetric_eigen().eigenvalues;
        assert!(eig.iter().all(|&e| e > -1e-9 * k.norm()));
        assert_eq!(eig.iter().filter(|&&e| e > 1e-6 * k.norm()).count(), 2);
    }

    #[test]
    fn mass_sums_to_beam_mass() {
        let (m, l) = (60.64, 0.315);
        let me = mass(m, l);
        let translation = SVector::<f64, 4>::new(1.0, 0.0, 1.0, 0.0);
        let total = (translation.transpose() * me * translation)[0];
        assert!((total - m * l).abs() < 1e-12 * m * l);
        assert!(me.symmetric_eigen().eigenvalues.iter().all(|&e| e > 0.0));
    }

    #[test]
    fn shape_functions_interpolate_nodes_and_sum_to_one() {
        let l = 0.5;
        let n0 = shape(0.0, l);
        let n1 = shape(1.0, l);
        assert_eq!((n0[0], n0[2]), (1.0, 0.0));
        assert_eq!((n1[0], n1[2]), (0.0, 1.0));
        for xi in [0.1, 0.37, 0.8] {
            let n = shape(xi, l);
            assert!((n[0] + n[2] - 1.0).abs() < 1e-14);
        }
    }
}
