//! `snnc fmt`: canonical layout of a `.snn` file.
