//! mrsim library.
