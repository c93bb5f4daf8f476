//! Domains: declared in the library, handed to the components whose ports
//! name them.
//!
//! `domain! { pub Hydraulic { across p: "Pa", through q: "m^3/s", fluid } }`
//! declares the marker type `Hydraulic` (which types the circuit's port
//! handles, `Port<Hydraulic>`) and, under the same name, the macro through
//! which a component's ports learn the domain's variables (the callback
//! pattern of `inherit`): a declaration with a node `A: Hydraulic` whose
//! domain has not been handed in yet expands to `Hydraulic! { @domain [
//! <the declaration> ] }`, and the domain's macro answers `component! {
//! @domain [Hydraulic { across p: "Pa", through q: "m^3/s", fluid }] <the
//! declaration> }`. One `use` of the name brings both the type and the
//! macro. The macro is exported (hidden, at the crate's root) when the
//! domain is `pub`, so that other crates' components can name it too.

use proc_macro2::{Ident, Span, TokenStream};
use quote::{format_ident, quote};
use syn::parse::{Parse, ParseStream};
use syn::{Attribute, LitStr, Token, Visibility, braced};

/// A domain's variables, as `domain!` declares them and as its macro hands
/// them to components.
pub(crate) struct DomainDef {
    /// The marker type's name (`Hydraulic`), which ports write.
    pub label: Ident,
    /// The across variable's name and unit.
    pub across: (Ident, LitStr),
    /// The through variable's name and unit.
    pub through: (Ident, LitStr),
    /// Whether the domain carries a working fluid.
    pub fluid: bool,
}

impl DomainDef {
    /// The lowercase name of the domain (`Hydraulic` -> `hydraulic`,
    /// `MagneticFlux` -> `magnetic_flux`).
    pub fn name(&self) -> String {
        let mut out = String::new();
        for (i, c) in self.label.to_string().chars().enumerate() {
            if c.is_uppercase() && i > 0 {
                out.push('_');
            }
            out.extend(c.to_lowercase());
        }
        out
    }

    /// What its macro hands to a component: `@domain [Label { .. }]`.
    pub fn handed(&self) -> TokenStream {
        let (label, (a, au), (t, tu)) = (&self.label, &self.across, &self.through);
        let fluid = self.fluid.then(|| quote!(, fluid));
        quote!(@domain [#label { across #a: #au, through #t: #tu #fluid }])
    }
}

impl Parse for DomainDef {
    fn parse(input: ParseStream) -> syn::Result<Self> {
        let label: Ident = input.parse()?;
        let body;
        braced!(body in input);
        let variable = |kw: &str| -> syn::Result<(Ident, LitStr)> {
            let k: Ident = body.parse()?;
            if k != kw {
                return Err(syn::Error::new(k.span(), format!("expected `{kw}`")));
            }
            let name: Ident = body.parse()?;
            body.parse::<Token![:]>()?;
            let unit: LitStr = body.parse()?;
            if let Err(e) = hydro_units::default_registry().parse(&unit.value()) {
                return Err(syn::Error::new(unit.span(), e.to_string()));
            }
            Ok((name, unit))
        };
        let across = variable("across")?;
        body.parse::<Token![,]>()?;
        let through = variable("through")?;
        let mut fluid = false;
        if body.parse::<Option<Token![,]>>()?.is_some() && !body.is_empty() {
            let k: Ident = body.parse()?;
            if k != "fluid" {
                return Err(syn::Error::new(
                    k.span(),
                    "expected `fluid` (the domain carries a working fluid) or the end",
                ));
            }
            fluid = true;
            body.parse::<Option<Token![,]>>()?;
        }
        if !body.is_empty() {
            return Err(body.error("unexpected tokens after the domain's variables"));
        }
        if across.0 == through.0 {
            return Err(syn::Error::new(
                through.0.span(),
                "the through variable needs a name of its own",
            ));
        }
        Ok(DomainDef {
            label,
            across,
            through,
            fluid,
        })
    }
}

/// A `domain!` invocation's documentation, visibility and domain.
pub(crate) fn declaration(
    input: TokenStream,
) -> syn::Result<(Vec<Attribute>, Visibility, DomainDef)> {
    syn::parse::Parser::parse2(
        |input: ParseStream| {
            let attrs = input.call(Attribute::parse_outer)?;
            let vis: Visibility = input.parse()?;
            let def: DomainDef = input.parse()?;
            Ok((attrs, vis, def))
        },
        input,
    )
}

/// `domain!`: the marker type, its `DomainType` and the macro that hands
/// the domain to components.
pub(crate) fn expand(input: TokenStream) -> syn::Result<TokenStream> {
    let (attrs, vis, def) = declaration(input)?;
    let docs = crate::parse::docs(&attrs)?;
    let label = &def.label;
    let name = def.name();
    let ((a, au), (t, tu)) = (&def.across, &def.through);
    let (a_s, t_s) = (a.to_string(), t.to_string());
    let fluid = def.fluid;
    let summary = format!(
        "A domain: across `{a}` [{}], through `{t}` [{}]{}.",
        au.value(),
        tu.value(),
        if fluid {
            ", carrying a working fluid"
        } else {
            ""
        }
    );
    let hidden = format_ident!("__hydro_domain_{}", label, span = Span::call_site());
    let handed = def.handed();
    let exported = crate::inherit::hidden_macro(
        &vis,
        label,
        &hidden,
        TokenStream::new(),
        quote! {
            (@domain [$($declaration:tt)*]) => {
                ::hydro_macros::component! {
                    #handed
                    $($declaration)*
                }
            };
        },
    );
    Ok(quote! {
        #(#[doc = #docs])*
        #[doc = ""]
        #[doc = #summary]
        #[derive(Clone, Copy, Debug)]
        #vis struct #label;

        impl ::hydro_core::component::domain::DomainType for #label {
            const DOMAIN: ::hydro_core::component::Domain = ::hydro_core::component::Domain {
                name: #name,
                across: (#a_s, #au),
                through: (#t_s, #tu),
                fluid: #fluid,
            };
        }

        #exported
    })
}

/// The first domain that a node of `def` names and that has not been
/// handed in yet.
pub(crate) fn unresolved(def: &crate::ast::ComponentDef) -> Option<&Ident> {
    def.nodes
        .iter()
        .map(|n| &n.domain)
        .find(|d| !def.domains.iter().any(|h| h.label == **d))
}

/// The expansion that asks `domain` for its variables.
pub(crate) fn ask(domain: &Ident, input: TokenStream) -> TokenStream {
    quote!(#domain! { @domain [ #input ] })
}
