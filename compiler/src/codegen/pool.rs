//! The constant pool: every table of a generated network (encoders, biases, decoder
//! columns, initial voltages, synapse lists) in one little-endian blob, each table at a
//! multiple of 64 bytes, and the typed `static` view the generated code reads it through
//! (`snnc_runtime::blob::view`, checked at compile time).

use proc_macro2::{Ident, TokenStream};
use quote::{format_ident, quote};

use ::snnc_runtime::Real;

/// A float type the generator can emit.
pub trait Emit: Real {
    const RUST: &'static str;
    fn bytes(self, out: &mut Vec<u8>);
    /// A literal of this type: exact (Rust's shortest round-trip form).
    fn lit(self) -> TokenStream;
}

impl Emit for f64 {
    const RUST: &'static str = "f64";
    fn bytes(self, out: &mut Vec<u8>) {
        out.extend_from_slice(&self.to_le_bytes());
    }
    fn lit(self) -> TokenStream {
        float_lit(self, "f64")
    }
}

impl Emit for f32 {
    const RUST: &'static str = "f32";
    fn bytes(self, out: &mut Vec<u8>) {
        out.extend_from_slice(&self.to_le_bytes());
    }
    fn lit(self) -> TokenStream {
        float_lit(f64::from(self), "f32")
    }
}

/// `x` as a literal of type `ty` (`f64` or `f32`); `x` must be exactly representable in
/// `ty` for `f32`, which holds for values converted from it.
pub fn float_lit(x: f64, ty: &str) -> TokenStream {
    let t = format_ident!("{}", ty);
    if x.is_nan() {
        return quote!(#t::NAN);
    }
    if x.is_infinite() {
        return if x > 0.0 { quote!(#t::INFINITY) } else { quote!(#t::NEG_INFINITY) };
    }
    let text = if ty == "f32" { format!("{:?}{ty}", x.abs() as f32) } else { format!("{:?}{ty}", x.abs()) };
    let lit: proc_macro2::Literal = text.parse().expect("a float literal");
    if x.is_sign_negative() {
        quote!((-#lit))
    } else {
        quote!(#lit)
    }
}

pub fn usize_lit(x: usize) -> proc_macro2::Literal {
    proc_macro2::Literal::usize_unsuffixed(x)
}

#[derive(Default)]
pub struct Pool {
    pub bytes: Vec<u8>,
    pub statics: Vec<TokenStream>,
}

impl Pool {
    fn align(&mut self) -> usize {
        while !self.bytes.len().is_multiple_of(64) {
            self.bytes.push(0);
        }
        self.bytes.len()
    }

    /// A typed view of the table at `offset`, through the runtime's checked `blob::view`
    /// (no `unsafe` in generated code).
    fn view(&mut self, name: &Ident, ty: TokenStream, offset: usize, doc: &str) {
        let off = usize_lit(offset);
        self.statics.push(quote! {
            #[doc = #doc]
            static #name: &#ty = ::snnc_runtime::blob::view(&BLOB, #off);
        });
    }

    /// A `[F; n]` table.
    pub fn vector<F: Emit>(&mut self, name: &Ident, values: &[F], doc: &str) {
        let off = self.align();
        values.iter().for_each(|v| v.bytes(&mut self.bytes));
        let n = usize_lit(values.len());
        self.view(name, quote!([F; #n]), off, doc);
    }

    /// A `[[F; inner]; values.len() / inner]` table.
    pub fn matrix<F: Emit>(&mut self, name: &Ident, values: &[F], inner: usize, doc: &str) {
        let off = self.align();
        values.iter().for_each(|v| v.bytes(&mut self.bytes));
        let (i, o) = (usize_lit(inner), usize_lit(values.len() / inner.max(1)));
        self.view(name, quote!([[F; #i]; #o]), off, doc);
    }

    /// A `[u32; n]` table.
    pub fn indices(&mut self, name: &Ident, values: &[u32], doc: &str) {
        let off = self.align();
        values.iter().for_each(|v| self.bytes.extend_from_slice(&v.to_le_bytes()));
        let n = usize_lit(values.len());
        self.view(name, quote!([u32; #n]), off, doc);
    }
}
