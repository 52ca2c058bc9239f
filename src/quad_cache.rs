//! The continuum elements' matrices, computed once per element shape.
//!
//! The mesh is structured: every element of a row has the row's height,
//! and away from the graded stretches the columns repeat one width, so
//! the same rectangle of the same material recurs hundreds of times. Its
//! matrices depend on its sides and material alone when computed in the
//! element's own coordinates (first node at the origin), not on where it
//! lies. The assembly walks the elements twice (pattern, then values);
//! both walks read the one computation per shape kept here. The damping
//! is not part of a shape: an absorbing layer's varies along the track,
//! so each element's is formed from the kept mass and stiffness, and its
//! stable step from the kept highest frequency.

use std::collections::HashMap;

use crate::elements::quad::{self, Matrix8};

/// Matrices of one rectangle, in [`quad`]'s node and dof order.
#[derive(Debug, Clone)]
pub struct QuadMatrices {
    /// Stiffness, N/m.
    pub stiffness: Matrix8,
    /// Mass, kg: consistent, or row-sum lumped for an explicit soil.
    pub mass: Matrix8,
    /// Damping (alpha + layer alpha) M + beta K, N s/m.
    pub damping: Matrix8,
    /// The element's stable step, s, when it is integrated explicitly.
    pub explicit: Option<f64>,
}

/// What is kept of one rectangle: its undamped matrices.
#[derive(Debug, Clone)]
struct Undamped {
    stiffness: Matrix8,
    mass: Matrix8,
    /// The highest frequency on the free dofs, rad/s, of a lumped element.
    highest: Option<f64>,
}

/// What a rectangle's matrices depend on, as bits: its sides, its
/// material, whether its mass is lumped and which of its dofs are free
/// (the fixed ones leave the stable step).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
struct Shape {
    sides: [u64; 2],
    material: [u64; 4],
    plane_strain: bool,
    lumped: bool,
    free: u8,
}

/// The matrices of the rectangles met so far, for one assembly.
pub struct QuadCache {
    /// Rayleigh coefficients (alpha 1/s, beta s).
    rayleigh: (f64, f64),
    /// The least stable step an explicit element may have, s.
    least_stable: f64,
    shapes: HashMap<Shape, Option<Undamped>>,
}

impl QuadCache {
    /// An empty cache for Rayleigh coefficients `rayleigh` (alpha 1/s,
    /// beta s), where a lumped element is explicit when its stable step is
    /// at least `least_stable` s.
    pub fn new(rayleigh: (f64, f64), least_stable: f64) -> QuadCache {
        QuadCache {
            rayleigh,
            least_stable,
            shapes: HashMap::new(),
        }
    }

    /// The matrices of the rectangle `width` x `height` m (height signed
    /// as the mesh's z runs) of `material`, its mass lumped if `lumped`,
    /// with free dofs `free` (bit i for dof i) and `layer_alpha` 1/s of
    /// mass-proportional damping over the Rayleigh damping; `None` for a
    /// degenerate one.
    pub fn get(
        &mut self,
        width: f64,
        height: f64,
        material: &quad::Material,
        lumped: bool,
        free: u8,
        layer_alpha: f64,
    ) -> Option<QuadMatrices> {
        let shape = Shape {
            sides: [width.to_bits(), height.to_bits()],
            material: [
                material.youngs_modulus.to_bits(),
                material.poisson.to_bits(),
                material.density.to_bits(),
                material.thickness.to_bits(),
            ],
            plane_strain: material.state == quad::PlaneState::Strain,
            lumped,
            free,
        };
        let undamped = self
            .shapes
            .entry(shape)
            .or_insert_with(|| undamped(width, height, material, lumped, free))
            .as_ref()?;
        let (alpha, beta) = (self.rayleigh.0 + layer_alpha, self.rayleigh.1);
        // Elements too small to be stable at the step stay implicit (at
        // the defaults, those of the half gaps at the track's ends).
        let explicit = undamped
            .highest
            .map(|omega| stable_step(omega, alpha, beta))
            .filter(|&stable| stable >= self.least_stable);
        Some(QuadMatrices {
            damping: undamped.mass * alpha + undamped.stiffness * beta,
            stiffness: undamped.stiffness,
            mass: undamped.mass,
            explicit,
        })
    }

    /// Distinct rectangles computed so far.
    #[cfg(test)]
    fn len(&self) -> usize {
        self.shapes.len()
    }
}

fn undamped(
    width: f64,
    height: f64,
    material: &quad::Material,
    lumped: bool,
    free: u8,
) -> Option<Undamped> {
    let coords = [[0.0, 0.0], [width, 0.0], [width, height], [0.0, height]];
    let stiffness = quad::stiffness(&coords, material)?;
    let consistent = quad::mass(&coords, material)?;
    let mass = if lumped {
        quad::lumped(&consistent)
    } else {
        consistent
    };
    let highest = lumped.then(|| highest_frequency(&mass, &stiffness, free));
    Some(Undamped {
        stiffness,
        mass,
        highest,
    })
}

