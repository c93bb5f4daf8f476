//! Composite components: parts (other components, parameters passed down)
//! and connections, as the manual builds cylinders, pipelines and valves.
//!
//! In: a [`ComponentDef`] with `components` and `connections` (and no
//! equations of its own). Out: the parameter struct (as a leaf's), port
//! handles, an `info()` describing the composite's ports and parameters, and
//! `impl Addable`: adding it to a circuit adds every part as `name.part`,
//! wires the connections, and returns the composite's ports, each being the
//! port of the first part it is connected to. Mistakes (unknown part or
//! port, an external port left unconnected, an input feeding two parts) are
//! compile errors at the offending name; type mismatches of the wiring are
//! caught by the Rust compiler on the generated `wire` calls.

use proc_macro2::TokenStream;
use quote::{format_ident, quote};
use syn::Ident;

use crate::ast::{BinOp, ConnEnd, Connection, Expr, IndexRange, ParamKind};
use crate::codegen::{Params, check_tokens, doc_text, node_infos, params, port_type, signal_infos};
use crate::declared::Declared;
use crate::lower::Model;

enum Kind {
    Node(TokenStream),
    Input,
    Output,
}

fn kind_of(def: &Declared, port: &Ident) -> Option<Kind> {
    if let Some(n) = def.nodes.iter().find(|n| n.name == *port) {
        return Some(Kind::Node(port_type(&n.domain)));
    }
    if def.inputs.iter().any(|s| s.name == *port) {
        return Some(Kind::Input);
    }
    def.outputs
        .iter()
        .any(|s| s.name == *port)
        .then_some(Kind::Output)
}

