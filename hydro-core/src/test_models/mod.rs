//! Shared test problems that every solver configuration runs (diffsol's habit):
//! the ROBER kinetics in DAE form and the 2D heat equation of SUNDIALS'
//! `idaHeat2D_bnd`. Public so that tests and benchmarks use the same models.

mod heat2d;
mod roberts;

pub use heat2d::Heat2d;
pub use roberts::Roberts;
