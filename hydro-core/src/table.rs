//! Lookup tables: 1D and 2D, linear, cubic (PCHIP) and spline, with the
//! manual's two extrapolations, and exact derivatives of any order.
//!
//! - "Linear": piecewise linear.
//! - "Cubic": shape-preserving piecewise cubic Hermite (Fritsch-Carlson slopes
//!   with the three-point end rule, as MATLAB's `pchip`).
//! - "Spline": the not-a-knot cubic spline (as MATLAB's `spline`; it
//!   reproduces any cubic exactly); a parabola for 3 points.
//! - Extrapolation "From last 2 points": linear, with the slope of the end
//!   segment's secant, whatever the interpolation; "From last point": held.
//!
//! A 2D table is the tensor product: 1D interpolation along the first axis
//! for every column, then along the second axis. At a breakpoint the
//! derivative is that of the segment to the right (of the last segment at the
//! upper end).

/// Interpolation method.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Method {
    /// Piecewise linear.
    Linear,
    /// PCHIP.
    Cubic,
    /// Not-a-knot cubic spline.
    Spline,
}

/// Extrapolation outside the breakpoints.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Extrapolation {
    /// Linear from the end segment.
    FromLastTwoPoints,
    /// Hold the end value.
    FromLastPoint,
}

impl Method {
    /// Parses the manual's option name.
    pub fn from_name(s: &str) -> Result<Method, String> {
        match s {
            "Linear" => Ok(Method::Linear),
            "Cubic" => Ok(Method::Cubic),
            "Spline" => Ok(Method::Spline),
            _ => Err(format!(
                "unknown interpolation method `{s}`; options are \"Linear\", \"Cubic\", \"Spline\""
            )),
        }
    }
}

impl Extrapolation {
    /// Parses the manual's option name.
    pub fn from_name(s: &str) -> Result<Extrapolation, String> {
        match s {
            "From last 2 points" => Ok(Extrapolation::FromLastTwoPoints),
            "From last point" => Ok(Extrapolation::FromLastPoint),
            _ => Err(format!(
                "unknown extrapolation `{s}`; options are \"From last 2 points\", \"From last point\""
            )),
        }
    }
}

/// Whether `v` is strictly increasing.
pub fn is_increasing(v: &[f64]) -> bool {
    v.windows(2).all(|w| w[0] < w[1])
}

/// A piecewise cubic Hermite interpolant (linear: slopes unused).
#[derive(Clone, Debug, PartialEq)]
pub struct Curve {
    x: Vec<f64>,
    y: Vec<f64>,
    m: Vec<f64>,
    method: Method,
    extrapolation: Extrapolation,
}

fn validate(x: &[f64], y: &[f64], method: Method) -> Result<(), String> {
    if x.len() != y.len() {
        return Err(format!(
            "{} breakpoints but {} table values",
            x.len(),
            y.len()
        ));
    }
    let need = if method == Method::Spline { 3 } else { 2 };
    if x.len() < need {
        return Err(format!(
            "at least {need} points are needed, found {}",
            x.len()
        ));
    }
    if x.iter().chain(y).any(|v| !v.is_finite()) {
        return Err("table values must be finite".into());
    }
    if !is_increasing(x) {
        return Err("breakpoints must be strictly increasing".into());
    }
    Ok(())
}

fn pchip_slopes(h: &[f64], d: &[f64]) -> Vec<f64> {
    let n = h.len() + 1;
    if n == 2 {
        return vec![d[0], d[0]];
    }
    let mut m = vec![0.0; n];
    for k in 1..n - 1 {
        if d[k - 1] * d[k] > 0.0 {
            let w1 = 2.0 * h[k] + h[k - 1];
            let w2 = h[k] + 2.0 * h[k - 1];
            m[k] = (w1 + w2) / (w1 / d[k - 1] + w2 / d[k]);
        }
    }
    let end = |h0: f64, h1: f64, d0: f64, d1: f64| {
        let s = ((2.0 * h0 + h1) * d0 - h0 * d1) / (h0 + h1);
        if s.signum() != d0.signum() || d0 == 0.0 {
            0.0
        } else if d0.signum() != d1.signum() && s.abs() > 3.0 * d0.abs() {
            3.0 * d0
        } else {
            s
        }
    };
    m[0] = end(h[0], h[1], d[0], d[1]);
    m[n - 1] = end(h[n - 2], h[n - 3], d[n - 2], d[n - 3]);
    m
}

