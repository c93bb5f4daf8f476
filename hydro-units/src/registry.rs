//! Dimensions, units and the registry that names them.
//!
//! In: unit definitions (`name = conversion * expression`). Out: [`Unit`]
//! values (SI factor, offset, dimension) for any unit expression. Never
//! panics on user input: every failure is a [`UnitError`].

use std::collections::BTreeMap;
use std::fmt;
use std::sync::OnceLock;

use crate::parse::{Token, tokenize};

/// Maximum number of dimensions a registry can hold (6 built in, the rest user-added).
pub const MAX_DIMS: usize = 12;

/// Index of the angle dimension, which is compatible with dimensionless.
pub const ANGLE: usize = 5;

/// A dimension vector: the exponent of each base dimension of the registry.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub struct Dimension(pub [i8; MAX_DIMS]);

impl Dimension {
    /// The dimension of a pure number.
    pub const NONE: Dimension = Dimension([0; MAX_DIMS]);

    fn combine(self, other: Dimension, sign: i8) -> Dimension {
        let mut d = self.0;
        for (a, b) in d.iter_mut().zip(other.0) {
            *a += sign * b;
        }
        Dimension(d)
    }

    /// Product of two dimensions.
    pub fn times(self, other: Dimension) -> Dimension {
        self.combine(other, 1)
    }

    /// Quotient of two dimensions.
    pub fn per(self, other: Dimension) -> Dimension {
        self.combine(other, -1)
    }

    /// Integer power of a dimension.
    pub fn powi(self, n: i32) -> Dimension {
        let mut d = self.0;
        for a in d.iter_mut() {
            *a = (*a as i32 * n) as i8;
        }
        Dimension(d)
    }

    /// Square root, when every exponent is even.
    pub fn sqrt(self) -> Option<Dimension> {
        let mut d = self.0;
        for a in d.iter_mut() {
            if *a % 2 != 0 {
                return None;
            }
            *a /= 2;
        }
        Some(Dimension(d))
    }

    /// True when the two agree in every dimension but angle.
    pub fn compatible(self, other: Dimension) -> bool {
        self.0
            .iter()
            .zip(other.0)
            .enumerate()
            .all(|(i, (a, b))| i == ANGLE || *a == b)
    }

    /// True when the dimension is a pure number (angle allowed).
    pub fn is_dimensionless(self) -> bool {
        self.compatible(Dimension::NONE)
    }
}

/// A unit: `si = value * factor + offset`, of a given dimension.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Unit {
    /// Multiplier to SI.
    pub factor: f64,
    /// Additive offset to SI (non-zero for `degC` and `degF` only).
    pub offset: f64,
    /// Dimension of the unit.
    pub dim: Dimension,
}

impl Unit {
    /// The unit `1`.
    pub const ONE: Unit = Unit {
        factor: 1.0,
        offset: 0.0,
        dim: Dimension::NONE,
    };

    /// Converts a value in this unit to SI.
    pub fn to_si(&self, value: f64) -> f64 {
        value * self.factor + self.offset
    }

    /// Converts an SI value to this unit.
    pub fn from_si(&self, value: f64) -> f64 {
        (value - self.offset) / self.factor
    }
}

/// An error of the unit registry.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum UnitError {
    /// The expression names a unit the registry does not know.
    #[error("unknown unit `{name}`{}", suggestion.as_ref().map(|s| format!("; did you mean `{s}`?")).unwrap_or_default())]
    Unknown {
        /// The unknown name.
        name: String,
        /// The nearest known name, if one is close.
        suggestion: Option<String>,
    },
    /// The expression does not parse.
    #[error("invalid unit expression `{expr}`: {reason}")]
    Syntax {
        /// The expression.
        expr: String,
        /// What is wrong.
        reason: String,
    },
    /// Two units of different dimensions.
    #[error("cannot convert `{from}` to `{to}`")]
    Incompatible {
        /// Source unit.
        from: String,
        /// Target unit.
        to: String,
    },
    /// A unit name that does not begin with a letter or holds other characters than letters and digits.
    #[error(
        "invalid unit name `{0}`: a unit name begins with a letter and holds only letters and numbers"
    )]
    InvalidName(String),
    /// A name defined twice.
    #[error("`{0}` is already defined in the unit registry")]
    Duplicate(String),
    /// A conversion that is not a positive finite number.
    #[error("conversion of `{name}` must be a positive real scalar, found {value}")]
    BadConversion {
        /// Unit name.
        name: String,
        /// The conversion given.
        value: f64,
    },
    /// No more room for dimensions.
    #[error("the registry holds at most {MAX_DIMS} dimensions")]
    TooManyDimensions,
}

