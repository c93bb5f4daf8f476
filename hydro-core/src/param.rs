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
