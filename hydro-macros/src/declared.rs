//! The declaration's interface, resolved: everything codegen emits besides
//! the equations (the parameter struct, setters and checks, the port
//! handles, the metadata of signals and variables, a composite's parts and
//! wiring). Lowering builds it from the parsed declaration
//! ([`Declared::of`]) and hands it on inside the [`crate::lower::Model`],
//! so that codegen reads the model alone: each parameter carries its SI
//! unit, each port its domain's name, each output the variable it reads.

use hydro_units::Unit;
use syn::{Ident, LitStr, Visibility};

use crate::ast::{ComponentDef, Connection, Expr, ParamKind, SignalDecl, SubDecl};

/// A parameter as declared, with its SI unit.
pub(crate) struct Param {
    pub docs: Vec<String>,
    pub name: Ident,
    pub kind: ParamKind,
    pub unit: Unit,
}

/// A conserving port: its domain's marker type as written, and the
/// domain's name.
pub(crate) struct Port {
    pub docs: Vec<String>,
    pub name: Ident,
    pub domain: Ident,
    pub domain_name: String,
}

/// A physical-signal output and the block variable it reads.
pub(crate) struct Output {
    pub docs: Vec<String>,
    pub name: Ident,
    pub unit: Option<LitStr>,
    pub var: usize,
}

/// A variable of the block's own (or a discrete one) for its metadata.
pub(crate) struct Variable {
    pub docs: Vec<String>,
    pub name: Ident,
    pub unit: Option<LitStr>,
    pub high: bool,
}

/// What codegen needs of the declaration besides the lowered equations.
pub(crate) struct Declared {
    pub docs: Vec<String>,
    pub vis: Visibility,
    pub name: Ident,
    pub nodes: Vec<Port>,
    pub inputs: Vec<SignalDecl>,
    pub outputs: Vec<Output>,
    /// The block's own variables in slot order: the declared ones, then
    /// an output that is no declared variable.
    pub variables: Vec<Variable>,
    pub discrete: Vec<Variable>,
    pub params: Vec<Param>,
    /// Checks with their source text.
    pub checks: Vec<(Expr, String)>,
    /// A composite's parts and connections.
    pub components: Vec<SubDecl>,
    pub connections: Vec<Connection>,
}

impl Declared {
    /// The interface of `def`, whose parameters have the SI units `units`
    /// (in declaration order).
    pub fn of(def: &ComponentDef, units: &[Unit]) -> Declared {
        let variable = |docs: &[String], name: &Ident, unit: &Option<LitStr>, high| Variable {
            docs: docs.to_vec(),
            name: name.clone(),
            unit: unit.clone(),
            high,
        };
        let mut variables: Vec<Variable> = def
            .variables
            .iter()
            .map(|v| variable(&v.docs, &v.name, &v.unit, v.high))
            .collect();
        let outputs = def
            .outputs
            .iter()
            .map(|s| {
                let var = match variables.iter().position(|v| v.name == s.name) {
                    Some(k) => k,
                    None => {
                        variables.push(variable(&s.docs, &s.name, &s.unit, false));
                        variables.len() - 1
                    }
                };
                Output {
                    docs: s.docs.clone(),
                    name: s.name.clone(),
                    unit: s.unit.clone(),
                    var,
                }
            })
            .collect();
        Declared {
            docs: def.docs.clone(),
            vis: def.vis.clone(),
            name: def.name.clone(),
            nodes: def
                .nodes
                .iter()
                .map(|n| Port {
                    docs: n.docs.clone(),
                    name: n.name.clone(),
                    domain: n.domain.clone(),
                    domain_name: def
                        .domain(n)
                        .map_or_else(|| n.domain.to_string(), |d| d.name()),
                })
                .collect(),
            inputs: def.inputs.clone(),
            outputs,
            variables,
            discrete: def
                .discrete
                .iter()
                .map(|d| variable(&d.docs, &d.name, &d.unit, true))
                .collect(),
            params: def
                .params
                .iter()
                .zip(units)
                .map(|(p, unit)| Param {
                    docs: p.docs.clone(),
                    name: p.name.clone(),
                    kind: p.kind.clone(),
                    unit: *unit,
                })
                .collect(),
            checks: def.checks.clone(),
            components: def.components.clone(),
            connections: def.connections.clone(),
        }
    }

    /// The parameter named `name`.
    pub fn param(&self, name: &Ident) -> Option<&Param> {
        self.params.iter().find(|p| p.name == *name)
    }
}
