//! Cholesky factorization of matrices on the track's pattern, in the layout
//! that solves it faster: an envelope in reverse Cuthill–McKee order for the
//! usual strip of track (`envelope`), or, with the crate's feature
//! `supernodal`, faer's supernodal factor with a minimum-degree ordering
//! where the strip is so deep that its band holds far more than the nested
//! fill (`supernodal`). The symbolic analysis is done once; numeric
//! factorizations reuse it, and solves reuse their work space, so a solve
//! allocates nothing.

mod envelope;
#[cfg(feature = "supernodal")]
mod supernodal;
mod tiles;

use crate::error::ModelError;
use crate::sparse::{Pattern, Values};
use envelope::{EnvelopeFactor, EnvelopeSymbolic};
#[cfg(feature = "supernodal")]
use supernodal::{SupernodalFactor, SupernodalSymbolic};

/// The envelope is chosen while it stores at most this many times the
/// supernodal factor's values: a single-right-hand-side solve cost about
/// 0.71 ns per stored value in the envelope, solved row by row, against
/// 1.22 ns in the supernodal factor (6 428 dofs, `cargo run --release
/// --bin track_bench` on the development machine), 1.7 times as much,
/// taken down to 1.5 to leave room for the machine's spread. The tiled
/// solve costs less per envelope value again, so the bound errs towards
/// the supernodal factor.
pub const ENVELOPE_PREFERENCE: f64 = 1.5;

/// Largest factor accepted, stored values: 4 GB of them, past which a host
/// process would rather get an error than an out-of-memory abort. A strip
/// of track never comes near it below [`crate::params::MAX_DOFS`]; soil
/// both deep and finely layered can, on the envelope.
pub const MAX_FACTOR_VALUES: usize = 500_000_000;

/// The symbolic analysis of a pattern in the chosen layout.
pub enum Symbolic {
    /// Band of the reverse Cuthill–McKee order.
    Envelope(EnvelopeSymbolic),
    /// Supernodes of the approximate-minimum-degree order.
    #[cfg(feature = "supernodal")]
    Supernodal(SupernodalSymbolic),
}

impl Symbolic {
    /// Analyses `pattern` in both layouts and keeps the one whose solves
    /// are expected faster ([`ENVELOPE_PREFERENCE`]); without the feature
    /// `supernodal`, the envelope.
    pub fn analyse(pattern: &Pattern) -> Result<Symbolic, ModelError> {
        Self::analyse_within(pattern, MAX_FACTOR_VALUES)
    }

    /// [`Symbolic::analyse`], refusing a factor of more than `limit` values.
    fn analyse_within(pattern: &Pattern, limit: usize) -> Result<Symbolic, ModelError> {
        let chosen = Self::choose(pattern)?;
        let values = chosen.factor_nnz();
        if values > limit {
            return Err(ModelError::Solver(format!(
                "the Cholesky factor would hold {values} values ({:.1} GB), more than the {:.1} GB \
                 accepted: coarsen the soil rows (mesh.soilTopHeight, mesh.soilGrowth, mesh.soilMaxHeight) or shorten the track",
                values as f64 * 8e-9,
                limit as f64 * 8e-9
            )));
        }
        Ok(chosen)
    }

    fn choose(pattern: &Pattern) -> Result<Symbolic, ModelError> {
        let envelope = EnvelopeSymbolic::analyse(pattern);
        #[cfg(feature = "supernodal")]
        {
            let supernodal = SupernodalSymbolic::analyse(pattern)?;
            let nested = supernodal.factor_nnz() as f64;
            if envelope.factor_nnz() as f64 > ENVELOPE_PREFERENCE * nested {
                return Ok(Symbolic::Supernodal(supernodal));
            }
        }
        Ok(Symbolic::Envelope(envelope))
    }

    /// Number of stored values of the factor L.
    pub fn factor_nnz(&self) -> usize {
        match self {
            Symbolic::Envelope(s) => s.factor_nnz(),
            #[cfg(feature = "supernodal")]
            Symbolic::Supernodal(s) => s.factor_nnz(),
        }
    }

    /// "envelope" or "supernodal".
    pub fn layout(&self) -> &'static str {
        match self {
            Symbolic::Envelope(_) => "envelope",
            #[cfg(feature = "supernodal")]
            Symbolic::Supernodal(_) => "supernodal",
        }
    }
}

