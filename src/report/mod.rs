//! Headless outputs over the same simulation: the text and JSON summary of an
//! experiment, its curve as CSV, Figure 7 as SVG, and a sweep table; where
//! they go, and text from files made safe to print.
pub mod compare;
pub mod csv;
pub mod outputs;
pub mod printable;
pub mod steps;
pub mod summary;
pub mod svg;
pub mod sweep;
