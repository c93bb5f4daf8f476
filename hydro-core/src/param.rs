//! Parameter values with units, as the generated builder setters take them.
//!
//! `.area(5e-5)` is SI; `.area((0.5, "cm^2"))` converts; a unit of another
//! dimension than the parameter's is refused with a message that the block
//! reports against the parameter's name.

use hydro_units::default_registry;

fn factor(value_unit: Option<&str>, param_unit: &str) -> Result<(f64, f64), String> {
    let reg = default_registry();
    let target = reg.parse(param_unit).map_err(|e| e.to_string())?;
    let Some(u) = value_unit else {
        return Ok((1.0, 0.0));
    };
    let given = reg.parse(u).map_err(|e| e.to_string())?;
    if !given.dim.compatible(target.dim) {
        return Err(format!("cannot convert `{u}` to `{param_unit}`"));
    }
    Ok((given.factor, given.offset))
}

/// A scalar with an optional unit (None: already SI).
#[derive(Clone, Debug, PartialEq)]
pub struct Quantity {
    /// The number.
    pub value: f64,
    /// Its unit expression.
    pub unit: Option<String>,
}

impl Quantity {
    /// The value in SI, checked against the parameter's unit.
    pub fn to_si(&self, param_unit: &str) -> Result<f64, String> {
        let (f, o) = factor(self.unit.as_deref(), param_unit)?;
        let v = self.value * f + o;
        if v.is_finite() {
            Ok(v)
        } else {
            Err(format!("value {v} is not finite"))
        }
    }
}

impl From<f64> for Quantity {
    fn from(value: f64) -> Self {
        Quantity { value, unit: None }
    }
}

impl From<(f64, &str)> for Quantity {
    fn from((value, unit): (f64, &str)) -> Self {
        Quantity {
            value,
            unit: Some(unit.into()),
        }
    }
}

/// A vector with an optional unit.
#[derive(Clone, Debug, PartialEq)]
pub struct Values {
    /// The numbers.
    pub values: Vec<f64>,
    /// Their unit expression.
    pub unit: Option<String>,
}

impl Values {
    /// The values in SI.
    pub fn to_si(&self, param_unit: &str) -> Result<Vec<f64>, String> {
        let (f, o) = factor(self.unit.as_deref(), param_unit)?;
        Ok(self.values.iter().map(|v| v * f + o).collect())
    }
}

impl From<Vec<f64>> for Values {
    fn from(values: Vec<f64>) -> Self {
        Values { values, unit: None }
    }
}

impl From<&[f64]> for Values {
    fn from(values: &[f64]) -> Self {
        Values {
            values: values.to_vec(),
            unit: None,
        }
    }
}

impl<const N: usize> From<[f64; N]> for Values {
    fn from(values: [f64; N]) -> Self {
        Values {
            values: values.to_vec(),
            unit: None,
        }
    }
}

impl<T: Into<Values>> From<(T, &str)> for Values {
    fn from((values, unit): (T, &str)) -> Self {
        Values {
            unit: Some(unit.into()),
            ..values.into()
        }
    }
}

/// A matrix (rows) with an optional unit.
#[derive(Clone, Debug, PartialEq)]
pub struct Rows {
    /// The rows.
    pub rows: Vec<Vec<f64>>,
    /// Their unit expression.
    pub unit: Option<String>,
}

impl Rows {
    /// The rows in SI.
    pub fn to_si(&self, param_unit: &str) -> Result<Vec<Vec<f64>>, String> {
        let (f, o) = factor(self.unit.as_deref(), param_unit)?;
        Ok(self
            .rows
            .iter()
            .map(|r| r.iter().map(|v| v * f + o).collect())
            .collect())
    }
}

impl From<Vec<Vec<f64>>> for Rows {
    fn from(rows: Vec<Vec<f64>>) -> Self {
        Rows { rows, unit: None }
    }
}

impl From<(Vec<Vec<f64>>, &str)> for Rows {
    fn from((rows, unit): (Vec<Vec<f64>>, &str)) -> Self {
        Rows {
            rows,
            unit: Some(unit.into()),
        }
    }
}

/// A parameter value given by name, as a model file gives it: a number, a
/// number with a unit, a vector or matrix (with an optional unit), or a
/// word (an option). [`crate::network::Configure::set`] converts it to the
/// parameter's kind and refuses a mismatch with a message.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    /// A scalar, SI when its unit is `None`.
    Scalar(Quantity),
    /// A vector.
    Vector(Values),
    /// A matrix.
    Matrix(Rows),
    /// Text: an option, or a number with its unit (`"0.5 cm^2"`).
    Text(String),
}

