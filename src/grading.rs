//! Geometric grading of element heights through a stack of soil layers,
//! shared by the mesh and by the size estimate of the parameter check.

/// Element heights through a stack of layers: geometric growth by `growth`
/// from `first`, rescaled within each layer so its boundaries are node rows.
/// Returns (height, layer index) per element row.
pub fn graded_rows(thicknesses: &[f64], first: f64, growth: f64) -> Vec<(f64, usize)> {
    let mut rows = Vec::new();
    let mut h = first;
    for (layer, &t) in thicknesses.iter().enumerate() {
        let mut heights = Vec::new();
        let mut sum = 0.0;
        while sum < t * (1.0 - 1e-9) {
            heights.push(h);
            sum += h;
            h *= growth;
        }
        // The last element would overshoot; rescale the layer to fit exactly.
        rows.extend(heights.iter().map(|&hi| (hi * t / sum, layer)));
    }
    rows
}
