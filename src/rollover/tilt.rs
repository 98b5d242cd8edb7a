//! SAE J2180 tilt-table mode: the vehicle stands on a table tilted by α, so in the table
//! frame gravity has the lateral component g sin α and the normal component g cos α. The
//! model equations then read exactly as in a steady turn with a = tan α and every weight
//! scaled by cos α = 1/√(1+a²) (see [`RollPlaneModel::evaluate`]); the threshold is
//! tan(α at lift-off).
#![forbid(unsafe_code)]
#![deny(missing_docs)]

use super::model::RollPlaneModel;
use super::solve::{solve, Loading, RolloverResult, SolveOptions};
use super::RolloverError;

/// Tilt-table result: the table angle at lift-off and the full response.
#[derive(Debug, Clone, PartialEq)]
pub struct TiltTableResult {
    /// Table angle at the lift-off criterion, rad.
    pub table_angle: f64,
    /// tan(table angle), in g.
    pub threshold_g: f64,
    /// The whole response on the table.
    pub response: RolloverResult,
}

/// Run the tilt-table test on `model`.
pub fn tilt_table(model: &RollPlaneModel, opts: &SolveOptions) -> Result<TiltTableResult, RolloverError> {
    let response = solve(model, &SolveOptions { loading: Loading::TiltTable, ..*opts })?;
    Ok(TiltTableResult { table_angle: response.threshold_g.atan(), threshold_g: response.threshold_g, response })
}
