//! The `component!` compiler: Simscape-style component declarations to
//! residual and exact Jacobian code, at build time.
//!
//! # Pipeline
//! `parse` (syn, spans kept) -> `lower` (name resolution, dimensional
//! analysis, equation count, conditions to zero crossings; the checks) ->
//! `ir` (hash-consed DAG; CSE by construction) -> `diff` (symbolic
//! derivatives) -> `simplify` (constant folding, identities, canonical
//! order; applied to every new node) -> `codegen` (Rust items against
//! hydro-core's `component` contract: residual, Jacobian over y and y',
//! zero crossings, and for every equation in which no derivative appears
//! its total time derivative Σ ∂F/∂y·y' + ∂F/∂t with that derivative's
//! Jacobian, which the network's index reduction uses; and the equations
//! that are exactly `slot_a − slot_b`, which the network eliminates). Mistakes are collected and reported
//! together with their spans; `fallback` emits a stub beside them (the
//! component's ports, `Addable` and setters), so that a circuit using the
//! component adds no errors of its own.
//!
//! # The DSL
//! ```text
//! component! {
//!     /// Doc of the component (manual name first).
//!     pub Name {
//!         nodes { /// doc
//!                 A: Hydraulic, R: Translational, S: Rotational, E: Electrical }
//!         inputs { U: "m" }                      // physical-signal inputs (unit)
//!         outputs { P: "Pa" }                    // physical-signal outputs (variables)
//!         parameters {
//!             area: 1e-4 "m^2",                  // scalar, default in the given unit
//!             cd: 0.7,                           // dimensionless
//!             n: int 5,                          // integer
//!             spec: "By volume" in ["By volume", "By length and diameter"], // option: enum `NameSpec`
//!             xs: [0.0, 1.0] "mm",               // vector
//!             zs: [[1.0, 2.0], [3.0, 4.0]] "Pa", // matrix (rows)
//!         }
//!         checks { area > 0; increasing(xs); positive(ys); len(xs) == len(ys); }
//!         fluid { rho, nu, beta, alpha }          // properties of the loop's fluid
//!         variables { q: 0.0 "m^3/s", x: x0 "m" high }   // start (parameter expression), unit, priority
//!         branches { q: A.q -> B.q; f: R.f -> *; }        // through variables; `*` = reference
//!         intermediates { p = A.p - B.p; }
//!         equations {
//!             if abs(q) >= qcr { q == ...; } else { q == ...; }   // events on dynamic conditions
//!             der(x) == v;
//!             y == if spec == "By volume" { a } else { b };       // static: parameter-only condition
//!             z == interp1(xs, ys, u, "Linear", "From last 2 points");
//!         }
//!         discrete { t0: -1e9 "s", x_from: 0.0 "m" }     // held values, start from parameters
//!         events {                                        // actions when a relation flips
//!             when I >= 0.5 * u_nom { t0 = time; x_from = x; } else { t0 = time; x_from = x; }
//!         }
//!     }
//! }
//! // a composite lists parts and wiring instead of variables and equations:
//! //     components { orifice: VariableOrifice { x0: x0, orientation: "Opens in positive direction" } }
//! //     connections { connect(A, orifice.A); connect(S, orifice.S); }
//! // arrays of parts whose length is an integer parameter, wired in `for` loops:
//! //     components { tube[k in 0..=n]: ResistiveTube { length: length / (n + 1.0) } }
//! //     connections {
//! //         connect(A, tube[0].A);
//! //         for k in 1..=n { connect(tube[k - 1].B, tube[k].A); }
//! //         connect(B, tube[n].B);
//! //     }
//! ```
//! Array bounds and indices are integer expressions of integer parameters,
//! loop variables and literals (`lo..=hi` or `lo..hi`); element `k` of
//! `tube` is named `name.tube{k}` in the circuit. A composite's own ports
//! are connected outside loops. An index that falls outside its array for
//! the parameter values given is a build error naming the composite and the
//! element (`index out of range` followed by the element and the array's bounds), not a panic.
//! Discrete variables are constants to the residual and change only in
//! `events`: `when rel { ... } else { ... }` runs its first list when the
//! relation becomes true and the `else` list when it becomes false, with
//! the values just before the event on the right-hand sides. The actions
//! also run once at the start time, for the side the relation is on there
//! (a block acts on its inputs from the start).
//! `^` is power and binds tighter than `*`, `/` and unary minus. Functions:
//! der, sqrt, abs, sign, exp, log, log10, pow, min, max, sin, cos, tan,
//! asin, acos, atan, atan2, sinh, cosh, tanh, interp1 (xs, ys, x, method,
//! extrapolation), interp2 (xs, ys, zs, x, y, method, extrapolation; a
//! table looked up only in branches of `if`s on enumerated parameters is
//! built and checked only when they select it, so the tables of an unused
//! parameterization may have any size), and the DSL functions in scope
//! (below); `time`, `PI` and `P_ATM` (101325 Pa, with its unit). The
//! differentiation rule of each built-in is documented in `diff`.
//!
//! # Functions
//! ```text
//! function! {
//!     /// The sharp-edged orifice law (doc of the function).
//!     pub(crate) fn orifice_flow(area: "m^2", p: "Pa", cd: "1", re_cr: "1",
//!                                dh: "m" = sqrt(4.0 * area / PI)) -> "m^3/s" {
//!         fluid { rho, nu }                       // the loop fluid's properties it reads
//!         p_cr = (re_cr * nu / (cd * dh))^2 * (rho / 2.0);   // local names, in order
//!         if abs(p) >= p_cr { cd * area * sqrt(2.0 / rho * abs(p)) * sign(p) }
//!         else { 2.0 * (cd^2 / re_cr) * area * dh / (nu * rho) * p }     // the result
//!     }
//! }
//! // in a component, with the function's macro in scope (`use ...::orifice_flow;`):
//! //     equations { q == orifice_flow(area, A.p - B.p, cd, re_cr); }
//! ```
//! A DSL function is an expression of its arguments, inlined where it is
//! called: it is differentiated as every expression is, and its `if`s are
//! the caller's relations (events, or continuous switches under
//! `no_event`), each call its own. An argument with a unit is checked at
//! the call (a bare number fits any); one without takes the dimension the
//! call gives (`ramp(x, x_lo, x_hi, y_lo, y_hi)` serves areas and
//! pressures alike); a default (`= expr`) is an expression of the
//! arguments before it; the result is checked against the declared unit.
//! The body sees its arguments, its locals, the fluid properties it names
//! and the constants, nothing of the caller's. It may call other
//! functions, not itself. `function!` expands to a macro of the function's
//! name, through which `component!` gets
//! the definition: a call of a name that is no built-in asks that macro,
//! so a misspelt function is the error "cannot find macro" at the call.
//! The library's shared hydraulic laws are such functions
//! (`hydro_lib::foundation::hydraulic::laws`: `orifice_flow`,
//! `mixture_bulk_modulus`, `ramp`).
//!
//! # Inheritance
//! ```text
//! partial! {
//!     /// Two ports with a flow from A to B (doc of the partial).
//!     pub(crate) FlowPath {
//!         nodes { A: Hydraulic, B: Hydraulic }
//!         variables { q: 0.0 "m^3/s" }
//!         branches { q: A.q -> B.q; }
//!     }
//! }
//! partial! { pub(crate) OrificeCoefficients { parameters { cd: 0.7, re_cr: 12.0 } checks { cd > 0.0; } } }
//! component! {
//!     /// A component inherits every member of the partials it extends, in order;
//!     /// `(cd: 0.65)` gives an inherited parameter a new default (and doc).
//!     pub NeedleValve extends FlowPath, OrificeCoefficients(cd: 0.65) { ... }
//! }
//! // a composite passes a partial's parameters to a part by name:
//! //     components { orifice: VariableOrifice { ..OrificeCoefficients, x0: x0_pa } }
//! ```
//! A partial (Simscape's base component, Modelica's `partial model`)
//! declares members: ports, parameters, checks, fluid properties,
//! variables, branches, intermediates, equations, discrete variables and
//! events, or parts and connections (what extends it is then a composite,
//! which adds its own parts and wiring). `Name extends A, B` merges them ahead of its own, in
//! that order (the parameters too, in the docs and setters); a partial may
//! extend partials. A name declared twice is an error at the second; a
//! modifier names a parameter some base declares and keeps its kind.
//! `..Base` in a part's arguments passes every parameter of `Base` (with
//! what `Base` inherited) under its own name, after the arguments written,
//! which win. Partials and functions are macros of their names; `pub` ones
//! can be extended and called from other crates (the library's
//! `hydro_lib::foundation::hydraulic::elements::partials` and
//! `hydro_lib::foundation::hydraulic::laws` are). Names in inherited members
//! (domains, functions) resolve where the extending component is written.
//!
//! # Domains
//! ```text
//! domain! {
//!     /// The thermal domain (doc of the domain).
//!     pub Thermal {
//!         across T: "K",        // the across variable, reached as `A.T`
//!         through Q: "W",       // the through variable, reached in branches: `q: A.Q -> B.Q`
//!                               // `, fluid`: the domain carries a working fluid (the hydraulic one)
//!     }
//! }
//! // in a component, with the domain in scope (`use ...::Thermal;`):
//! //     nodes { A: Thermal, B: Thermal }
//! ```
//! A domain declares the across and through variables of its ports with
//! their units; the compiler knows no domain of its own (the library's
//! `Hydraulic`, `Translational`, `Rotational` and `Electrical` are declared
//! so, in `hydro_lib::foundation::domains`). `domain!` expands to a marker
//! type of the domain's name, which types the circuit's port handles
//! (`Port<Thermal>`: ports of two domains cannot be connected), and to a
//! macro of the same name through which `component!` gets the variables:
//! one `use` brings both. A node's domain is named where the component is
//! written, inherited nodes too (import the domains of a partial's ports
//! where it is extended); an unknown domain is the error "cannot find
//! macro" at the port. The domain's name in the runtime (`hydro blocks
//! --json`, error messages) is the type's in snake case (`thermal`).
//!
//! An option parameter (`spec: "By volume" in [...]`) is stored as a Rust
//! enum generated beside the component and named after it and the
//! parameter (`NameSpec`), one variant per option in UpperCamelCase
//! (`ByVolume`, `ByLengthAndDiameter`; "From last 2 points" gives
//! `FromLast2Points`), implementing `hydro_core::param::OptionSet` (the
//! names, every variant) and `Display` (the option's words). Its setter
//! takes the variant or the words (`OptionArg`); in equations, checks and
//! composites the option is compared and passed by its words, as written.
//! Two options that give one variant name are an error at the second.
//! A number in an equation, intermediate or check may carry a unit, in any
//! of three forms: `(1.0, "s")` (as the Rust setters take it), `{1.0, "s"}`
//! (Simscape's) or `1.0 "s"`; it is converted to SI at expansion and its
//! dimension is checked like any other term's (`A.p - B.p == (1.0, "mm")`
//! is an error: Pa vs m). A bare number fits any dimension. A composite's
//! values for its parts' parameters are checked the same way, at compile
//! time (every component lists its parameters' dimensions in `PARAM_DIMS`):
//! a length given to a resistance is an error naming the part.
//! Every `if` whose condition depends on unknowns or time is an event: the
//! relation `lhs op rhs` gets the zero-crossing function `lhs - rhs`, and the
//! branch in force (the mode) is held between located events. `min`, `max`,
//! `abs` and `sign` are evaluated directly and do not create events.
//! `no_event(cond)` (Modelica's `noEvent`) declares a condition whose two
//! sides agree on its surface, so that the expression it selects is
//! continuous (a regime change with a continuous law, a saturation, a ramp):
//! its mode is not held between located events but set by the solver from
//! the state, at every residual and Jacobian and at each step's end, with
//! no zero crossing; the step's error test guards the kink (ARCHITECTURE.md,
//! "Continuous switches without events"). A relation used both inside and
//! outside `no_event` is an event.
//! `if no_event(re <= re_l) { laminar } else { turbulent }`. The library's
//! test `every_no_event_law_is_continuous_across_its_surface` sweeps every
//! block's residual for jumps; a `no_event` in a `when` is an error.

