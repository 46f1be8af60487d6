//! The `mobot` Python package (pyo3 + maturin).
//!
//! Nothing is implemented here yet: the bindings arrive with the Python issue. Until then this
//! crate is an empty library so the workspace has its final shape.