/// A numeric L L^T factorization with its solve work space.
pub enum Factor {
    /// Of a [`Symbolic::Envelope`].
    Envelope(EnvelopeFactor),
    /// Of a [`Symbolic::Supernodal`].
    #[cfg(feature = "supernodal")]
    Supernodal(SupernodalFactor),
}

impl Factor {
    /// Factorizes the matrix with `values` on `pattern`; fails when it is not
    /// numerically positive definite.
    pub fn new(
        symbolic: &Symbolic,
        pattern: &Pattern,
        values: &Values,
    ) -> Result<Factor, ModelError> {
        let mut factor = match symbolic {
            Symbolic::Envelope(s) => Factor::Envelope(EnvelopeFactor::empty(s)),
            #[cfg(feature = "supernodal")]
            Symbolic::Supernodal(s) => Factor::Supernodal(SupernodalFactor::empty(s)),
        };
        factor.refactor(symbolic, pattern, values)?;
        Ok(factor)
    }

    /// Factorizes new values on the same pattern.
    /// On failure the factor must not be used until a factorization
    /// succeeds.
    pub fn refactor(
        &mut self,
        symbolic: &Symbolic,
        pattern: &Pattern,
        values: &Values,
    ) -> Result<(), ModelError> {
        match (self, symbolic) {
            (Factor::Envelope(f), Symbolic::Envelope(s)) => f.refactor(s, pattern, values),
            #[cfg(feature = "supernodal")]
            (Factor::Supernodal(f), Symbolic::Supernodal(s)) => f.refactor(s, pattern, values),
            #[cfg(feature = "supernodal")]
            _ => Err(mismatch()),
        }
    }

    /// Values a solve reads: the envelope's tiles (with their zeros and
    /// the diagonal blocks' inverses), or the supernodal factor's values.
    pub fn solve_values(&self, symbolic: &Symbolic) -> usize {
        match (self, symbolic) {
            (Factor::Envelope(f), _) => f.solve_values(),
            #[cfg(feature = "supernodal")]
            (Factor::Supernodal(_), s) => s.factor_nnz(),
        }
    }

    /// Overwrites `rhs` with the solution of A x = rhs.
    pub fn solve_in_place(&mut self, symbolic: &Symbolic, rhs: &mut [f64]) {
        match (self, symbolic) {
            (Factor::Envelope(f), Symbolic::Envelope(s)) => f.solve_in_place(s, rhs),
            #[cfg(feature = "supernodal")]
            (Factor::Supernodal(f), Symbolic::Supernodal(s)) => f.solve_in_place(s, rhs),
            #[cfg(feature = "supernodal")]
            _ => unreachable!("{}", mismatch()),
        }
    }
}

