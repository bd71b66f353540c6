//! Structural checks on a finished [`Model`](super::Model).