mod ast;
mod codegen;
mod composite;
mod declared;
mod diff;
mod domain;
mod fallback;
mod inherit;
mod ir;
mod lower;
mod parse;
mod simplify;
mod text;

#[cfg(test)]
mod fuzz;
#[cfg(test)]
mod tests;

use proc_macro::TokenStream;

/// Declares a component; see the crate documentation for the language.
#[proc_macro]
pub fn component(input: TokenStream) -> TokenStream {
    expand(input.into()).into()
}

/// Declares a partial component, whose members the components that
/// `extends` it inherit; see the crate documentation.
#[proc_macro]
pub fn partial(input: TokenStream) -> TokenStream {
    let input: proc_macro2::TokenStream = input.into();
    parse::declaration(input.clone())
        .and_then(|def| match inherit::unresolved(&def) {
            Some(base) => Ok(inherit::ask(base, "partial", input.clone())),
            None => inherit::partial(&def, input),
        })
        .unwrap_or_else(syn::Error::into_compile_error)
        .into()
}

/// Declares a domain of conserving ports (its across and through
/// variables); see the crate documentation.
#[proc_macro]
pub fn domain(input: TokenStream) -> TokenStream {
    domain::expand(input.into())
        .unwrap_or_else(syn::Error::into_compile_error)
        .into()
}