/// The largest stable step, s, of an element integrated explicitly whose
/// highest frequency is `omega` rad/s: 2 (sqrt(1 + xi^2) - xi) / omega
/// for the ratio xi = alpha / (2 omega) + beta omega / 2 of its damping
/// alpha M + beta K there (central differences with the damping on the
/// predicted velocity). The mesh's highest frequency is at most the
/// highest of its elements' (Irons' bound).
fn stable_step(omega: f64, alpha: f64, beta: f64) -> f64 {
    let xi = alpha / (2.0 * omega) + 0.5 * beta * omega;
    2.0 * ((1.0 + xi * xi).sqrt() - xi) / omega
}

/// The highest frequency, rad/s, of an element with the lumped
/// (diagonal) mass `m` and stiffness `k` on its free dofs `free`.
fn highest_frequency(m: &Matrix8, k: &Matrix8, free: u8) -> f64 {
    // The fixed dofs' rows and columns zeroed: their eigenvalues are 0,
    // the rest those of the free block.
    let is_free = |i: usize| free & (1 << i) != 0;
    let scaled = Matrix8::from_fn(|a, b| {
        if is_free(a) && is_free(b) {
            k[(a, b)] / (m[(a, a)] * m[(b, b)]).sqrt()
        } else {
            0.0
        }
    });
    scaled
        .symmetric_eigenvalues()
        .iter()
        .fold(0.0f64, |h, &l| h.max(l))
        .sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn soil() -> quad::Material {
        quad::Material {
            youngs_modulus: 1.2e8,
            poisson: 0.3,
            density: 1900.0,
            thickness: 7.0,
            state: quad::PlaneState::Strain,
        }
    }

    /// The element's own coordinates give the matrices of the same
    /// rectangle placed anywhere, to round-off of its coordinates.
    #[test]
    fn a_rectangle_has_the_matrices_of_its_sides_wherever_it_lies() {
        let mut cache = QuadCache::new((0.5, 1e-4), 1e-4);
        let (w, h) = (0.63, 0.25);
        let local = cache.get(w, h, &soil(), false, 0xff, 0.0).unwrap();
        let (x0, z0) = (250.47, -1.35);
        let placed = [[x0, z0], [x0 + w, z0], [x0 + w, z0 + h], [x0, z0 + h]];
        let k = quad::stiffness(&placed, &soil()).unwrap();
        // The placed corners carry round-off of 1e-16 of 250 m, which is
        // 4e-14 of the 0.63 m side; the stiffness goes with the sides'
        // ratios, so 1e-12 leaves that a margin and no more.
        let scale = k.amax();
        assert!((local.stiffness - k).amax() <= 1e-12 * scale);
        assert_eq!(cache.len(), 1);
        cache.get(w, h, &soil(), false, 0xff, 0.0).unwrap();
        assert_eq!(cache.len(), 1, "the same shape is computed once");
        cache.get(w, h, &soil(), true, 0xff, 0.0).unwrap();
        cache.get(w, h, &soil(), true, 0x0f, 0.0).unwrap();
        assert_eq!(
            cache.len(),
            3,
            "lumping and free dofs are part of the shape"
        );
    }

    /// Fixing dofs can only raise the stable step (it removes modes), and
    /// an element below the least step is implicit.
    #[test]
    fn fixed_dofs_and_the_least_step_decide_the_explicit_ones() {
        let (w, h) = (0.63, 0.25);
        let mut cache = QuadCache::new((0.5, 1e-4), 0.0);
        let all = cache
            .get(w, h, &soil(), true, 0xff, 0.0)
            .unwrap()
            .explicit
            .unwrap();
        let top_free = cache
            .get(w, h, &soil(), true, 0x0f, 0.0)
            .unwrap()
            .explicit
            .unwrap();
        assert!(top_free >= all);
        let mut strict = QuadCache::new((0.5, 1e-4), 2.0 * all);
        assert!(strict
            .get(w, h, &soil(), true, 0xff, 0.0)
            .unwrap()
            .explicit
            .is_none());
        assert!(strict
            .get(w, h, &soil(), false, 0xff, 0.0)
            .unwrap()
            .explicit
            .is_none());
    }

    #[test]
    fn a_degenerate_rectangle_has_no_matrices() {
        let mut cache = QuadCache::new((0.5, 1e-4), 1e-4);
        assert!(cache.get(0.0, 0.25, &soil(), false, 0xff, 0.0).is_none());
    }
}
