//! The Foundation library's domains of conserving ports, declared as any
//! author's domain would be (`domain!`): a port of a block names one
//! (`A: Hydraulic`), and its across variable is reached as `A.p`, its
//! through variable through a branch (`q: A.q -> B.q`). Each name is both
//! the marker type of the circuit's port handles (`Port<Hydraulic>`) and
//! the macro that hands the domain to the block's compiler, so one `use`
//! brings both.

use hydro_macros::domain;

domain! {
    /// The hydraulic domain (Simscape's `foundation.hydraulic.hydraulic`):
    /// gauge pressure across, volumetric flow rate through; its nodes
    /// carry the working fluid (a Hydraulic Fluid block names it for the
    /// loop of nodes it is connected to).
    pub Hydraulic {
        across p: "Pa",
        through q: "m^3/s",
        fluid,
    }
}

domain! {
    /// The mechanical translational domain
    /// (`foundation.mechanical.translational`): velocity across, force
    /// through.
    pub Translational {
        across v: "m/s",
        through f: "N",
    }
}

domain! {
    /// The mechanical rotational domain (`foundation.mechanical.rotational`):
    /// angular velocity across, torque through.
    pub Rotational {
        across w: "rad/s",
        through t: "N*m",
    }
}

domain! {
    /// The electrical domain (`foundation.electrical.electrical`): voltage
    /// across, current through.
    pub Electrical {
        across v: "V",
        through i: "A",
    }
}