/// Declares a function of the DSL, which components inline where they
/// call it; see the crate documentation.
#[proc_macro]
pub fn function(input: TokenStream) -> TokenStream {
    inherit::expand_function(input.into())
        .unwrap_or_else(syn::Error::into_compile_error)
        .into()
}

fn expand(input: proc_macro2::TokenStream) -> proc_macro2::TokenStream {
    match try_expand(input) {
        Ok(tokens) => tokens,
        Err((e, def)) => {
            let mut out = e.into_compile_error();
            if let Some(def) = def {
                out.extend(fallback::stub(&def));
            }
            out
        }
    }
}

/// The expansion, or the errors with the declaration when it parsed (for
/// the fallback stub).
fn try_expand(
    input: proc_macro2::TokenStream,
) -> Result<proc_macro2::TokenStream, (syn::Error, Option<Box<ast::ComponentDef>>)> {
    let mut def = parse::declaration(input.clone()).map_err(|e| (e, None))?;
    if let Some(base) = inherit::unresolved(&def) {
        return Ok(inherit::ask(base, "component", input));
    }
    if let Some(f) = inherit::unresolved_function(&def) {
        return Ok(inherit::ask(f, "component", input));
    }
    if let Some(d) = domain::unresolved(&def) {
        return Ok(domain::ask(d, input));
    }
    if let Err(e) = parse::resolve_inherited(&mut def) {
        return Err((e, Some(Box::new(def))));
    }
    lower::Lowerer::new(&def)
        .lower()
        .and_then(|model| {
            if model.declared.components.is_empty() {
                codegen::generate(model)
            } else {
                composite::generate(&model)
            }
        })
        .map_err(|e| (e, Some(Box::new(def))))
}