/// One row of [`Registry::units`], as `pm_getunits` lists it.
#[derive(Clone, Debug, PartialEq)]
pub struct UnitInfo {
    /// Unit name.
    pub name: String,
    /// Conversion factor to the base expression (1 for fundamental units).
    pub conversion: f64,
    /// Base expression (the unit itself for fundamental units).
    pub expression: String,
}

#[derive(Clone, Debug)]
struct Def {
    conversion: f64,
    expression: String,
    unit: Unit,
    /// Whether SI prefixes may be put before the name.
    prefixable: bool,
    order: usize,
}

/// A unit registry.
#[derive(Clone, Debug)]
pub struct Registry {
    dims: Vec<(String, String)>,
    defs: BTreeMap<String, Def>,
}

const PREFIXES: &[(&str, f64)] = &[
    ("G", 1e9),
    ("M", 1e6),
    ("k", 1e3),
    ("c", 1e-2),
    ("m", 1e-3),
    ("u", 1e-6),
    ("n", 1e-9),
];

fn valid_name(name: &str) -> bool {
    let mut chars = name.chars();
    chars.next().is_some_and(|c| c.is_ascii_alphabetic())
        && chars.all(|c| c.is_ascii_alphanumeric())
}

impl Default for Registry {
    fn default() -> Self {
        Self::standard()
    }
}

impl Registry {
    /// A registry with no dimensions and no units.
    pub fn empty() -> Self {
        Registry {
            dims: Vec::new(),
            defs: BTreeMap::new(),
        }
    }

    /// The default registry: the manual's 53 units, prefixes, `degC`, `degF`.
    pub fn standard() -> Self {
        let mut r = Self::empty();
        for (dim, unit) in [
            ("length", "m"),
            ("mass", "kg"),
            ("time", "s"),
            ("charge", "C"),
            ("temperature", "K"),
            ("angle", "rad"),
        ] {
            r.add_dimension(dim, unit).expect("built-in dimension");
        }
        let pi = std::f64::consts::PI;
        let table: &[(&str, f64, &str)] = &[
            ("cm", 0.01, "m"),
            ("mm", 0.001, "m"),
            ("km", 1000.0, "m"),
            ("in", 0.0254, "m"),
            ("ft", 0.3048, "m"),
            ("mi", 1609.344, "m"),
            ("yd", 0.9144, "m"),
            ("l", 1e-3, "m^3"),
            ("gal", 3.785411784e-3, "m^3"),
            ("g", 1e-3, "kg"),
            ("mg", 1e-6, "kg"),
            ("lbm", 0.45359237, "kg"),
            ("oz", 0.028349523125, "kg"),
            ("slug", 14.593902937206364, "kg"),
            ("N", 1.0, "kg*m/s^2"),
            ("lbf", 4.4482216152605, "N"),
            ("dyn", 1e-5, "N"),
            ("lb", 4.4482216152605, "N"),
            ("min", 60.0, "s"),
            ("hr", 3600.0, "s"),
            ("deg", pi / 180.0, "rad"),
            ("rev", 2.0 * pi, "rad"),
            ("mph", 1.0, "mi/hr"),
            ("fpm", 1.0, "ft/min"),
            ("fps", 1.0, "ft/s"),
            ("rpm", 1.0, "rev/min"),
            ("J", 1.0, "N*m"),
            ("Btu", 1055.05585262, "J"),
            ("W", 1.0, "J/s"),
            ("HP", 745.69987158227, "W"),
            ("A", 1.0, "C/s"),
            ("V", 1.0, "W/A"),
            ("F", 1.0, "C/V"),
            ("H", 1.0, "V*s/A"),
            ("Ohm", 1.0, "V/A"),
            ("Pa", 1.0, "N/m^2"),
            ("bar", 1e5, "Pa"),
            ("psi", 6894.757293168361, "Pa"),
            ("atm", 101325.0, "Pa"),
            ("lpm", 1.0, "l/min"),
            ("gpm", 1.0, "gal/min"),
            ("Poise", 0.1, "Pa*s"),
            ("cP", 1e-3, "Pa*s"),
            ("reyn", 1.0, "psi*s"),
            ("St", 1e-4, "m^2/s"),
            ("cSt", 1e-6, "m^2/s"),
            ("Newt", 1.0, "in^2/s"),
            ("Hz", 1.0, "1/s"),
        ];
        for (name, conversion, expr) in table {
            r.add_unit(name, *conversion, expr).expect("built-in unit");
        }
        for name in [
            "m", "g", "s", "N", "Pa", "J", "W", "l", "bar", "Hz", "A", "V",
        ] {
            if let Some(d) = r.defs.get_mut(name) {
                d.prefixable = true;
            }
        }
        for (name, factor, offset) in [
            ("degC", 1.0, 273.15),
            ("degF", 5.0 / 9.0, 273.15 - 32.0 * 5.0 / 9.0),
        ] {
            let mut dim = Dimension::NONE;
            dim.0[4] = 1;
            let order = r.defs.len();
            r.defs.insert(
                name.to_string(),
                Def {
                    conversion: factor,
                    expression: "K".into(),
                    unit: Unit {
                        factor,
                        offset,
                        dim,
                    },
                    prefixable: false,
                    order,
                },
            );
        }
        r
    }

