//! `snnc inspect`: what a model builds.
