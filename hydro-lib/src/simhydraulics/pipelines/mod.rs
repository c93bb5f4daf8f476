//! Pipelines.

mod hydraulic_pipeline;
mod segmented_pipeline;

pub use hydraulic_pipeline::{HydraulicPipeline, HydraulicPipelinePorts};
pub use segmented_pipeline::{SegmentedPipeline, SegmentedPipelinePorts};