/// An index or a count: an integer expression of integer parameters, loop
/// variables in scope and integer literals, as `i64` tokens.
fn int_tokens(def: &Declared, vars: &[&Ident], e: &Expr) -> Result<TokenStream, syn::Error> {
    let int = |x: &Expr| int_tokens(def, vars, x);
    Ok(match e {
        Expr::Num(v, _) if v.fract() == 0.0 && v.abs() < 1e15 => {
            let n = *v as i64;
            quote!(#n)
        }
        Expr::Name(n) if vars.contains(&n) => quote!(#n),
        Expr::Name(n)
            if def
                .params
                .iter()
                .any(|p| p.name == *n && matches!(p.kind, ParamKind::Integer { .. })) =>
        {
            quote!(self.#n)
        }
        Expr::Paren(x) => {
            let x = int(x)?;
            quote!((#x))
        }
        Expr::Neg(x, _) => {
            let x = int(x)?;
            quote!((-#x))
        }
        Expr::Binary(op @ (BinOp::Add | BinOp::Sub | BinOp::Mul | BinOp::Div), l, r, _) => {
            let (l, r) = (int(l)?, int(r)?);
            let op = match op {
                BinOp::Add => quote!(+),
                BinOp::Sub => quote!(-),
                BinOp::Mul => quote!(*),
                _ => quote!(/),
            };
            quote!((#l #op #r))
        }
        other => {
            return Err(syn::Error::new(
                other.span(),
                "an index or a part count is an integer expression of integer parameters, \
                 loop variables and integer literals",
            ));
        }
    })
}

/// Checks the parts and ports a connection names (recursively through
/// `for` loops, whose variables are `vars`).
fn check_connection(def: &Declared, c: &Connection, vars: &[&Ident], errors: &mut Vec<syn::Error>) {
    match c {
        Connection::Connect(a, b) => {
            for end in [a, b] {
                match &end.part {
                    Some(p) => match def.components.iter().find(|c| c.name == *p) {
                        None => {
                            let names: Vec<String> = def
                                .components
                                .iter()
                                .map(|c| format!("`{}`", c.name))
                                .collect();
                            errors.push(syn::Error::new(
                                p.span(),
                                format!(
                                    "unknown part `{p}`; `{}` has parts {}",
                                    def.name,
                                    names.join(", ")
                                ),
                            ));
                        }
                        Some(part) if part.array.is_some() != end.index.is_some() => {
                            let msg = if part.array.is_some() {
                                format!(
                                    "part `{p}` is an array: name one element, `{p}[i].{}`",
                                    end.port
                                )
                            } else {
                                format!("part `{p}` is not an array")
                            };
                            errors.push(syn::Error::new(p.span(), msg));
                        }
                        Some(_) => {}
                    },
                    None if kind_of(def, &end.port).is_none() => errors.push(syn::Error::new(
                        end.port.span(),
                        format!("unknown port `{}` of `{}`", end.port, def.name),
                    )),
                    None if !vars.is_empty() => errors.push(syn::Error::new(
                        end.port.span(),
                        format!(
                            "connect the composite's own port `{}` outside `for` loops",
                            end.port
                        ),
                    )),
                    None => {}
                }
            }
            if a.part.is_none() && b.part.is_none() {
                errors.push(syn::Error::new(
                    a.port.span(),
                    "connect a composite's own ports through its parts",
                ));
            }
        }
        Connection::For(r, body) => {
            let mut inner = vars.to_vec();
            inner.push(&r.var);
            for c in body {
                check_connection(def, c, &inner, errors);
            }
        }
    }
}

/// The first and last index of a range as `i64` tokens (malformed bounds
/// are reported into `errors`).
fn bounds(
    def: &Declared,
    vars: &[&Ident],
    r: &IndexRange,
    errors: &mut Vec<syn::Error>,
) -> Option<(TokenStream, TokenStream)> {
    match (int_tokens(def, vars, &r.lo), int_tokens(def, vars, &r.hi)) {
        (Ok(l), Ok(h)) => Some((l, if r.inclusive { h } else { quote!((#h - 1)) })),
        (a, b) => {
            errors.extend(a.err().into_iter().chain(b.err()));
            None
        }
    }
}

/// The composite's arrays of parts: their bounds (`lo_part`, `hi_part`,
/// evaluated from the parameters when the composite is added) and the
/// tokens that name their elements.
struct Arrays {
    /// `let lo_part: i64 = ..; let hi_part: i64 = ..;` per array.
    ranges: Vec<TokenStream>,
}

impl Arrays {
    fn of(def: &Declared, errors: &mut Vec<syn::Error>) -> Arrays {
        let mut ranges = Vec::new();
        for part in &def.components {
            let Some(r) = &part.array else { continue };
            let (lo, hi) = (local("lo", &part.name), local("hi", &part.name));
            if let Some((l, h)) = bounds(def, &[], r, errors) {
                ranges.push(quote!(let #lo: i64 = #l; let #hi: i64 = #h;));
            }
        }
        Arrays { ranges }
    }

    /// The port handle `end` names (`part_x.A`, `part_tube[(i - lo) as usize].A`).
    fn part_port(
        &self,
        def: &Declared,
        end: &ConnEnd,
        vars: &[&Ident],
        errors: &mut Vec<syn::Error>,
    ) -> TokenStream {
        let (Some(part), port) = (end.part.as_ref(), &end.port) else {
            return quote!();
        };
        let var = local("part", part);
        match &end.index {
            None => quote!(#var.#port),
            Some(ix) => {
                let lo = local("lo", part);
                match int_tokens(def, vars, ix) {
                    Ok(i) => quote!(#var[(#i - #lo) as usize].#port),
                    Err(e) => {
                        errors.push(e);
                        quote!()
                    }
                }
            }
        }
    }

    /// The run-time check that `end`'s index lies within its array
    /// (pushing a description onto `bad` if not).
    /// (A malformed index is reported by [`Arrays::part_port`].)
    fn check(&self, def: &Declared, end: &ConnEnd, vars: &[&Ident]) -> TokenStream {
        let (Some(part), Some(ix)) = (end.part.as_ref(), end.index.as_ref()) else {
            return quote!();
        };
        let (lo, hi) = (local("lo", part), local("hi", part));
        let label = part.to_string();
        match int_tokens(def, vars, ix) {
            Ok(i) => quote! {
                let k: i64 = #i;
                if k < #lo || k > #hi {
                    bad.push(format!("`{}[{}]` (elements {}..={})", #label, k, #lo, #hi));
                }
            },
            Err(_) => quote!(),
        }
    }

    /// The wiring of a connection between parts, and its index checks.
    fn wiring(
        &self,
        def: &Declared,
        c: &Connection,
        vars: &[&Ident],
        errors: &mut Vec<syn::Error>,
    ) -> (TokenStream, TokenStream) {
        match c {
            Connection::Connect(a, b) => {
                let (x, y) = (
                    self.part_port(def, a, vars, errors),
                    self.part_port(def, b, vars, errors),
                );
                let (ka, kb) = (self.check(def, a, vars), self.check(def, b, vars));
                (quote!(circuit.wire(#x, #y);), quote!(#ka #kb))
            }
            Connection::For(r, body) => {
                let Some((lo, hi)) = bounds(def, vars, r, errors) else {
                    return (quote!(), quote!());
                };
                let mut inner = vars.to_vec();
                inner.push(&r.var);
                let (w, k): (Vec<_>, Vec<_>) = body
                    .iter()
                    .map(|c| self.wiring(def, c, &inner, errors))
                    .unzip();
                let i = &r.var;
                (
                    quote!(for #i in #lo..=#hi { #(#w)* }),
                    quote!(for #i in #lo..=#hi { #(#k)* }),
                )
            }
        }
    }
}

/// Functions a parameter expression evaluates itself; any other call names
/// a Rust function in scope of the component (e.g. a loss-data lookup).
const PARAMETER_FUNCTIONS: &[&str] = &[
    "len",
    "rows",
    "cols",
    "increasing",
    "abs",
    "sqrt",
    "sin",
    "cos",
    "tan",
    "exp",
    "log",
];

/// The dimension of a value passed to a part, where the composite can tell
/// it: its own parameters, numbers with units and their products and
/// quotients; `None` (not checked) for bare numbers, options and calls.
fn arg_dim(def: &Declared, e: &Expr) -> Option<hydro_units::Dimension> {
    match e {
        Expr::Quantity(_, d, _) => Some(*d),
        Expr::Name(n) => {
            let p = def.param(n)?;
            match p.kind {
                ParamKind::Scalar { .. } | ParamKind::Vector { .. } | ParamKind::Matrix { .. } => {
                    Some(p.unit.dim)
                }
                _ => None,
            }
        }
        Expr::Paren(x) | Expr::Neg(x, _) => arg_dim(def, x),
        Expr::Binary(op, a, b, _) => {
            let (da, db) = (arg_dim(def, a), arg_dim(def, b));
            let zero = hydro_units::Dimension::default();
            match op {
                BinOp::Add | BinOp::Sub => da.or(db),
                BinOp::Mul => Some(da.unwrap_or(zero).times(db.unwrap_or(zero))),
                BinOp::Div => Some(da.unwrap_or(zero).per(db.unwrap_or(zero))),
                _ => None,
            }
            .filter(|_| da.is_some() || db.is_some())
        }
        _ => None,
    }
}

/// The value passed to a part's setter.
fn arg_tokens(def: &Declared, e: &Expr) -> Result<TokenStream, syn::Error> {
    if let Expr::Str(s) = e {
        return Ok(quote!(#s));
    }
    if let Expr::If(c, a, b, _) = e {
        let (c, a, b) = (
            check_tokens(def, c)?,
            arg_tokens(def, a)?,
            arg_tokens(def, b)?,
        );
        return Ok(quote!(if #c { #a } else { #b }));
    }
    if let Expr::Call(f, args) = e
        && !PARAMETER_FUNCTIONS.contains(&f.to_string().as_str())
    {
        let args = args
            .iter()
            .map(|a| arg_tokens(def, a))
            .collect::<Result<Vec<_>, _>>()?;
        return Ok(quote!(#f(#(#args),*)));
    }
    if let Expr::Name(n) = e
        && let Some(p) = def.param(n)
    {
        match &p.kind {
            ParamKind::Enum { .. } => {
                return Ok(quote!(::hydro_core::param::OptionSet::name(self.#n)));
            }
            ParamKind::Vector { .. } | ParamKind::Matrix { .. } => {
                return Ok(quote!(self.#n.clone()));
            }
            ParamKind::Integer { .. } => return Ok(quote!(self.#n)),
            ParamKind::Scalar { .. } => {}
        }
    }
    check_tokens(def, e)
}

/// What adding the composite to a circuit does, gathered stage by stage.
#[derive(Default)]
struct Expansion {
    /// `let part_x = circuit.add(..);` per part (and per pass-through).
    parts: Vec<TokenStream>,
    /// `circuit.wire(..);` per connection.
    wires: Vec<TokenStream>,
    /// The run-time checks that indices lie within their arrays.
    index_checks: Vec<TokenStream>,
    /// The compile-time checks of the values' dimensions.
    dim_checks: Vec<TokenStream>,
    /// The port struct's fields, their values, and the placeholders of a
    /// composite that adds nothing.
    port_fields: Vec<TokenStream>,
    port_values: Vec<TokenStream>,
    placeholders: Vec<TokenStream>,
    /// `circuit.name_port(..)` / `name_output(..)`: the composite's own
    /// names for its ports in the results.
    names: Vec<TokenStream>,
}

/// The composite's Rust items, in stages: the parts and their wiring are
/// checked, the connections wired, the composite's own ports resolved to
/// its parts', the parts added with their values; then the items.
pub(crate) fn generate(m: &Model) -> Result<TokenStream, syn::Error> {
    let def = &m.declared;
    let mut errors: Vec<syn::Error> = Vec::new();
    for (k, part) in def.components.iter().enumerate() {
        if def.components[..k].iter().any(|p| p.name == part.name) {
            errors.push(syn::Error::new(
                part.name.span(),
                format!("duplicate part `{}`", part.name),
            ));
        }
    }
    let arrays = Arrays::of(def, &mut errors);
    for c in &def.connections {
        check_connection(def, c, &[], &mut errors);
    }
    let mut x = Expansion::default();
    let partners = wire_connections(def, &arrays, &mut x, &mut errors);
    external_ports(def, &arrays, &partners, &mut x, &mut errors);
    add_parts(def, &mut x, &mut errors);
    if let Some(e) = errors.into_iter().reduce(|mut a, b| {
        a.combine(b);
        a
    }) {
        return Err(e);
    }
    let port_idents: Vec<&Ident> = partners
        .iter()
        .filter(|(p, list)| kind_of(def, p).is_some() && !list.is_empty())
        .map(|(p, _)| p)
        .collect();
    Ok(items(def, params(def)?, &port_idents, &arrays.ranges, x))
}

/// Wires the connections between parts, and gathers the partners of every
/// port of the composite's own, in connection order.
fn wire_connections<'d>(
    def: &'d Declared,
    arrays: &Arrays,
    x: &mut Expansion,
    errors: &mut Vec<syn::Error>,
) -> Vec<(Ident, Vec<&'d ConnEnd>)> {
    let mut partners: Vec<(Ident, Vec<&ConnEnd>)> = def
        .nodes
        .iter()
        .map(|n| n.name.clone())
        .chain(def.inputs.iter().map(|s| s.name.clone()))
        .chain(def.outputs.iter().map(|s| s.name.clone()))
        .map(|n| (n, Vec::new()))
        .collect();
    for c in &def.connections {
        match c {
            Connection::Connect(a, b) if a.part.is_some() && b.part.is_some() => {}
            Connection::Connect(a, b) => {
                let (outer, inner) = if a.part.is_none() { (a, b) } else { (b, a) };
                if let Some((_, list)) = partners.iter_mut().find(|(n, _)| *n == outer.port) {
                    list.push(inner);
                }
                x.index_checks.push(arrays.check(def, inner, &[]));
                continue;
            }
            Connection::For(..) => {}
        }
        let (w, k) = arrays.wiring(def, c, &[], errors);
        x.wires.push(w);
        x.index_checks.push(k);
    }
    partners
}

/// Each port of the composite's own is the port of the first part it is
/// connected to; a node's other partners are wired to it, an input that
/// feeds several parts gets a pass-through.
fn external_ports(
    def: &Declared,
    arrays: &Arrays,
    partners: &[(Ident, Vec<&ConnEnd>)],
    x: &mut Expansion,
    errors: &mut Vec<syn::Error>,
) {
    let nowhere = quote!(::hydro_core::component::BlockId::NOWHERE);
    for (port, list) in partners {
        let Some(kind) = kind_of(def, port) else {
            continue;
        };
        let Some(first) = list.first() else {
            errors.push(syn::Error::new(
                port.span(),
                format!("port `{port}` is connected to no part"),
            ));
            continue;
        };
        let first_tokens = arrays.part_port(def, first, &[], errors);
        let label = port.to_string();
        match kind {
            Kind::Node(d) => {
                for other in &list[1..] {
                    let o = arrays.part_port(def, other, &[], errors);
                    x.wires.push(quote!(circuit.wire(#first_tokens, #o);));
                }
                let doc = format!("Conserving port `{port}`.");
                x.port_fields.push(quote!(#[doc = #doc] pub #port: #d,));
                x.placeholders
                    .push(quote!(#port: ::hydro_core::component::Port::new(#nowhere, 0),));
                x.names.push(
                    quote!(circuit.name_port(&format!("{}.{}", name, #label), #first_tokens);),
                );
            }
            Kind::Input if list.len() > 1 => {
                // one input for several parts: a pass-through hands the signal on
                let pass = format_ident!("pass_{}", port.to_string().to_lowercase());
                x.parts.push(quote! {
                    let #pass = circuit.add(&format!("{}.{}", name, #label), ::hydro_core::signal::Pass);
                });
                for other in list.iter() {
                    let o = arrays.part_port(def, other, &[], errors);
                    x.wires.push(quote!(circuit.wire(#pass.O, #o);));
                }
                let doc = format!("Physical-signal input `{port}`.");
                x.port_fields
                    .push(quote!(#[doc = #doc] pub #port: ::hydro_core::component::Input,));
                x.port_values.push(quote!(#port: #pass.I,));
                x.placeholders.push(
                    quote!(#port: ::hydro_core::component::Input { block: #nowhere, index: 0 },),
                );
                continue;
            }
            Kind::Input | Kind::Output => {
                if list.len() > 1 {
                    errors.push(syn::Error::new(
                        port.span(),
                        format!("signal output `{port}` of a composite is one part's output"),
                    ));
                }
                let (ty, what, placeholder) = if matches!(kind, Kind::Input) {
                    (
                        quote!(Input),
                        "input",
                        quote!(Input { block: #nowhere, index: 0 }),
                    )
                } else {
                    (
                        quote!(Output),
                        "output",
                        quote!(Output { block: #nowhere, var: 0 }),
                    )
                };
                let doc = format!("Physical-signal {what} `{port}`.");
                x.port_fields
                    .push(quote!(#[doc = #doc] pub #port: ::hydro_core::component::#ty,));
                x.placeholders
                    .push(quote!(#port: ::hydro_core::component::#placeholder,));
                if let Some(o) = def.outputs.iter().find(|o| o.name == *port) {
                    let unit = o.unit.as_ref().map_or_else(|| "1".into(), |u| u.value());
                    x.names.push(quote!(
                        circuit.name_output(&format!("{}.{}", name, #label), #first_tokens, #unit);
                    ));
                }
            }
        }
        x.port_values.push(quote!(#port: #first_tokens,));
    }
}

/// Adds every part (an array's elements in a loop) with the values the
/// composite gives its parameters, each checked against the parameter's
/// dimension at compile time.
fn add_parts(def: &Declared, x: &mut Expansion, errors: &mut Vec<syn::Error>) {
    for part in &def.components {
        let (pn, ty) = (&part.name, &part.ty);
        let var = local("part", pn);
        let mut setters = Vec::new();
        for (arg, e) in &part.args {
            if let Some(d) = arg_dim(def, e) {
                let exps = d.0;
                let a = arg.to_string();
                let msg = format!(
                    "part `{pn}`: the value given to `{a}` is in {}, not in the parameter's dimension",
                    hydro_units::default_registry().describe(d)
                );
                x.dim_checks.push(quote::quote_spanned! {e.span()=>
                    const _: () = ::std::assert!(
                        ::hydro_core::component::param_dim_is(<#ty>::PARAM_DIMS, #a, [#(#exps),*]),
                        #msg
                    );
                });
            }
            match arg_tokens(def, e) {
                Ok(v) => setters.push(quote!(.#arg(#v))),
                Err(e) => errors.push(e),
            }
        }
        let label = pn.to_string();
        x.parts.push(match &part.array {
            None => quote! {
                let #var = circuit.add(&format!("{}.{}", name, #label), #ty::default() #(#setters)*);
            },
            Some(r) => {
                let (lo, hi) = (local("lo", pn), local("hi", pn));
                let i = &r.var;
                quote! {
                    let #var: ::std::vec::Vec<_> = (#lo..=#hi)
                        .map(|#i| circuit.add(&format!("{}.{}{}", name, #label, #i), #ty::default() #(#setters)*))
                        .collect();
                }
            }
        });
    }
}

/// The items: the parameter struct with its defaults, setters and
/// `info()`, the port handles, `Configure` and `PortList`, and `Addable`,
/// which checks the parameters and the indices and then adds the parts.
fn items(
    def: &Declared,
    params: Params,
    port_idents: &[&Ident],
    ranges: &[TokenStream],
    x: Expansion,
) -> TokenStream {
    let Params {
        fields,
        defaults,
        setters,
        infos,
        values: _,
        checks,
        arms,
        dims,
        enums,
    } = params;
    let Expansion {
        parts,
        wires,
        index_checks,
        dim_checks,
        port_fields,
        port_values,
        placeholders,
        names,
    } = x;
    let (vis, name) = (&def.vis, &def.name);
    let ports_name = format_ident!("{}Ports", name);
    // an index outside its array (for some parameter values) is a build
    // error naming the part, not a panic: the composite then adds nothing
    let index_guard = def.components.iter().any(|p| p.array.is_some()).then(|| {
        quote! {
            let mut bad: ::std::vec::Vec<::std::string::String> = ::std::vec::Vec::new();
            #(#index_checks)*
            if !bad.is_empty() {
                errs.push(::hydro_core::component::ParamError {
                    param: "connections".into(),
                    message: format!("index out of range: {}", bad.join(", ")),
                });
                circuit.defer_errors(name, errs);
                return #ports_name { #(#placeholders)* };
            }
        }
    });
    let name_str = name.to_string();
    let doc = doc_text(&def.docs);
    let ports_doc = format!("Port handles of a [`{name}`] in a circuit.");
    let by_name = crate::codegen::by_name(
        name,
        &ports_name,
        &arms,
        port_idents,
        quote!(Self::info().parameters),
    );
    let nodes = node_infos(def);
    let (inputs, outputs) = signal_infos(def, false);
    let part_list: Vec<String> = def
        .components
        .iter()
        .map(|c| match &c.array {
            Some(r) => format!("{}[{}]", c.name, r.text),
            None => c.name.to_string(),
        })
        .collect();
    let text = format!("composite of: {}\n", part_list.join(", "));
    quote! {
        #enums

        #[doc = #doc]
        #[derive(Clone, Debug)]
        #vis struct #name {
            #(#fields)*
            errors: ::std::vec::Vec<::hydro_core::component::ParamError>,
        }

        // defaults converted to SI can print as approximations of constants (90 deg = π/2)
        #[allow(clippy::approx_constant, clippy::excessive_precision)]
        impl ::std::default::Default for #name {
            fn default() -> Self {
                #name { #(#defaults)* errors: ::std::vec::Vec::new() }
            }
        }

        #[allow(clippy::approx_constant, clippy::excessive_precision)]
        impl #name {
            #(#setters)*
            #dims

            /// Ports and parameters of the composite (it has no equations of its own).
            pub fn info() -> &'static ::hydro_core::component::ComponentInfo {
                static INFO: ::hydro_core::component::ComponentInfo = ::hydro_core::component::ComponentInfo {
                    name: #name_str,
                    doc: #doc,
                    nodes: &[#(#nodes),*],
                    inputs: &[#(#inputs),*],
                    outputs: &[#(#outputs),*],
                    variables: &[],
                    branches: &[],
                    parameters: &[#(#infos),*],
                    relations: &[],
                    continuous: &[],
                    discrete: &[],
                    uses_fluid: false,
                    jac_y: &[],
                    jac_yp: &[],
                    equations_text: #text,
                    dt: ::hydro_core::component::TimeDerivatives::NONE,
                };
                &INFO
            }
        }

        #[doc = #ports_doc]
        #[allow(non_snake_case)]
        #[derive(Clone, Copy, Debug)]
        #vis struct #ports_name {
            #(#port_fields)*
        }

        #by_name

        impl ::hydro_core::network::Addable for #name {
            type Ports = #ports_name;
            fn add_to(self, circuit: &mut ::hydro_core::network::Circuit, name: &str) -> #ports_name {
                // a composite that contains itself, directly or through
                // another, is refused instead of recursing without end
                if !circuit.enter_composite(name) {
                    return #ports_name { #(#placeholders)* };
                }
                let ports = self.expand(circuit, name);
                circuit.leave_composite();
                ports
            }
        }

        impl #name {
            fn expand(self, circuit: &mut ::hydro_core::network::Circuit, name: &str) -> #ports_name {
                #(#dim_checks)*
                let mut errs = self.errors.clone();
                #(#checks)*
                #(#ranges)*
                // refused parameters (an option index past its list, an
                // array length N = 0 or beyond its bound) expand nothing:
                // the parts would read them
                if !errs.is_empty() {
                    circuit.defer_errors(name, errs);
                    return #ports_name { #(#placeholders)* };
                }
                #index_guard
                circuit.defer_errors(name, errs);
                #(#parts)*
                #(#wires)*
                #(#names)*
                #ports_name { #(#port_values)* }
            }
        }
    }
}

/// The generated local variable `prefix_name` of a part: placed at the
/// part's name, resolved where the composite is declared (a part a partial
/// declares has the partial's hygiene, its wiring in the composite the
/// composite's; both must name one variable).
fn local(prefix: &str, name: &syn::Ident) -> syn::Ident {
    let span = proc_macro2::Span::call_site().located_at(name.span());
    format_ident!("{prefix}_{name}", span = span)
}
