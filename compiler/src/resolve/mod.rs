//! AST + tables → IR.
