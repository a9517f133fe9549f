//! physics.md: to be written.
