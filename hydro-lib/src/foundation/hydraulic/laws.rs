//! The hydraulic laws that many blocks share, written once as DSL
//! functions (`function!`): each block that calls one inlines it, so it is
//! differentiated with the block's equations and its conditions are the
//! block's relations.

use hydro_macros::function;

function! {
    /// The orifice law's critical pressure (errata §0; Fixed Orifice page),
    /// p_cr = ρ/2·(Re_cr·ν/(C_D·D_H))², where its laminar and turbulent
    /// flows meet.
    pub fn orifice_critical_pressure(cd: "1", re_cr: "1", dh: "m") -> "Pa" {
        fluid { rho, nu }
        (re_cr * nu / (cd * dh))^2 * (rho / 2.0)
    }
}

function! {
    /// The orifice law's turbulent regime, q = C_D·A·√(2/ρ·|p|)·sign(p).
    pub fn orifice_turbulent(area: "m^2", p: "Pa", cd: "1") -> "m^3/s" {
        fluid { rho }
        root = sqrt(abs(p) * (2.0 / rho));
        direction = sign(p);
        cd * area * root * direction
    }
}

function! {
    /// The orifice law's laminar regime, q = 2·C_D²/Re_cr·A·D_H/(ν·ρ)·p.
    pub fn orifice_laminar(area: "m^2", p: "Pa", cd: "1", re_cr: "1", dh: "m") -> "m^3/s" {
        fluid { rho, nu }
        2.0 * (cd^2 / re_cr) * area * dh / (nu * rho) * p
    }
}

function! {
    /// The sharp-edged orifice law every orifice and valve shares (errata
    /// §0; Fixed Orifice page): turbulent above the critical pressure,
    /// laminar below it ([`orifice_turbulent`], [`orifice_laminar`],
    /// [`orifice_critical_pressure`]). D_H is the orifice's hydraulic
    /// diameter, √(4A/π) unless given. Both regimes give the same flow at
    /// ±p_cr, so the regime is a continuous switch followed from the state
    /// (`no_event`): no zero crossing is located, the error test guards the
    /// kink. Measured (`ida_comparison`, against rtol 1e-8 references): the
    /// Closed-Loop Actuator demo 3,307 -> 2,011 steps at rtol 1e-4 (184
    /// located crossings -> none), fewer steps and smaller errors at 1e-3,
    /// 1e-5 and 1e-6, a larger error at 1e-4 (3.9e-2 against 1.5e-2, where
    /// IDA's own controller gives 1.3e-1); the Single-Acting Cylinder and
    /// the Flapper-Nozzle demos fewer steps and smaller or equal errors at
    /// all four tolerances.
    pub fn orifice_flow(
        area: "m^2",
        p: "Pa",
        cd: "1",
        re_cr: "1",
        dh: "m" = sqrt(4.0 * area / PI),
    ) -> "m^3/s" {
        if no_event(abs(p) >= orifice_critical_pressure(cd, re_cr, dh)) {
            orifice_turbulent(area, p, cd)
        } else {
            orifice_laminar(area, p, cd, re_cr, dh)
        }
    }
}

function! {
    /// [`orifice_flow`] with its regime located as an event (taken without
    /// a restart, the law being continuous), for the pressure-operated
    /// valves (check valves, relief valve, shuttle valve, the Pressure
    /// Compensator in the pressure-reducing and pressure-compensated
    /// valves), whose opening the same pressure sets and which often sit
    /// between nodes without capacity. Measured: the Graetz circuit, whose
    /// every node is such, gives its regulated flow alike in both
    /// half-cycles to within 1e-6 with its check valves' and compensator's
    /// regimes located, 7e-6 with the compensator's alone, 1.6e-5 with
    /// none: without a state its outputs are interpolated algebraic
    /// values, and located switches start both half-cycles' steps alike.
    pub fn orifice_flow_located(
        area: "m^2",
        p: "Pa",
        cd: "1",
        re_cr: "1",
        dh: "m" = sqrt(4.0 * area / PI),
    ) -> "m^3/s" {
        if abs(p) >= orifice_critical_pressure(cd, re_cr, dh) {
            orifice_turbulent(area, p, cd)
        } else {
            orifice_laminar(area, p, cd, re_cr, dh)
        }
    }
}

function! {
    /// The bulk modulus of the loop fluid with entrained gas at gauge
    /// pressure p (Constant Volume Chamber page), n the gas's specific heat
    /// ratio: E = β·(1 + α·r)/(1 + α·r·β/(n·(p_a + p))), r = (p_a/(p_a + p))^(1/n).
    /// Without gas it is β at every pressure, below −p_a too (where r, a
    /// power of a negative ratio, is not a number).
    pub fn mixture_bulk_modulus(p: "Pa", n: "1") -> "Pa" {
        fluid { beta, alpha }
        if alpha == 0.0 {
            beta
        } else {
            beta * (1.0 + alpha * (P_ATM / (P_ATM + p))^(1.0 / n))
                / (1.0 + alpha * (P_ATM / (P_ATM + p))^(1.0 / n) * beta / (n * (P_ATM + p)))
        }
    }
}

function! {
    /// A level rising linearly between two thresholds: y_lo up to x_lo,
    /// y_hi from x_hi, linear in between (the pressure-operated valves'
    /// opening law, area against pressure). Continuous at both thresholds,
    /// so both are continuous switches (`no_event`): no zero crossing is
    /// located, the solver sets their modes from the state. Any units:
    /// x and the thresholds share one, the levels another.
    ///
    /// The line between the thresholds is held within [y_lo, y_hi]: on
    /// its own side the same values, and where a mode lags the iterate (a
    /// switch that flipped its limit of times in one correction, the mode
    /// an event restart holds) the law's own end value instead of the line
    /// carried past its end, which took a check valve's area below zero
    /// just under its cracking pressure (with a leakage area of 1e-14 m²:
    /// the orifice's hydraulic diameter, √(4A/π), not a number, and the
    /// Graetz bridge stopped at 0.996 s). Measured (2026-12-24): the Graetz
    /// bridge's compensator at 1/10 of the demo's opening at rtol 1e-3,
    /// which stopped at 0.986 s, runs to its end; the demo itself 832 → 836
    /// steps with 579 → 515 Jacobians, 83 → 65 failed corrector solves and
    /// 36 → 30 located regime changes; every other demo's counters as
    /// they were.
    pub fn ramp(x, x_lo, x_hi, y_lo, y_hi) {
        if no_event(x <= x_lo) {
            y_lo
        } else if no_event(x >= x_hi) {
            y_hi
        } else {
            min(
                max(y_lo + (y_hi - y_lo) / (x_hi - x_lo) * (x - x_lo), min(y_lo, y_hi)),
                max(y_lo, y_hi),
            )
        }
    }
}
