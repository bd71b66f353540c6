//! Where a vector lives in the generated network: a state field or a slice of one, a
//! delay line's read side, or one value read as a whole row of equal elements.

use super::super::pool::usize_lit;
use proc_macro2::{Ident, TokenStream};
use quote::quote;

/// An `len`-vector at `base[off..]`, or (`broadcast`) one value at `base[off]` read as
/// `len` equal elements.
#[derive(Clone)]
pub(super) struct Place {
    pub base: TokenStream,
    pub off: usize,
    pub len: usize,
    pub broadcast: bool,
}

impl Place {
    pub fn new(base: TokenStream, off: usize, len: usize) -> Place {
        Place { base, off, len, broadcast: false }
    }

    pub fn field(name: &Ident, len: usize) -> Place {
        Place::new(quote!(self.#name), 0, len)
    }

    /// The same storage read as `len` copies of its first element.
    pub fn broadcast(self, len: usize) -> Place {
        Place { len, broadcast: true, ..self }
    }

    /// Element `r` (an expression).
    pub fn at(&self, r: TokenStream) -> TokenStream {
        let b = &self.base;
        if self.broadcast {
            return self.at_lit(0);
        }
        if self.off == 0 {
            quote!(#b[#r])
        } else {
            let o = usize_lit(self.off);
            quote!(#b[#o + #r])
        }
    }

    pub fn at_lit(&self, r: usize) -> TokenStream {
        let b = &self.base;
        let i = usize_lit(self.off + if self.broadcast { 0 } else { r });
        quote!(#b[#i])
    }
}
