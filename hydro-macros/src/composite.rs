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

use crate::ast::{ComponentDef, ConnEnd, Expr, ParamKind};
use crate::codegen::{Params, check_tokens, domain_tokens, node_infos, params};
use crate::lower::Model;

enum Kind {
    Node(TokenStream),
    Input,
    Output,
}

fn kind_of(def: &ComponentDef, port: &Ident) -> Option<Kind> {
    if let Some(n) = def.nodes.iter().find(|n| n.name == *port) {
        return Some(Kind::Node(domain_tokens(&n.domain)));
    }
    if def.inputs.iter().any(|s| s.name == *port) {
        return Some(Kind::Input);
    }
    def.outputs
        .iter()
        .any(|s| s.name == *port)
        .then_some(Kind::Output)
}

fn part_port(end: &ConnEnd) -> TokenStream {
    let (part, port) = (end.part.as_ref().expect("part end"), &end.port);
    let var = format_ident!("part_{}", part);
    quote!(#var.#port)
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

/// The value passed to a part's setter.
fn arg_tokens(def: &ComponentDef, e: &Expr) -> Result<TokenStream, syn::Error> {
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
        && let Some(p) = def.params.iter().find(|p| p.name == *n)
    {
        match &p.kind {
            ParamKind::Enum { options, .. } => return Ok(quote!([#(#options),*][self.#n])),
            ParamKind::Vector { .. } | ParamKind::Matrix { .. } => {
                return Ok(quote!(self.#n.clone()));
            }
            ParamKind::Integer { .. } => return Ok(quote!(self.#n)),
            ParamKind::Scalar { .. } => {}
        }
    }
    check_tokens(def, e)
}

pub(crate) fn generate(def: &ComponentDef, m: &Model) -> Result<TokenStream, syn::Error> {
    let mut errors: Vec<syn::Error> = Vec::new();
    let err = |errors: &mut Vec<syn::Error>, span: proc_macro2::Span, msg: String| {
        errors.push(syn::Error::new(span, msg))
    };
    if !(def.variables.is_empty()
        && def.equations.is_empty()
        && def.branches.is_empty()
        && def.intermediates.is_empty())
    {
        err(
            &mut errors,
            def.name.span(),
            format!(
                "composite `{}` cannot have variables, branches, intermediates or equations of its own",
                def.name
            ),
        );
    }
    for (k, part) in def.components.iter().enumerate() {
        if def.components[..k].iter().any(|p| p.name == part.name) {
            err(
                &mut errors,
                part.name.span(),
                format!("duplicate part `{}`", part.name),
            );
        }
    }
    // partners of every external port, in connection order
    let mut partners: Vec<(Ident, Vec<&ConnEnd>)> = def
        .nodes
        .iter()
        .map(|n| n.name.clone())
        .chain(def.inputs.iter().map(|s| s.name.clone()))
        .chain(def.outputs.iter().map(|s| s.name.clone()))
        .map(|n| (n, Vec::new()))
        .collect();
    let mut wires = Vec::new();
    for (a, b) in &def.connections {
        for end in [a, b] {
            match &end.part {
                Some(p) if !def.components.iter().any(|c| c.name == *p) => {
                    let names: Vec<String> = def
                        .components
                        .iter()
                        .map(|c| format!("`{}`", c.name))
                        .collect();
                    err(
                        &mut errors,
                        p.span(),
                        format!(
                            "unknown part `{p}`; `{}` has parts {}",
                            def.name,
                            names.join(", ")
                        ),
                    );
                }
                None if kind_of(def, &end.port).is_none() => {
                    err(
                        &mut errors,
                        end.port.span(),
                        format!("unknown port `{}` of `{}`", end.port, def.name),
                    );
                }
                _ => {}
            }
        }
        match (&a.part, &b.part) {
            (None, None) => err(
                &mut errors,
                a.port.span(),
                "connect a composite's own ports through its parts".into(),
            ),
            (Some(_), Some(_)) => {
                let (x, y) = (part_port(a), part_port(b));
                wires.push(quote!(circuit.wire(#x, #y);));
            }
            (None, Some(_)) | (Some(_), None) => {
                let (outer, inner) = if a.part.is_none() { (a, b) } else { (b, a) };
                if let Some((_, list)) = partners.iter_mut().find(|(n, _)| *n == outer.port) {
                    list.push(inner);
                }
            }
        }
    }
    let mut port_fields = Vec::new();
    let mut port_values = Vec::new();
    let mut names = Vec::new();
    let mut parts = Vec::new();
    for (port, list) in &partners {
        let Some(kind) = kind_of(def, port) else {
            continue;
        };
        let Some(first) = list.first() else {
            err(
                &mut errors,
                port.span(),
                format!("port `{port}` is connected to no part"),
            );
            continue;
        };
        let first_tokens = part_port(first);
        match kind {
            Kind::Node(d) => {
                for other in &list[1..] {
                    let o = part_port(other);
                    wires.push(quote!(circuit.wire(#first_tokens, #o);));
                }
                let doc = format!("Conserving port `{port}`.");
                port_fields.push(quote!(#[doc = #doc] pub #port: ::hydro_core::component::Port<::hydro_core::component::domain::#d>,));
            }
            Kind::Input if list.len() > 1 => {
                // one input for several parts: a pass-through hands the signal on
                let pass = format_ident!("pass_{}", port.to_string().to_lowercase());
                let label = port.to_string();
                parts.push(quote! {
                    let #pass = circuit.add(&format!("{}.{}", name, #label), ::hydro_core::signal::Pass);
                });
                for other in list.iter() {
                    let o = part_port(other);
                    wires.push(quote!(circuit.wire(#pass.O, #o);));
                }
                let doc = format!("Physical-signal input `{port}`.");
                port_fields.push(quote!(#[doc = #doc] pub #port: ::hydro_core::component::Input,));
                port_values.push(quote!(#port: #pass.I,));
                continue;
            }
            Kind::Input | Kind::Output => {
                if list.len() > 1 {
                    err(
                        &mut errors,
                        port.span(),
                        format!("signal output `{port}` of a composite is one part's output"),
                    );
                }
                let (ty, what) = if matches!(kind, Kind::Input) {
                    (quote!(Input), "input")
                } else {
                    (quote!(Output), "output")
                };
                let doc = format!("Physical-signal {what} `{port}`.");
                port_fields.push(quote!(#[doc = #doc] pub #port: ::hydro_core::component::#ty,));
            }
        }
        port_values.push(quote!(#port: #first_tokens,));
        let label = port.to_string();
        match kind_of(def, port) {
            Some(Kind::Node(_)) => names
                .push(quote!(circuit.name_port(&format!("{}.{}", name, #label), #first_tokens);)),
            Some(Kind::Output) => {
                let unit = def
                    .outputs
                    .iter()
                    .find(|o| o.name == *port)
                    .and_then(|o| o.unit.as_ref().map(|u| u.value()))
                    .unwrap_or_else(|| "1".into());
                names.push(quote!(
                    circuit.name_output(&format!("{}.{}", name, #label), #first_tokens, #unit);
                ))
            }
            _ => {}
        }
    }
    for part in &def.components {
        let (pn, ty) = (&part.name, &part.ty);
        let var = format_ident!("part_{}", pn);
        let mut setters = Vec::new();
        for (arg, e) in &part.args {
            match arg_tokens(def, e) {
                Ok(v) => setters.push(quote!(.#arg(#v))),
                Err(e) => errors.push(e),
            }
        }
        let label = pn.to_string();
        parts.push(quote! {
            let #var = circuit.add(&format!("{}.{}", name, #label), #ty::default() #(#setters)*);
        });
    }
    if let Some(e) = errors.into_iter().reduce(|mut a, b| {
        a.combine(b);
        a
    }) {
        return Err(e);
    }

    let Params {
        fields,
        defaults,
        setters,
        infos,
        values: _,
        checks,
    } = params(def, m)?;
    let (vis, name) = (&def.vis, &def.name);
    let name_str = name.to_string();
    let doc = def.docs.join("\n");
    let ports_name = format_ident!("{}Ports", name);
    let ports_doc = format!("Port handles of a [`{name}`] in a circuit.");
    let nodes = node_infos(def);
    let signal = |s: &crate::ast::SignalDecl| {
        let (n, d) = (s.name.to_string(), s.docs.join("\n"));
        let u = s
            .unit
            .as_ref()
            .map(|l| l.value())
            .unwrap_or_else(|| "1".into());
        quote!(::hydro_core::component::SignalInfo { name: #n, unit: #u, var: 0, doc: #d })
    };
    let inputs = def.inputs.iter().map(signal);
    let outputs = def.outputs.iter().map(signal);
    let part_list: Vec<String> = def.components.iter().map(|c| c.name.to_string()).collect();
    let text = format!("composite of: {}\n", part_list.join(", "));
    Ok(quote! {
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

        impl ::hydro_core::network::Addable for #name {
            type Ports = #ports_name;
            fn add_to(self, circuit: &mut ::hydro_core::network::Circuit, name: &str) -> #ports_name {
                let mut errs = self.errors.clone();
                #(#checks)*
                circuit.defer_errors(name, errs);
                #(#parts)*
                #(#wires)*
                #(#names)*
                #ports_name { #(#port_values)* }
            }
        }
    })
}