/// A factor is only ever made from its own symbolic analysis.
#[cfg(feature = "supernodal")]
fn mismatch() -> ModelError {
    ModelError::Solver("a factor used with the analysis of another layout".into())
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::{TrackModel, TrackParams};

    /// y = A x with A on `pattern` (both triangles stored).
    fn product(pattern: &Pattern, a: &Values, x: &[f64]) -> Vec<f64> {
        let mut y = vec![0.0; pattern.n];
        for (col, &xc) in x.iter().enumerate() {
            for p in pattern.col_ptr[col]..pattern.col_ptr[col + 1] {
                y[pattern.rows[p]] += a.0[p] * xc;
            }
        }
        y
    }

    fn max_abs(v: &[f64]) -> f64 {
        v.iter().fold(0.0, |m, x| m.max(x.abs()))
    }

    /// Normwise backward error of x for A x = b:
    /// |b - A x| / (|A| |x| + |b|), infinity norms.
    pub(crate) fn backward_error(pattern: &Pattern, a: &Values, x: &[f64], b: &[f64]) -> f64 {
        let r: Vec<f64> = product(pattern, a, x)
            .iter()
            .zip(b)
            .map(|(ax, b)| b - ax)
            .collect();
        let norm_a = (0..pattern.n)
            .map(|c| {
                (pattern.col_ptr[c]..pattern.col_ptr[c + 1])
                    .map(|p| a.0[p].abs())
                    .sum::<f64>()
            })
            .fold(0.0, f64::max);
        max_abs(&r) / (norm_a * max_abs(x) + max_abs(b))
    }

    /// Cholesky is backward stable: the computed x solves a matrix within
    /// c(w) eps |L| |L^T| of A, c growing with the row length w (here about
    /// 60). 1e-12 is a hundred times w eps; it does not depend on the
    /// condition number, which for the stiffness alone is large. Both
    /// layouts (those built) are held to it on the effective matrix of a step and on the
    /// stiffness.
    #[test]
    fn solves_of_the_track_matrices_are_backward_stable_in_every_layout_built() {
        let model = TrackModel::new(TrackParams {
            track_length: 60.48,
            monitor_x: 32.76,
            mud_pumping: crate::params::MudPumping {
                start: 32.76,
                ..TrackParams::default().mud_pumping
            },
            ..TrackParams::default()
        })
        .expect("a valid track");
        let system = model.system();
        let pattern = &system.pattern;
        let dt = 1e-4;
        let effective = system.mass.combine(
            1.0,
            &system.damping,
            0.5 * dt,
            &system.stiffness,
            0.25 * dt * dt,
        );
        let layouts = [
            Symbolic::Envelope(EnvelopeSymbolic::analyse(pattern)),
            #[cfg(feature = "supernodal")]
            Symbolic::Supernodal(SupernodalSymbolic::analyse(pattern).unwrap()),
        ];
        let b: Vec<f64> = (0..pattern.n)
            .map(|i| ((i * 7919) % 1000) as f64 * 1e-3 - 0.5)
            .collect();
        for symbolic in &layouts {
            for (name, matrix) in [("effective", &effective), ("stiffness", &system.stiffness)] {
                let mut factor = Factor::new(symbolic, pattern, matrix).expect("positive definite");
                let mut x = b.clone();
                factor.solve_in_place(symbolic, &mut x);
                let error = backward_error(pattern, matrix, &x, &b);
                println!("{} {name}: backward error {error:.2e}", symbolic.layout());
                assert!(error < 1e-12, "{} {name}: {error:e}", symbolic.layout());
            }
        }
    }

    /// Four-node quadrilaterals on a grid of `columns` by `rows` nodes,
    /// one dof per node.
    #[cfg(feature = "supernodal")]
    fn grid(columns: usize, rows: usize) -> Pattern {
        let node = |c: usize, r: usize| Some(c * rows + r);
        let cells: Vec<[Option<usize>; 4]> = (0..columns - 1)
            .flat_map(|c| {
                (0..rows - 1).map(move |r| {
                    [
                        node(c, r),
                        node(c + 1, r),
                        node(c, r + 1),
                        node(c + 1, r + 1),
                    ]
                })
            })
            .collect();
        Pattern::from_elements(columns * rows, cells.iter().map(|e| e.as_slice()))
    }

    /// A long strip takes the envelope, a square the supernodal factor.
    #[cfg(feature = "supernodal")]
    #[test]
    fn the_layout_follows_the_shape_of_the_mesh() {
        let strip = Symbolic::analyse(&grid(2000, 8)).unwrap();
        let square = Symbolic::analyse(&grid(120, 120)).unwrap();
        assert_eq!(strip.layout(), "envelope");
        assert_eq!(square.layout(), "supernodal");
    }

    /// A factor above the limit is refused before it is allocated, with
    /// its size in the message.
    #[test]
    fn a_factor_above_the_limit_is_refused() {
        let links: Vec<[Option<usize>; 2]> = (0..99).map(|i| [Some(i), Some(i + 1)]).collect();
        let chain = Pattern::from_elements(100, links.iter().map(|l| l.as_slice()));
        assert!(Symbolic::analyse_within(&chain, 199).is_ok());
        match Symbolic::analyse_within(&chain, 198) {
            Err(ModelError::Solver(message)) => {
                assert!(message.contains("199 values"), "{message}")
            }
            other => panic!("not refused: {:?}", other.map(|s| s.factor_nnz())),
        }
    }

    /// The default track is a strip.
    #[test]
    fn the_default_track_takes_the_envelope() {
        let model = TrackModel::new(TrackParams::default()).expect("the default track");
        assert_eq!(
            Symbolic::analyse(&model.system().pattern).unwrap().layout(),
            "envelope"
        );
    }
}
