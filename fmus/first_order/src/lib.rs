//! first_order FMU.
