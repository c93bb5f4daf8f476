//! The generated equations and their non-zero derivatives, pinned per block.
//! Review a changed snapshot as code: it is the mathematics the block solves.

use hydro::core::component::Block;
use hydro::prelude::*;

fn text(b: &dyn Block) -> &'static str {
    b.info().equations_text
}

#[test]
fn fixed_orifice_equations() {
    insta::assert_snapshot!(text(&FixedOrifice::default()));
}

#[test]
fn constant_volume_chamber_equations() {
    insta::assert_snapshot!(text(&ConstantVolumeChamber::default()));
}

#[test]
fn linear_hydraulic_resistance_equations() {
    insta::assert_snapshot!(text(&LinearHydraulicResistance::default()));
}
