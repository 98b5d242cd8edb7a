//! Unit tests of the right-hand side's steps.
