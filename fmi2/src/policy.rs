//! `solver.maxSubsteps`, the bound on the wall time of one fmi2DoStep that
//! every FMU of the project has: a communication step that would need more
//! substeps is refused before it starts.

/// Public name of the parameter.
pub const MAX_SUBSTEPS_NAME: &str = "solver.maxSubsteps";
/// Its description in the modelDescription.
pub const MAX_SUBSTEPS_DESCRIPTION: &str =
    "Largest number of substeps in one communication step; a longer step is refused before it starts";

/// How long one communication step may be.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct StepPolicy {
    /// Largest substep count of one communication step, -.
    pub max_substeps: i32,
}

impl Default for StepPolicy {
    fn default() -> Self {
        Self {
            max_substeps: 100_000,
        }
    }
}

impl StepPolicy {
    /// The bound as a count; 0 for an invalid (negative) setting.
    pub fn limit(&self) -> u64 {
        u64::try_from(self.max_substeps).unwrap_or(0)
    }

    /// Checks the setting; the message names the parameter, the value and
    /// the valid range.
    pub fn validate(&self) -> Result<(), String> {
        if self.max_substeps < 1 {
            return Err(format!(
                "parameter {MAX_SUBSTEPS_NAME} = {:e} is outside its valid range [1, {}]",
                f64::from(self.max_substeps),
                i32::MAX
            ));
        }
        Ok(())
    }
}