    /// Adds a dimension with its fundamental unit (`pm_adddimension`).
    pub fn add_dimension(&mut self, dimension: &str, unit: &str) -> Result<(), UnitError> {
        if !valid_name(unit) {
            return Err(UnitError::InvalidName(unit.into()));
        }
        if self.defs.contains_key(unit) {
            return Err(UnitError::Duplicate(unit.into()));
        }
        if self.dims.iter().any(|(d, _)| d == dimension) {
            return Err(UnitError::Duplicate(dimension.into()));
        }
        if self.dims.len() == MAX_DIMS {
            return Err(UnitError::TooManyDimensions);
        }
        let mut dim = Dimension::NONE;
        dim.0[self.dims.len()] = 1;
        self.dims.push((dimension.into(), unit.into()));
        let order = self.defs.len();
        self.defs.insert(
            unit.into(),
            Def {
                conversion: 1.0,
                expression: unit.into(),
                unit: Unit {
                    factor: 1.0,
                    offset: 0.0,
                    dim,
                },
                prefixable: false,
                order,
            },
        );
        Ok(())
    }

    /// Adds `name = conversion * expression` (`pm_addunit`).
    pub fn add_unit(
        &mut self,
        name: &str,
        conversion: f64,
        expression: &str,
    ) -> Result<(), UnitError> {
        if !valid_name(name) {
            return Err(UnitError::InvalidName(name.into()));
        }
        if self.defs.contains_key(name) {
            return Err(UnitError::Duplicate(name.into()));
        }
        if !(conversion.is_finite() && conversion > 0.0) {
            return Err(UnitError::BadConversion {
                name: name.into(),
                value: conversion,
            });
        }
        let base = self.parse(expression)?;
        if base.offset != 0.0 {
            return Err(UnitError::Syntax {
                expr: expression.into(),
                reason: "an affine temperature cannot define another unit".into(),
            });
        }
        let order = self.defs.len();
        self.defs.insert(
            name.into(),
            Def {
                conversion,
                expression: expression.into(),
                unit: Unit {
                    factor: conversion * base.factor,
                    offset: 0.0,
                    dim: base.dim,
                },
                prefixable: false,
                order,
            },
        );
        Ok(())
    }

    /// Every unit with its conversion and base expression (`pm_getunits`), in definition order.
    pub fn units(&self) -> Vec<UnitInfo> {
        let mut rows: Vec<(&String, &Def)> = self.defs.iter().collect();
        rows.sort_by_key(|(_, d)| d.order);
        rows.into_iter()
            .map(|(name, d)| UnitInfo {
                name: name.clone(),
                conversion: d.conversion,
                expression: d.expression.clone(),
            })
            .collect()
    }

    /// The names of the dimensions with their fundamental units.
    pub fn dimensions(&self) -> &[(String, String)] {
        &self.dims
    }

