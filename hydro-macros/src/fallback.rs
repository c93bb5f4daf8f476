//! The stub emitted beside compile errors, so that one mistake does not cascade
//! into errors at every use of the component.

use proc_macro2::TokenStream;
use quote::quote;

use crate::ast::ComponentDef;

/// A unit struct of the component's name with `Default`.
pub(crate) fn stub(def: &ComponentDef) -> TokenStream {
    let (vis, name) = (&def.vis, &def.name);
    quote! {
        #[derive(Clone, Debug, Default)]
        #vis struct #name;
    }
}
