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

use crate::ast::{ComponentDef, Equation, Expr, FunctionDef};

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
pub(crate) fn ask(base: &impl quote::ToTokens, asker: &str, input: TokenStream) -> TokenStream {
    let asker = Ident::new(asker, Span::call_site());
    quote!(#base! { @extend #asker [ #input ] })
}

/// `function!`: parses the function (after the functions it calls, handed
/// in as `@function [..]`), asks for the next function it calls that is
/// not there yet, or emits its macro.
pub(crate) fn expand_function(input: TokenStream) -> syn::Result<TokenStream> {
    let trees: Vec<TokenTree> = input.clone().into_iter().collect();
    let (mut handed, mut functions) = (TokenStream::new(), Vec::new());
    let mut i = 0;
    while let [
        TokenTree::Punct(at),
        TokenTree::Ident(kw),
        TokenTree::Group(g),
        ..,
    ] = &trees[i..]
    {
        if at.as_char() != '@' || kw != "function" || g.delimiter() != Delimiter::Bracket {
            break;
        }
        handed.extend(trees[i..i + 3].iter().cloned());
        functions.push(syn::parse2::<FunctionDef>(g.stream())?);
        i += 3;
    }
    let own: TokenStream = trees[i..].iter().cloned().collect();
    let (docs, vis, f) = syn::parse::Parser::parse2(
        |input: syn::parse::ParseStream| {
            let attrs = input.call(syn::Attribute::parse_outer)?;
            let docs = crate::parse::docs(&attrs)?;
            let vis: syn::Visibility = input.fork().parse()?;
            let f: FunctionDef = input.parse()?;
            Ok((docs, vis, f))
        },
        own.clone(),
    )?;
    // the units are checked once, here, not at every call
    for unit in f
        .args
        .iter()
        .filter_map(|(_, u, _)| u.as_ref())
        .chain(&f.ret)
    {
        if let Err(e) = hydro_units::default_registry().parse(&unit.value()) {
            return Err(syn::Error::new(unit.span(), e.to_string()));
        }
    }
    let mut calls = Vec::new();
    for e in function_expressions(&f) {
        calls_in(e, &mut calls);
    }
    if let Some(own_call) = calls.iter().find(|c| ***c == f.name) {
        return Err(syn::Error::new(
            own_call.span(),
            format!(
                "`{}` calls itself: a DSL function is inlined, so it may not recurse",
                f.name
            ),
        ));
    }
    match calls.into_iter().find(|c| unknown_call(c, &functions)) {
        Some(g) => Ok(ask(g, "function", input)),
        None => Ok(answering_macro(
            &f.name,
            &docs,
            &vis,
            "A DSL function: `component!` inlines it where its equations call it.",
            quote!(#handed @function [#own]),
        )),
    }
}

/// `partial!`: the macro that hands the partial's members (its inherited
/// ones first) to the declarations that extend it.
pub(crate) fn partial(def: &ComponentDef, input: TokenStream) -> syn::Result<TokenStream> {
    if let Some(m) = def.modifiers.first() {
        return Err(syn::Error::new(
            m.name.span(),
            "a partial hands its bases' members on as they are: give new defaults where a \
             component extends it",
        ));
    }
    let name = &def.name;
    let (mut handed, own) = handed(input);
    crate::parse::sort_by_extends(&mut handed, &def.extends);
    let bodies = handed.into_iter().map(|(_, body)| body).chain(own);
    Ok(answering_macro(
        name,
        &def.docs,
        &def.vis,
        "A partial component: `component! { Name extends ... }` inherits its members.",
        quote!(#(@base [#name #bodies])*),
    ))
}

/// The `macro_rules!` through which a partial or a function reaches the
/// declarations that name it: asked `@extend asker [declaration]`, it
/// re-invokes `asker` with `handed` (its `@base`/`@function` groups) ahead
/// of the declaration; re-exported with `vis` (a `pub` one through
/// [`hidden_macro`], as every domain's).
fn answering_macro(
    name: &Ident,
    docs: &[String],
    vis: &syn::Visibility,
    what: &str,
    handed: TokenStream,
) -> TokenStream {
    let rules = quote! {
        (@extend $asker:ident [$($declaration:tt)*]) => {
            ::hydro_macros::$asker! {
                #handed
                $($declaration)*
            }
        };
    };
    match vis {
        syn::Visibility::Public(_) => {
            let hidden = quote::format_ident!("__hydro_{}", name);
            hidden_macro(
                vis,
                name,
                &hidden,
                quote!(#(#[doc = #docs])* #[doc = ""] #[doc = #what]),
                rules,
            )
        }
        syn::Visibility::Inherited => quote! {
            #(#[doc = #docs])*
            #[doc = ""]
            #[doc = #what]
            macro_rules! #name { #rules }
        },
        _ => quote! {
            #(#[doc = #docs])*
            #[doc = ""]
            #[doc = #what]
            macro_rules! #name { #rules }
            #[allow(unused_imports)]
            #vis use #name;
        },
    }
}

/// A macro the DSL generates, defined as `hidden` and re-exported under
/// `name` with `vis` (`docs` on the re-export); `#[macro_export]`ed when
/// `vis` is `pub`, since a macro-expanded exported macro cannot be named by
/// path in its own crate, but a `use` of it can, and other crates name it
/// by path. Domains always take this form (their name is also the marker
/// type's), partials and functions when they are `pub`.
pub(crate) fn hidden_macro(
    vis: &syn::Visibility,
    name: &Ident,
    hidden: &Ident,
    docs: TokenStream,
    rules: TokenStream,
) -> TokenStream {
    let export = matches!(vis, syn::Visibility::Public(_)).then(|| quote!(#[macro_export]));
    quote! {
        #[doc(hidden)]
        #export
        macro_rules! #hidden { #rules }
        #docs
        #[allow(unused_imports)]
        #vis use #hidden as #name;
    }
}

/// The braced bodies of a partial's invocation: those handed in by its
/// own bases (`@base [Label { .. }]`) with their labels, and its own (the
/// last brace group).
fn handed(input: TokenStream) -> (Vec<(Ident, Group)>, Option<Group>) {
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
    (out, own)
}

/// The functions the language itself knows (the rest are DSL functions,
/// whose macros hand them in).
const BUILTINS: &[&str] = &[
    "der",
    "pow",
    "min",
    "max",
    "atan2",
    "interp1",
    "interp2",
    "no_event",
    "len",
    "rows",
    "cols",
    "increasing",
    "positive",
    crate::parse::QUANTITY,
];

/// The first function that `def` calls (in its own expressions or in the
/// bodies of the functions handed in) that is neither built in nor handed
/// in yet.
pub(crate) fn unresolved_function(def: &ComponentDef) -> Option<&Ident> {
    let mut calls = Vec::new();
    for e in expressions(def) {
        calls_in(e, &mut calls);
    }
    calls.into_iter().find(|f| unknown_call(f, &def.functions))
}

/// Whether a call of `f` is neither built in nor of a function in `known`.
fn unknown_call(f: &Ident, known: &[FunctionDef]) -> bool {
    let name = f.to_string();
    crate::ir::Func::from_name(&name).is_none()
        && !BUILTINS.contains(&name.as_str())
        && !known.iter().any(|g| g.name == *f)
}

/// A function's expressions: its defaults, locals and result.
fn function_expressions(f: &FunctionDef) -> impl Iterator<Item = &Expr> {
    f.args
        .iter()
        .filter_map(|(_, _, d)| d.as_ref())
        .chain(f.locals.iter().map(|(_, e)| e))
        .chain([&f.body])
}

/// Every expression of a declaration that the compiler lowers, with those
/// of the functions handed in (a composite's values for its parts are Rust
/// expressions of its parameters, which may call Rust functions).
fn expressions(def: &ComponentDef) -> Vec<&Expr> {
    fn equations<'a>(eqs: &'a [Equation], out: &mut Vec<&'a Expr>) {
        for eq in eqs {
            match eq {
                Equation::Eq { lhs, rhs, .. } => out.extend([lhs, rhs]),
                Equation::If {
                    arms, otherwise, ..
                } => {
                    for (c, body) in arms {
                        out.push(c);
                        equations(body, out);
                    }
                    equations(otherwise, out);
                }
            }
        }
    }
    let mut out: Vec<&Expr> = Vec::new();
    equations(&def.equations, &mut out);
    out.extend(def.intermediates.iter().map(|(_, e)| e));
    out.extend(def.checks.iter().map(|(e, _)| e));
    out.extend(def.variables.iter().chain(&def.discrete).map(|v| &v.start));
    for ev in &def.events {
        out.push(&ev.cond);
        out.extend(ev.then.iter().chain(&ev.otherwise).map(|(_, e)| e));
    }
    out.extend(def.functions.iter().flat_map(function_expressions));
    out
}

/// The names of the functions `e` calls, into `out`.
fn calls_in<'a>(e: &'a Expr, out: &mut Vec<&'a Ident>) {
    match e {
        Expr::Call(f, args) => {
            out.push(f);
            args.iter().for_each(|a| calls_in(a, out));
        }
        Expr::Neg(x, _) | Expr::Not(x, _) | Expr::Paren(x) => calls_in(x, out),
        Expr::Binary(_, a, b, _) => {
            calls_in(a, out);
            calls_in(b, out);
        }
        Expr::If(c, a, b, _) => [c, a, b].into_iter().for_each(|x| calls_in(x, out)),
        Expr::Num(..) | Expr::Quantity(..) | Expr::Str(_) | Expr::Name(_) | Expr::Port(..) => {}
    }
}