impl Value {
    fn kind(&self) -> &'static str {
        match self {
            Value::Scalar(_) => "a number",
            Value::Vector(_) => "a vector",
            Value::Matrix(_) => "a matrix",
            Value::Text(_) => "text",
        }
    }

    /// The value as a scalar: a number, or text `"<number> <unit>"`.
    pub fn scalar(&self) -> Result<Quantity, String> {
        match self {
            Value::Scalar(q) => Ok(q.clone()),
            Value::Text(s) => parse_quantity(s),
            other => Err(format!("expects a number, found {}", other.kind())),
        }
    }

    /// The value as an integer (a whole number without unit).
    pub fn integer(&self) -> Result<i64, String> {
        let q = self.scalar()?;
        if q.unit.is_some() || q.value.fract() != 0.0 || q.value.abs() > 9.0e15 {
            return Err(format!("expects a whole number, found {}", show(&q)));
        }
        Ok(q.value as i64)
    }

    /// A truth value, as an integer 0 or 1 or the words `true`/`false`, `on`/`off`.
    pub fn boolean(&self) -> Result<bool, String> {
        if let Value::Text(s) = self {
            match s.to_ascii_lowercase().as_str() {
                "true" | "on" | "yes" => return Ok(true),
                "false" | "off" | "no" => return Ok(false),
                _ => {}
            }
        }
        match self.integer() {
            Ok(0) => Ok(false),
            Ok(1) => Ok(true),
            _ => Err("expects true or false".into()),
        }
    }

    /// The option of enumerated type `E` this text names (see [`Value::option`]).
    pub fn choice<E: OptionSet>(&self) -> Result<E, String> {
        self.option(E::NAMES).map(|i| E::ALL[i])
    }

    /// The index of the option among `options`, matched without regard to
    /// case; a wrong word gets the nearest options.
    pub fn option(&self, options: &[&str]) -> Result<usize, String> {
        let Value::Text(s) = self else {
            return Err(format!(
                "expects one of {}, found {}",
                quoted(options),
                self.kind()
            ));
        };
        if let Some(i) = options.iter().position(|o| o.eq_ignore_ascii_case(s)) {
            return Ok(i);
        }
        let near = nearest(s, options.iter().copied());
        Err(format!(
            "`{s}` is not an option{}; options are {}",
            near.map(|n| format!(" (did you mean \"{n}\"?)"))
                .unwrap_or_default(),
            quoted(options)
        ))
    }

    /// The value as a vector.
    pub fn vector(&self) -> Result<Values, String> {
        match self {
            Value::Vector(v) => Ok(v.clone()),
            other => Err(format!("expects a vector, found {}", other.kind())),
        }
    }

    /// The value as a matrix.
    pub fn matrix(&self) -> Result<Rows, String> {
        match self {
            Value::Matrix(m) => Ok(m.clone()),
            other => Err(format!("expects a matrix, found {}", other.kind())),
        }
    }
}

fn show(q: &Quantity) -> String {
    match &q.unit {
        Some(u) => format!("{} {u}", q.value),
        None => q.value.to_string(),
    }
}

/// The type of an enumerated parameter: a Rust enum whose variants are the
/// block's options in the manual's order (`component!` generates one per
/// option parameter, named after the block and the parameter, as
/// `VariableOrificeMethod`). A field of such a type cannot hold anything
/// but one of its options.
pub trait OptionSet: Copy + Sized + 'static {
    /// The options' names, as the manual writes them.
    const NAMES: &'static [&'static str];
    /// Every option, in the order of [`OptionSet::NAMES`].
    const ALL: &'static [Self];
    /// The option's position in the list.
    fn index(self) -> usize;
    /// The option's name, as the manual writes it.
    fn name(self) -> &'static str {
        Self::NAMES[self.index()]
    }
}

/// What an option's setter takes: the option itself
/// (`VariableOrificeMethod::Cubic`) or its name (`"Cubic"`, in any case;
/// a word that is no option is refused with the nearest ones).
pub trait OptionArg<E: OptionSet> {
    /// The option, or why the word names none.
    fn resolve(self) -> Result<E, String>;
}

impl<E: OptionSet> OptionArg<E> for E {
    fn resolve(self) -> Result<E, String> {
        Ok(self)
    }
}

impl<E: OptionSet> OptionArg<E> for &str {
    fn resolve(self) -> Result<E, String> {
        Value::Text(self.into()).choice()
    }
}

fn quoted(options: &[&str]) -> String {
    options
        .iter()
        .map(|o| format!("\"{o}\""))
        .collect::<Vec<_>>()
        .join(", ")
}

/// The candidate nearest to `word` (case-insensitive edit distance), if it
/// is near enough to be a plausible misspelling: at most a third of the
/// word's letters wrong.
pub fn nearest<'a>(word: &str, candidates: impl IntoIterator<Item = &'a str>) -> Option<&'a str> {
    let w = word.to_lowercase();
    candidates
        .into_iter()
        .map(|c| (hydro_units::edit_distance(&w, &c.to_lowercase()), c))
        .filter(|(d, _)| *d <= w.chars().count().div_ceil(3).max(2))
        .min_by_key(|(d, _)| *d)
        .map(|(_, c)| c)
}

/// Parses `"<number> <unit>"` (the unit optional, a space between).
pub fn parse_quantity(text: &str) -> Result<Quantity, String> {
    let t = text.trim();
    let (number, unit) = match t.split_once(char::is_whitespace) {
        Some((n, u)) => (n, Some(u.trim())),
        None => (t, None),
    };
    let value: f64 = number.parse().map_err(|_| {
        format!("expects a number with an optional unit (\"0.5 cm^2\"), found \"{text}\"")
    })?;
    if let Some(u) = unit {
        default_registry().parse(u).map_err(|e| e.to_string())?;
    }
    Ok(Quantity {
        value,
        unit: unit.map(str::to_string),
    })
}
