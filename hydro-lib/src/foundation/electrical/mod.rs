//! Foundation/Electrical: the electrical domain (across v \[V\], through i \[A\])
//! with the Foundation library's basic elements and sources, beyond the
//! SimHydraulics manual (a solenoid valve's coil, a sensor's circuit).
//! Positive direction P → N throughout, as Simscape's `+` → `-`: the current
//! is positive when it flows from P to N through the block, and the voltage
//! is v = v_P − v_N.

pub mod elements;
pub mod sources;
