//! Parsing: token stream -> [`ComponentDef`].
//!
//! The sections are parsed with syn; expressions are parsed as Rust
//! expressions and converted, with `^` re-associated to bind tighter than
//! `*`, `/` and unary minus (Rust gives it the precedence of bit-xor).
//! Parsing never stops at the first mistake inside a section: unsupported
//! expressions are collected as errors with their spans.

use quote::ToTokens;
use syn::parse::{Parse, ParseStream};
use syn::spanned::Spanned;
use syn::{Attribute, Ident, LitStr, Token, Visibility, braced, bracketed};

use crate::ast::*;

pub(crate) fn docs(attrs: &[Attribute]) -> syn::Result<Vec<String>> {
    let mut out = Vec::new();
    for a in attrs {
        if a.path().is_ident("doc") {
            if let syn::Meta::NameValue(nv) = &a.meta
                && let syn::Expr::Lit(syn::ExprLit {
                    lit: syn::Lit::Str(s),
                    ..
                }) = &nv.value
            {
                out.push(s.value().trim().to_string());
                continue;
            }
        } else {
            return Err(syn::Error::new_spanned(
                a,
                "only `///` doc comments are allowed here",
            ));
        }
    }
    Ok(out)
}

fn number(input: ParseStream) -> syn::Result<f64> {
    let neg = input.peek(Token![-]);
    if neg {
        input.parse::<Token![-]>()?;
    }
    let la = input.lookahead1();
    let v = if la.peek(syn::LitFloat) {
        let l = input.parse::<syn::LitFloat>()?;
        finite(l.base10_parse()?, l.span())?
    } else if la.peek(syn::LitInt) {
        let l = input.parse::<syn::LitInt>()?;
        finite(l.base10_parse()?, l.span())?
    } else {
        return Err(la.error());
    };
    Ok(if neg { -v } else { v })
}

/// A number literal's value, refused where it overflows f64 (`1e400`).
fn finite(v: f64, span: proc_macro2::Span) -> syn::Result<f64> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(syn::Error::new(span, "number out of range of f64"))
    }
}

/// The macro's input as a declaration. An unfinished one is reported at
/// its last token (the input is parsed as the contents of a group spanning
/// that token, whose end is where syn places an unexpected end of input).
pub(crate) fn declaration(input: proc_macro2::TokenStream) -> syn::Result<ComponentDef> {
    let end = input
        .clone()
        .into_iter()
        .last()
        .map_or_else(proc_macro2::Span::call_site, |t| t.span());
    let mut group = proc_macro2::Group::new(proc_macro2::Delimiter::Brace, input);
    group.set_span(end);
    let wrapped = proc_macro2::TokenTree::Group(group).into();
    syn::parse::Parser::parse2(
        |outer: ParseStream| {
            let content;
            braced!(content in outer);
            let def: ComponentDef = content.parse()?;
            if !content.is_empty() {
                return Err(content.error("unexpected token after the declaration"));
            }
            Ok(def)
        },
        wrapped,
    )
}

/// `parser` over `tokens`, a group's contents parsed afresh: an
/// "unexpected end of input" is placed at `end` (the group's closing
/// delimiter), where a fresh parse would place it at the whole invocation.
fn parse_group<T>(
    parser: impl syn::parse::Parser<Output = T>,
    tokens: proc_macro2::TokenStream,
    end: proc_macro2::Span,
) -> syn::Result<T> {
    parser.parse2(tokens).map_err(|e| {
        let message = e.to_string();
        if message.starts_with("unexpected end of input") {
            syn::Error::new(end, message)
        } else {
            e
        }
    })
}

fn numbers(input: ParseStream) -> syn::Result<Vec<f64>> {
    let content;
    bracketed!(content in input);
    let list = content.parse_terminated(number, Token![,])?;
    Ok(list.into_iter().collect())
}

fn opt_unit(input: ParseStream) -> syn::Result<Option<LitStr>> {
    if input.peek(LitStr) {
        Ok(Some(input.parse()?))
    } else {
        Ok(None)
    }
}

impl Parse for ParamDecl {
    fn parse(input: ParseStream) -> syn::Result<Self> {
        let docs = docs(&input.call(Attribute::parse_outer)?)?;
        let name: Ident = input.parse()?;
        input.parse::<Token![:]>()?;
        let kind = if input.peek(LitStr) {
            let default: LitStr = input.parse()?;
            input.parse::<Token![in]>()?;
            let content;
            bracketed!(content in input);
            let options =
                content.parse_terminated(|p: ParseStream| p.parse::<LitStr>(), Token![,])?;
            ParamKind::Enum {
                default,
                options: options.into_iter().collect(),
            }
        } else if input.peek(syn::token::Bracket) {
            let fork = input.fork();
            let inner;
            bracketed!(inner in fork);
            if inner.peek(syn::token::Bracket) {
                let content;
                bracketed!(content in input);
                let rows = content.parse_terminated(numbers, Token![,])?;
                ParamKind::Matrix {
                    rows: rows.into_iter().collect(),
                    unit: opt_unit(input)?,
                }
            } else {
                ParamKind::Vector {
                    values: numbers(input)?,
                    unit: opt_unit(input)?,
                }
            }
        } else if input.peek(Ident) && input.fork().parse::<Ident>()? == "int" {
            input.parse::<Ident>()?;
            let neg = input.peek(Token![-]);
            if neg {
                input.parse::<Token![-]>()?;
            }
            let v: i64 = input.parse::<syn::LitInt>()?.base10_parse()?;
            ParamKind::Integer {
                value: if neg { -v } else { v },
            }
        } else {
            ParamKind::Scalar {
                value: number(input)?,
                unit: opt_unit(input)?,
            }
        };
        Ok(ParamDecl { docs, name, kind })
    }
}

