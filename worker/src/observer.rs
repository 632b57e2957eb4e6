//! Hearing of every job's end: the hook through which an embedding process (the API server's
//! in-process worker) feeds its metrics, without a loop of its own around the worker's.

use swatch_store::JobKind;

use crate::ExecutionOutcome;

/// One job's end, as a [`JobObserver`] hears of it.
#[derive(Debug, Clone, Copy)]
pub struct JobReport<'a> {
    /// The job's kind.
    pub kind: JobKind,
    /// How it ended.
    pub outcome: &'a ExecutionOutcome,
    /// Wall time of this attempt, claim to outcome.
    pub seconds: f64,
    /// For a capture this attempt stored: its iterations per second of optimisation (summed
    /// over resumed attempts).
    pub iterations_per_second: Option<f64>,
}

/// Told of every job a worker ran (not of idle polls). Called on the worker's task: keep it
/// quick.
pub trait JobObserver: Send + Sync {
    /// A job ended.
    fn job_finished(&self, report: &JobReport<'_>);
}