fn spline_slopes(h: &[f64], d: &[f64]) -> Vec<f64> {
    let n = h.len() + 1;
    if n == 3 {
        // the parabola through three points
        let c = (d[1] - d[0]) / (h[0] + h[1]);
        return vec![d[0] - c * h[0], d[0] + c * h[0], d[1] + c * h[1]];
    }
    let mut a = nalgebra::DMatrix::<f64>::zeros(n, n);
    let mut b = nalgebra::DVector::<f64>::zeros(n);
    let x31 = h[0] + h[1];
    a[(0, 0)] = h[1];
    a[(0, 1)] = x31;
    b[0] = ((h[0] + 2.0 * x31) * h[1] * d[0] + h[0] * h[0] * d[1]) / x31;
    for i in 1..n - 1 {
        a[(i, i - 1)] = h[i];
        a[(i, i)] = 2.0 * (h[i - 1] + h[i]);
        a[(i, i + 1)] = h[i - 1];
        b[i] = 3.0 * (h[i] * d[i - 1] + h[i - 1] * d[i]);
    }
    let xn = h[n - 2] + h[n - 3];
    a[(n - 1, n - 2)] = xn;
    a[(n - 1, n - 1)] = h[n - 3];
    b[n - 1] = (h[n - 2] * h[n - 2] * d[n - 3] + (2.0 * xn + h[n - 2]) * h[n - 3] * d[n - 2]) / xn;
    match a.lu().solve(&b) {
        Some(m) => m.iter().copied().collect(),
        None => d.iter().copied().chain([d[n - 2]]).collect(),
    }
}

impl Curve {
    /// Builds the interpolant of (x, y).
    pub fn new(
        x: &[f64],
        y: &[f64],
        method: Method,
        extrapolation: Extrapolation,
    ) -> Result<Curve, String> {
        validate(x, y, method)?;
        let h: Vec<f64> = x.windows(2).map(|w| w[1] - w[0]).collect();
        let d: Vec<f64> = (0..h.len()).map(|k| (y[k + 1] - y[k]) / h[k]).collect();
        let m = match method {
            Method::Linear => d.iter().copied().chain([d[d.len() - 1]]).collect(),
            Method::Cubic => pchip_slopes(&h, &d),
            Method::Spline => spline_slopes(&h, &d),
        };
        Ok(Curve {
            x: x.to_vec(),
            y: y.to_vec(),
            m,
            method,
            extrapolation,
        })
    }

    /// The breakpoints.
    pub fn breakpoints(&self) -> &[f64] {
        &self.x
    }

    /// The `order`-th derivative at `x` (order 0: the value).
    pub fn eval(&self, x: f64, order: usize) -> f64 {
        let n = self.x.len();
        let (x0, xn) = (self.x[0], self.x[n - 1]);
        if x < x0 || x > xn {
            let (k, xe) = if x < x0 { (0, x0) } else { (n - 2, xn) };
            let ye = if x < x0 { self.y[0] } else { self.y[n - 1] };
            let slope = match self.extrapolation {
                Extrapolation::FromLastTwoPoints => {
                    (self.y[k + 1] - self.y[k]) / (self.x[k + 1] - self.x[k])
                }
                Extrapolation::FromLastPoint => 0.0,
            };
            return match order {
                0 => ye + slope * (x - xe),
                1 => slope,
                _ => 0.0,
            };
        }
        let k = self
            .x
            .partition_point(|v| *v <= x)
            .saturating_sub(1)
            .min(n - 2);
        let h = self.x[k + 1] - self.x[k];
        let t = x - self.x[k];
        let d = (self.y[k + 1] - self.y[k]) / h;
        if self.method == Method::Linear {
            return match order {
                0 => self.y[k] + d * t,
                1 => d,
                _ => 0.0,
            };
        }
        let (m0, m1) = (self.m[k], self.m[k + 1]);
        let c = [
            self.y[k],
            m0,
            (3.0 * d - 2.0 * m0 - m1) / h,
            (m0 + m1 - 2.0 * d) / (h * h),
        ];
        match order {
            0 => c[0] + t * (c[1] + t * (c[2] + t * c[3])),
            1 => c[1] + t * (2.0 * c[2] + 3.0 * t * c[3]),
            2 => 2.0 * c[2] + 6.0 * t * c[3],
            3 => 6.0 * c[3],
            _ => 0.0,
        }
    }
}

