//! The hydraulic laws that many blocks share, written once as DSL
//! functions (`function!`): each block that calls one inlines it, so it is
//! differentiated with the block's equations and its conditions are the
//! block's relations.

use hydro_macros::function;

function! {
    /// The sharp-edged orifice law every orifice and valve shares (errata
    /// §0; Fixed Orifice page): turbulent, q = C_D·A·√(2/ρ·|p|)·sign(p),
    /// above the critical pressure p_cr = ρ/2·(Re_cr·ν/(C_D·D_H))², laminar,
    /// q = 2·C_D²/Re_cr·A·D_H/(ν·ρ)·p, below it; the regime switch is an
    /// event. D_H is the orifice's hydraulic diameter, √(4A/π) unless given.
    pub fn orifice_flow(
        area: "m^2",
        p: "Pa",
        cd: "1",
        re_cr: "1",
        dh: "m" = sqrt(4.0 * area / PI),
    ) -> "m^3/s" {
        fluid { rho, nu }
        p_cr = (re_cr * nu / (cd * dh))^2 * (rho / 2.0);
        laminar = 2.0 * (cd^2 / re_cr) * area * dh / (nu * rho) * p;
        root = sqrt(abs(p) * (2.0 / rho));
        direction = sign(p);
        turbulent = cd * area * root * direction;
        if abs(p) >= p_cr { turbulent } else { laminar }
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
    pub fn ramp(x, x_lo, x_hi, y_lo, y_hi) {
        if no_event(x <= x_lo) {
            y_lo
        } else if no_event(x >= x_hi) {
            y_hi
        } else {
            y_lo + (y_hi - y_lo) / (x_hi - x_lo) * (x - x_lo)
        }
    }
}
