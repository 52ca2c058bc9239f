//! Geometric grading of element heights through a stack of soil layers,
//! shared by the mesh and by the size estimate of the parameter check.

/// Element heights through a stack of layers: geometric growth by `growth`
/// from `first`, none taller than `cap`, rescaled within each layer so its
/// boundaries are node rows (rescaling only shrinks them). Returns (height,
/// layer index) per element row, or None past `max_rows` rows (layers
/// thick against the rows, which no mesh size limit would admit).
pub fn graded_rows(
    thicknesses: &[f64],
    first: f64,
    growth: f64,
    cap: f64,
    max_rows: usize,
) -> Option<Vec<(f64, usize)>> {
    let mut rows = Vec::new();
    let mut h = first.min(cap);
    for (layer, &t) in thicknesses.iter().enumerate() {
        let mut heights = Vec::new();
        let mut sum = 0.0;
        while sum < t * (1.0 - 1e-9) {
            if rows.len() + heights.len() >= max_rows {
                return None;
            }
            heights.push(h);
            sum += h;
            h = (h * growth).min(cap);
        }
        // The last element would overshoot; rescale the layer to fit exactly.
        rows.extend(heights.iter().map(|&hi| (hi * t / sum, layer)));
    }
    Some(rows)
}

#[cfg(test)]
mod tests {
    use super::*;

    const LAYERS: [f64; 3] = [0.4, 2.3, 3.0];

    /// A cap above every row leaves the grading as it is, bit for bit.
    #[test]
    fn a_cap_above_every_row_changes_nothing() {
        let free = graded_rows(&LAYERS, 0.2, 1.5, f64::INFINITY, 100).expect("rows");
        assert_eq!(
            graded_rows(&LAYERS, 0.2, 1.5, 100.0, 100),
            Some(free.clone())
        );
        assert!(
            free.iter().any(|&(h, _)| h > 1.0),
            "the test needs tall rows"
        );
    }

    /// A layer that would take more rows than allowed gives none, at once
    /// (a 1e300 m layer in 100 m rows once ran out of memory).
    #[test]
    fn too_many_rows_are_refused() {
        assert_eq!(graded_rows(&[0.4, 2.3, 1e300], 0.2, 1.5, 100.0, 1000), None);
        assert_eq!(graded_rows(&[0.4, 2.3, 1e300], 0.2, 1.0, 1e9, 1000), None);
        assert_eq!(
            graded_rows(&LAYERS, 0.2, 1.5, 0.3, 20).map(|r| r.len()),
            Some(20)
        );
        assert_eq!(graded_rows(&LAYERS, 0.2, 1.5, 0.3, 19), None);
    }

    /// Capped rows are no taller than the cap and still fill each layer.
    #[test]
    fn capped_rows_fill_the_layers_below_the_cap() {
        let rows = graded_rows(&LAYERS, 0.2, 1.5, 0.3, 100).expect("rows");
        for (layer, &t) in LAYERS.iter().enumerate() {
            let heights: Vec<f64> = rows
                .iter()
                .filter(|&&(_, l)| l == layer)
                .map(|&(h, _)| h)
                .collect();
            assert!((heights.iter().sum::<f64>() - t).abs() < 1e-12 * t);
            assert!(
                heights.iter().all(|&h| h <= 0.3 * (1.0 + 1e-9)),
                "{heights:?}"
            );
        }
        assert_eq!(rows.len(), 2 + 8 + 10);
    }
}