    fn lookup(&self, name: &str) -> Result<Unit, UnitError> {
        if let Some(d) = self.defs.get(name) {
            return Ok(d.unit);
        }
        for (p, f) in PREFIXES {
            if let Some(rest) = name.strip_prefix(p)
                && let Some(d) = self.defs.get(rest).filter(|d| d.prefixable)
            {
                return Ok(Unit {
                    factor: f * d.unit.factor,
                    ..d.unit
                });
            }
        }
        Err(UnitError::Unknown {
            name: name.into(),
            suggestion: self.nearest(name),
        })
    }

    /// The unit a misspelt `name` most likely meant: a power written
    /// without `^` (`cm2` → `cm^2`), else the nearest defined unit by edit
    /// distance (case counts: `mn` → `min`, not `mN`), else a prefixed one.
    fn nearest(&self, name: &str) -> Option<String> {
        let base = name.trim_end_matches(|c: char| c.is_ascii_digit());
        if base.len() < name.len() && !base.is_empty() && self.lookup(base).is_ok() {
            return Some(format!("{base}^{}", &name[base.len()..]));
        }
        // nearest first; among equals, one that starts with the same
        // letter, then the longer (a slip more often drops a letter)
        let limit = (name.chars().count() / 2).max(2);
        let first = name.chars().next();
        let best = |names: &mut dyn Iterator<Item = String>| {
            names
                .map(|k| {
                    let key = (
                        edit_distance(&k, name),
                        k.chars().next() != first,
                        std::cmp::Reverse(k.len()),
                    );
                    (key, k)
                })
                .filter(|((d, _, _), _)| *d <= limit)
                .min()
        };
        let plain = best(&mut self.defs.keys().cloned());
        let prefixed = best(
            &mut self
                .defs
                .iter()
                .filter(|(_, d)| d.prefixable)
                .flat_map(|(k, _)| PREFIXES.iter().map(move |(p, _)| format!("{p}{k}"))),
        );
        match (plain, prefixed) {
            (Some(a), Some(b)) if b.0 < a.0 => Some(b.1),
            (Some(a), _) => Some(a.1),
            (None, b) => b.map(|b| b.1),
        }
    }

    /// Parses a unit expression such as `kg*m/s^2`, `Pa/m^3/s` or `1/s`.
    pub fn parse(&self, expr: &str) -> Result<Unit, UnitError> {
        let tokens = tokenize(expr)?;
        if let [Token::Name(n)] = tokens.as_slice() {
            return self.lookup(n);
        }
        let mut p = Parser {
            reg: self,
            tokens: &tokens,
            pos: 0,
            expr,
        };
        let u = p.product()?;
        if p.pos != tokens.len() {
            return Err(p.error("unexpected trailing input"));
        }
        Ok(u)
    }

    /// Converts `value` from `from` to `to`.
    pub fn convert(&self, value: f64, from: &str, to: &str) -> Result<f64, UnitError> {
        let a = self.parse(from)?;
        let b = self.parse(to)?;
        if !a.dim.compatible(b.dim) {
            return Err(UnitError::Incompatible {
                from: from.into(),
                to: to.into(),
            });
        }
        Ok(b.from_si(a.to_si(value)))
    }

    /// Writes a dimension as an expression in the fundamental units (`kg*m^-1*s^-2`).
    pub fn format_dim(&self, dim: Dimension) -> String {
        let parts: Vec<String> = self
            .dims
            .iter()
            .zip(dim.0)
            .filter(|(_, e)| *e != 0)
            .map(|((_, u), e)| {
                if e == 1 {
                    u.clone()
                } else {
                    format!("{u}^{e}")
                }
            })
            .collect();
        if parts.is_empty() {
            "1".into()
        } else {
            parts.join("*")
        }
    }
}

