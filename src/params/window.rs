//! How a line computed on a moving window follows the wheels (see
//! `crate::line`).

/// The moving window's length and margins.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WindowSettings {
    /// Length of the window, m (rounded down to whole slab periods).
    pub length: f64,
    /// Track kept behind the rearmost loaded wheel, m.
    pub rear_margin: f64,
    /// Track kept ahead of the foremost loaded wheel, m.
    pub front_margin: f64,
    /// Track kept either side of a monitoring section while the wheels
    /// pass it, m: from when the section comes within the front margin of
    /// the end of the window the wheels alone would get until that window
    /// starts past it. The window's ends, and the transients a move
    /// starts there, stay this far from the section meanwhile; 0 lets
    /// the ends follow the wheels alone.
    pub section_margin: f64,
}

impl Default for WindowSettings {
    /// 20 slab periods (100.8 m) with 30 m margins: the shortest setting
    /// `window_margins` measured within 1 % in displacements and 3 % in
    /// accelerations on the paper's reference case.
    fn default() -> Self {
        Self {
            length: 100.8,
            rear_margin: 30.0,
            front_margin: 30.0,
            section_margin: 60.0,
        }
    }
}
