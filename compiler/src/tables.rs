//! TOML tables with source positions.
