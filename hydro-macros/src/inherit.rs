//! Inheritance: partial components and the declarations that extend them.
//!
//! A proc macro sees only its own tokens, so a partial's members reach the
//! declarations that extend it through a macro of its own (the callback
//! pattern): `partial! { pub(crate) Base { sections } }` expands to a
//! `macro_rules! Base` that hands its sections to whichever of
//! `component!` and `partial!` asks, ahead of the asker's own tokens, as
//! `@base [Base { sections }]`. A declaration `Name extends Base, Other`
//! whose bases have not been handed in yet expands to
//! `Base! { @extend component [ <the declaration> ] }`; each base's macro
//! answers with the declaration again, its own members in front, until
//! every base is there. The parser then merges the members in the order of
//! the `extends` list, ahead of the declaration's own (Simscape's `<`,
//! Modelica's `extends`): a name declared twice is the lowering's
//! duplicate error, at the second declaration. A partial extending another
//! hands on both bodies under its own name, so `..Base` in a part's
//! arguments (every parameter of `Base`, passed under its own name) covers
//! what `Base` inherited too. The spans are the partial's own tokens, so
//! a mistake in an inherited member is reported where it is written.

use proc_macro2::{Delimiter, Group, Ident, Span, TokenStream, TokenTree};
use quote::quote;

use crate::ast::ComponentDef;

/// The first base of `def` whose members have not been handed in yet.
pub(crate) fn unresolved(def: &ComponentDef) -> Option<&syn::Path> {
    def.extends.iter().find(|path| {
        let last = &path.segments.last().expect("a path has a segment").ident;
        !def.bases.iter().any(|(label, _)| label == last)
    })
}

/// The expansion that asks `base` for its members: `base! { @extend
/// asker [ input ] }`, where `asker` (`component` or `partial`) is the
/// macro the answer re-invokes.
pub(crate) fn ask(base: &syn::Path, asker: &str, input: TokenStream) -> TokenStream {
    let asker = Ident::new(asker, Span::call_site());
    quote!(#base! { @extend #asker [ #input ] })
}

/// `partial!`: the macro that hands the partial's members (its inherited
/// ones first) to the declarations that extend it.
pub(crate) fn partial(def: &ComponentDef, input: TokenStream) -> syn::Result<TokenStream> {
    if !def.components.is_empty() || !def.connections.is_empty() {
        return Err(syn::Error::new(
            def.name.span(),
            "a partial component declares members (ports, parameters, checks, variables, \
             branches, intermediates, equations, events), not parts or connections",
        ));
    }
    if let Some(m) = def.modifiers.first() {
        return Err(syn::Error::new(
            m.name.span(),
            "a partial hands its bases' members on as they are: give new defaults where a \
             component extends it",
        ));
    }
    if let syn::Visibility::Public(p) = &def.vis {
        return Err(syn::Error::new(
            p.span,
            "a partial is visible within its crate at most: write `pub(crate)`",
        ));
    }
    let name = &def.name;
    let mut handed = handed(input);
    crate::parse::sort_by_extends(&mut handed, &def.extends);
    let bodies = handed.into_iter().map(|(_, body)| body);
    let docs = &def.docs;
    let vis = &def.vis;
    let export = (!matches!(def.vis, syn::Visibility::Inherited)).then(|| {
        quote! {
            #[allow(unused_imports)]
            #vis use #name;
        }
    });
    Ok(quote! {
        #(#[doc = #docs])*
        #[doc = ""]
        #[doc = "A partial component: `component! { Name extends ... }` inherits its members."]
        macro_rules! #name {
            (@extend $asker:ident [$($declaration:tt)*]) => {
                ::hydro_macros::$asker! {
                    #(@base [#name #bodies])*
                    $($declaration)*
                }
            };
        }
        #export
    })
}

/// The braced bodies of a partial's invocation with their labels: those
/// handed in by its own bases (`@base [Label { .. }]`), then its own (the
/// last group, labelled with its name).
fn handed(input: TokenStream) -> Vec<(Ident, Group)> {
    let mut out = Vec::new();
    let mut own = None;
    let mut after_base = false;
    for tree in input {
        match &tree {
            TokenTree::Group(g) if after_base && g.delimiter() == Delimiter::Bracket => {
                let mut label = None;
                for t in g.stream() {
                    match t {
                        TokenTree::Ident(i) if label.is_none() => label = Some(i),
                        TokenTree::Group(b) if b.delimiter() == Delimiter::Brace => {
                            out.extend(label.clone().map(|l| (l, b)))
                        }
                        _ => {}
                    }
                }
            }
            TokenTree::Group(g) if g.delimiter() == Delimiter::Brace => own = Some(g.clone()),
            _ => {}
        }
        after_base = matches!(&tree, TokenTree::Ident(i) if i == "base");
    }
    // the own body sorts last: its label is no base's
    let own_label = Ident::new("__own", Span::call_site());
    out.extend(own.map(|g| (own_label, g)));
    out
}
