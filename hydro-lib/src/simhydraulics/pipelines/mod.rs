//! Pipelines.

mod hydraulic_pipeline;
mod segmented_pipeline;

pub use hydraulic_pipeline::*;
pub use segmented_pipeline::*;