impl Parse for NodeDecl {
    fn parse(input: ParseStream) -> syn::Result<Self> {
        let docs = docs(&input.call(Attribute::parse_outer)?)?;
        let name = input.parse()?;
        input.parse::<Token![:]>()?;
        Ok(NodeDecl {
            docs,
            name,
            domain: input.parse()?,
        })
    }
}

impl Parse for SignalDecl {
    fn parse(input: ParseStream) -> syn::Result<Self> {
        let docs = docs(&input.call(Attribute::parse_outer)?)?;
        let name = input.parse()?;
        let unit = if input.peek(Token![:]) {
            input.parse::<Token![:]>()?;
            Some(input.parse()?)
        } else {
            None
        };
        Ok(SignalDecl { docs, name, unit })
    }
}

/// `start "unit" [high|low]` up to the next top-level comma: the unit is the
/// last string literal, so a start value may itself compare an option string.
impl Parse for VarDecl {
    fn parse(input: ParseStream) -> syn::Result<Self> {
        let docs = docs(&input.call(Attribute::parse_outer)?)?;
        let name = input.parse()?;
        let colon = input.parse::<Token![:]>()?;
        let mut tokens: Vec<proc_macro2::TokenTree> = Vec::new();
        while !input.is_empty() && !input.peek(Token![,]) {
            tokens.push(input.parse()?);
        }
        let mut high = false;
        if let Some(proc_macro2::TokenTree::Ident(i)) = tokens.last()
            && (i == "high" || i == "low")
        {
            high = i == "high";
            tokens.pop();
        }
        let mut unit = None;
        if let Some(last) = tokens.last()
            && let Ok(lit) = syn::parse2::<LitStr>(quote::quote!(#last))
        {
            // a literal, possibly in the invisible group a macro_rules fragment makes
            unit = Some(lit);
            tokens.pop();
        }
        let end = tokens.last().map_or(colon.span, |t| t.span());
        let stream: proc_macro2::TokenStream = tokens.into_iter().collect();
        let start = convert(&parse_group(syn::Expr::parse, stream, end)?)?;
        Ok(VarDecl {
            docs,
            name,
            start,
            unit,
            high,
        })
    }
}

fn branch_end(input: ParseStream) -> syn::Result<Option<(Ident, Ident)>> {
    if input.peek(Token![*]) {
        input.parse::<Token![*]>()?;
        return Ok(None);
    }
    let node: Ident = input.parse()?;
    input.parse::<Token![.]>()?;
    Ok(Some((node, input.parse()?)))
}

impl Parse for BranchDecl {
    fn parse(input: ParseStream) -> syn::Result<Self> {
        let var = input.parse()?;
        input.parse::<Token![:]>()?;
        let from = branch_end(input)?;
        input.parse::<Token![->]>()?;
        let to = branch_end(input)?;
        Ok(BranchDecl { var, from, to })
    }
}

fn stmts(input: ParseStream) -> syn::Result<Vec<syn::Stmt>> {
    let content;
    let brace = braced!(content in input);
    let tokens = quantities(content.parse::<proc_macro2::TokenStream>()?);
    let mut stmts = parse_group(syn::Block::parse_within, tokens, brace.span.close())?;
    // a stray `;` (an empty statement) says nothing, as in Rust
    stmts
        .retain(|s| !matches!(s, syn::Stmt::Expr(syn::Expr::Verbatim(v), Some(_)) if v.is_empty()));
    Ok(stmts)
}

/// The name the quantity forms are rewritten to before syn parses them.
pub(crate) const QUANTITY: &str = "__hydro_quantity";

/// Rewrites the literal-with-unit forms that are not Rust, `1.0 "s"` and
/// `{1.0, "s"}`, into a call `__hydro_quantity(1.0, "s")`, which
/// [`raw`] reads (as it reads the Rust tuple `(1.0, "s")`).
fn quantities(tokens: proc_macro2::TokenStream) -> proc_macro2::TokenStream {
    use proc_macro2::{Delimiter, Group, Punct, Spacing, TokenTree as T};
    let is_number = |t: &T| matches!(t, T::Literal(l) if l.to_string().starts_with(|c: char| c.is_ascii_digit()));
    let is_string = |t: &T| matches!(t, T::Literal(l) if l.to_string().starts_with('"'));
    let call = |inner: Vec<T>, span: proc_macro2::Span| -> Vec<T> {
        let mut g = Group::new(Delimiter::Parenthesis, inner.into_iter().collect());
        g.set_span(span);
        vec![T::Ident(Ident::new(QUANTITY, span)), T::Group(g)]
    };
    let list: Vec<T> = tokens.into_iter().collect();
    let mut out = Vec::new();
    let mut k = 0;
    while k < list.len() {
        let t = &list[k];
        // `{1.0, "s"}` or `{-1.0, "s"}`
        if let T::Group(g) = t
            && g.delimiter() == Delimiter::Brace
        {
            let inner: Vec<T> = g.stream().into_iter().collect();
            let body = match inner.first() {
                Some(T::Punct(p)) if p.as_char() == '-' => &inner[1..],
                _ => &inner[..],
            };
            if let [n, T::Punct(c), u] = body
                && is_number(n)
                && c.as_char() == ','
                && is_string(u)
            {
                out.extend(call(inner.clone(), g.span()));
                k += 1;
                continue;
            }
            let mut g2 = Group::new(Delimiter::Brace, quantities(g.stream()));
            g2.set_span(g.span());
            out.push(T::Group(g2));
            k += 1;
            continue;
        }
        // `1.0 "s"`
        if is_number(t) && list.get(k + 1).is_some_and(is_string) {
            let comma = T::Punct(Punct::new(',', Spacing::Alone));
            out.extend(call(vec![t.clone(), comma, list[k + 1].clone()], t.span()));
            k += 2;
            continue;
        }
        if let T::Group(g) = t {
            let mut g2 = Group::new(g.delimiter(), quantities(g.stream()));
            g2.set_span(g.span());
            out.push(T::Group(g2));
        } else {
            out.push(t.clone());
        }
        k += 1;
    }
    out.into_iter().collect()
}

/// A number with its unit, in SI with its dimension.
fn quantity(value: &syn::Expr, unit: &syn::Expr) -> syn::Result<Expr> {
    let number = match raw(value)? {
        Expr::Num(v, _) => Some(v),
        Expr::Neg(x, _) => match *x {
            Expr::Num(v, _) => Some(-v),
            _ => None,
        },
        _ => None,
    };
    let Some(number) = number else {
        return Err(syn::Error::new_spanned(
            value,
            "a value with a unit is a number: (1.0, \"s\")",
        ));
    };
    let syn::Expr::Lit(syn::ExprLit {
        lit: syn::Lit::Str(u),
        ..
    }) = unit
    else {
        return Err(syn::Error::new_spanned(
            unit,
            "the unit is a string: (1.0, \"s\")",
        ));
    };
    let parsed = hydro_units::default_registry()
        .parse(&u.value())
        .map_err(|e| syn::Error::new(u.span(), e.to_string()))?;
    Ok(Expr::Quantity(parsed.to_si(number), parsed.dim, u.span()))
}

fn equations(stmts: &[syn::Stmt], errors: &mut Vec<syn::Error>) -> Vec<Equation> {
    let mut out = Vec::new();
    for s in stmts {
        match s {
            syn::Stmt::Expr(syn::Expr::Binary(b), _) if matches!(b.op, syn::BinOp::Eq(_)) => {
                match (convert(&b.left), convert(&b.right)) {
                    (Ok(lhs), Ok(rhs)) => out.push(Equation::Eq {
                        lhs,
                        rhs,
                        span: b.op.span(),
                    }),
                    (l, r) => errors.extend(l.err().into_iter().chain(r.err())),
                }
            }
            syn::Stmt::Expr(syn::Expr::If(i), _) => match equation_if(i, errors) {
                Ok(e) => out.push(e),
                Err(e) => errors.push(e),
            },
            other => errors.push(syn::Error::new_spanned(
                other,
                "expected an equation `lhs == rhs;` or an `if` of equations",
            )),
        }
    }
    out
}

fn equation_if(i: &syn::ExprIf, errors: &mut Vec<syn::Error>) -> syn::Result<Equation> {
    let mut arms = vec![(convert(&i.cond)?, equations(&i.then_branch.stmts, errors))];
    let mut otherwise = Vec::new();
    let mut tail = i.else_branch.as_ref();
    while let Some((_, e)) = tail {
        match &**e {
            syn::Expr::If(next) => {
                arms.push((
                    convert(&next.cond)?,
                    equations(&next.then_branch.stmts, errors),
                ));
                tail = next.else_branch.as_ref();
            }
            syn::Expr::Block(b) => {
                otherwise = equations(&b.block.stmts, errors);
                tail = None;
            }
            other => return Err(syn::Error::new_spanned(other, "expected `else { ... }`")),
        }
    }
    if i.else_branch.is_none() {
        return Err(syn::Error::new(
            i.if_token.span,
            "an `if` of equations needs an `else` branch with as many equations",
        ));
    }
    Ok(Equation::If {
        arms,
        otherwise,
        span: i.if_token.span,
    })
}

fn section<T: Parse>(input: ParseStream) -> syn::Result<Vec<T>> {
    let content;
    braced!(content in input);
    Ok(content
        .parse_terminated(T::parse, Token![,])?
        .into_iter()
        .collect())
}

fn section_semi<T: Parse>(input: ParseStream) -> syn::Result<Vec<T>> {
    let content;
    braced!(content in input);
    let mut out = Vec::new();
    while !content.is_empty() {
        out.push(content.parse()?);
        if !content.is_empty() {
            content.parse::<Token![;]>()?;
        }
    }
    Ok(out)
}

const SECTIONS: &str = "nodes, inputs, outputs, parameters, checks, fluid, variables, discrete, branches, intermediates, equations, events, components, connections";

fn assignments(input: ParseStream) -> syn::Result<Vec<(Ident, Expr)>> {
    let mut out = Vec::new();
    for s in stmts(input)? {
        match &s {
            syn::Stmt::Expr(syn::Expr::Assign(a), _) => match &*a.left {
                syn::Expr::Path(p) if p.path.get_ident().is_some() => out.push((
                    p.path.get_ident().cloned().expect("checked"),
                    convert(&a.right)?,
                )),
                l => return Err(syn::Error::new_spanned(l, "expected a discrete variable")),
            },
            other => {
                return Err(syn::Error::new_spanned(
                    other,
                    "expected `name = expression;`",
                ));
            }
        }
    }
    Ok(out)
}

impl Parse for EventDecl {
    fn parse(input: ParseStream) -> syn::Result<Self> {
        let kw: Ident = input.parse()?;
        if kw != "when" {
            return Err(syn::Error::new(
                kw.span(),
                "expected `when condition { ... } else { ... }`",
            ));
        }
        let cond = convert(&input.call(syn::Expr::parse_without_eager_brace)?)?;
        let then = assignments(input)?;
        let otherwise = if input.peek(Token![else]) {
            input.parse::<Token![else]>()?;
            assignments(input)?
        } else {
            Vec::new()
        };
        Ok(EventDecl {
            cond,
            then,
            otherwise,
        })
    }
}

/// `lo..=hi` or `lo..hi` as an index range over `var`.
fn index_range(var: Ident, e: &syn::Expr) -> syn::Result<IndexRange> {
    match e {
        syn::Expr::Range(r) => match (&r.start, &r.end) {
            (Some(lo), Some(hi)) => Ok(IndexRange {
                var,
                lo: convert(lo)?,
                hi: convert(hi)?,
                inclusive: matches!(r.limits, syn::RangeLimits::Closed(_)),
                text: quote::ToTokens::to_token_stream(r)
                    .to_string()
                    .replace(" ..= ", "..=")
                    .replace(" .. ", ".."),
            }),
            _ => Err(syn::Error::new_spanned(
                r,
                "a range needs both bounds: `lo..=hi`",
            )),
        },
        other => Err(syn::Error::new_spanned(
            other,
            "expected a range `lo..=hi` or `lo..hi`",
        )),
    }
}

impl Parse for SubDecl {
    fn parse(input: ParseStream) -> syn::Result<Self> {
        let name = input.parse()?;
        let array = if input.peek(syn::token::Bracket) {
            let content;
            syn::bracketed!(content in input);
            let var: Ident = content.parse()?;
            content.parse::<Token![in]>()?;
            let range: syn::Expr = content.parse()?;
            Some(index_range(var, &range)?)
        } else {
            None
        };
        input.parse::<Token![:]>()?;
        let ty = input.parse()?;
        let content;
        braced!(content in input);
        let (mut args, mut spread) = (Vec::new(), Vec::new());
        while !content.is_empty() {
            if content.peek(Token![..]) {
                content.parse::<Token![..]>()?;
                spread.push(content.parse()?);
                if !content.is_empty() {
                    content.parse::<Token![,]>()?;
                }
                continue;
            }
            let arg: Ident = content.parse()?;
            content.parse::<Token![:]>()?;
            let e: syn::Expr = content.parse()?;
            args.push((arg, convert(&e)?));
            if !content.is_empty() {
                content.parse::<Token![,]>()?;
            }
        }
        Ok(SubDecl {
            name,
            ty,
            args,
            spread,
            array,
        })
    }
}

fn conn_end(e: &syn::Expr) -> syn::Result<ConnEnd> {
    let ident = |e: &syn::Expr| match e {
        syn::Expr::Path(p) => p.path.get_ident().cloned(),
        _ => None,
    };
    match e {
        syn::Expr::Path(p) if p.path.get_ident().is_some() => Ok(ConnEnd {
            part: None,
            index: None,
            port: p.path.get_ident().cloned().expect("checked"),
        }),
        syn::Expr::Field(f) => match (&*f.base, &f.member) {
            (base, syn::Member::Named(m)) if ident(base).is_some() => Ok(ConnEnd {
                part: ident(base),
                index: None,
                port: m.clone(),
            }),
            (syn::Expr::Index(ix), syn::Member::Named(m)) if ident(&ix.expr).is_some() => {
                Ok(ConnEnd {
                    part: ident(&ix.expr),
                    index: Some(convert(&ix.index)?),
                    port: m.clone(),
                })
            }
            _ => Err(syn::Error::new_spanned(
                f,
                "expected `part.port` or `part[index].port`",
            )),
        },
        other => Err(syn::Error::new_spanned(
            other,
            "expected a port `A` or `part.port`",
        )),
    }
}

/// `connect(a, b);` or `for i in lo..=hi { connect(...); ... }`
fn connection(s: &syn::Stmt) -> syn::Result<Connection> {
    match s {
        syn::Stmt::Expr(syn::Expr::Call(c), _)
            if matches!(&*c.func, syn::Expr::Path(p) if p.path.is_ident("connect"))
                && c.args.len() == 2 =>
        {
            Ok(Connection::Connect(
                conn_end(&c.args[0])?,
                conn_end(&c.args[1])?,
            ))
        }
        syn::Stmt::Expr(syn::Expr::ForLoop(f), _) => {
            let var = match &*f.pat {
                syn::Pat::Ident(p) => p.ident.clone(),
                other => return Err(syn::Error::new_spanned(other, "expected a loop variable")),
            };
            let range = index_range(var, &f.expr)?;
            let body = f
                .body
                .stmts
                .iter()
                .map(connection)
                .collect::<syn::Result<Vec<_>>>()?;
            Ok(Connection::For(range, body))
        }
        _ => Err(syn::Error::new_spanned(
            s,
            "expected `connect(a, b);` or `for i in lo..=hi { ... }`",
        )),
    }
}

impl Parse for ComponentDef {
    fn parse(input: ParseStream) -> syn::Result<Self> {
        let mut def = ComponentDef {
            docs: Vec::new(),
            vis: Visibility::Inherited,
            name: Ident::new("_", proc_macro2::Span::call_site()),
            extends: Vec::new(),
            modifiers: Vec::new(),
            bases: Vec::new(),
            functions: Vec::new(),
            domains: Vec::new(),
            nodes: Vec::new(),
            inputs: Vec::new(),
            outputs: Vec::new(),
            params: Vec::new(),
            checks: Vec::new(),
            fluid: Vec::new(),
            variables: Vec::new(),
            branches: Vec::new(),
            intermediates: Vec::new(),
            equations: Vec::new(),
            components: Vec::new(),
            connections: Vec::new(),
            discrete: Vec::new(),
            events: Vec::new(),
        };
        let mut errors: Vec<syn::Error> = Vec::new();
        // the members of the partials it extends, handed in by their
        // macros ahead of the declaration: `@base [Partial { sections }]`
        // and the functions it calls: `@function [fn name(..) { .. }]`,
        // and the domains of its nodes: `@domain [Hydraulic { .. }]`
        let mut handed: Vec<(Ident, proc_macro2::TokenStream)> = Vec::new();
        while input.peek(Token![@]) {
            input.parse::<Token![@]>()?;
            let kw: Ident = input.parse()?;
            let group;
            bracketed!(group in input);
            if kw == "function" {
                def.functions.push(group.parse()?);
                continue;
            }
            if kw == "domain" {
                def.domains.push(group.parse()?);
                continue;
            }
            if kw != "base" {
                return Err(syn::Error::new(kw.span(), "expected `@base [..]`"));
            }
            let label: Ident = group.parse()?;
            let body;
            braced!(body in group);
            handed.push((label, body.parse()?));
        }
        def.docs = docs(&input.call(Attribute::parse_outer)?)?;
        def.vis = input.parse()?;
        def.name = input.parse()?;
        if input.peek(Ident) && input.fork().parse::<Ident>()? == "extends" {
            input.parse::<Ident>()?;
            loop {
                def.extends.push(input.call(syn::Path::parse_mod_style)?);
                if input.peek(syn::token::Paren) {
                    let content;
                    syn::parenthesized!(content in input);
                    let modifiers = content.parse_terminated(ParamDecl::parse, Token![,])?;
                    def.modifiers.extend(modifiers);
                }
                if !input.peek(Token![,]) {
                    break;
                }
                input.parse::<Token![,]>()?;
            }
        }
        // the bases' members in the order of the `extends` list (their
        // macros answer one at a time, each in front of the last)
        sort_by_extends(&mut handed, &def.extends);
        for (label, tokens) in handed {
            let first = def.params.len();
            syn::parse::Parser::parse2(
                |body: ParseStream| sections(&mut def, body, &mut errors),
                tokens,
            )?;
            let names = def.params[first..].iter().map(|p| p.name.clone()).collect();
            def.bases.push((label, names));
        }
        let body;
        braced!(body in input);
        let inherited = (def.components.len(), def.connections.len());
        sections(&mut def, &body, &mut errors)?;
        // a composite's own parts and wiring come first, then those it
        // inherits: the network's blocks in the order they had before the
        // parts moved into partials (the order of the unknowns, and so the
        // rounding of a run, follows it)
        def.components.rotate_left(inherited.0);
        def.connections.rotate_left(inherited.1);
        match errors.into_iter().reduce(|mut a, b| {
            a.combine(b);
            a
        }) {
            Some(e) => Err(e),
            None => Ok(def),
        }
    }
}

/// `name = expression;`: an intermediate, or a local name of a function.
fn definition(s: &syn::Stmt) -> syn::Result<(Ident, Expr)> {
    let syn::Stmt::Expr(syn::Expr::Assign(a), _) = s else {
        return Err(syn::Error::new_spanned(s, "expected `name = expression;`"));
    };
    let e = convert(&a.right)?;
    match &*a.left {
        syn::Expr::Path(p) if p.path.get_ident().is_some() => {
            Ok((p.path.get_ident().cloned().expect("checked"), e))
        }
        l => Err(syn::Error::new_spanned(l, "expected a name")),
    }
}

impl Parse for FunctionDef {
    /// `fn name(x: "m", y: "Pa" = default, z) -> "unit" { fluid { rho }
    /// local = expr; ...; result }`, after its docs and visibility.
    fn parse(input: ParseStream) -> syn::Result<Self> {
        input.call(Attribute::parse_outer)?;
        input.parse::<Visibility>()?;
        input.parse::<Token![fn]>()?;
        let name: Ident = input.parse()?;
        let content;
        syn::parenthesized!(content in input);
        // the quantity forms (`1e4 "Pa"`) rewritten before syn reads the defaults
        let args = syn::parse::Parser::parse2(
            |list: ParseStream| {
                let mut args = Vec::new();
                while !list.is_empty() {
                    let arg: Ident = list.parse()?;
                    let unit = if list.peek(Token![:]) {
                        list.parse::<Token![:]>()?;
                        Some(list.parse::<LitStr>()?)
                    } else {
                        None
                    };
                    let default = if list.peek(Token![=]) {
                        list.parse::<Token![=]>()?;
                        Some(convert(&list.parse::<syn::Expr>()?)?)
                    } else {
                        None
                    };
                    args.push((arg, unit, default));
                    if !list.is_empty() {
                        list.parse::<Token![,]>()?;
                    }
                }
                Ok(args)
            },
            quantities(content.parse()?),
        )?;
        let ret = if input.peek(Token![->]) {
            input.parse::<Token![->]>()?;
            Some(input.parse::<LitStr>()?)
        } else {
            None
        };
        let body_group;
        braced!(body_group in input);
        let mut fluid = Vec::new();
        if body_group.peek(Ident) && body_group.fork().parse::<Ident>()? == "fluid" {
            body_group.parse::<Ident>()?;
            fluid = section(&body_group)?;
        }
        let rest: proc_macro2::TokenStream = body_group.parse()?;
        let block = proc_macro2::Group::new(proc_macro2::Delimiter::Brace, rest);
        let stmts = syn::parse::Parser::parse2(stmts, block.into_token_stream())?;
        let (last, lets) = match stmts.split_last() {
            Some((syn::Stmt::Expr(e, None), lets)) => (convert(e)?, lets),
            _ => {
                return Err(syn::Error::new(
                    name.span(),
                    "a function's body ends with its result, an expression without `;`",
                ));
            }
        };
        let locals = lets.iter().map(definition).collect::<syn::Result<_>>()?;
        Ok(FunctionDef {
            name,
            args,
            ret,
            fluid,
            locals,
            body: last,
        })
    }
}

/// Orders the members handed in by the bases (`(label, tokens)`) as the
/// `extends` list names the bases (a stable sort: a base's own bases stay
/// ahead of it).
pub(crate) fn sort_by_extends<T>(handed: &mut [(Ident, T)], extends: &[syn::Path]) {
    handed.sort_by_key(|(label, _)| {
        extends
            .iter()
            .position(|p| p.segments.last().is_some_and(|s| s.ident == *label))
            .unwrap_or(usize::MAX)
    });
}

/// A modifier of an inherited parameter, `extends Base(opening_max: 5e-3
/// "m")` (Modelica's `extends Base(p = v)`): a new default (and, if given,
/// a new doc) for a parameter of the same kind that a base declares.
fn modify(def: &mut ComponentDef, m: ParamDecl, errors: &mut Vec<syn::Error>) {
    let inherited = def.bases.iter().any(|(_, names)| names.contains(&m.name));
    match def.params.iter_mut().find(|p| p.name == m.name) {
        Some(p)
            if inherited && std::mem::discriminant(&p.kind) == std::mem::discriminant(&m.kind) =>
        {
            p.kind = m.kind;
            if !m.docs.is_empty() {
                p.docs = m.docs;
            }
        }
        Some(_) if inherited => errors.push(syn::Error::new(
            m.name.span(),
            format!(
                "`{}` is inherited as another kind of parameter (a number stays a number, \
                 an option an option, a table a table of the same shape)",
                m.name
            ),
        )),
        _ => errors.push(syn::Error::new(
            m.name.span(),
            format!("`{}` is no parameter of the partials extended here", m.name),
        )),
    }
}

/// The sections of one body (the declaration's own, or a partial's) into
/// `def`, after what is there; each section at most once per body.
fn sections(
    def: &mut ComponentDef,
    body: ParseStream,
    errors: &mut Vec<syn::Error>,
) -> syn::Result<()> {
    {
        let mut seen: Vec<String> = Vec::new();
        while !body.is_empty() {
            let kw: Ident = body.parse()?;
            let k = kw.to_string();
            if seen.contains(&k) {
                errors.push(syn::Error::new(
                    kw.span(),
                    format!("duplicate section `{k}`"),
                ));
            }
            seen.push(k.clone());
            match k.as_str() {
                "nodes" => def.nodes.extend(section(body)?),
                "inputs" => def.inputs.extend(section(body)?),
                "outputs" => def.outputs.extend(section(body)?),
                "parameters" => def.params.extend(section(body)?),
                "variables" => def.variables.extend(section(body)?),
                "fluid" => def.fluid.extend(section(body)?),
                "branches" => def.branches.extend(section_semi(body)?),
                "checks" => {
                    for s in stmts(body)? {
                        match &s {
                            syn::Stmt::Expr(e, _) => match convert(e) {
                                Ok(c) => def.checks.push((c, quote::quote!(#e).to_string())),
                                Err(e) => errors.push(e),
                            },
                            other => {
                                errors.push(syn::Error::new_spanned(other, "expected a condition"))
                            }
                        }
                    }
                }
                "intermediates" => {
                    for s in stmts(body)? {
                        match definition(&s) {
                            Ok(d) => def.intermediates.push(d),
                            Err(e) => errors.push(e),
                        }
                    }
                }
                "equations" => {
                    let s = stmts(body)?;
                    def.equations.extend(equations(&s, errors));
                }
                "components" => def.components.extend(section(body)?),
                "discrete" => def.discrete.extend(section(body)?),
                "events" => {
                    let content;
                    braced!(content in body);
                    while !content.is_empty() {
                        def.events.push(content.parse()?);
                    }
                }
                "connections" => {
                    for s in stmts(body)? {
                        match connection(&s) {
                            Ok(c) => def.connections.push(c),
                            Err(e) => errors.push(e),
                        }
                    }
                }
                _ => {
                    return Err(syn::Error::new(
                        kw.span(),
                        format!("unknown section `{k}`; expected one of: {SECTIONS}"),
                    ));
                }
            }
        }
    }
    Ok(())
}

/// Once every base is merged: applies the modifiers of inherited
/// parameters, and resolves every part's `..Base` into arguments (each
/// parameter of the partial `Base` that the declaration extends, passed
/// under its own name, unless the part's arguments name it already).
pub(crate) fn resolve_inherited(def: &mut ComponentDef) -> syn::Result<()> {
    let mut errors: Vec<syn::Error> = Vec::new();
    for m in std::mem::take(&mut def.modifiers) {
        modify(def, m, &mut errors);
    }
    for part in &mut def.components {
        for base in std::mem::take(&mut part.spread) {
            let members: Vec<&Ident> = def
                .bases
                .iter()
                .filter(|(label, _)| *label == base)
                .flat_map(|(_, names)| names)
                .collect();
            if members.is_empty() {
                errors.push(syn::Error::new(
                    base.span(),
                    format!(
                        "`..{base}`: `{}` extends no partial `{base}` with parameters",
                        def.name
                    ),
                ));
            }
            for name in members {
                if !part.args.iter().any(|(a, _)| a == name) {
                    let arg = Ident::new(&name.to_string(), base.span());
                    part.args.push((arg.clone(), Expr::Name(arg)));
                }
            }
        }
    }
    match errors.into_iter().reduce(|mut a, b| {
        a.combine(b);
        a
    }) {
        Some(e) => Err(e),
        None => Ok(()),
    }
}

/// syn expression -> DSL expression.
pub(crate) fn convert(e: &syn::Expr) -> syn::Result<Expr> {
    Ok(fix_pow(raw(e)?))
}

fn raw(e: &syn::Expr) -> syn::Result<Expr> {
    use syn::Expr as E;
    Ok(match e {
        E::Lit(l) => match &l.lit {
            syn::Lit::Float(f) => Expr::Num(finite(f.base10_parse()?, f.span())?, f.span()),
            syn::Lit::Int(i) => Expr::Num(finite(i.base10_parse()?, i.span())?, i.span()),
            syn::Lit::Str(s) => Expr::Str(s.clone()),
            syn::Lit::Bool(b) => Expr::Num(if b.value { 1.0 } else { 0.0 }, b.span),
            other => return Err(syn::Error::new_spanned(other, "unsupported literal")),
        },
        E::Path(p) => match p.path.get_ident() {
            Some(i) => Expr::Name(i.clone()),
            None => return Err(syn::Error::new_spanned(p, "expected a name")),
        },
        E::Field(f) => match (&*f.base, &f.member) {
            (E::Path(p), syn::Member::Named(m)) if p.path.get_ident().is_some() => {
                Expr::Port(p.path.get_ident().cloned().expect("checked"), m.clone())
            }
            _ => return Err(syn::Error::new_spanned(f, "expected `node.variable`")),
        },
        E::Call(c)
            if matches!(&*c.func, E::Path(p) if p.path.is_ident(QUANTITY)) && c.args.len() == 2 =>
        {
            quantity(&c.args[0], &c.args[1])?
        }
        E::Tuple(t) if t.elems.len() == 2 => quantity(&t.elems[0], &t.elems[1])?,
        E::Call(c) => {
            let name = match &*c.func {
                E::Path(p) if p.path.get_ident().is_some() => {
                    p.path.get_ident().cloned().expect("checked")
                }
                other => return Err(syn::Error::new_spanned(other, "expected a function name")),
            };
            Expr::Call(name, c.args.iter().map(raw).collect::<syn::Result<_>>()?)
        }
        E::Paren(p) => Expr::Paren(Box::new(raw(&p.expr)?)),
        E::Group(g) => raw(&g.expr)?,
        E::Unary(u) => match u.op {
            syn::UnOp::Neg(t) => Expr::Neg(Box::new(raw(&u.expr)?), t.span),
            syn::UnOp::Not(t) => Expr::Not(Box::new(raw(&u.expr)?), t.span),
            _ => return Err(syn::Error::new_spanned(u, "unsupported operator")),
        },
        E::Binary(b) => {
            use syn::BinOp as B;
            let op = match b.op {
                B::Add(_) => BinOp::Add,
                B::Sub(_) => BinOp::Sub,
                B::Mul(_) => BinOp::Mul,
                B::Div(_) => BinOp::Div,
                B::BitXor(_) => BinOp::Pow,
                B::Lt(_) => BinOp::Lt,
                B::Le(_) => BinOp::Le,
                B::Gt(_) => BinOp::Gt,
                B::Ge(_) => BinOp::Ge,
                B::Eq(_) => BinOp::Eq,
                B::Ne(_) => BinOp::Ne,
                B::And(_) => BinOp::And,
                B::Or(_) => BinOp::Or,
                _ => return Err(syn::Error::new_spanned(b.op, "unsupported operator")),
            };
            Expr::Binary(
                op,
                Box::new(raw(&b.left)?),
                Box::new(raw(&b.right)?),
                b.op.span(),
            )
        }
        E::If(i) => {
            let then = block_expr(&i.then_branch)?;
            let Some((_, els)) = &i.else_branch else {
                return Err(syn::Error::new(
                    i.if_token.span,
                    "an `if` expression needs an `else`",
                ));
            };
            let els = match &**els {
                E::Block(b) => block_expr(&b.block)?,
                other => raw(other)?,
            };
            Expr::If(
                Box::new(raw(&i.cond)?),
                Box::new(then),
                Box::new(els),
                i.if_token.span,
            )
        }
        E::Block(b) => block_expr(&b.block)?,
        other => return Err(syn::Error::new_spanned(other, "unsupported expression")),
    })
}

fn block_expr(b: &syn::Block) -> syn::Result<Expr> {
    match b.stmts.as_slice() {
        [syn::Stmt::Expr(e, None)] => raw(e),
        _ => Err(syn::Error::new(
            b.brace_token.span.join(),
            "expected a single expression in this branch",
        )),
    }
}

/// An item of a flattened arithmetic expression.
enum Item {
    Operand(Expr),
    Op(BinOp, proc_macro2::Span),
    Neg(proc_macro2::Span),
}

fn arith(op: BinOp) -> bool {
    matches!(
        op,
        BinOp::Add | BinOp::Sub | BinOp::Mul | BinOp::Div | BinOp::Pow
    )
}

/// Flattens a maximal arithmetic subtree (as Rust grouped it) into infix items.
fn flatten(e: Expr, out: &mut Vec<Item>) {
    match e {
        Expr::Binary(op, l, r, s) if arith(op) => {
            flatten(*l, out);
            out.push(Item::Op(op, s));
            flatten(*r, out);
        }
        Expr::Neg(x, s) => {
            out.push(Item::Neg(s));
            flatten(*x, out);
        }
        other => out.push(Item::Operand(fix_pow(other))),
    }
}

fn precedence(op: BinOp) -> u8 {
    match op {
        BinOp::Add | BinOp::Sub => 1,
        BinOp::Mul | BinOp::Div => 2,
        _ => 4,
    }
}

/// Precedence climbing over the items: `+ -` < `* /` < unary minus < `^` (right-associative).
fn climb(items: &mut std::iter::Peekable<std::vec::IntoIter<Item>>, min: u8) -> Expr {
    let mut lhs = match items.next() {
        Some(Item::Operand(e)) => e,
        Some(Item::Neg(s)) => Expr::Neg(Box::new(climb(items, 3)), s),
        // unreachable for items built by `flatten`; keep a harmless operand
        _ => Expr::Num(0.0, proc_macro2::Span::call_site()),
    };
    while let Some(Item::Op(op, _)) = items.peek() {
        let (op, prec) = (*op, precedence(*op));
        if prec < min {
            break;
        }
        let Some(Item::Op(_, s)) = items.next() else {
            break;
        };
        // `^` is right-associative and binds its right operand tighter than unary minus
        let next = if op == BinOp::Pow { prec } else { prec + 1 };
        let rhs = climb(items, next);
        lhs = Expr::Binary(op, Box::new(lhs), Box::new(rhs), s);
    }
    lhs
}

/// Re-reads `^` as power: Rust parses it as bit-xor, below `+ - * /` and
/// unary minus; every maximal arithmetic subtree is flattened and regrouped
/// with the precedence of mathematics (`-x^2` is `-(x^2)`, `a*b^c - d` is
/// `(a*(b^c)) - d`).
fn fix_pow(e: Expr) -> Expr {
    match e {
        Expr::Binary(op, ..) if arith(op) => regroup(e),
        Expr::Neg(..) => regroup(e),
        Expr::Binary(op, l, r, s) => {
            Expr::Binary(op, Box::new(fix_pow(*l)), Box::new(fix_pow(*r)), s)
        }
        Expr::Not(x, s) => Expr::Not(Box::new(fix_pow(*x)), s),
        Expr::Call(f, args) => Expr::Call(f, args.into_iter().map(fix_pow).collect()),
        Expr::If(c, a, b, s) => Expr::If(
            Box::new(fix_pow(*c)),
            Box::new(fix_pow(*a)),
            Box::new(fix_pow(*b)),
            s,
        ),
        Expr::Paren(x) => Expr::Paren(Box::new(fix_pow(*x))),
        other => other,
    }
}

fn regroup(e: Expr) -> Expr {
    let mut items = Vec::new();
    flatten(e, &mut items);
    climb(&mut items.into_iter().peekable(), 0)
}