impl Registry {
    /// A dimension as an engineer writes it: a derived unit where one is
    /// usual (`Pa`, `N`, `m^3/s`, `Pa*s/m^3`, `N*m/rad`), else the base
    /// units as a fraction (`kg/s`, `1/m`); for messages.
    pub fn describe(&self, dim: Dimension) -> String {
        const NAMED: &[&str] = &[
            "Pa",
            "N",
            "N*m",
            "W",
            "m^3/s",
            "Pa*s/m^3",
            "Pa/(m^3/s)^2",
            "N/m",
            "N*s/m",
            "N*m/rad",
            "N*m*s/rad",
            "kg/m^3",
            "m^2/s",
            "Pa/s",
            "m^3/rad",
            "m/s",
            "m/s^2",
            "rad/s",
            "rad/s^2",
            "m^2",
            "m^3",
            "kg*m^2",
            "Pa*s",
        ];
        if let Some(n) = NAMED
            .iter()
            .find(|n| self.parse(n).is_ok_and(|u| u.dim == dim))
        {
            return (*n).to_string();
        }
        let power = |u: &str, e: i8| {
            if e == 1 {
                u.to_string()
            } else {
                format!("{u}^{e}")
            }
        };
        let side = |sign: i8| -> Vec<String> {
            self.dims
                .iter()
                .zip(dim.0)
                .filter(|(_, e)| *e * sign > 0)
                .map(|((_, u), e)| power(u, e * sign))
                .collect()
        };
        let (num, den) = (side(1), side(-1));
        let top = if num.is_empty() {
            "1".to_string()
        } else {
            num.join("*")
        };
        match den.len() {
            0 => top,
            1 => format!("{top}/{}", den[0]),
            _ => format!("{top}/({})", den.join("*")),
        }
    }
}

impl fmt::Display for Dimension {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&default_registry().describe(*self))
    }
}

/// The shared default registry.
pub fn default_registry() -> &'static Registry {
    static REG: OnceLock<Registry> = OnceLock::new();
    REG.get_or_init(Registry::standard)
}

/// Levenshtein distance between `a` and `b` (characters), for the
/// did-you-mean of unknown names.
pub fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut prev: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut cur = vec![i + 1];
        for (j, cb) in b.iter().enumerate() {
            let sub = prev[j] + usize::from(ca != *cb);
            cur.push(sub.min(prev[j + 1] + 1).min(cur[j] + 1));
        }
        prev = cur;
    }
    prev[b.len()]
}

/// Recursive-descent parser: `product := power (('*'|'/') power)*`,
/// `power := atom ('^' int)?`, `atom := name | '1' | '(' product ')'`.
struct Parser<'a> {
    reg: &'a Registry,
    tokens: &'a [Token],
    pos: usize,
    expr: &'a str,
}

impl Parser<'_> {
    fn error(&self, reason: &str) -> UnitError {
        UnitError::Syntax {
            expr: self.expr.into(),
            reason: reason.into(),
        }
    }

    fn product(&mut self) -> Result<Unit, UnitError> {
        let mut u = self.power()?;
        while let Some(op @ (Token::Star | Token::Slash)) = self.tokens.get(self.pos) {
            let op = op.clone();
            self.pos += 1;
            let v = self.power()?;
            u = if op == Token::Star {
                Unit {
                    factor: u.factor * v.factor,
                    offset: 0.0,
                    dim: u.dim.times(v.dim),
                }
            } else {
                Unit {
                    factor: u.factor / v.factor,
                    offset: 0.0,
                    dim: u.dim.per(v.dim),
                }
            };
        }
        Ok(u)
    }

    fn power(&mut self) -> Result<Unit, UnitError> {
        let u = self.atom()?;
        if self.tokens.get(self.pos) != Some(&Token::Caret) {
            return Ok(u);
        }
        self.pos += 1;
        let n = match self.tokens.get(self.pos) {
            Some(Token::Int(n)) => *n,
            _ => return Err(self.error("`^` must be followed by a signed integer exponent")),
        };
        self.pos += 1;
        Ok(Unit {
            factor: u.factor.powi(n),
            offset: 0.0,
            dim: u.dim.powi(n),
        })
    }

    fn atom(&mut self) -> Result<Unit, UnitError> {
        let tok = self.tokens.get(self.pos).cloned();
        self.pos += 1;
        match tok {
            Some(Token::Name(n)) => {
                let u = self.reg.lookup(&n)?;
                if u.offset != 0.0 {
                    return Err(self.error("an affine temperature (degC, degF) must stand alone"));
                }
                Ok(u)
            }
            Some(Token::Int(1)) => Ok(Unit::ONE),
            Some(Token::Open) => {
                let u = self.product()?;
                if self.tokens.get(self.pos) != Some(&Token::Close) {
                    return Err(self.error("missing `)`"));
                }
                self.pos += 1;
                Ok(u)
            }
            _ => Err(self.error("expected a unit name, `1` or `(`")),
        }
    }
}
