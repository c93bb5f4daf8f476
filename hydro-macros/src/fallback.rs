//! The stub emitted beside compile errors, so that one mistake does not cascade
//! into errors at every use of the component.
//!
//! The stub has the component's name with `Default`, its port handles
//! (`{Name}Ports`, one field per declared node, input and output, of the
//! declared kind), an `Addable` implementation, so that `circuit.add`
//! accepts it, and a setter per declared parameter that takes any value: a
//! circuit that uses a component whose declaration has a mistake reports
//! that mistake alone. The stub is never run (the crate does not compile).

use std::collections::HashSet;

use proc_macro2::TokenStream;
use quote::{format_ident, quote};

use crate::ast::ComponentDef;
use crate::codegen::port_type;

/// The stub of `def`.
pub(crate) fn stub(def: &ComponentDef) -> TokenStream {
    let (vis, name) = (&def.vis, &def.name);
    let ports_name = format_ident!("{}Ports", name);
    let nowhere = quote!(::hydro_core::component::BlockId::NOWHERE);
    // a name declared twice is a mistake of its own: the stub has it once
    let mut seen = HashSet::new();
    let mut fields = Vec::new();
    let mut inits = Vec::new();
    for n in &def.nodes {
        if seen.insert(n.name.to_string()) {
            let (pn, ty) = (&n.name, port_type(&n.domain));
            fields.push(quote!(pub #pn: #ty,));
            inits.push(quote!(#pn: ::hydro_core::component::Port::new(#nowhere, 0),));
        }
    }
    for s in &def.inputs {
        if seen.insert(s.name.to_string()) {
            let pn = &s.name;
            fields.push(quote!(pub #pn: ::hydro_core::component::Input,));
            inits.push(quote!(#pn: ::hydro_core::component::Input { block: #nowhere, index: 0 },));
        }
    }
    for s in &def.outputs {
        if seen.insert(s.name.to_string()) {
            let pn = &s.name;
            fields.push(quote!(pub #pn: ::hydro_core::component::Output,));
            inits.push(quote!(#pn: ::hydro_core::component::Output { block: #nowhere, var: 0 },));
        }
    }
    let mut params = HashSet::new();
    let setters = def
        .params
        .iter()
        .filter(|p| params.insert(p.name.to_string()))
        .map(|p| {
            let pn = &p.name;
            quote!(#vis fn #pn<T>(self, _value: T) -> Self { self })
        });
    quote! {
        #[doc(hidden)]
        #[derive(Clone, Debug, Default)]
        #vis struct #name;

        #[doc(hidden)]
        #[allow(non_snake_case)]
        #[derive(Clone, Copy, Debug)]
        #vis struct #ports_name {
            #(#fields)*
        }

        impl ::hydro_core::network::Addable for #name {
            type Ports = #ports_name;
            fn add_to(self, _circuit: &mut ::hydro_core::network::Circuit, _name: &str) -> #ports_name {
                #ports_name { #(#inits)* }
            }
        }

        #[allow(dead_code)]
        impl #name {
            #(#setters)*
        }
    }
}