/// A table of a block: 1D or 2D.
#[derive(Clone, Debug, PartialEq)]
pub enum Table {
    /// y(x).
    One(Curve),
    /// z(x, y) over a grid: one curve along x per column, and the y axis.
    Two {
        /// Curves along the first axis, one per second-axis breakpoint.
        columns: Vec<Curve>,
        /// Second-axis breakpoints.
        y: Vec<f64>,
        /// Method.
        method: Method,
        /// Extrapolation.
        extrapolation: Extrapolation,
    },
    /// A table of a parameterization the block's options do not select:
    /// not built, so its data is not checked. Generated code computes
    /// every branch of a parameter switch and keeps the selected one, so
    /// its lookups are evaluated but never used: they give 0.
    Unused,
}

impl Table {
    /// A 1D table from option names.
    pub fn new1(x: &[f64], y: &[f64], method: &str, extrapolation: &str) -> Result<Table, String> {
        Ok(Table::One(Curve::new(
            x,
            y,
            Method::from_name(method)?,
            Extrapolation::from_name(extrapolation)?,
        )?))
    }

    /// A 2D table: `z[i][j]` is the value at (x\[i\], y\[j\]).
    pub fn new2(
        x: &[f64],
        y: &[f64],
        z: &[Vec<f64>],
        method: &str,
        extrapolation: &str,
    ) -> Result<Table, String> {
        let method = Method::from_name(method)?;
        let extrapolation = Extrapolation::from_name(extrapolation)?;
        if z.len() != x.len() || z.iter().any(|r| r.len() != y.len()) {
            return Err(format!(
                "the table must be {}x{} (first-axis by second-axis breakpoints)",
                x.len(),
                y.len()
            ));
        }
        validate(y, &vec![0.0; y.len()], method)?;
        let columns = (0..y.len())
            .map(|j| {
                let col: Vec<f64> = z.iter().map(|r| r[j]).collect();
                Curve::new(x, &col, method, extrapolation)
            })
            .collect::<Result<_, _>>()?;
        Ok(Table::Two {
            columns,
            y: y.to_vec(),
            method,
            extrapolation,
        })
    }

    /// 1D lookup: derivative of order `d` at x (NaN for a 2D table, 0 for
    /// an unused one).
    pub fn eval1(&self, x: f64, d: usize) -> f64 {
        match self {
            Table::One(c) => c.eval(x, d),
            Table::Two { .. } => f64::NAN,
            Table::Unused => 0.0,
        }
    }

    /// 2D lookup: ∂^(dx+dy) z / ∂x^dx ∂y^dy at (x, y) (NaN for a 1D table,
    /// 0 for an unused one).
    pub fn eval2(&self, x: f64, y: f64, dx: usize, dy: usize) -> f64 {
        match self {
            Table::One(_) => f64::NAN,
            Table::Unused => 0.0,
            Table::Two {
                columns,
                y: ys,
                method,
                extrapolation,
            } => {
                let v: Vec<f64> = columns.iter().map(|c| c.eval(x, dx)).collect();
                match Curve::new(ys, &v, *method, *extrapolation) {
                    Ok(c) => c.eval(y, dy),
                    Err(_) => f64::NAN,
                }
            }
        }
    }
}
